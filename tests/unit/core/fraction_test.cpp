// The core's rational functions in FLINT: lowest terms (the pair must equal the expression, have
// no common factor, and be the same pair whatever form the same function came in: reports
// print it, and a run must be reproducible), identities, and the numerators of conditions.
#include <catch2/catch.hpp>

#include "core/fraction.h"

using dc::core::lowest_terms;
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
  const auto f = lowest_terms(e);
  CHECK(same_function(f, e));
  CHECK(f.second.is_equal(ex(1)));  // a polynomial has denominator exactly 1
  CHECK(GiNaC::expand(f.first - (x + 1)).is_zero());

  const ex g = (2 * x * y + 2 * x) / (4 * y * y - 4);
  const auto h = lowest_terms(g);
  CHECK(same_function(h, g));
  CHECK(GiNaC::expand(h.second - (y - 1)).is_zero());  // monic, the common y + 1 gone
}

TEST_CASE("the same function gives the same pair in any form", "[core][fraction]") {
  symbol a("a"), b("b"), c("c");
  const auto f1 = lowest_terms((a - b) / (c - a));
  const auto f2 = lowest_terms((b - a) / (a - c));
  const auto f3 = lowest_terms(3 * (a - b) / (3 * c - 3 * a));
  CHECK(f1.first.is_equal(f2.first));
  CHECK(f1.second.is_equal(f2.second));
  CHECK(f1.first.is_equal(f3.first));
  CHECK(f1.second.is_equal(f3.second));
}

TEST_CASE("what is not a rational function gets GiNaC's numer_denom", "[core][fraction]") {
  symbol x("x");
  const ex e = GiNaC::sqrt(x) / (x + 1);
  const auto f = lowest_terms(e);
  CHECK(same_function(f, e));
  const auto zero = lowest_terms(x / (x + 1) - x / (x + 1));
  CHECK(zero.first.is_zero());
}

TEST_CASE("FLINT decides identities of rational functions, and nothing else", "[core][fraction]") {
  symbol x("x"), y("y");
  CHECK(dc::core::equal_rational_functions((x * x - y * y) / (x - y), x + y) == true);
  CHECK(dc::core::equal_rational_functions(1 / (x + y), 1 / x + 1 / y) == false);
  CHECK_FALSE(dc::core::equal_rational_functions(GiNaC::sqrt(x), x).has_value());
  CHECK(dc::core::identically_zero(GiNaC::pow(x + 1, 3) - GiNaC::expand(GiNaC::pow(x + 1, 3))));
  CHECK(dc::core::identically_zero(GiNaC::sqrt(x) * GiNaC::sqrt(x) - x));
}

TEST_CASE("the numerator of a condition: as written for a rational function", "[core][fraction]") {
  symbol x("x"), y("y");
  // no gcd: the factor x + 1 shared with the denominator stays
  CHECK(GiNaC::expand(dc::core::numerator((x * x - 1) / (x + 1)) - (x * x - 1)).is_zero());
  CHECK(GiNaC::expand(dc::core::numerator(1 / x + 1 / y) - (x + y)).is_zero());
  CHECK(GiNaC::expand(dc::core::numerator(GiNaC::sqrt(x) / y) - GiNaC::sqrt(x)).is_zero());
}
