// The proposer of factorisations (untrusted): the irreducible factors of each polynomial, found
// by FLINT or by dividing by factors already known, multiplying back exactly; GiNaC's factor()
// for conditions with roots; and what the core makes of the proposals (core/domain.h).
#include <catch2/catch.hpp>

#include <algorithm>

#include "core/domain.h"
#include "search/factor.h"

using dc::core::Factoring;
using dc::search::numerator_factors;
using GiNaC::ex;
using GiNaC::symbol;

namespace {

// f is among the factors, up to sign
bool has(const std::vector<ex>& fs, const ex& f) {
  return std::any_of(fs.begin(), fs.end(), [&](const ex& g) {
    return GiNaC::expand(g - f).is_zero() || GiNaC::expand(g + f).is_zero();
  });
}

ex product(const Factoring& f) {
  ex p = 1;
  for (const auto& [base, k] : f) p *= GiNaC::pow(base, k);
  return GiNaC::expand(p);
}

}  // namespace

TEST_CASE("polynomials split into irreducible factors", "[search][factor]") {
  symbol x("x"), y("y");
  const auto r = numerator_factors({x * x - 1, 2 * x * y * y + 4 * y * y});
  REQUIRE(r.size() == 2);
  REQUIRE(r[0]);
  CHECK(r[0]->size() == 2);
  CHECK(has(*r[0], x - 1));
  CHECK(has(*r[0], x + 1));
  REQUIRE(r[1]);  // constants are dropped, repeated factors kept once
  CHECK(r[1]->size() == 2);
  CHECK(has(*r[1], y));
  CHECK(has(*r[1], x + 2));
}

TEST_CASE("a factorisation multiplies back exactly, constant and multiplicities included",
          "[search][factor]") {
  symbol x("x"), y("y");
  const ex p = GiNaC::expand(6 * GiNaC::pow(x - y, 3) * (x + 2));
  const auto f = dc::search::factor_polynomials({p});
  REQUIRE(f[0]);
  CHECK(GiNaC::expand(product(*f[0]) - p).is_zero());
}

TEST_CASE("a large polynomial is divided by the factors of smaller ones", "[search][factor]") {
  // |g h|^2 = |g|^2 |h|^2 for quaternions: the norm of a product of three splits into the
  // three norms (found from the smaller polynomials), without a factorisation of its own
  std::vector<ex> norms, q{1, 0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    symbol a("a" + std::to_string(k)), b("b" + std::to_string(k)), c("c" + std::to_string(k)),
        d("d" + std::to_string(k));
    norms.push_back(a * a + b * b + c * c + d * d);
    q = {q[0] * a - q[1] * b - q[2] * c - q[3] * d, q[0] * b + q[1] * a + q[2] * d - q[3] * c,
         q[0] * c - q[1] * d + q[2] * a + q[3] * b, q[0] * d + q[1] * c - q[2] * b + q[3] * a};
  }
  const ex big = GiNaC::expand(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const auto r = numerator_factors({big, norms[0], norms[1], norms[2]});
  REQUIRE(r[0]);
  CHECK(r[0]->size() == 3);
  for (const auto& n : norms) CHECK(has(*r[0], n));
}

TEST_CASE("what is not a polynomial is left to GiNaC's factor()", "[search][factor]") {
  symbol x("x"), y("y");
  const auto r =
      numerator_factors({GiNaC::sqrt(x) + 1, GiNaC::sin(x), x * GiNaC::Pi, x, 1 / (x + 1)});
  CHECK_FALSE(r[0]);
  CHECK_FALSE(r[1]);
  CHECK_FALSE(r[2]);
  REQUIRE(r[3]);
  CHECK(r[3]->size() == 1);
  CHECK_FALSE(r[4]);
  const ex c = GiNaC::expand(GiNaC::sqrt(x) * (y * y - 1));
  const auto p = dc::search::propose_factorings({c});
  REQUIRE(p[0]);
  CHECK(GiNaC::expand(product(*p[0]) - c).is_zero());
}

TEST_CASE("the core splits conditions by the proposals: both paths", "[search][factor]") {
  symbol x("x"), y("y");
  dc::core::Domain d;
  d.require_nonzero(x * x - y * y);
  d.require_nonzero(GiNaC::sqrt(x));
  d.require_nonzero(x + 1);
  const auto whole = dc::core::nonzero_conditions(d);
  const auto c = dc::core::split_conditions(whole, dc::search::propose_factorings(whole));
  CHECK(has(c, x - y));
  CHECK(has(c, x + y));
  CHECK(has(c, x + 1));
  CHECK(has(c, x));  // sqrt(x) != 0 iff x != 0
  CHECK(c.size() == 4);
}
