#pragma once
// The instructions of a tape (tape.h), shared by its compiler and its runner only. Each code
// fixes the register files of its operands and result: s_ scalars, v_ vectors (and rows),
// m_ 3x3 matrices, q_ quaternions.
#include <cstdint>

namespace dc::numeric {

enum class Code : std::uint8_t {
  // scalar results
  s_add,
  s_sub,
  s_neg,
  s_mul,
  s_div,
  s_pow,
  s_tan,
  s_sqrt,
  s_abs,
  s_normalize,
  s_norm2,
  s_sincos,  // out = sin a, register b = cos a: one call for both
  dot,       // v . v, also a row times a vector
  v_norm,
  v_norm2,
  m_norm,
  m_norm2,
  q_norm,
  q_norm2,
  det,
  trace,
  q_re,
  // vector (or row) results
  v_lit,  // 3 scalars from literal_args_
  v_add,
  v_sub,
  v_neg,
  v_scale,
  v_div,
  v_cross,
  v_normalize,
  v_copy,  // v_copy: transpose of a vector or row
  mv_mul,  // matrix times vector
  rm_mul,  // row times matrix
  q_vec,
  // matrix results
  m_lit,   // 9 scalars from literal_args_, row-major
  m_cols,  // three vectors as columns (matrix_of)
  m_add,
  m_sub,
  m_neg,
  m_scale,
  m_div,
  m_mul,
  m_transpose,
  m_skew,
  m_outer,
  m_pow,
  m_normalize,
  // quaternion results
  q_pair,
  q_add,
  q_sub,
  q_neg,
  q_scale,
  q_div,
  q_mul,
  q_pow,
  q_normalize,
  q_pure,
  q_promote,
  q_conj,
  q_inv,
};

}  // namespace dc::numeric
