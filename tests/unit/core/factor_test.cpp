// The factoring of divisors into a Theorem's side conditions: the irreducible factors of each
// numerator, found by FLINT or by dividing by factors already known, and nothing for what is
// not a rational function (the caller's GiNaC path takes those).
#include <catch2/catch.hpp>

#include <algorithm>

#include "core/domain.h"
#include "core/factor.h"

using dc::core::numerator_factors;
using GiNaC::ex;
using GiNaC::symbol;

namespace {

// f is among the factors, up to sign
bool has(const std::vector<ex>& fs, const ex& f) {
  return std::any_of(fs.begin(), fs.end(), [&](const ex& g) {
    return GiNaC::expand(g - f).is_zero() || GiNaC::expand(g + f).is_zero();
  });
}

}  // namespace

TEST_CASE("numerators split into irreducible factors", "[core][factor]") {
  symbol x("x"), y("y");
  const auto r = numerator_factors({x * x - 1, 2 * x * y * y + 4 * y * y, (x * x - 1) / (x + 1)});
  REQUIRE(r.size() == 3);
  REQUIRE(r[0]);
  CHECK(r[0]->size() == 2);
  CHECK(has(*r[0], x - 1));
  CHECK(has(*r[0], x + 1));
  REQUIRE(r[1]);  // constants are dropped, repeated factors kept once
  CHECK(r[1]->size() == 2);
  CHECK(has(*r[1], y));
  CHECK(has(*r[1], x + 2));
  REQUIRE(r[2]);  // the numerator as written: its denominator is a divisor of its own
  CHECK(has(*r[2], x - 1));
  CHECK(has(*r[2], x + 1));
}

TEST_CASE("a large divisor is divided by the factors of smaller ones", "[core][factor]") {
  // |g h|^2 = |g|^2 |h|^2 for quaternions: the norm of a product of three splits into the
  // three norms (found from the smaller divisors), without a factorisation of its own
  std::vector<ex> norms, q{1, 0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    symbol a("a" + std::to_string(k)), b("b" + std::to_string(k)), c("c" + std::to_string(k)), d("d" + std::to_string(k));
    norms.push_back(a * a + b * b + c * c + d * d);
    q = {q[0] * a - q[1] * b - q[2] * c - q[3] * d, q[0] * b + q[1] * a + q[2] * d - q[3] * c,
         q[0] * c - q[1] * d + q[2] * a + q[3] * b, q[0] * d + q[1] * c - q[2] * b + q[3] * a};
  }
  const ex big = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  const auto r = numerator_factors({big, norms[0], norms[1], norms[2]});
  REQUIRE(r[0]);
  CHECK(r[0]->size() == 3);
  for (const auto& n : norms) CHECK(has(*r[0], n));
}

TEST_CASE("what is not a rational function is left to the caller", "[core][factor]") {
  symbol x("x");
  const auto r = numerator_factors({GiNaC::sqrt(x) + 1, GiNaC::sin(x), x * GiNaC::Pi, x});
  CHECK_FALSE(r[0]);
  CHECK_FALSE(r[1]);
  CHECK_FALSE(r[2]);
  REQUIRE(r[3]);
  CHECK(r[3]->size() == 1);
}

TEST_CASE("nonzero_conditions combine both paths", "[core][factor]") {
  symbol x("x"), y("y");
  dc::core::Domain d;
  d.require_nonzero(x * x - y * y);
  d.require_nonzero(GiNaC::sqrt(x));
  d.require_nonzero(x + 1);
  const auto c = dc::core::nonzero_conditions(d);
  CHECK(has(c, x - y));
  CHECK(has(c, x + y));
  CHECK(has(c, x + 1));
  CHECK(has(c, x));  // sqrt(x) != 0 iff x != 0
  CHECK(c.size() == 4);
}
