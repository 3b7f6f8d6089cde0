#include "core/domain.h"

#include <algorithm>

#include "core/factor.h"

namespace dc::core {

namespace {
bool contains(const std::vector<GiNaC::ex>& v, const GiNaC::ex& e) {
  return std::any_of(v.begin(), v.end(), [&](const GiNaC::ex& x) { return x.is_equal(e); });
}
bool has_conjugate(const GiNaC::ex& e) {
  if (is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == "conjugate") return true;
  for (size_t i = 0; i < e.nops(); ++i)
    if (has_conjugate(e.op(i))) return true;
  return false;
}

}  // namespace

void Domain::require_nonzero(const GiNaC::ex& e) {
  if (is_a<GiNaC::numeric>(e)) return;  // a non-zero constant needs no condition; zero is caught by the evaluator
  if (!contains(nonzero, e)) nonzero.push_back(e);
}

void Domain::require_nonnegative(const GiNaC::ex& e) {
  if (is_a<GiNaC::numeric>(e)) return;
  if (!contains(nonnegative, e)) nonnegative.push_back(e);
}

std::vector<GiNaC::ex> nonzero_conditions(const Domain& d) {
  std::vector<GiNaC::ex> factors;
  auto add_factor = [&](GiNaC::ex f) {
    if (is_a<GiNaC::numeric>(f)) return;
    // a factor and its negative vanish together: keep one sign
    if (is_a<GiNaC::mul>(f) || is_a<GiNaC::add>(f)) {
      GiNaC::ex neg = GiNaC::expand(-f);
      if (contains(factors, neg)) return;
    }
    if (!contains(factors, f)) factors.push_back(f);
  };
  // rational functions: FLINT's factorisation, checked (factor.h)
  const auto flint = numerator_factors(d.nonzero);
  for (std::size_t i = 0; i < d.nonzero.size(); ++i)
    if (flint[i])
      for (const auto& f : *flint[i]) add_factor(f);
  // the rest (roots, sin and cos ...): GiNaC's factor(), far too slow on large expressions,
  // which are kept whole instead
  constexpr size_t kFactorable = 64;
  for (std::size_t i = 0; i < d.nonzero.size(); ++i) {
    if (flint[i]) continue;
    const GiNaC::ex n = GiNaC::expand(GiNaC::normal(d.nonzero[i]).numer());
    const size_t terms = is_a<GiNaC::add>(n) ? n.nops() : 1;
    // GiNaC 1.8's factor() crashes on conjugate(): what holds one is kept whole
    const GiNaC::ex f = terms <= kFactorable && !has_conjugate(n) ? GiNaC::factor(n) : n;
    GiNaC::exvector parts;
    if (is_a<GiNaC::mul>(f)) {
      for (size_t k = 0; k < f.nops(); ++k) parts.push_back(f.op(k));
    } else {
      parts.push_back(f);
    }
    for (auto p : parts) {
      if (is_a<GiNaC::power>(p) && p.op(1).info(GiNaC::info_flags::posint)) p = p.op(0);
      // sqrt(e) != 0 iff e != 0
      if (is_a<GiNaC::power>(p) && p.op(1).is_equal(GiNaC::ex(GiNaC::numeric(1, 2)))) p = p.op(0);
      add_factor(GiNaC::expand(p));
    }
  }
  return factors;  // in the order found; reports sort them as printed
}

}  // namespace dc::core
