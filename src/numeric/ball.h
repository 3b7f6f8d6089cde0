#pragma once
// Ball arithmetic: a value `mid` and a bound `rad` on its error, |true value - mid| <= rad,
// carried through every operation. The bound follows the computation: a sum of numbers near
// 10^18 that cancels to 1 keeps an error of about 10^18 * 2^-52, which a fixed tolerance
// cannot know. Each operation adds the rounding of its own result, bounded by the magnitudes
// of its operands (so the bound holds for any evaluation order, up to a small factor), plus
// the propagated radii including their products (not only first order).
//
// T is double (the twin's precision) or GiNaC::numeric holding CLN floats at the current
// GiNaC::Digits (the same formulas at raised precision; see digits_guard.h).
#include <cln/real.h>
#include <ginac/ginac.h>

#include <algorithm>
#include <cmath>

namespace dc::numeric {

template <class T>
struct Arith;

template <>
struct Arith<double> {
  // twice the unit roundoff: libm's sin, cos, tan, pow are within one ulp, not half
  static double unit() { return 0x1p-52; }
  // below the normal range rounding is absolute, not relative
  static double tiny() { return 0x1p-1000; }
  static double from(const GiNaC::numeric& n) { return n.to_double(); }
  static double pi() { return M_PI; }
  static double abs(double x) { return std::fabs(x); }
  static double sqrt(double x) { return std::sqrt(x); }
  static double sin(double x) { return std::sin(x); }
  static double cos(double x) { return std::cos(x); }
  static double tan(double x) { return std::tan(x); }
  static bool finite(double x) { return std::isfinite(x); }
};

template <>
struct Arith<GiNaC::numeric> {
  using N = GiNaC::numeric;
  // CLN floats made at Digits carry at least that many decimal digits; two are kept as slack
  static N unit() { return GiNaC::pow(N(10), N(2 - GiNaC::Digits)); }
  static N tiny() { return 0; }  // CLN's exponent range does not underflow at these sizes
  // a float (a double sample point) is made exact first: CLN gives a mixed operation the
  // precision of its shorter operand, and one double-float would drag everything down to 53 bits
  static N from(const N& n) {
    if (!n.is_real()) return N(0);
    const N exact = n.is_rational() ? n : N(cln::rational(cln::the<cln::cl_R>(n.to_cl_N())));
    return GiNaC::ex_to<N>(exact.evalf());
  }
  static N pi() { return GiNaC::ex_to<N>(GiNaC::evalf(GiNaC::Pi)); }
  static N abs(const N& x) { return GiNaC::abs(x); }
  static N sqrt(const N& x) { return GiNaC::sqrt(x); }
  static N sin(const N& x) { return GiNaC::sin(x); }
  static N cos(const N& x) { return GiNaC::cos(x); }
  static N tan(const N& x) { return GiNaC::tan(x); }
  static bool finite(const N& x) { return x.is_real(); }
};

template <class T>
struct Ball {
  T mid{}, rad{};
  bool ok =
      true;  // false: no real value here (root of a negative, division by a ball around 0, overflow)

  static Ball bad() { return Ball{T(0), T(0), false}; }
  /// A number known to the precision of T: rounded once on the way in.
  static Ball rounded(const T& v) {
    return Ball{v, Arith<T>::abs(v) * Arith<T>::unit() + Arith<T>::tiny(), Arith<T>::finite(v)};
  }
  /// A number that T holds exactly (0, 1, small integers).
  static Ball exact(const T& v) { return Ball{v, T(0), true}; }
  bool finite() const { return ok && Arith<T>::finite(mid) && Arith<T>::finite(rad); }
};

template <class T>
T max_of(const T& a, const T& b) {
  return a < b ? b : a;
}

template <class T>
Ball<T> operator+(const Ball<T>& a, const Ball<T>& b) {
  using A = Arith<T>;
  if (!a.ok || !b.ok) return Ball<T>::bad();
  const T m = a.mid + b.mid;
  return {m, a.rad + b.rad + A::unit() * (A::abs(a.mid) + A::abs(b.mid)) + A::tiny(), true};
}

template <class T>
Ball<T> operator-(const Ball<T>& a) {
  return {-a.mid, a.rad, a.ok};
}

template <class T>
Ball<T> operator-(const Ball<T>& a, const Ball<T>& b) {
  return a + (-b);
}

template <class T>
Ball<T> operator*(const Ball<T>& a, const Ball<T>& b) {
  using A = Arith<T>;
  if (!a.ok || !b.ok) return Ball<T>::bad();
  const T m = a.mid * b.mid;
  const T r = A::abs(a.mid) * b.rad + A::abs(b.mid) * a.rad + a.rad * b.rad +
              A::unit() * A::abs(m) + A::tiny();
  return {m, r, true};
}

/// 1/a; not a number when the ball contains 0.
template <class T>
Ball<T> inverse(const Ball<T>& a) {
  using A = Arith<T>;
  const T m = A::abs(a.mid);
  if (!a.ok || !(a.rad < m)) return Ball<T>::bad();
  // |1/x - 1/m| <= r / (m (m - r)) for |x - m| <= r < m
  return {T(1) / a.mid, a.rad / (m * (m - a.rad)) + A::unit() / m + A::tiny(), true};
}

template <class T>
Ball<T> operator/(const Ball<T>& a, const Ball<T>& b) {
  return a * inverse(b);
}

/// sqrt is monotone: the image of [mid - rad, mid + rad] clipped at 0 bounds the error.
template <class T>
Ball<T> sqrt(const Ball<T>& a) {
  using A = Arith<T>;
  if (!a.ok) return Ball<T>::bad();
  const T hi = a.mid + a.rad;
  if (hi < T(0)) return Ball<T>::bad();
  const T lo = max_of(a.mid - a.rad, T(0));
  const T s = A::sqrt(max_of(a.mid, T(0)));
  const T sh = A::sqrt(hi);
  const T r = max_of(sh - s, s - A::sqrt(lo)) + 2 * A::unit() * sh + A::tiny();
  return {s, r, true};
}

template <class T>
Ball<T> abs(const Ball<T>& a) {
  return {Arith<T>::abs(a.mid), a.rad, a.ok};
}

// sin and cos have slope at most 1
template <class T>
Ball<T> sin(const Ball<T>& a) {
  if (!a.ok) return Ball<T>::bad();
  return {Arith<T>::sin(a.mid), a.rad + Arith<T>::unit() + Arith<T>::tiny(), true};
}

template <class T>
Ball<T> cos(const Ball<T>& a) {
  if (!a.ok) return Ball<T>::bad();
  return {Arith<T>::cos(a.mid), a.rad + Arith<T>::unit() + Arith<T>::tiny(), true};
}

/// tan' = 1/cos^2, and |cos| >= |cos(mid)| - rad on the ball: a pole inside is not a number.
template <class T>
Ball<T> tan(const Ball<T>& a) {
  using A = Arith<T>;
  if (!a.ok) return Ball<T>::bad();
  const T c = A::abs(A::cos(a.mid)) - a.rad - A::unit();
  if (!(c > T(0))) return Ball<T>::bad();
  const T t = A::tan(a.mid);
  return {t, a.rad / (c * c) + A::unit() * (A::abs(t) + 1) + A::tiny(), true};
}

/// a^n by repeated squaring, n >= 0 (callers invert first for n < 0).
template <class T, class Mul, class One>
T power_by_squaring(T base, unsigned long n, Mul mul, One one) {
  T r = one();
  while (n) {
    if (n & 1) r = mul(r, base);
    n >>= 1;
    if (n) base = mul(base, base);
  }
  return r;
}

/// The ball certainly excludes 0, with margin: |mid| > 2 rad.
template <class T>
bool bounded_away_from_zero(const Ball<T>& a) {
  return a.finite() && Arith<T>::abs(a.mid) > 2 * a.rad;
}

}  // namespace dc::numeric
