#include "search/factor.h"

#include <algorithm>
#include <numeric>

#include "core/symbol_order.h"
#include "search/polynomial.h"
// after polynomial.h: GiNaC's headers must come before FLINT's
#include <flint/fmpq_mpoly_factor.h>

namespace dc::search {

namespace {

// Beyond this many terms a polynomial that no known factor divides is kept whole: a condition
// stated unfactored is still exact, and factoring it could take longer than the whole proof.
constexpr std::size_t kFactorLimit = 4000;
// GiNaC's factor() is far too slow on large expressions, which are kept whole instead.
constexpr std::size_t kGinacFactorable = 64;

bool is_constant(const Poly& p) { return fmpq_mpoly_is_fmpq(p.get(), p.ctx()) != 0; }

bool same_up_to_sign(const Poly& a, const Poly& b) {
  if (a == b) return true;
  Poly neg(a.ring());
  fmpq_mpoly_neg(neg.get(), a.get(), a.ctx());
  return neg == b;
}

// q = a / b if b divides a exactly
bool divides(const Poly& a, const Poly& b, Poly& q) {
  return fmpq_mpoly_divides(q.get(), a.get(), b.get(), a.ctx()) != 0;
}

struct Part {
  Poly base;
  long exp;
};

// FLINT's factorisation of p into irreducible integral primitive bases; false if it fails,
// or if p's degree is past what factoring can do in a step's budget (x^(2^36) - 1)
bool flint_factor(const Poly& p, std::vector<Part>& out) {
  constexpr slong kFactorDegree = 400;
  if (!fmpq_mpoly_total_degree_fits_si(p.get(), p.ctx()) ||
      fmpq_mpoly_total_degree_si(p.get(), p.ctx()) > kFactorDegree)
    return false;
  fmpq_mpoly_factor_t f;
  fmpq_mpoly_factor_init(f, p.ctx());
  bool ok = fmpq_mpoly_factor(f, p.get(), p.ctx()) && fmpq_mpoly_factor_make_integral(f, p.ctx());
  for (slong i = 0; ok && i < fmpq_mpoly_factor_length(f, p.ctx()); ++i) {
    Poly base(p.ring());
    fmpq_mpoly_factor_get_base(base.get(), f, i, p.ctx());
    out.push_back(Part{std::move(base), fmpq_mpoly_factor_get_exp_si(f, i, p.ctx())});
  }
  fmpq_mpoly_factor_clear(f, p.ctx());
  return ok;
}

// The constant c with num = c * prod base^exp, if there is one
std::optional<Poly> cofactor(const Poly& num, const std::vector<Part>& parts) {
  Poly prod = *to_poly(1, num.ring());
  for (const auto& part : parts)
    for (long k = 0; k < part.exp; ++k) prod = prod * part.base;
  Poly q(num.ring());
  if (num.is_zero() || !divides(num, prod, q) || !is_constant(q) || q.is_zero())
    return std::nullopt;
  return q;
}

// A polynomial with rational coefficients, as GiNaC holds it: what the ring can take
bool is_polynomial(const GiNaC::ex& e) {
  if (is_a<GiNaC::symbol>(e)) return true;
  if (is_a<GiNaC::numeric>(e)) return GiNaC::ex_to<GiNaC::numeric>(e).is_rational();
  if (is_a<GiNaC::power>(e))
    return e.op(1).info(GiNaC::info_flags::nonnegint) && is_polynomial(e.op(0));
  if (!is_a<GiNaC::add>(e) && !is_a<GiNaC::mul>(e)) return false;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (!is_polynomial(e.op(i))) return false;
  return true;
}

// num's parts: first the known factors that divide it, then FLINT's factors of the rest
std::vector<Part> parts_of(const Poly& num, const std::vector<Poly>& known) {
  std::vector<Part> parts;
  Poly rest = num;
  for (const auto& k : known) {
    long exp = 0;
    Poly q(num.ring());
    while (!is_constant(rest) && divides(rest, k, q)) rest = q, ++exp;
    if (exp > 0) parts.push_back(Part{k, exp});
  }
  if (is_constant(rest)) return parts;
  std::vector<Part> more;
  if (rest.length() > kFactorLimit || !flint_factor(rest, more)) more = {Part{rest, 1}};
  for (auto& m : more)
    if (!is_constant(m.base)) parts.push_back(std::move(m));
  return parts;
}

bool has_conjugate(const GiNaC::ex& e) {
  if (is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == "conjugate")
    return true;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (has_conjugate(e.op(i))) return true;
  return false;
}

// One part f of GiNaC's factorisation as (base, exponent): g^k as (g, k), sqrt(e) as (e, 1/2)
std::pair<GiNaC::ex, GiNaC::numeric> base_and_exponent(GiNaC::ex f) {
  GiNaC::numeric k = 1;
  if (is_a<GiNaC::power>(f) && f.op(1).info(GiNaC::info_flags::posint)) {
    k = GiNaC::ex_to<GiNaC::numeric>(f.op(1));
    f = f.op(0);
  }
  if (is_a<GiNaC::power>(f) && f.op(1).is_equal(GiNaC::ex(GiNaC::numeric(1, 2)))) {
    k /= 2;
    f = f.op(0);
  }
  return {GiNaC::expand(f), k};
}

// GiNaC's factorisation of a condition that holds roots or functions
core::Factoring ginac_factoring(const GiNaC::ex& c) {
  const std::size_t terms = is_a<GiNaC::add>(c) ? c.nops() : 1;
  const GiNaC::ex f = terms <= kGinacFactorable && !has_conjugate(c) ? GiNaC::factor(c) : c;
  if (!is_a<GiNaC::mul>(f)) return {base_and_exponent(f)};
  core::Factoring out;
  for (std::size_t i = 0; i < f.nops(); ++i) out.push_back(base_and_exponent(f.op(i)));
  return out;
}

}  // namespace

std::vector<std::optional<core::Factoring>> factor_polynomials(const std::vector<GiNaC::ex>& es) {
  std::vector<std::optional<core::Factoring>> result(es.size());
  // one ring for all of them, so that factors found for one can divide another
  std::vector<GiNaC::symbol> vars;
  for (const auto& e : es)
    if (is_polynomial(e)) core::add_symbols(e, vars);
  core::sort_by_name(vars);  // the sign FLINT gives a factor depends on the ring's order
  const PolyRing ring(vars);
  std::vector<std::optional<Poly>> nums(es.size());
  for (std::size_t i = 0; i < es.size(); ++i)
    if (is_polynomial(es[i]))
      if (auto p = to_poly(es[i], ring); p && !p->is_zero()) nums[i] = std::move(*p);
  std::vector<std::size_t> order(es.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return (nums[a] ? nums[a]->length() : 0) < (nums[b] ? nums[b]->length() : 0);
  });
  std::vector<Poly> known;  // irreducible (or kept whole) factors found so far
  for (const std::size_t i : order) {
    if (!nums[i]) continue;
    const std::vector<Part> parts = parts_of(*nums[i], known);
    const auto c = cofactor(*nums[i], parts);
    if (!c) continue;  // FLINT's answer does not multiply back: left to the caller's other means
    core::Factoring out{{to_ex(*c), GiNaC::numeric(1)}};
    for (const auto& part : parts) {
      out.push_back({to_ex(part.base), GiNaC::numeric(part.exp)});
      if (std::none_of(known.begin(), known.end(),
                       [&](const Poly& k) { return same_up_to_sign(k, part.base); }))
        known.push_back(part.base);
    }
    result[i] = std::move(out);
  }
  return result;
}

std::vector<std::optional<std::vector<GiNaC::ex>>> numerator_factors(
    const std::vector<GiNaC::ex>& es) {
  std::vector<std::optional<std::vector<GiNaC::ex>>> result;
  for (const auto& f : factor_polynomials(es)) {
    result.emplace_back();
    if (!f) continue;
    result.back().emplace();
    for (const auto& [base, k] : *f)
      if (!is_a<GiNaC::numeric>(base)) result.back()->push_back(base);
  }
  return result;
}

std::vector<std::optional<core::Factoring>> propose_factorings(
    const std::vector<GiNaC::ex>& conditions) {
  auto result = factor_polynomials(conditions);
  for (std::size_t i = 0; i < conditions.size(); ++i)
    if (!result[i] && !is_a<GiNaC::numeric>(conditions[i]))
      result[i] = ginac_factoring(conditions[i]);
  return result;
}

core::Theorem factor_conditions(const core::Theorem& theorem) {
  return core::factor_conditions(theorem, propose_factorings(theorem.nonzero()));
}

}  // namespace dc::search
