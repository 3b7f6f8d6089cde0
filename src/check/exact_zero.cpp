#include "check/exact_zero.h"

#include <flint/fmpz.h>
#include <flint/fmpz_factor.h>

#include <map>
#include <sstream>

namespace dc::check {

namespace {

using GiNaC::numeric;

// Calls `visit` on each term of a sum (on e itself when it is not a sum); false as soon as
// `visit` refuses one, which the callers read as "not of the supported form".
template <class Visit>
bool each_term(const GiNaC::ex& e, Visit&& visit) {
  if (!is_a<GiNaC::add>(e)) return visit(e);
  for (size_t i = 0; i < e.nops(); ++i)
    if (!visit(e.op(i))) return false;
  return true;
}

// The same for the factors of a product.
template <class Visit>
bool each_factor(const GiNaC::ex& t, Visit&& visit) {
  if (!is_a<GiNaC::mul>(t)) return visit(t);
  for (size_t i = 0; i < t.nops(); ++i)
    if (!visit(t.op(i))) return false;
  return true;
}

// Factoring a radicand this large could take long (FLINT's fmpz_factor falls back to ECM and
// the quadratic sieve); the caller then uses numeric evidence instead. Radicands here come from
// exact sample points with small components.
constexpr const char* kLargestRadicand = "1000000000000000000000000000000";  // 10^30

numeric to_numeric(const fmpz_t z) {
  char* digits = fmpz_get_str(nullptr, 10, z);
  const numeric n(digits);
  flint_free(digits);
  return n;
}

// n = s^2 * k with k square-free, from n's prime factorisation (FLINT's fmpz_factor); nullopt
// for n past kLargestRadicand.
std::optional<std::pair<numeric, numeric>> split_square(const numeric& n) {
  if (n > numeric(kLargestRadicand) || !n.is_pos_integer()) return std::nullopt;
  std::ostringstream digits;
  digits << n;
  fmpz_t z;
  fmpz_init(z);
  fmpz_set_str(z, digits.str().c_str(), 10);
  fmpz_factor_t f;
  fmpz_factor_init(f);
  fmpz_factor(f, z);
  numeric s = 1, k = 1;
  for (slong i = 0; i < f->num; ++i) {
    const numeric prime = to_numeric(f->p + i);
    const ulong e = f->exp[i];
    s *= GiNaC::pow(prime, numeric(long(e / 2)));
    if (e % 2) k *= prime;
  }
  fmpz_factor_clear(f);
  fmpz_clear(z);
  return std::make_pair(s, k);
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
  if (!each_factor(t, factor)) return std::nullopt;
  const auto split = split_square(radicand);
  if (!split) return std::nullopt;
  return std::make_pair(coeff * split->first, split->second);
}

// A sum of rational multiples of square roots of rationals: zero iff the coefficients of each
// square-free radicand cancel (exact_zero.h).
std::optional<bool> radical_sum_is_zero(const GiNaC::ex& e) {
  std::map<numeric, numeric, std::less<>> by_radicand;
  auto add = [&](const GiNaC::ex& t) {
    const auto f = term_form(t);
    if (!f) return false;
    by_radicand[f->second] += f->first;
    return true;
  };
  if (!each_term(e, add)) return std::nullopt;
  for (const auto& [k, c] : by_radicand)
    if (!c.is_zero()) return false;
  return true;
}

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
    if (!each_factor(t, factor)) return false;
    by_exponent[r] += rest;
    return true;
  };
  if (!each_term(e, add)) return std::nullopt;
  bool zero = true;
  for (const auto& [r, c] : by_exponent) {
    const auto z = radical_sum_is_zero(GiNaC::expand(c));
    if (!z) return std::nullopt;
    zero = zero && *z;
  }
  return zero;
}

}  // namespace

// A polynomial in pi whose coefficients are sums of rational multiples of square roots of
// rationals (the values at the sampler's points of acos(cos t) - t, 2 pi/3 - 4 pi/3): pi is
// transcendental (Lindemann), so it vanishes exactly when every coefficient does.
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

}  // namespace dc::check
