#pragma once
// The matrix form of a vector that is linear in a target vector p: each term written as a
// matrix times p (a x p = S_a p, (a.p) b = b a^T p, a.(b x p) c = c (a x b)^T p, c p = c I3 p,
// a x (b x p) = S_a S_b p), and the terms with the same matrix collected into (...)p.
#include <string>
#include <vector>

#include "expand/vector_algebra.h"

namespace dc::expand {

/// I3, S(a), S(a) S(b), or col row^T.
struct MatrixMonomial {
  enum class Kind { identity, skew, skew2, outer };
  Kind kind = Kind::identity;
  std::string a, b;      // skew: S(a); skew2: S(a) S(b)
  MonomialPtr col, row;  // outer: col row^T
};

/// A scalar sum times a matrix monomial (one scalar term until like terms are collected).
struct MatrixTerm {
  ScalarSum coefficient;
  MatrixMonomial matrix;
};
using MatrixSum = std::vector<MatrixTerm>;

class MatrixForm {
 public:
  explicit MatrixForm(const VectorAlgebra& algebra) : algebra_(algebra) {}

  /// The term as a matrix times the target; ExpandError if it has none of the forms above.
  MatrixTerm of(const VectorTerm& t) const;
  /// The terms with the same matrix collected, their coefficients combined.
  static MatrixSum collect(const MatrixSum& in);
  /// (sum of coefficient * matrix)*p.
  ExprPtr print(const MatrixSum& m) const;

 private:
  MatrixTerm outer_form(const VectorTerm& t, const Factor& with_target) const;
  MatrixTerm skew_form(const VectorTerm& t) const;
  [[noreturn]] void fail(const VectorTerm& t) const;

  const VectorAlgebra& algebra_;
};

ExprPtr matrix_e(const MatrixMonomial& m);

}  // namespace dc::expand
