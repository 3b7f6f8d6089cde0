#include "core/factor.h"

#include <algorithm>
#include <numeric>

#include "core/fraction.h"
#include "core/symbol_order.h"
// after polynomial.h (via fraction.h): GiNaC's headers must come before FLINT's
#include <flint/fmpq_mpoly_factor.h>

namespace dc::core {

namespace {

// Beyond this many terms a numerator that no known factor divides is kept whole: a condition
// stated unfactored is still exact, and factoring it could take longer than the whole proof.
constexpr std::size_t kFactorLimit = 4000;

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
  if (!fmpq_mpoly_total_degree_fits_si(p.get(), p.ctx()) || fmpq_mpoly_total_degree_si(p.get(), p.ctx()) > kFactorDegree)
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

// the check that makes a factorisation usable: num = c * prod base^exp for a constant c != 0
bool reproduces(const Poly& num, const std::vector<Part>& parts) {
  Poly prod = *to_poly(1, num.ring());
  for (const auto& part : parts)
    for (long k = 0; k < part.exp; ++k) prod = prod * part.base;
  Poly q(num.ring());
  return !num.is_zero() && divides(num, prod, q) && is_constant(q) && !q.is_zero();
}

}  // namespace

std::vector<std::optional<std::vector<GiNaC::ex>>> numerator_factors(const std::vector<GiNaC::ex>& es) {
  std::vector<std::optional<std::vector<GiNaC::ex>>> result(es.size());
  // one ring for all of them, so that factors found for one can divide another
  std::vector<GiNaC::symbol> vars;
  std::vector<bool> rational(es.size());
  for (std::size_t i = 0; i < es.size(); ++i) {
    bool ok = true;
    ExSet seen;
    std::vector<GiNaC::symbol> mine = vars;
    collect_rational_symbols(es[i], mine, ok, seen);
    rational[i] = ok;
    if (ok) vars = std::move(mine);
  }
  sort_by_name(vars);  // the sign FLINT gives a factor depends on the ring's order
  const PolyRing ring(vars);
  FractionConverter converter(ring);
  std::vector<std::optional<Poly>> nums(es.size());
  for (std::size_t i = 0; i < es.size(); ++i) {
    if (!rational[i]) continue;
    if (auto f = converter.convert(es[i]); f && !f->num.is_zero() && !f->den.is_zero()) nums[i] = std::move(f->num);
  }
  std::vector<std::size_t> order(es.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return (nums[a] ? nums[a]->length() : 0) < (nums[b] ? nums[b]->length() : 0);
  });

  std::vector<Poly> known;  // irreducible (or kept whole) factors found so far
  for (const std::size_t i : order) {
    if (!nums[i]) continue;
    const Poly& num = *nums[i];
    std::vector<Part> parts;
    Poly rest = num;
    for (const auto& k : known) {
      long exp = 0;
      Poly q(ring);
      while (!is_constant(rest) && divides(rest, k, q)) rest = q, ++exp;
      if (exp > 0) parts.push_back(Part{k, exp});
    }
    if (!is_constant(rest)) {
      std::vector<Part> more;
      if (rest.length() > kFactorLimit || !flint_factor(rest, more)) more = {Part{rest, 1}};
      for (auto& m : more) {
        if (is_constant(m.base)) continue;
        parts.push_back(m);
      }
    }
    if (!reproduces(num, parts)) continue;  // left to the caller's other means
    std::vector<GiNaC::ex> out;
    for (const auto& part : parts) {
      out.push_back(to_ex(part.base));
      if (std::none_of(known.begin(), known.end(), [&](const Poly& k) { return same_up_to_sign(k, part.base); }))
        known.push_back(part.base);
    }
    result[i] = std::move(out);
  }
  return result;
}

}  // namespace dc::core
