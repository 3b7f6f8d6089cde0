// Rational functions brought to lowest terms by FLINT: the pair must equal the expression, have
// no common factor, and be the same pair whatever form the same function came in (reports
// print it, and a run must be reproducible).
#include <catch2/catch.hpp>

#include "core/fraction.h"

using dc::core::reduced_fraction;
using GiNaC::ex;
using GiNaC::symbol;

namespace {

bool same_function(const std::pair<ex, ex>& f, const ex& e) {
  return GiNaC::normal(f.first / f.second - e).is_zero();
}

}  // namespace

TEST_CASE("reduced fractions cancel common factors", "[core][fraction]") {
  symbol x("x"), y("y");
  const ex e = (x * x - 1) / (x - 1);
  const auto f = reduced_fraction(e);
  REQUIRE(f);
  CHECK(same_function(*f, e));
  CHECK(f->second.is_equal(ex(1)));  // a polynomial has denominator exactly 1
  CHECK(GiNaC::expand(f->first - (x + 1)).is_zero());

  const ex g = (2 * x * y + 2 * x) / (4 * y * y - 4);
  const auto h = reduced_fraction(g);
  REQUIRE(h);
  CHECK(same_function(*h, g));
  CHECK(GiNaC::expand(h->second - (y - 1)).is_zero());  // monic, the common y + 1 gone
}

TEST_CASE("the same function gives the same pair in any form", "[core][fraction]") {
  symbol a("a"), b("b"), c("c");
  const auto f1 = reduced_fraction((a - b) / (c - a));
  const auto f2 = reduced_fraction((b - a) / (a - c));
  const auto f3 = reduced_fraction(3 * (a - b) / (3 * c - 3 * a));
  REQUIRE(f1);
  REQUIRE(f2);
  REQUIRE(f3);
  CHECK(f1->first.is_equal(f2->first));
  CHECK(f1->second.is_equal(f2->second));
  CHECK(f1->first.is_equal(f3->first));
  CHECK(f1->second.is_equal(f3->second));
}

TEST_CASE("reduced fractions refuse what is not a rational function", "[core][fraction]") {
  symbol x("x");
  CHECK_FALSE(reduced_fraction(GiNaC::sqrt(x) / (x + 1)));
  CHECK_FALSE(reduced_fraction(GiNaC::cos(x)));
  const auto zero = reduced_fraction(x / (x + 1) - x / (x + 1));
  REQUIRE(zero);
  CHECK(zero->first.is_zero());
}
