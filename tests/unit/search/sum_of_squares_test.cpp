// The untrusted sum-of-squares search: what it finds (the course's cases), and that it answers
// nullopt, never a wrong decomposition, for what is not a sum of squares.
#include <catch2/catch.hpp>

#include "search/sum_of_squares.h"

using dc::search::sum_of_squares;
using GiNaC::ex;
using GiNaC::symbol;

namespace {

// p = sum w b^2, every w > 0
bool decomposes(const ex& p) {
  const auto s = sum_of_squares(p);
  if (!s) return false;
  ex rest = p;
  for (const auto& w : *s) {
    if (!w.weight.is_positive()) return false;
    rest -= w.weight * GiNaC::pow(w.base, 2);
  }
  return GiNaC::expand(rest).is_zero();
}

}  // namespace

TEST_CASE("sum_of_squares finds norms, completed squares and Lagrange's identity",
          "[search][squares]") {
  symbol x("x"), y("y"), q0("q0"), q1("q1"), q2("q2"), q3("q3");
  CHECK(decomposes(x * x + y * y));
  CHECK(decomposes(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3));
  CHECK(decomposes(GiNaC::pow(x - 1, 2)));
  CHECK(decomposes(3 * GiNaC::pow(x - y, 2) + GiNaC::pow(x + 2 * y, 2)));
  symbol a1("a1"), a2("a2"), a3("a3"), b1("b1"), b2("b2"), b3("b3");
  const ex aa = a1 * a1 + a2 * a2 + a3 * a3, bb = b1 * b1 + b2 * b2 + b3 * b3,
           ab = a1 * b1 + a2 * b2 + a3 * b3;
  CHECK(decomposes(aa * bb - ab * ab));  // |a|^2 |b|^2 - (a.b)^2 = |a x b|^2
  const auto two = sum_of_squares(x * x + y * y);
  REQUIRE(two);
  CHECK(two->size() == 2);
}

TEST_CASE("sum_of_squares finds nothing for what can be negative", "[search][squares]") {
  symbol x("x"), y("y");
  CHECK_FALSE(sum_of_squares(x * x - y * y));
  CHECK_FALSE(sum_of_squares(x * y));
  CHECK_FALSE(sum_of_squares(-x * x));
  CHECK_FALSE(sum_of_squares(x * x - 2 * x));  // (x - 1)^2 - 1
  CHECK_FALSE(sum_of_squares(x));
  CHECK_FALSE(sum_of_squares(0));
  CHECK_FALSE(sum_of_squares(GiNaC::sqrt(x) + x * x));  // not a polynomial
}
