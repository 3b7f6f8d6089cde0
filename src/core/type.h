#pragma once
// The shapes derivcheck computes with. A vector is a 3x1 matrix and a row vector a 1x3 one, so
// that one matrix product covers matrix-vector, outer (x y^T) and inner (x^T y) products; a 1x1
// result collapses to a scalar. Quaternions are their own kind: (scalar, vector) pairs.
namespace dc::core {

struct Type {
  enum class Kind { scalar, matrix, quaternion };
  Kind kind = Kind::scalar;
  unsigned rows = 1, cols = 1;  // meaningful for matrices only

  static Type scalar() { return {Kind::scalar, 1, 1}; }
  static Type vector() { return {Kind::matrix, 3, 1}; }
  static Type row() { return {Kind::matrix, 1, 3}; }
  static Type matrix(unsigned r, unsigned c) { return {Kind::matrix, r, c}; }
  static Type quaternion() { return {Kind::quaternion, 1, 1}; }

  bool is_scalar() const { return kind == Kind::scalar; }
  bool is_matrix() const { return kind == Kind::matrix; }
  bool is_quaternion() const { return kind == Kind::quaternion; }
  bool is_vector() const { return is_matrix() && rows == 3 && cols == 1; }
  bool is_row() const { return is_matrix() && rows == 1 && cols == 3; }
  bool is_square() const { return is_matrix() && rows == cols; }

  /// Number of scalar components (a quaternion has four: w, x, y, z).
  unsigned size() const { return is_quaternion() ? 4 : (is_scalar() ? 1 : rows * cols); }

  friend bool operator==(const Type&, const Type&) = default;
};

}  // namespace dc::core
