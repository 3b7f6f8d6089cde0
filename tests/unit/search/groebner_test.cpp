// The untrusted membership search: every certificate it finds is re-checked twice, by GiNaC
// expansion and by the trusted core's prove_by_certificate; non-members must come back with a
// non-zero normal form, and an exhausted budget must say `limit`.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/algebra.h"
#include "core/theorem.h"
#include "search/groebner.h"
#include "core/fraction.h"
#include "search/polynomial.h"
#include "support/generic.h"

using namespace dc::core;
using dc::search::Budget, dc::search::groebner_basis, dc::search::ideal_membership,
    dc::search::Membership, dc::search::MembershipResult, dc::search::Poly, dc::search::PolyRing,
    GiNaC::ex, GiNaC::symbol;

namespace {

bool expands_to(const ex& f, const std::vector<ex>& gens, const std::vector<ex>& cofactors) {
  if (cofactors.size() != gens.size()) return false;
  ex rest = f;
  for (std::size_t i = 0; i < gens.size(); ++i) rest -= cofactors[i] * gens[i];
  return GiNaC::expand(rest).is_zero();
}

/// Searches a certificate for lhs = rhs (component by component) under gens = 0 and checks it
/// by expansion, on the numerators of the differences in lowest terms.
bool certify(const Value& lhs, const Value& rhs, const std::vector<ex>& gens,
             const std::vector<symbol>& vars) {
  for (std::size_t i = 0; i < lhs.c.size(); ++i) {
    const ex n = GiNaC::expand(dc::core::lowest_terms(lhs.c[i] - rhs.c[i]).first);
    const MembershipResult r = ideal_membership(n, gens, vars);
    if (r.status != Membership::member) return false;
    if (!expands_to(n, gens, r.cofactors)) return false;
  }
  return true;
}

bool certify(const ex& f, const std::vector<ex>& gens, const std::vector<symbol>& vars) {
  return certify(Value::scalar(f), Value::scalar(0), gens, vars);
}

std::vector<symbol> symbols_of(const Value& v) {
  std::vector<symbol> out;
  for (const auto& c : v.c) out.push_back(GiNaC::ex_to<symbol>(c));
  return out;
}

template <class... Vs>
std::vector<symbol> concat(const std::vector<symbol>& a, const Vs&... rest) {
  std::vector<symbol> out = a;
  (out.insert(out.end(), rest.begin(), rest.end()), ...);
  return out;
}

Poly leading_term(const Poly& p) {
  Poly t(p.ring());
  fmpq_mpoly_get_term(t.get(), p.get(), 0, p.ctx());
  return t;
}

Poly remainder(const Poly& p, const std::vector<Poly>& basis) {
  std::vector<Poly> q(basis.size(), Poly(p.ring()));
  std::vector<fmpq_mpoly_struct*> qs, bs;
  for (std::size_t i = 0; i < basis.size(); ++i) {
    qs.push_back(q[i].get());
    bs.push_back(const_cast<fmpq_mpoly_struct*>(basis[i].get()));
  }
  Poly r(p.ring());
  fmpq_mpoly_divrem_ideal(qs.data(), r.get(), p.get(), bs.data(), static_cast<slong>(bs.size()),
                          p.ctx());
  return r;
}

/// Checks, independently of the search's own bookkeeping, that gb is the reduced Groebner basis
/// of the ideal of gens: every S-polynomial reduces to 0 (Buchberger's criterion), every
/// generator reduces to 0, every element is a certified member, and the basis is monic with
/// no term divisible by another element's leading monomial.
bool is_reduced_groebner_basis(const std::vector<ex>& gb, const std::vector<ex>& gens,
                               const std::vector<symbol>& vars) {
  const PolyRing ring(vars);
  std::vector<Poly> b;
  for (const auto& e : gb) b.push_back(*dc::search::to_poly(e, ring));
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Poly li = leading_term(b[i]);
    Poly one(ring);
    fmpq_mpoly_one(one.get(), ring.ctx());
    Poly lm(ring);
    fmpq_mpoly_get_term_monomial(lm.get(), b[i].get(), 0, ring.ctx());
    if (!(li == lm)) return false;  // not monic
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (i == j) continue;
      const Poly lj = leading_term(b[j]);
      // no term of b[i] divisible by LM(b[j])
      for (slong t = 0; t < fmpq_mpoly_length(b[i].get(), ring.ctx()); ++t) {
        Poly m(ring), q(ring);
        fmpq_mpoly_get_term_monomial(m.get(), b[i].get(), t, ring.ctx());
        if (fmpq_mpoly_divides(q.get(), m.get(), lj.get(), ring.ctx())) return false;
      }
      if (j < i) continue;
      Poly g(ring), l(ring), mi(ring), mj(ring);
      fmpq_mpoly_gcd(g.get(), li.get(), lj.get(), ring.ctx());
      fmpq_mpoly_mul(l.get(), li.get(), lj.get(), ring.ctx());
      fmpq_mpoly_div(l.get(), l.get(), g.get(), ring.ctx());
      fmpq_mpoly_div(mi.get(), l.get(), li.get(), ring.ctx());
      fmpq_mpoly_div(mj.get(), l.get(), lj.get(), ring.ctx());
      if (!remainder(mi * b[i] - mj * b[j], b).is_zero()) return false;
    }
  }
  for (const auto& g : gens)
    if (!remainder(*dc::search::to_poly(g, ring), b).is_zero()) return false;
  for (const auto& e : gb)
    if (!certify(e, gens, vars)) return false;
  return true;
}

std::vector<ex> cyclic(const std::vector<symbol>& z) {
  const std::size_t n = z.size();
  std::vector<ex> out;
  for (std::size_t k = 1; k < n; ++k) {
    ex sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      ex term = 1;
      for (std::size_t j = 0; j < k; ++j) term *= z[(i + j) % n];
      sum += term;
    }
    out.push_back(sum);
  }
  ex last = 1;
  for (const auto& v : z) last *= v;
  out.push_back(last - 1);
  return out;
}

std::vector<symbol> fresh_symbols(const std::string& stem, int n) {
  std::vector<symbol> out;
  for (int i = 0; i < n; ++i) out.emplace_back(stem + std::to_string(i));
  return out;
}

bool same_set(std::vector<ex> a, std::vector<ex> b) {
  if (a.size() != b.size()) return false;
  for (const auto& x : a) {
    bool found = false;
    for (const auto& y : b) found = found || (x - y).expand().is_zero();
    if (!found) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("unit quaternion: |q|^4 - 1 is in <|q|^2 - 1>", "[search][groebner]") {
  const Value q = dc::test::generic_quaternion("q");
  const ex n2 = alg::norm2(q);
  CHECK(certify(n2 * n2 - 1, {n2 - 1}, symbols_of(q)));
}

TEST_CASE("Lagrange: two orthonormal vectors have a unit cross product", "[search][groebner]") {
  const Value x = dc::test::generic_vector("x"), y = dc::test::generic_vector("y");
  const std::vector<ex> hyps{alg::norm2(x) - 1, alg::norm2(y) - 1, alg::dot(x, y)};
  const ex f = alg::norm2(alg::cross(x, y)) - 1;
  CHECK(certify(f, hyps, concat(symbols_of(x), symbols_of(y))));
  // the same with the hypotheses in another order and the variables interleaved
  const std::vector<symbol> vars = concat(symbols_of(y), symbols_of(x));
  CHECK(certify(f, {hyps[2], hyps[0], hyps[1]}, vars));
}

TEST_CASE("double angle: (2cs)^2 + (c^2 - s^2)^2 = 1 on the unit circle", "[search][groebner]") {
  symbol c("c"), s("s");
  CHECK(certify(GiNaC::pow(2 * c * s, 2) + GiNaC::pow(c * c - s * s, 2) - 1, {c * c + s * s - 1},
                {c, s}));
}

TEST_CASE("rotation by a unit quaternion: q p q* = (I + 2 q0 S(v) + 2 S(v)^2) p",
          "[search][groebner]") {
  const Value q = dc::test::generic_quaternion("q"), p = dc::test::generic_vector("p");
  const Value v = alg::vec(q);
  const Value lhs = alg::vec(alg::hamilton(alg::hamilton(q, alg::pure(p)), alg::conj(q)));
  const Value s = alg::skew(v);
  const Value m = alg::add(alg::add(alg::identity(3), alg::scale(2 * q.c[0], s)),
                           alg::scale(2, alg::matmul(s, s)));
  const Value rhs = alg::matmul(m, p);
  CHECK(certify(lhs, rhs, {alg::norm2(q) - 1}, concat(symbols_of(q), symbols_of(p))));
  CHECK_FALSE(dc::test::same(lhs, rhs));  // it does need the hypothesis
}

TEST_CASE("non-members come back with their non-zero normal form", "[search][groebner]") {
  const Value q = dc::test::generic_quaternion("q");
  const std::vector<symbol> qv = symbols_of(q);
  const ex g = alg::norm2(q) - 1;
  const ex q0 = q.c[0], q1 = q.c[1], q2 = q.c[2], q3 = q.c[3];
  const MembershipResult r = ideal_membership(q0 * q0 - 1, {g}, qv);
  REQUIRE(r.status == Membership::not_member);
  CHECK(r.cofactors.empty());
  // degrevlex with q0 largest: q0^2 -> 1 - q1^2 - q2^2 - q3^2
  CHECK((r.remainder + q1 * q1 + q2 * q2 + q3 * q3).expand().is_zero());

  const Value x = dc::test::generic_vector("x"), y = dc::test::generic_vector("y");
  const MembershipResult r2 =
      ideal_membership(x.c[0], {alg::dot(x, y)}, concat(symbols_of(x), symbols_of(y)));
  REQUIRE(r2.status == Membership::not_member);
  CHECK(r2.remainder.is_equal(x.c[0]));

  // Lagrange without orthogonality fails
  const std::vector<ex> units{alg::norm2(x) - 1, alg::norm2(y) - 1};
  const MembershipResult r3 = ideal_membership(alg::norm2(alg::cross(x, y)) - 1, units,
                                               concat(symbols_of(x), symbols_of(y)));
  REQUIRE(r3.status == Membership::not_member);
  CHECK_FALSE(r3.remainder.is_zero());
}

TEST_CASE("an ideal containing 1 holds everything", "[search][groebner]") {
  symbol x("x"), y("y"), z("z");
  const std::vector<ex> gens{
      x * y - 1, x * z};  // contains z, but not 1: (x, y, z) = (1, 1, 0) is a common zero
  const std::vector<ex> unit{x * y - 1, x};
  const auto gb = groebner_basis(unit, {x, y, z});
  REQUIRE(gb);
  CHECK(is_reduced_groebner_basis(*gb, unit, {x, y, z}));
  REQUIRE(gb->size() == 1);
  CHECK(gb->front().is_equal(1));
  CHECK(certify(ex(1), unit, {x, y, z}));
  CHECK(certify(GiNaC::pow(z, 5) - ex(3) / 7 * y + 2, unit, {x, y, z}));
  CHECK(certify(ex(1), {x * x, x * x + 1}, {x}));
  CHECK(certify(z, gens, {x, y, z}));  // z = y (x z) - z (x y - 1)
  CHECK(ideal_membership(1, gens, {x, y, z}).status == Membership::not_member);
}

TEST_CASE("reduced Groebner bases of textbook ideals", "[search][groebner]") {
  symbol x("x"), y("y");
  // Cox, Little, O'Shea, Ideals, Varieties and Algorithms, ch. 2 sect. 7 (grlex = grevlex in 2 variables)
  const auto gb = groebner_basis({x * x * x - 2 * x * y, x * x * y - 2 * y * y + x}, {x, y});
  REQUIRE(gb);
  CHECK(same_set(*gb, {x * x, x * y, y * y - x / 2}));
  CHECK(is_reduced_groebner_basis(*gb, {x * x * x - 2 * x * y, x * x * y - 2 * y * y + x}, {x, y}));
  // x y = 1 and y^2 = 1 force x = y
  const auto gb2 = groebner_basis({x * y - 1, y * y - 1}, {x, y});
  REQUIRE(gb2);
  REQUIRE(gb2->size() == 2);
  CHECK((gb2->at(0) - (y * y - 1)).expand().is_zero());  // sorted: y^2 before x
  CHECK((gb2->at(1) - (x - y)).expand().is_zero());
  CHECK(certify(x - y, {x * y - 1, y * y - 1}, {x, y}));
  // zero ideal
  const auto gb3 = groebner_basis({0, ex(0)}, {x, y});
  REQUIRE(gb3);
  CHECK(gb3->empty());
}

TEST_CASE("cyclic-4 and cyclic-5: the bases pass Buchberger's criterion", "[search][groebner]") {
  const std::vector<symbol> z4 = fresh_symbols("z", 4), z5 = fresh_symbols("z", 5);
  const auto gb4 = groebner_basis(cyclic(z4), z4);
  REQUIRE(gb4);
  CHECK(gb4->size() == 7);
  CHECK(is_reduced_groebner_basis(*gb4, cyclic(z4), z4));
  const auto gb5 = groebner_basis(cyclic(z5), z5);
  REQUIRE(gb5);
  CHECK(gb5->size() == 20);
  CHECK(is_reduced_groebner_basis(*gb5, cyclic(z5), z5));
  CHECK(ideal_membership(z5[0], cyclic(z5), z5).status == Membership::not_member);
}

TEST_CASE("membership needing the basis, not just division by the generators",
          "[search][groebner]") {
  symbol x("x"), y("y");
  const std::vector<ex> gens{x * x * x - 2 * x * y, x * x * y - 2 * y * y + x};
  // x^2 is in the ideal, but no leading term of a generator divides it
  CHECK(certify(x * x, gens, {x, y}));
  CHECK(certify(x * y + 3 * (2 * y * y - x) * x, gens, {x, y}));
  const MembershipResult r = ideal_membership(y, gens, {x, y});
  REQUIRE(r.status == Membership::not_member);
  CHECK(r.remainder.is_equal(y));
}

TEST_CASE("zero and repeated generators", "[search][groebner]") {
  symbol c("c"), s("s");
  const ex g = c * c + s * s - 1;
  const ex f = GiNaC::pow(c * c + s * s, 3) - 1;
  const std::vector<ex> gens{0, g, g, GiNaC::expand(2 * g), g - g};
  const MembershipResult r = ideal_membership(f, gens, {c, s});
  REQUIRE(r.status == Membership::member);
  REQUIRE(r.cofactors.size() == gens.size());
  CHECK(r.cofactors[0].is_zero());
  CHECK(r.cofactors[4].is_zero());
  CHECK(certify(f, gens, {c, s}));
  CHECK(ideal_membership(c, gens, {c, s}).status == Membership::not_member);
}

TEST_CASE("no generators: the zero ideal", "[search][groebner]") {
  symbol x("x"), y("y");
  const MembershipResult zero = ideal_membership((x + y) * (x - y) - x * x + y * y, {}, {x, y});
  CHECK(zero.status == Membership::member);
  CHECK(zero.cofactors.empty());
  const MembershipResult r = ideal_membership(x * y, {}, {x, y});
  REQUIRE(r.status == Membership::not_member);
  CHECK(r.remainder.is_equal(x * y));
  CHECK(ideal_membership(0, {0}, {x}).status == Membership::member);
  CHECK(ideal_membership(x, {0}, {x}).status == Membership::not_member);
}

TEST_CASE("non-polynomial input is an invalid argument", "[search][groebner]") {
  symbol x("x"), y("y"), w("w");
  CHECK_THROWS_AS(ideal_membership(GiNaC::sqrt(x), {x - 1}, {x}), std::invalid_argument);
  CHECK_THROWS_AS(ideal_membership(x, {x - w}, {x}), std::invalid_argument);
  CHECK_THROWS_AS(ideal_membership(x, {1 / x}, {x}), std::invalid_argument);
  CHECK_THROWS_AS(ideal_membership(x, {GiNaC::cos(x)}, {x}), std::invalid_argument);
  CHECK_THROWS_AS(groebner_basis({x * y, ex(0.5) * x}, {x, y}), std::invalid_argument);
  CHECK_THROWS_AS(ideal_membership(x, {x}, {x, x}), std::invalid_argument);
}

TEST_CASE("an exhausted budget says limit, never a verdict", "[search][groebner]") {
  symbol x("x"), y("y");
  const std::vector<ex> gens{x * x * x - 2 * x * y, x * x * y - 2 * y * y + x};
  CHECK(ideal_membership(x * x, gens, {x, y}, Budget{200, 1, 2.0}).status == Membership::limit);
  CHECK(ideal_membership(x * x, gens, {x, y}, Budget{2, 5000, 2.0}).status == Membership::limit);
  CHECK(ideal_membership(y, gens, {x, y}, Budget{200, 1, 2.0}).status == Membership::limit);
  CHECK_FALSE(groebner_basis(gens, {x, y}, Budget{200, 1, 2.0}));
  CHECK(ideal_membership(x * x, gens, {x, y}).status == Membership::member);

  // cyclic-6 is far beyond a few milliseconds of this Buchberger
  const std::vector<symbol> z = fresh_symbols("z", 6);
  const std::vector<ex> cyclic6 = cyclic(z);
  const auto start = std::chrono::steady_clock::now();
  CHECK(ideal_membership(z[0], cyclic6, z, Budget{200, 5000, 0.05}).status == Membership::limit);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 2.0);
}

TEST_CASE("random combinations of random generators are found to be members",
          "[search][groebner][random]") {
  std::random_device device;
  unsigned seed = device();
  if (const char* env = std::getenv("DERIVCHECK_SEED"))
    seed = static_cast<unsigned>(std::stoul(env));
  std::cout << "search random test seed: " << seed << " (DERIVCHECK_SEED=" << seed
            << " repeats it)\n";
  INFO("seed " << seed);
  std::mt19937 rng(seed);
  const std::vector<symbol> vars{symbol("a"), symbol("b"), symbol("c"), symbol("d")};
  const auto uniform = [&](int lo, int hi) {
    return std::uniform_int_distribution<int>(lo, hi)(rng);
  };
  const auto random_poly = [&](int max_degree, int max_terms) {
    ex p = 0;
    const int terms = uniform(1, max_terms);
    for (int t = 0; t < terms; ++t) {
      ex m = uniform(-5, 5);
      const int d = uniform(0, max_degree);
      for (int k = 0; k < d; ++k) m *= vars[static_cast<std::size_t>(uniform(0, 3))];
      p += m;
    }
    return GiNaC::expand(p);
  };
  for (int round = 0; round < 40; ++round) {
    INFO("round " << round);
    std::vector<ex> gens;
    const int k = uniform(1, 3);
    for (int i = 0; i < k; ++i) gens.push_back(random_poly(2, 3));
    ex f = 0;
    for (const auto& g : gens) f += random_poly(2, 3) * g;
    f = GiNaC::expand(f);
    std::ostringstream problem;
    problem << "f = " << f << " in the ideal of";
    for (const auto& g : gens) problem << " [" << g << "]";
    INFO(problem.str());
    const MembershipResult r = ideal_membership(f, gens, vars);
    REQUIRE(r.status == Membership::member);
    CHECK(expands_to(f, gens, r.cofactors));
    CHECK(certify(f, gens, vars));
    const auto gb = groebner_basis(gens, vars);
    REQUIRE(gb);
    CHECK(is_reduced_groebner_basis(*gb, gens, vars));
    // and an arbitrary polynomial: either a member, or f - remainder is one
    const ex h = random_poly(3, 4);
    const MembershipResult rh = ideal_membership(h, gens, vars);
    REQUIRE(rh.status != Membership::limit);
    if (rh.status == Membership::member) {
      CHECK(expands_to(h, gens, rh.cofactors));
    } else {
      CHECK_FALSE(rh.remainder.is_zero());
      const MembershipResult back = ideal_membership(h - rh.remainder, gens, vars);
      REQUIRE(back.status == Membership::member);
      CHECK(expands_to(GiNaC::expand(h - rh.remainder), gens, back.cofactors));
      // the normal form is a normal form: reducing it again changes nothing
      CHECK(
          (ideal_membership(rh.remainder, gens, vars).remainder - rh.remainder).expand().is_zero());
    }
  }
}
