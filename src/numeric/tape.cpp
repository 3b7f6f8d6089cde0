// Running a tape (tape.h): each instruction loops over the lanes of the batch. The operations
// are the tree walk's (evaluate.cpp), written for fixed-size Eigen types, and give its doubles:
// products are summed in the order of Eigen's dynamic-size products (mul below), and the
// reductions of a 3x3 matrix (det, norm, normalize) go through the tree walk's dynamic type
// (Eigen sums a dynamic 3x3 matrix in another order than a fixed one; det of one is an LU).
#include <cmath>

#include "numeric/eigen_convention.h"
#include "numeric/num_value.h"
#include "numeric/tape.h"
#include "numeric/tape_code.h"

namespace dc::numeric {

namespace {

// Limits of the domain test (TapeRunner::outside), those of the cross-check's `inside`.
constexpr double kNonzero = 1e-3;
constexpr double kNonnegative = 1e-9;

// The tree walk's value of a 3x3 matrix, aligned as it is inside a NumValue.
NumValue dynamic(const Eigen::Matrix3d& m) { return NumValue::matrix(Mat(m)); }

// Products summed left to right, (a0 b0 + a1 b1) + a2 b2, as Eigen sums them for the tree
// walk's dynamic matrices; its unrolled fixed-size product sums a0 b0 + (a1 b1 + a2 b2).
Eigen::Matrix3d mul(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  Eigen::Matrix3d o;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) o(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
  return o;
}

Eigen::Vector3d mul(const Eigen::Matrix3d& a, const Eigen::Vector3d& v) {
  Eigen::Vector3d o;
  for (int i = 0; i < 3; ++i) o(i) = a(i, 0) * v(0) + a(i, 1) * v(1) + a(i, 2) * v(2);
  return o;
}

// A row times a matrix, the row held as a vector.
Eigen::Vector3d row_mul(const Eigen::Vector3d& r, const Eigen::Matrix3d& a) {
  Eigen::Vector3d o;
  for (int j = 0; j < 3; ++j) o(j) = r(0) * a(0, j) + r(1) * a(1, j) + r(2) * a(2, j);
  return o;
}

}  // namespace

TapeRunner::TapeRunner(const Tape& tape, unsigned batch)
    : tape_(tape),
      batch_(batch == 0 ? 1 : batch),
      s_(std::size_t(tape.count_[0]) * batch_, 0.0),
      v_(std::size_t(tape.count_[1]) * batch_, Eigen::Vector3d::Zero()),
      m_(std::size_t(tape.count_[2]) * batch_, Eigen::Matrix3d::Zero()),
      q_(std::size_t(tape.count_[3]) * batch_, Eigen::Quaterniond::Identity()),
      outside_(batch_, 0) {
  for (const auto& [r, value] : tape.constants_)
    for (unsigned i = 0; i < batch_; ++i) S(r)[i] = value;
  for (const auto r : tape.identities_)
    for (unsigned i = 0; i < batch_; ++i) M(r)[i] = Eigen::Matrix3d::Identity();
}

void TapeRunner::run(unsigned lanes) {
  if (lanes > batch_) lanes = batch_;
  for (unsigned i = 0; i < lanes; ++i) outside_[i] = 0;
  for (const Instr& in : tape_.program_) execute(in, lanes);
}

double TapeRunner::component(std::size_t k, unsigned c, unsigned lane) const {
  const Reg r = tape_.outputs_[k];
  const std::size_t at = std::size_t(r.index) * batch_ + lane;
  switch (r.shape) {
    case Shape::scalar: return s_[at];
    case Shape::vector:
    case Shape::row: return v_[at](c);
    case Shape::matrix: return m_[at](c / 3, c % 3);
    case Shape::quaternion: return from_eigen(q_[at])[c];
  }
  return NAN;
}

std::vector<double> TapeRunner::components(std::size_t k, unsigned lane) const {
  std::vector<double> out;
  const unsigned n = Tape::components(tape_.outputs_[k].shape);
  for (unsigned c = 0; c < n; ++c) out.push_back(component(k, c, lane));
  return out;
}

const double* TapeRunner::raw(std::size_t k, unsigned lane) const {
  const Reg r = tape_.outputs_[k];
  const std::size_t at = std::size_t(r.index) * batch_ + lane;
  switch (r.shape) {
    case Shape::scalar: return &s_[at];
    case Shape::vector:
    case Shape::row: return v_[at].data();
    case Shape::matrix: return m_[at].data();
    case Shape::quaternion: return q_[at].coeffs().data();
  }
  return nullptr;
}

void TapeRunner::execute(const Instr& in, unsigned lanes) {
  const std::uint32_t o = in.out.index;
  const std::uint32_t* lit = tape_.literal_args_.data() + in.lit;
  auto flag = [&](unsigned i, bool bad) { outside_[i] |= std::uint8_t(bad); };
  switch (in.code) {
#define LANES for (unsigned i = 0; i < lanes; ++i)
    case Code::s_add: LANES S(o)[i] = S(in.a)[i] + S(in.b)[i]; break;
    case Code::s_sub: LANES S(o)[i] = S(in.a)[i] - S(in.b)[i]; break;
    case Code::s_neg: LANES S(o)[i] = S(in.a)[i] * -1.0; break;
    case Code::s_mul: LANES S(o)[i] = S(in.a)[i] * S(in.b)[i]; break;
    case Code::s_div:
      LANES {
        flag(i, std::fabs(S(in.b)[i]) < kNonzero);
        S(o)[i] = S(in.a)[i] * (1 / S(in.b)[i]);
      }
      break;
    case Code::s_pow:
      LANES {
        if (in.n < 0) flag(i, std::fabs(S(in.a)[i]) < kNonzero);
        S(o)[i] = std::pow(S(in.a)[i], double(in.n));
      }
      break;
    case Code::s_sincos:
      LANES ::sincos(S(in.a)[i], &S(o)[i], &S(in.b)[i]);
      break;  // glibc's sin and cos, in one call
    case Code::s_tan:
      LANES {
        flag(i, std::fabs(std::cos(S(in.a)[i])) < kNonzero);
        S(o)[i] = std::tan(S(in.a)[i]);
      }
      break;
    case Code::s_sqrt:
      LANES {
        flag(i, S(in.a)[i] < kNonnegative);
        S(o)[i] = std::sqrt(S(in.a)[i]);
      }
      break;
    case Code::s_abs: LANES S(o)[i] = std::fabs(S(in.a)[i]); break;
    case Code::s_normalize:
      LANES {
        const double x = S(in.a)[i], n = x * x;  // Eigen's normalized() of a 1x1 matrix
        flag(i, n < kNonzero);
        S(o)[i] = n > 0 ? x / std::sqrt(n) : x;
      }
      break;
    case Code::s_norm2: LANES S(o)[i] = S(in.a)[i] * S(in.a)[i]; break;
    case Code::dot: LANES S(o)[i] = V(in.a)[i].dot(V(in.b)[i]); break;
    case Code::v_norm: LANES S(o)[i] = V(in.a)[i].norm(); break;
    case Code::v_norm2: LANES S(o)[i] = V(in.a)[i].squaredNorm(); break;
    case Code::m_norm: LANES S(o)[i] = dynamic(M(in.a)[i]).m.norm(); break;
    case Code::m_norm2: LANES S(o)[i] = dynamic(M(in.a)[i]).m.squaredNorm(); break;
    case Code::q_norm: LANES S(o)[i] = Q(in.a)[i].norm(); break;
    case Code::q_norm2: LANES S(o)[i] = Q(in.a)[i].squaredNorm(); break;
    case Code::det: LANES S(o)[i] = dynamic(M(in.a)[i]).m.determinant(); break;
    case Code::trace:
      LANES S(o)[i] = dynamic(M(in.a)[i]).m.trace();
      break;  // summed as the tree walk sums
    case Code::q_re: LANES S(o)[i] = Q(in.a)[i].w(); break;
    case Code::v_lit:
      LANES V(o)[i] = Eigen::Vector3d(S(lit[0])[i], S(lit[1])[i], S(lit[2])[i]);
      break;
    case Code::v_add: LANES V(o)[i] = V(in.a)[i] + V(in.b)[i]; break;
    case Code::v_sub: LANES V(o)[i] = V(in.a)[i] - V(in.b)[i]; break;
    case Code::v_neg: LANES V(o)[i] = V(in.a)[i] * -1.0; break;
    case Code::v_scale: LANES V(o)[i] = V(in.b)[i] * S(in.a)[i]; break;
    case Code::v_div:
      LANES {
        flag(i, std::fabs(S(in.b)[i]) < kNonzero);
        V(o)[i] = V(in.a)[i] * (1 / S(in.b)[i]);
      }
      break;
#ifdef DERIVCHECK_SABOTAGE_TWIN
    // sabotage, built only in tests/unit/twin: the twin's cross product with its sign flipped
    case Code::v_cross: LANES V(o)[i] = V(in.b)[i].cross(V(in.a)[i]); break;
#else
    case Code::v_cross: LANES V(o)[i] = V(in.a)[i].cross(V(in.b)[i]); break;
#endif
    case Code::v_normalize:
      LANES {
        flag(i, V(in.a)[i].squaredNorm() < kNonzero);
        V(o)[i] = V(in.a)[i].normalized();
      }
      break;
    case Code::v_copy: LANES V(o)[i] = V(in.a)[i]; break;
    case Code::mv_mul: LANES V(o)[i] = mul(M(in.a)[i], V(in.b)[i]); break;
    case Code::rm_mul: LANES V(o)[i] = row_mul(V(in.a)[i], M(in.b)[i]); break;
    case Code::q_vec: LANES V(o)[i] = Q(in.a)[i].vec(); break;
    case Code::m_lit:
      LANES for (unsigned r = 0; r < 3; ++r) for (unsigned c = 0; c < 3; ++c) M(o)[i](r, c) =
          S(lit[r * 3 + c])[i];
      break;
    case Code::m_cols:
      LANES {
        M(o)[i].col(0) = V(in.a)[i];
        M(o)[i].col(1) = V(in.b)[i];
        M(o)[i].col(2) = V(in.c)[i];
      }
      break;
    case Code::m_add: LANES M(o)[i] = M(in.a)[i] + M(in.b)[i]; break;
    case Code::m_sub: LANES M(o)[i] = M(in.a)[i] - M(in.b)[i]; break;
    case Code::m_neg: LANES M(o)[i] = M(in.a)[i] * -1.0; break;
    case Code::m_scale: LANES M(o)[i] = M(in.b)[i] * S(in.a)[i]; break;
    case Code::m_div:
      LANES {
        flag(i, std::fabs(S(in.b)[i]) < kNonzero);
        M(o)[i] = M(in.a)[i] * (1 / S(in.b)[i]);
      }
      break;
    case Code::m_mul: LANES M(o)[i] = mul(M(in.a)[i], M(in.b)[i]); break;
    case Code::m_transpose: LANES M(o)[i] = M(in.a)[i].transpose(); break;
    case Code::m_skew: LANES M(o)[i] = skew(V(in.a)[i]); break;
    case Code::m_outer: LANES M(o)[i].noalias() = V(in.a)[i] * V(in.b)[i].transpose(); break;
    case Code::m_pow:
      LANES {
        Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
        for (long k = 0; k < in.n; ++k) r = mul(r, M(in.a)[i]);
        M(o)[i] = r;
      }
      break;
    case Code::m_normalize:
      LANES {
        const NumValue x = dynamic(M(in.a)[i]);
        flag(i, x.m.squaredNorm() < kNonzero);
        M(o)[i] = x.m.normalized();
      }
      break;
    case Code::q_pair: LANES Q(o)[i] = to_eigen(S(in.a)[i], V(in.b)[i]); break;
    case Code::q_add:
      LANES Q(o)[i] = Eigen::Quaterniond(Q(in.a)[i].coeffs() + Q(in.b)[i].coeffs());
      break;
    case Code::q_sub:
      LANES Q(o)[i] = Eigen::Quaterniond(Q(in.a)[i].coeffs() - Q(in.b)[i].coeffs());
      break;
    case Code::q_neg: LANES Q(o)[i] = Eigen::Quaterniond(Q(in.a)[i].coeffs() * -1.0); break;
    case Code::q_scale: LANES Q(o)[i] = Eigen::Quaterniond(Q(in.b)[i].coeffs() * S(in.a)[i]); break;
    case Code::q_div:
      LANES {
        flag(i, std::fabs(S(in.b)[i]) < kNonzero);
        Q(o)[i] = Eigen::Quaterniond(Q(in.a)[i].coeffs() * (1 / S(in.b)[i]));
      }
      break;
    case Code::q_mul: LANES Q(o)[i] = Q(in.a)[i] * Q(in.b)[i]; break;  // Eigen's Hamilton product
    case Code::q_pow:
      LANES {
        if (in.n < 0) flag(i, Q(in.a)[i].squaredNorm() < kNonzero);
        const Eigen::Quaterniond b = in.n < 0 ? Q(in.a)[i].inverse() : Q(in.a)[i];
        Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
        for (long k = 0; k < std::labs(in.n); ++k) r = r * b;
        Q(o)[i] = r;
      }
      break;
    case Code::q_normalize:
      LANES {
        flag(i, Q(in.a)[i].squaredNorm() < kNonzero);
        Q(o)[i] = Q(in.a)[i].normalized();
      }
      break;
    case Code::q_pure: LANES Q(o)[i] = to_eigen(0, V(in.a)[i]); break;
    case Code::q_promote: LANES Q(o)[i] = to_eigen(S(in.a)[i], Eigen::Vector3d::Zero()); break;
    case Code::q_conj: LANES Q(o)[i] = Q(in.a)[i].conjugate(); break;
    case Code::q_inv:
      LANES {
        flag(i, Q(in.a)[i].squaredNorm() < kNonzero);
        Q(o)[i] = Q(in.a)[i].inverse();
      }
      break;
#undef LANES
  }
}

}  // namespace dc::numeric
