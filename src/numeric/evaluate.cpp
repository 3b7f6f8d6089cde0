#include "numeric/evaluate.h"

#include <cmath>
#include <stdexcept>

#include "numeric/eigen_convention.h"

namespace dc::numeric {

namespace {

using core::Op;

Eigen::Vector3d as_vector(const NumValue& v) {
  return Eigen::Vector3d(v.m(0, 0), v.m(1, 0), v.m(2, 0));
}

NumValue from_vector(const Eigen::Vector3d& x) { return NumValue::matrix(Mat(x)); }

NumValue scaled(double s, const NumValue& v) {
  if (v.type.is_quaternion()) return NumValue::quaternion(Eigen::Quaterniond(v.q.coeffs() * s));
  return NumValue::matrix(v.m * s);
}

NumValue combine(const NumValue& a, const NumValue& b, double sign) {
  if (a.type.is_quaternion())
    return NumValue::quaternion(Eigen::Quaterniond(a.q.coeffs() + sign * b.q.coeffs()));
  return NumValue::matrix(a.m + sign * b.m);
}

double norm2(const NumValue& v) {
  if (v.type.is_quaternion()) return v.q.squaredNorm();
  return v.m.squaredNorm();
}

class Evaluator {
 public:
  explicit Evaluator(const Point& p) : point_(p) {}

  NumValue eval(const core::Term& t) {
    if (auto it = memo_.find(&t); it != memo_.end()) return it->second;
    NumValue v = compute(t);
    memo_.emplace(&t, v);
    return v;
  }

 private:
  double sc(const core::TermPtr& t) { return eval(*t).s(); }

  NumValue compute(const core::Term& t) {
    const auto& a = t.args;
    switch (t.op) {
      case Op::number: return NumValue::scalar(GiNaC::ex_to<GiNaC::numeric>(t.atom).to_double());
      case Op::pi: return NumValue::scalar(M_PI);
      case Op::symbol: return NumValue::scalar(point_.at(t.atom));
      case Op::vector_lit: return from_vector(Eigen::Vector3d(sc(a[0]), sc(a[1]), sc(a[2])));
      case Op::matrix_lit: {
        Mat m(t.type.rows, t.type.cols);
        for (unsigned i = 0; i < t.type.rows; ++i)
          for (unsigned j = 0; j < t.type.cols; ++j) m(i, j) = sc(a[i * t.type.cols + j]);
        return NumValue::matrix(m);
      }
      case Op::pair: return NumValue::quaternion(to_eigen(sc(a[0]), as_vector(eval(*a[1]))));
      case Op::add: return combine(eval(*a[0]), eval(*a[1]), 1);
      case Op::sub: return combine(eval(*a[0]), eval(*a[1]), -1);
      case Op::neg: return scaled(-1, eval(*a[0]));
      case Op::scale: return scaled(sc(a[0]), eval(*a[1]));
      case Op::div: return scaled(1 / sc(a[1]), eval(*a[0]));
      case Op::matmul: return NumValue::matrix(eval(*a[0]).m * eval(*a[1]).m);
      case Op::hamilton:
        return NumValue::quaternion(eval(*a[0]).q * eval(*a[1]).q);  // Eigen's Hamilton product
      case Op::power: return power(eval(*a[0]), t.n);
      case Op::transpose: return NumValue::matrix(eval(*a[0]).m.transpose());
      case Op::dot: return NumValue::scalar(as_vector(eval(*a[0])).dot(as_vector(eval(*a[1]))));
#ifdef DERIVCHECK_SABOTAGE_TWIN
      // sabotage, built only in tests/unit/twin: the twin's cross product with its sign flipped
      case Op::cross: return from_vector(as_vector(eval(*a[1])).cross(as_vector(eval(*a[0]))));
#else
      case Op::cross: return from_vector(as_vector(eval(*a[0])).cross(as_vector(eval(*a[1]))));
#endif
      case Op::skew: return NumValue::matrix(Mat(skew(as_vector(eval(*a[0])))));
      case Op::normalize: {
        NumValue x = eval(*a[0]);
        if (x.type.is_quaternion()) return NumValue::quaternion(x.q.normalized());
        return NumValue::matrix(x.m.normalized());
      }
      case Op::pure: return NumValue::quaternion(to_eigen(0, as_vector(eval(*a[0]))));
      case Op::promote: return NumValue::quaternion(to_eigen(sc(a[0]), Eigen::Vector3d::Zero()));
      case Op::conj: return NumValue::quaternion(eval(*a[0]).q.conjugate());
      case Op::inv: return NumValue::quaternion(eval(*a[0]).q.inverse());
      case Op::re: return NumValue::scalar(eval(*a[0]).q.w());
      case Op::vec: return from_vector(eval(*a[0]).q.vec());
      case Op::norm: {
        NumValue x = eval(*a[0]);
        if (x.type.is_scalar()) return NumValue::scalar(std::fabs(x.s()));
        return NumValue::scalar(x.type.is_quaternion() ? x.q.norm() : x.m.norm());
      }
      case Op::norm2: return NumValue::scalar(norm2(eval(*a[0])));
      case Op::det: return NumValue::scalar(eval(*a[0]).m.determinant());
      case Op::trace: return NumValue::scalar(eval(*a[0]).m.trace());
      case Op::identity: return NumValue::matrix(Mat::Identity(t.type.rows, t.type.cols));
      case Op::sin: return NumValue::scalar(std::sin(sc(a[0])));
      case Op::cos: return NumValue::scalar(std::cos(sc(a[0])));
      case Op::tan: return NumValue::scalar(std::tan(sc(a[0])));
      case Op::sqrt: return NumValue::scalar(std::sqrt(sc(a[0])));
      case Op::abs: return NumValue::scalar(std::fabs(sc(a[0])));
      case Op::matrix_of: return matrix_of(t);
      case Op::entry: return entry(eval(*a[0]), t.n);
      case Op::matinv: return NumValue::matrix(Mat(eval(*a[0]).m.inverse()));
      case Op::exp: return NumValue::scalar(std::exp(sc(a[0])));
      case Op::log: return NumValue::scalar(std::log(sc(a[0])));
      case Op::acos: return NumValue::scalar(std::acos(sc(a[0])));
      case Op::atan2: return NumValue::scalar(std::atan2(sc(a[0]), sc(a[1])));
      case Op::qexp: return NumValue::quaternion(quaternion_exp(eval(*a[0]).q));
      case Op::qlog: return NumValue::quaternion(quaternion_log(eval(*a[0]).q));
    }
    throw std::logic_error("numeric::evaluate: unknown op");
  }

  NumValue power(const NumValue& base, long n) {
    if (base.type.is_scalar()) return NumValue::scalar(std::pow(base.s(), double(n)));
    if (base.type.is_quaternion()) {
      Eigen::Quaterniond b = n < 0 ? base.q.inverse() : base.q;
      Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
      for (long i = 0; i < std::labs(n); ++i) r = r * b;
      return NumValue::quaternion(r);
    }
    Mat r = Mat::Identity(base.m.rows(), base.m.cols());
    for (long i = 0; i < n; ++i) r = r * base.m;
    return NumValue::matrix(r);
  }

  // component n in the exact path's order: w, x, y, z of a quaternion; row-major entries
  static NumValue entry(const NumValue& x, long n) {
    if (x.type.is_quaternion())
      return NumValue::scalar(from_eigen(x.q)[static_cast<std::size_t>(n)]);
    const long cols = x.m.cols();
    return NumValue::scalar(x.m(n / cols, n % cols));
  }

  // exp and log of a quaternion from their series' closed forms, in doubles (Eigen has neither)
  static Eigen::Quaterniond quaternion_exp(const Eigen::Quaterniond& q) {
    const double r = q.vec().norm(), ew = std::exp(q.w());
    const Eigen::Vector3d v =
        r == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(q.vec() * (std::sin(r) / r));
    return to_eigen(ew * std::cos(r), ew * v);
  }
  static Eigen::Quaterniond quaternion_log(const Eigen::Quaterniond& q) {
    const double nq = q.norm(), r = q.vec().norm();
    return to_eigen(std::log(nq), q.vec() * (std::acos(q.w() / nq) / r));
  }

  // Column j of M is e evaluated with p = e_j: exact for a linear e (which the exact path has
  // checked), and independent of the symbolic coefficient extraction.
  NumValue matrix_of(const core::Term& t) {
    const core::Term& p = *t.args[1];
    Mat m(3, 3);
    for (unsigned j = 0; j < 3; ++j) {
      Point at = point_;
      for (unsigned k = 0; k < 3; ++k) at[p.args[k]->atom] = (k == j) ? 1.0 : 0.0;
      Evaluator inner(at);
      NumValue col = inner.eval(*t.args[0]);
      for (unsigned i = 0; i < 3; ++i) m(i, j) = col.m(i, 0);
    }
    return NumValue::matrix(m);
  }

  const Point& point_;
  std::map<const core::Term*, NumValue> memo_;
};

}  // namespace

NumValue evaluate(const core::Term& t, const Point& at) { return Evaluator(at).eval(t); }

}  // namespace dc::numeric
