#include "numeric/ball_ex.h"

#include <functional>

namespace dc::numeric {

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using A = Arith<numeric>;

// f monotone on [lo_dom, hi_dom] (the ball clipped to it: the exact value lies in the domain,
// or GiNaC would not have produced a real number): the image of the ball's ends bounds f.
BigBall monotone(const BigBall& a, const std::function<numeric(const numeric&)>& f,
                 const numeric* lo_dom, const numeric* hi_dom) {
  if (!a.ok) return BigBall::bad();
  numeric lo = a.mid - a.rad, hi = a.mid + a.rad, m = a.mid;
  if (lo_dom) {
    if (hi < *lo_dom) return BigBall::bad();
    lo = max_of(lo, *lo_dom), m = max_of(m, *lo_dom);
  }
  if (hi_dom) {
    if (lo > *hi_dom) return BigBall::bad();
    hi = hi < *hi_dom ? hi : *hi_dom, m = m < *hi_dom ? m : *hi_dom;
  }
  const numeric fm = f(m), fl = f(lo), fh = f(hi);
  if (!fm.is_real() || !fl.is_real() || !fh.is_real()) return BigBall::bad();
  const numeric r = max_of(A::abs(fh - fm), A::abs(fm - fl)) + A::unit() * (A::abs(fm) + 1);
  return {fm, r, true};
}

BigBall power(const BigBall& base, const numeric& e) {
  if (e.is_integer()) {
    const BigBall b = e.is_negative() ? inverse(base) : base;
    const numeric n = GiNaC::abs(e);
    if (!n.is_pos_integer() && !n.is_zero()) return BigBall::bad();
    if (n > numeric(1 << 20)) return BigBall::bad();  // not a value a sample point produces
    return power_by_squaring(
        b, static_cast<unsigned long>(n.to_long()),
        [](const BigBall& x, const BigBall& y) { return x * y; }, [] { return BigBall::exact(1); });
  }
  if ((e * 2).is_integer()) return power(sqrt(base), e * 2);  // x^(k/2) = sqrt(x)^k
  return BigBall::bad();
}

BigBall function(const GiNaC::function& f, const BigBall& a) {
  const std::string name = f.get_name();
  static const numeric minus_one(-1), one(1), zero(0);
  if (name == "sin") return sin(a);
  if (name == "cos") return cos(a);
  if (name == "tan") return tan(a);
  if (name == "abs") return abs(a);
  if (name == "exp")
    return monotone(
        a, [](const numeric& x) { return GiNaC::exp(x); }, nullptr, nullptr);
  if (name == "atan")
    return monotone(
        a, [](const numeric& x) { return GiNaC::atan(x); }, nullptr, nullptr);
  if (name == "log") {
    if (!(a.mid - a.rad > zero)) return BigBall::bad();  // no bound near the pole
    return monotone(
        a, [](const numeric& x) { return GiNaC::log(x); }, nullptr, nullptr);
  }
  if (name == "asin")
    return monotone(
        a, [](const numeric& x) { return GiNaC::asin(x); }, &minus_one, &one);
  if (name == "acos") {
    // decreasing: negate to use the increasing form
    const BigBall r = monotone(
        a, [](const numeric& x) { return -GiNaC::acos(x); }, &minus_one, &one);
    return -r;
  }
  return BigBall::bad();
}

}  // namespace

BigBall ball_of(const ex& e) {
  if (is_a<numeric>(e)) {
    const numeric n = GiNaC::ex_to<numeric>(e);
    if (!n.is_real()) return BigBall::bad();
    if (n.is_integer() && GiNaC::abs(n) < numeric(1L << 40)) return BigBall::exact(A::from(n));
    return BigBall::rounded(A::from(n));
  }
  if (is_a<GiNaC::constant>(e)) {
    const ex f = GiNaC::evalf(e);
    if (!is_a<numeric>(f) || !GiNaC::ex_to<numeric>(f).is_real()) return BigBall::bad();
    return BigBall::rounded(GiNaC::ex_to<numeric>(f));
  }
  if (is_a<GiNaC::add>(e)) {
    BigBall s = BigBall::exact(0);
    for (size_t i = 0; i < e.nops(); ++i) s = s + ball_of(e.op(i));
    return s;
  }
  if (is_a<GiNaC::mul>(e)) {
    BigBall p = BigBall::exact(1);
    for (size_t i = 0; i < e.nops(); ++i) p = p * ball_of(e.op(i));
    return p;
  }
  if (is_a<GiNaC::power>(e)) {
    if (!is_a<numeric>(e.op(1))) return BigBall::bad();
    return power(ball_of(e.op(0)), GiNaC::ex_to<numeric>(e.op(1)));
  }
  if (is_a<GiNaC::function>(e) && e.nops() == 1)
    return function(GiNaC::ex_to<GiNaC::function>(e), ball_of(e.op(0)));
  return BigBall::bad();
}

}  // namespace dc::numeric
