#pragma once
// The grammar-aware claim generator of the property test (tests/property/README.md).
//
// Expressions are typed trees over scalars, vectors, 3x3 matrices and quaternions. A TRUE claim
// is C[L] = C[R] for a known identity L = R (instantiated with random well-typed
// sub-expressions) inside a random context C; a FALSE claim is the same with one edit on the
// rewritten side (a sign, swapped arguments, a dropped term, a constant, a conj, a variable).
// Both are checked numerically here (doubles, at random points that satisfy the claim's
// assumptions) before they are used: a TRUE claim must agree at every point, a FALSE one must
// differ clearly at some point. That numeric screen is the generator's own ground truth; it is
// independent of derivcheck (which never sees it).
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace prop {

enum class Ty { S, V, M, Q };

enum class Op {
  Var,
  Const,
  Half,
  Add,
  Sub,
  Neg,
  SMul,
  Div,
  MatVec,
  MatMat,
  QMul,
  Outer,
  Inner,
  Pow,
  Transpose,
  VecLit,
  QuatLit,
  Dot,
  Cross,
  Skew,
  Pure,
  Conj,
  Inv,
  Re,
  VecPart,
  Norm,
  Norm2,
  Bars,
  Det,
  Trace,
  I3,
  Sin,
  Cos,
  Tan,
  Sqrt,
  Abs,
  RMat,
  Pi,
  Normalize,
  MatrixOf
};

struct Node;
using P = std::shared_ptr<const Node>;

struct Node {
  Op op;
  Ty ty;
  std::string name;  // Var
  long k = 0;        // Const value, Pow exponent
  std::vector<P> kids;
};

/// A numeric value: scalar d[0]; vector d[0..2]; quaternion (w, x, y, z) d[0..3]; matrix row-major.
struct Val {
  Ty ty = Ty::S;
  std::array<double, 9> d{};
  bool ok = true;  // false: outside the domain (sqrt of a negative, division by ~0, a pole of tan)
};

struct Assumption {
  enum Kind { NonNeg, Unit } kind;
  std::string var;   // the scalar (NonNeg) or quaternion (Unit)
  std::string text;  // as written in the file: "a >= 0", "norm2(q) = 1", "|q| = 1"
};

struct Claim {
  bool truth = true;
  std::string identity;  // the identity used
  std::string mutation;  // for a false claim: the one edit
  P lhs, rhs;
  std::vector<Assumption> assumptions;
  bool uses_R = false;
  std::string file_text;  // the whole .deriv file
};

std::string print(const P& e);
Val eval(const P& e, const std::vector<std::pair<std::string, Val>>& env);
std::size_t size(const P& e);

/// The claim number `index` of the run with `seed`: the same pair always gives the same claim.
/// Claims alternate: even indices true, odd indices false.
Claim generate(std::uint64_t seed, std::uint64_t index);

}  // namespace prop
