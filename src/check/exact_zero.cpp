#include "check/exact_zero.h"

#include <map>

namespace dc::check {

namespace {

using GiNaC::numeric;

// Square-free part of a positive integer by trial division; nullopt when too large to factor
// quickly (the caller then falls back to numeric evidence).
std::optional<std::pair<numeric, numeric>> split_square(numeric n) {  // n = s^2 * k, k square-free
  if (n > numeric("1000000000000")) return std::nullopt;
  numeric s = 1, k = 1;
  for (long p = 2; numeric(p) * numeric(p) <= n; ++p) {
    long e = 0;
    while (GiNaC::irem(n, numeric(p)).is_zero()) {
      n = n / p;
      ++e;
    }
    s *= GiNaC::pow(numeric(p), numeric(e / 2));
    if (e % 2) k *= p;
  }
  return std::make_pair(s, k * n);
}

// One term c * prod(r_i^(e_i/2)) as (coefficient, square-free radicand).
std::optional<std::pair<numeric, numeric>> term_form(const GiNaC::ex& t) {
  numeric coeff = 1, radicand = 1;
  auto factor = [&](const GiNaC::ex& f) -> bool {
    if (is_a<numeric>(f)) {
      const numeric n = GiNaC::ex_to<numeric>(f);
      if (!n.is_rational()) return false;
      coeff *= n;
      return true;
    }
    if (!is_a<GiNaC::power>(f) || !is_a<numeric>(f.op(0)) || !is_a<numeric>(f.op(1))) return false;
    const numeric base = GiNaC::ex_to<numeric>(f.op(0)), e = GiNaC::ex_to<numeric>(f.op(1));
    if (!base.is_rational() || !base.is_positive() || !(e * 2).is_integer()) return false;
    const numeric twice = e * 2;  // base^(twice/2)
    const numeric whole = twice.is_even() ? twice / 2 : (twice - 1) / 2;
    coeff *= GiNaC::pow(base, whole);
    if (!twice.is_even()) {
      // sqrt(p/q) = sqrt(p q) / q
      const numeric p = base.numer(), q = base.denom();
      coeff /= q;
      radicand *= p * q;
    }
    return true;
  };
  if (is_a<GiNaC::mul>(t)) {
    for (size_t i = 0; i < t.nops(); ++i)
      if (!factor(t.op(i))) return std::nullopt;
  } else if (!factor(t)) {
    return std::nullopt;
  }
  const auto split = split_square(radicand);
  if (!split) return std::nullopt;
  return std::make_pair(coeff * split->first, split->second);
}

}  // namespace

std::optional<bool> exact_is_zero(const GiNaC::ex& v) {
  const GiNaC::ex e = GiNaC::expand(v);
  std::map<numeric, numeric, std::less<>> by_radicand;
  auto add = [&](const GiNaC::ex& t) {
    const auto f = term_form(t);
    if (!f) return false;
    by_radicand[f->second] += f->first;
    return true;
  };
  if (is_a<GiNaC::add>(e)) {
    for (size_t i = 0; i < e.nops(); ++i)
      if (!add(e.op(i))) return std::nullopt;
  } else if (!add(e)) {
    return std::nullopt;
  }
  for (const auto& [k, c] : by_radicand)
    if (!c.is_zero()) return false;
  return true;
}

}  // namespace dc::check
