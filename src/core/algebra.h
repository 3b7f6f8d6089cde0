#pragma once
// The one definition of derivcheck's algebra: scalars, 3-vectors, matrices and quaternions over
// GiNaC expressions, every operation written once as component formulas.
//
// Conventions (README "Conventions"): Hamilton product (i j = k), quaternions scalar-first
// (w, x, y, z) written as pairs (s, v), active rotation p' = q p q^-1 (= q p conj(q) for unit q).
//
// Operations that divide or take roots record their requirements in a Domain. Shape errors are
// programming errors here (the type checker rules them out first) and throw std::logic_error.
#include "core/domain.h"
#include "core/value.h"

namespace dc::core::alg {

using GiNaC::ex;

// construction
Value identity(unsigned n);
Value zero(const Type& t);
Value pair(const Value& s, const Value& v);  // the quaternion (s, v)
Value pure(const Value& v);                  // (0, v)
Value promote(const Value& s);               // scalar s as the quaternion (s, 0)
Value re(const Value& q);                    // scalar part
Value vec(const Value& q);                   // vector part

// linear structure, on every shape
Value add(const Value& a, const Value& b);
Value sub(const Value& a, const Value& b);
Value neg(const Value& a);
Value scale(const ex& s, const Value& a);
Value divide(const Value& a, const ex& s, Domain& d);

// vectors and matrices
ex dot(const Value& a, const Value& b);
Value cross(const Value& a, const Value& b);
Value outer(const Value& a, const Value& b);  // a b^T
Value skew(const Value& a);                   // S(a), with S(a) b = a x b
Value transpose(const Value& a);
Value matmul(const Value& a, const Value& b);  // 1x1 results become scalars
ex det(const Value& m);
ex trace(const Value& m);

// quaternions
Value hamilton(const Value& p, const Value& q);
Value conj(const Value& q);
ex norm2(const Value& x);  // |x|^2 of a vector or quaternion, x^2 of a scalar
ex norm(const Value& x, Domain& d);
Value inv(const Value& q, Domain& d);
Value normalize(const Value& x, Domain& d);  // N(x) = x / |x|

/// Integer powers of scalars, square matrices and quaternions (negative only for scalars and
/// quaternions, through division and inv).
Value power(const Value& base, long n, Domain& d);

/// The matrix M with e = M p, for a vector e that is linear (and homogeneous) in the vector p of
/// distinct symbols. Throws NotLinear otherwise.
struct NotLinear : std::runtime_error {
  using std::runtime_error::runtime_error;
};
Value matrix_of(const Value& e, const Value& p);

/// The rotation matrix of q: the matrix of p -> vec(q p q^-1), computed, not typed in.
/// Its entries carry the factor 1/|q|^2 (recorded in d).
Value rotation_matrix(const Value& q, Domain& d);

}  // namespace dc::core::alg

namespace dc::core::alg {

// ---- issue 14: inverse matrices, exp and log, inverse trigonometric functions ----

/// The adjugate of a square matrix of size 1, 2 or 3: adj(M) M = det(M) I.
Value adjugate(const Value& m);
/// M^-1 = adj(M) / det M; det M != 0 recorded in d.
Value matrix_inverse(const Value& m, Domain& d);

/// exp(q) = e^w (cos|v|, sin|v| v/|v|) for q = (w, v); |v| != 0 recorded, except when v is
/// identically 0, where the removable singularity has its limit: exp((w, 0)) = (e^w, 0).
Value quaternion_exp(const Value& q, Domain& d);
/// log(q) = (ln|q|, acos(w/|q|) v/|v|), the principal branch (angle in [0, pi]); |q| != 0 and
/// |v| != 0 recorded (log((w, 0)) is not unique for w < 0).
Value quaternion_log(const Value& q, Domain& d);

/// arccos x in [0, pi]; 1 - x^2 >= 0 recorded.
ex arccos(const ex& x, Domain& d);
/// atan2(y, x), the angle of the point (x, y), in (-pi, pi), as 2 atan(y / (sqrt(x^2 + y^2) + x)):
/// exact off the ray y = 0, x <= 0, where that divisor vanishes (recorded as != 0).
ex arctan2(const ex& y, const ex& x, Domain& d);

}  // namespace dc::core::alg
