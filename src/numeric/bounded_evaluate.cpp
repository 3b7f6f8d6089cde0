#include "numeric/bounded_evaluate.h"

#include <stdexcept>
#include <type_traits>

namespace dc::numeric {

namespace {

using core::Op;

template <class T>
class BallEvaluator {
 public:
  using B = Ball<T>;
  using V = BallValue<T>;

  explicit BallEvaluator(const BallPoint<T>& p) : point_(p) {}

  V eval(const core::Term& t) {
    if (auto it = memo_.find(&t); it != memo_.end()) return it->second;
    V v = compute(t);
    memo_.emplace(&t, v);
    return v;
  }

 private:
  static V shaped(const core::Type& type, std::vector<B> c) {
    V v;
    v.quaternion = type.is_quaternion();
    v.rows = type.is_matrix() ? type.rows : 1;
    v.cols = type.is_matrix() ? type.cols : 1;
    v.c = std::move(c);
    return v;
  }
  static V matrix(unsigned rows, unsigned cols, std::vector<B> c) {
    V v;
    v.rows = rows, v.cols = cols, v.c = std::move(c);
    return v;
  }
  static V scalar(const B& b) { return matrix(1, 1, {b}); }
  static V quaternion(std::vector<B> c) {
    V v;
    v.quaternion = true, v.c = std::move(c);
    return v;
  }

  B sc(const core::TermPtr& t) { return eval(*t).c.at(0); }

  static V map(const V& a, B (*f)(const B&)) {
    V r = a;
    for (auto& x : r.c) x = f(x);
    return r;
  }
  static V zip(const V& a, const V& b, bool subtract) {
    V r = a;
    for (size_t i = 0; i < r.c.size(); ++i) r.c[i] = subtract ? a.c[i] - b.c[i] : a.c[i] + b.c[i];
    return r;
  }
  static V scaled(const B& s, const V& a) {
    V r = a;
    for (auto& x : r.c) x = s * x;
    return r;
  }
  static B sum_of_squares(const V& a) {
    B s = B::exact(T(0));
    for (const auto& x : a.c) s = s + x * x;
    return s;
  }
  static V matmul(const V& a, const V& b) {
    std::vector<B> c;
    for (unsigned i = 0; i < a.rows; ++i)
      for (unsigned j = 0; j < b.cols; ++j) {
        B s = B::exact(T(0));
        for (unsigned k = 0; k < a.cols; ++k) s = s + a.c[i * a.cols + k] * b.c[k * b.cols + j];
        c.push_back(s);
      }
    return matrix(a.rows, b.cols, std::move(c));
  }
  // (a0, a) (b0, b) = (a0 b0 - a.b, a0 b + b0 a + a x b), written out
  static V hamilton(const V& p, const V& q) {
    const auto& a = p.c;
    const auto& b = q.c;
    return quaternion({a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                       a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                       a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                       a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]});
  }
  static V cross(const V& x, const V& y) {
    const auto& a = x.c;
    const auto& b = y.c;
    return matrix(
        3, 1, {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]});
  }
  static V skew(const V& x) {
    const auto& a = x.c;
    const B z = B::exact(T(0));
    return matrix(3, 3, {z, -a[2], a[1], a[2], z, -a[0], -a[1], a[0], z});
  }
  static V conj(const V& q) { return quaternion({q.c[0], -q.c[1], -q.c[2], -q.c[3]}); }
  static V identity(unsigned n) {
    std::vector<B> c;
    for (unsigned i = 0; i < n * n; ++i) c.push_back(B::exact(T(i % (n + 1) == 0 ? 1 : 0)));
    return matrix(n, n, std::move(c));
  }
  static B det(const V& m) {
    const auto& a = m.c;
    if (m.rows == 1) return a[0];
    if (m.rows == 2) return a[0] * a[3] - a[1] * a[2];
    if (m.rows != 3) return B::bad();
    return a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
           a[2] * (a[3] * a[7] - a[4] * a[6]);
  }
  static V transpose(const V& m) {
    std::vector<B> c;
    for (unsigned j = 0; j < m.cols; ++j)
      for (unsigned i = 0; i < m.rows; ++i) c.push_back(m.c[i * m.cols + j]);
    return matrix(m.cols, m.rows, std::move(c));
  }

  V power(const V& base, long n) {
    const unsigned long k = static_cast<unsigned long>(n < 0 ? -n : n);
    if (base.quaternion) {
      const V b = n < 0 ? scaled(inverse(sum_of_squares(base)), conj(base)) : base;
      return power_by_squaring(b, k, hamilton, [] {
        return quaternion({B::exact(1), B::exact(0), B::exact(0), B::exact(0)});
      });
    }
    if (base.rows == 1 && base.cols == 1) {
      const B b = n < 0 ? inverse(base.c[0]) : base.c[0];
      return scalar(power_by_squaring(
          b, k, [](const B& x, const B& y) { return x * y; }, [] { return B::exact(1); }));
    }
    if (n < 0)
      return matrix(base.rows, base.cols,
                    std::vector<B>(base.c.size(), B::bad()));  // not in the language
    return power_by_squaring(base, k, matmul, [&] { return identity(base.rows); });
  }

  V compute(const core::Term& t) {
    const auto& a = t.args;
    switch (t.op) {
      case Op::number:
        return scalar(B::rounded(Arith<T>::from(GiNaC::ex_to<GiNaC::numeric>(t.atom))));
      case Op::pi: return scalar(B::rounded(Arith<T>::pi()));
      case Op::symbol: return scalar(point_.at(t.atom));
      case Op::vector_lit: return matrix(3, 1, {sc(a[0]), sc(a[1]), sc(a[2])});
      case Op::matrix_lit: {
        std::vector<B> c;
        for (const auto& x : a) c.push_back(sc(x));
        return shaped(t.type, std::move(c));
      }
      case Op::pair: {
        const V v = eval(*a[1]);
        return quaternion({sc(a[0]), v.c[0], v.c[1], v.c[2]});
      }
      case Op::add: return zip(eval(*a[0]), eval(*a[1]), false);
      case Op::sub: return zip(eval(*a[0]), eval(*a[1]), true);
      case Op::neg: return map(eval(*a[0]), [](const B& x) { return -x; });
      case Op::scale: return scaled(sc(a[0]), eval(*a[1]));
      case Op::div: return scaled(inverse(sc(a[1])), eval(*a[0]));
      case Op::matmul: return matmul(eval(*a[0]), eval(*a[1]));
      case Op::hamilton: return hamilton(eval(*a[0]), eval(*a[1]));
      case Op::power: return power(eval(*a[0]), t.n);
      case Op::transpose: return transpose(eval(*a[0]));
      case Op::dot: {
        const V x = eval(*a[0]), y = eval(*a[1]);
        return scalar(x.c[0] * y.c[0] + x.c[1] * y.c[1] + x.c[2] * y.c[2]);
      }
      case Op::cross: return cross(eval(*a[0]), eval(*a[1]));
      case Op::skew: return skew(eval(*a[0]));
      case Op::normalize: {
        const V x = eval(*a[0]);
        return scaled(inverse(sqrt(sum_of_squares(x))), x);
      }
      case Op::pure: {
        const V v = eval(*a[0]);
        return quaternion({B::exact(0), v.c[0], v.c[1], v.c[2]});
      }
      case Op::promote: return quaternion({sc(a[0]), B::exact(0), B::exact(0), B::exact(0)});
      case Op::conj: return conj(eval(*a[0]));
      case Op::inv: {
        const V q = eval(*a[0]);
        return scaled(inverse(sum_of_squares(q)), conj(q));
      }
      case Op::re: return scalar(eval(*a[0]).c[0]);
      case Op::vec: {
        const V q = eval(*a[0]);
        return matrix(3, 1, {q.c[1], q.c[2], q.c[3]});
      }
      case Op::norm: {
        const V x = eval(*a[0]);
        if (!x.quaternion && x.c.size() == 1) return scalar(abs(x.c[0]));
        return scalar(sqrt(sum_of_squares(x)));
      }
      case Op::norm2: return scalar(sum_of_squares(eval(*a[0])));
      case Op::det: return scalar(det(eval(*a[0])));
      case Op::trace: {
        const V m = eval(*a[0]);
        B s = B::exact(T(0));
        for (unsigned i = 0; i < std::min(m.rows, m.cols); ++i) s = s + m.c[i * m.cols + i];
        return scalar(s);
      }
      case Op::identity: return identity(t.type.rows);
      case Op::sin: return scalar(sin(sc(a[0])));
      case Op::cos: return scalar(cos(sc(a[0])));
      case Op::tan: return scalar(tan(sc(a[0])));
      case Op::sqrt: return scalar(sqrt(sc(a[0])));
      case Op::abs: return scalar(abs(sc(a[0])));
      case Op::matrix_of: return matrix_of(t);
      case Op::entry: return scalar(eval(*a[0]).c.at(static_cast<std::size_t>(t.n)));
      case Op::matinv: return matrix_inverse(eval(*a[0]));
      case Op::exp: return scalar(monotone(sc(a[0]), Fn::exp));
      case Op::log: return scalar(monotone(sc(a[0]), Fn::log));
      case Op::acos: return scalar(monotone(sc(a[0]), Fn::acos));
      case Op::atan2: return scalar(atan2(sc(a[0]), sc(a[1])));
      case Op::qexp: return quaternion_exp(eval(*a[0]));
      case Op::qlog: return quaternion_log(eval(*a[0]));
    }
    throw std::logic_error("numeric::evaluate_ball: unknown op");
  }

  // ---- issue 14: the same formulas as core/algebra.cpp, on balls ----
  enum class Fn { exp, log, acos, atan };
  static T apply(Fn f, const T& x) {
    if constexpr (std::is_same_v<T, double>) {
      switch (f) {
        case Fn::exp: return std::exp(x);
        case Fn::log: return std::log(x);
        case Fn::acos: return -std::acos(x);  // negated: increasing
        case Fn::atan: return std::atan(x);
      }
    } else {
      switch (f) {
        case Fn::exp: return GiNaC::exp(x);
        case Fn::log: return GiNaC::log(x);
        case Fn::acos: return -GiNaC::acos(x);
        case Fn::atan: return GiNaC::atan(x);
      }
    }
    return x;
  }
  // f increasing on its domain (the ball clipped to it: the exact value lies in the domain
  // where the point is admissible): the images of the ends bound the error; libm's exp, log,
  // acos and atan are within a few ulps, hence 4 units of rounding
  static B monotone(const B& a, Fn f) {
    using A = Arith<T>;
    if (!a.ok) return B::bad();
    T lo = a.mid - a.rad, hi = a.mid + a.rad, m = a.mid;
    if (f == Fn::log && !(lo > T(0))) return B::bad();
    if (f == Fn::acos) {
      if (hi < T(-1) || lo > T(1)) return B::bad();
      lo = max_of(lo, T(-1)), m = max_of(m, T(-1));
      hi = hi < T(1) ? hi : T(1), m = m < T(1) ? m : T(1);
    }
    const T fm = apply(f, m), fl = apply(f, lo), fh = apply(f, hi);
    if (!A::finite(fm) || !A::finite(fl) || !A::finite(fh)) return B::bad();
    const B r{fm, max_of(fh - fm, fm - fl) + 4 * A::unit() * (A::abs(fm) + 1) + A::tiny(), true};
    return f == Fn::acos ? -r : r;
  }
  static B atan2(const B& y, const B& x) {
    return B::exact(T(2)) * monotone(y / (sqrt(x * x + y * y) + x), Fn::atan);
  }
  static V matrix_inverse(const V& m) {
    const unsigned n = m.rows;
    std::vector<B> adj(n * n, B::bad());
    const auto& c = m.c;
    if (n == 1) adj = {B::exact(T(1))};
    if (n == 2) adj = {c[3], -c[1], -c[2], c[0]};
    if (n == 3)
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) {
          const unsigned i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
          adj[j * 3 + i] = c[i1 * 3 + j1] * c[i2 * 3 + j2] - c[i1 * 3 + j2] * c[i2 * 3 + j1];
        }
    return scaled(inverse(det(m)), matrix(n, n, std::move(adj)));
  }
  static V quaternion_exp(const V& q) {
    const B ew = monotone(q.c[0], Fn::exp);
    bool zero = true;
    for (int i = 1; i < 4; ++i)
      zero = zero && q.c[i].ok && q.c[i].mid == T(0) && q.c[i].rad == T(0);
    if (zero) return quaternion({ew, B::exact(T(0)), B::exact(T(0)), B::exact(T(0))});
    const B r = sqrt(q.c[1] * q.c[1] + q.c[2] * q.c[2] + q.c[3] * q.c[3]);
    const B k = ew * sin(r) * inverse(r);
    return quaternion({ew * cos(r), k * q.c[1], k * q.c[2], k * q.c[3]});
  }
  static V quaternion_log(const V& q) {
    const B nq = sqrt(sum_of_squares(q));
    const B k = monotone(q.c[0] * inverse(nq), Fn::acos) *
                inverse(sqrt(q.c[1] * q.c[1] + q.c[2] * q.c[2] + q.c[3] * q.c[3]));
    return quaternion({monotone(nq, Fn::log), k * q.c[1], k * q.c[2], k * q.c[3]});
  }

  // column j is e at p = e_j, as in the Eigen twin
  V matrix_of(const core::Term& t) {
    const core::Term& p = *t.args[1];
    std::vector<B> c(9);
    for (unsigned j = 0; j < 3; ++j) {
      BallPoint<T> at = point_;
      for (unsigned k = 0; k < 3; ++k) at[p.args[k]->atom] = B::exact(T(k == j ? 1 : 0));
      BallEvaluator inner(at);
      const V col = inner.eval(*t.args[0]);
      for (unsigned i = 0; i < 3; ++i) c[i * 3 + j] = col.c[i];
    }
    return matrix(3, 3, std::move(c));
  }

  const BallPoint<T>& point_;
  std::map<const core::Term*, V> memo_;
};

}  // namespace

template <class T>
BallValue<T> evaluate_ball(const core::Term& t, const BallPoint<T>& at) {
  return BallEvaluator<T>(at).eval(t);
}

template BallValue<double> evaluate_ball(const core::Term&, const BallPoint<double>&);
template BallValue<GiNaC::numeric> evaluate_ball(const core::Term&,
                                                 const BallPoint<GiNaC::numeric>&);

}  // namespace dc::numeric
