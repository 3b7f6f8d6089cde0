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

namespace {
std::optional<bool> radical_sum_is_zero(const GiNaC::ex& e);
std::optional<bool> exponential_sum_is_zero(const GiNaC::ex& e);
}  // namespace

// A polynomial in pi whose coefficients are sums of rational multiples of square roots of
// rationals (the values at the sampler's points of acos(cos t) - t, 2 pi/3 - 4 pi/3): pi is
// transcendental (Lindemann), so it vanishes exactly when every coefficient does.
namespace {

// A sum of terms c exp(r) with rational r and radical sums c (the values of exp(q0) at a
// rational q0): by Lindemann-Weierstrass, exponentials of distinct rationals are linearly
// independent over the algebraic numbers, so it vanishes exactly when each exponent's
// coefficient does. (Nothing is said about a sum that holds pi as well: whether pi and e are
// algebraically independent is not known.)
std::optional<bool> exponential_sum_is_zero(const GiNaC::ex& e) {
  std::map<numeric, GiNaC::ex, std::less<>> by_exponent;
  auto add = [&](const GiNaC::ex& t) {
    numeric r = 0;
    GiNaC::ex rest = 1;
    auto factor = [&](const GiNaC::ex& f) {
      if (is_a<GiNaC::function>(f) && GiNaC::ex_to<GiNaC::function>(f).get_name() == "exp") {
        if (!is_a<numeric>(f.op(0)) || !GiNaC::ex_to<numeric>(f.op(0)).is_rational()) return false;
        r += GiNaC::ex_to<numeric>(f.op(0));
        return true;
      }
      rest *= f;
      return true;
    };
    if (is_a<GiNaC::mul>(t)) {
      for (size_t i = 0; i < t.nops(); ++i)
        if (!factor(t.op(i))) return false;
    } else if (!factor(t)) {
      return false;
    }
    by_exponent[r] += rest;
    return true;
  };
  if (is_a<GiNaC::add>(e)) {
    for (size_t i = 0; i < e.nops(); ++i)
      if (!add(e.op(i))) return std::nullopt;
  } else if (!add(e)) {
    return std::nullopt;
  }
  bool zero = true;
  for (const auto& [r, c] : by_exponent) {
    const auto z = radical_sum_is_zero(GiNaC::expand(c));
    if (!z) return std::nullopt;
    zero = zero && *z;
  }
  return zero;
}

}  // namespace

std::optional<bool> exact_is_zero(const GiNaC::ex& v) {
  const GiNaC::ex e = GiNaC::expand(v);
  if (!e.has(GiNaC::Pi)) {
    if (const auto z = radical_sum_is_zero(e)) return z;
    return exponential_sum_is_zero(e);
  }
  const GiNaC::symbol p("exact_zero_pi");
  const GiNaC::ex poly = GiNaC::expand(e.subs(GiNaC::Pi == p));
  const int degree = poly.degree(p);
  if (poly.ldegree(p) < 0 || degree > 64) return std::nullopt;
  bool zero = true;
  for (int k = 0; k <= degree; ++k) {
    const GiNaC::ex c = poly.coeff(p, k);
    if (c.has(p)) return std::nullopt;
    const auto z = radical_sum_is_zero(GiNaC::expand(c));
    if (!z) return std::nullopt;
    zero = zero && *z;
  }
  return zero;
}

namespace {

std::optional<bool> radical_sum_is_zero(const GiNaC::ex& e) {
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

}  // namespace

}  // namespace dc::check
