// Printed fractions that do not depend on how GiNaC happened to build an expression: equal
// values written differently give the same num/den, and nothing in it throws.
#include <catch2/catch.hpp>

#include "check/canonical_form.h"

using dc::check::canonical_fraction;
using dc::check::canonical_key;
using GiNaC::ex;
using GiNaC::pow;
using GiNaC::sqrt;
using GiNaC::symbol;

namespace {

bool same_fraction(const ex& a, const ex& b) {
  const auto [na, da] = canonical_fraction(a);
  const auto [nb, db] = canonical_fraction(b);
  return na.is_equal(nb) && da.is_equal(db);
}

}  // namespace

TEST_CASE("canonical fractions: equal values give the same numerator and denominator",
          "[check][canonical]") {
  const symbol x("x"), y("y"), t("t");
  const ex s = x * x + y * y;
  // a root above and below: A*sqrt(s)/B and A*s/(B*sqrt(s))
  // (the numerator expanded, so that GiNaC does not merge s with 1/sqrt(s) by itself)
  CHECK(same_fraction(x * sqrt(s) / y, GiNaC::expand(x * s) / (y * sqrt(s))));
  // a sum over a common denominator, or two fractions
  CHECK(same_fraction(GiNaC::cos(t) / sqrt(s) + x / sqrt(s), (GiNaC::cos(t) + x) / sqrt(s)));
  // integer coefficients: (x + y - 2 sqrt(x y))/2, whatever the order of the terms
  const auto [n, d] = canonical_fraction(x / 2 + y / 2 - sqrt(x * y));
  CHECK(d.is_equal(ex(2)));
  CHECK(GiNaC::expand(n - (x + y - 2 * sqrt(x * y))).is_zero());
  // the value is kept
  CHECK(GiNaC::normal(n / d - (x / 2 + y / 2 - sqrt(x * y))).is_zero());
}

TEST_CASE("canonical fractions: a root of a quotient, nested roots and functions do not throw",
          "[check][canonical]") {
  const symbol x("x"), y("y");
  for (const ex& e : {sqrt(x / y) * sqrt(y), sqrt(1 + sqrt(x)) / sqrt(x), GiNaC::sin(sqrt(x)) / x,
                      pow(x, GiNaC::numeric(1, 3)) * y, GiNaC::Pi * sqrt(ex(2)) / x}) {
    CAPTURE(e);
    std::pair<ex, ex> nd;
    REQUIRE_NOTHROW(nd = canonical_fraction(e));
    CHECK_FALSE(nd.second.is_zero());
  }
}

TEST_CASE("canonical keys: the operand order of sums and products does not show",
          "[check][canonical]") {
  const symbol a("a"), b("b"), c("c");
  CHECK(canonical_key(GiNaC::sin(a + b * c)) == canonical_key(GiNaC::sin(c * b + a)));
  CHECK(canonical_key(GiNaC::sin(a + b)) != canonical_key(GiNaC::sin(a - b)));
}
