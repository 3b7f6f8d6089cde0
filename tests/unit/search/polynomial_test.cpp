// GiNaC <-> FLINT conversion: round trips, degrevlex leading terms, and the expressions that
// are not polynomials in the ring and must be refused rather than crash.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "search/polynomial.h"

using dc::search::Poly, dc::search::PolyRing, dc::search::to_ex, dc::search::to_poly, GiNaC::ex,
    GiNaC::symbol;

namespace {

bool round_trips(const ex& e, const PolyRing& ring) {
  const auto p = to_poly(e, ring);
  return p && (to_ex(*p) - GiNaC::expand(e)).expand().is_zero();
}

}  // namespace

TEST_CASE("polynomials round-trip through FLINT", "[search][polynomial]") {
  symbol x("x"), y("y"), z("z");
  const PolyRing ring({x, y, z});
  CHECK(round_trips(0, ring));
  CHECK(round_trips(ex(7) / 3, ring));
  CHECK(round_trips(x, ring));
  CHECK(round_trips(x * x * y - ex(3) / 4 * z + 1, ring));
  CHECK(round_trips(GiNaC::pow(x - 2 * y + z / 5, 7), ring));  // read unexpanded
  CHECK(round_trips(GiNaC::pow(x, 1000) * GiNaC::pow(z, 77) - y, ring));
  // coefficients beyond a machine word, both ways
  const ex big = GiNaC::pow(ex(2), 100) / GiNaC::pow(ex(3), 70);
  CHECK(round_trips(big * x * y - GiNaC::pow(ex(10), 40), ring));
  CHECK(round_trips(-big, ring));
  // a polynomial in fewer of the ring's symbols
  CHECK(round_trips(y * y, ring));
}

TEST_CASE("to_ex gives the expanded polynomial in the ring's symbols", "[search][polynomial]") {
  symbol a("a"), b("b");
  const PolyRing ring({a, b});
  const auto p = to_poly((a + b) * (a - b), ring);
  REQUIRE(p);
  CHECK(to_ex(*p).is_equal(GiNaC::expand(a * a - b * b)));
  CHECK(p->length() == 2);
}

TEST_CASE("an expression whose negative powers cancel on expansion is accepted",
          "[search][polynomial]") {
  symbol x("x");
  const PolyRing ring({x});
  const auto p = to_poly(x * (1 / x + 1), ring);
  REQUIRE(p);
  CHECK((to_ex(*p) - (x + 1)).expand().is_zero());
}

TEST_CASE("non-polynomials are refused, not crashed on", "[search][polynomial]") {
  symbol x("x"), y("y"), w("w");
  const PolyRing ring({x, y});
  CHECK_FALSE(to_poly(x + w, ring));                   // a symbol outside the ring
  CHECK_FALSE(to_poly(GiNaC::sqrt(x), ring));          // fractional power
  CHECK_FALSE(to_poly(GiNaC::sqrt(ex(2)) * x, ring));  // irrational coefficient
  CHECK_FALSE(to_poly(GiNaC::sin(x) + 1, ring));       // function
  CHECK_FALSE(to_poly(1 / x, ring));                   // negative power
  CHECK_FALSE(to_poly(y / (x + 1), ring));
  CHECK_FALSE(to_poly((x * x - 1) / (x - 1), ring));  // a rational function as written
  CHECK_FALSE(to_poly(GiNaC::pow(x, y), ring));       // symbolic exponent
  CHECK_FALSE(to_poly(ex(2.5) * x, ring));            // floating point
  CHECK_FALSE(to_poly(GiNaC::I * x, ring));           // complex
  CHECK_FALSE(to_poly(GiNaC::Pi * x, ring));          // constant
  CHECK_FALSE(to_poly(GiNaC::lst{x, y}, ring));       // not even a scalar
}

TEST_CASE("an empty ring holds the rational constants", "[search][polynomial]") {
  const PolyRing ring({});
  CHECK(round_trips(ex(-5) / 8, ring));
  symbol x("x");
  CHECK_FALSE(to_poly(x, ring));
}

TEST_CASE("a repeated symbol is an error", "[search][polynomial]") {
  symbol x("x");
  CHECK_THROWS_AS(PolyRing({x, x}), std::invalid_argument);
}

TEST_CASE("term 0 is the degrevlex leading term, vars[0] largest", "[search][polynomial]") {
  symbol x("x"), y("y"), z("z");
  const PolyRing ring({x, y, z});
  const auto lead = [&](const ex& e) {
    const auto p = to_poly(e, ring);
    REQUIRE(p);
    Poly m(ring);
    fmpq_mpoly_get_term_monomial(m.get(), p->get(), 0, ring.ctx());
    return to_ex(m);
  };
  CHECK(
      lead(x * z + y * y).is_equal(y * y));  // same degree: smaller power of the last variable wins
  CHECK(lead(x * x + y * y * y).is_equal(GiNaC::pow(y, 3)));  // degree first
  CHECK(lead(z + y + x).is_equal(x));
}

TEST_CASE("Poly has value semantics", "[search][polynomial]") {
  symbol x("x"), y("y");
  const PolyRing ring({x, y});
  const Poly a = *to_poly(x + y, ring);
  Poly b = a;
  b += a;
  CHECK(to_ex(a).is_equal(to_ex(*to_poly(x + y, ring))));
  CHECK((to_ex(b) - 2 * (x + y)).expand().is_zero());
  Poly c = std::move(b);
  CHECK(b.is_zero());  // NOLINT(bugprone-use-after-move): moved-from is documented as zero
  CHECK((to_ex(c * a - a * a) - (x + y) * (x + y)).expand().is_zero());
  CHECK(c - a == a);
  CHECK_FALSE(c == a);
}
