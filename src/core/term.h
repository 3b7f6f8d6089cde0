#pragma once
// Typed terms: what the type checker produces from source expressions and what both evaluators
// (the exact one here, the Eigen twin in numeric/) interpret. A term knows nothing of syntax:
// names are resolved, definitions inlined, and every node carries its shape.
#include <ginac/ginac.h>

#include <memory>
#include <vector>

#include "core/type.h"

namespace dc::core {

enum class Op {
  number,      // atom: an exact rational
  pi,          // the constant pi
  symbol,      // atom: a real GiNaC symbol
  vector_lit,  // args: 3 scalars
  matrix_lit,  // args: rows*cols scalars, row-major
  pair,        // args: scalar, vector -> quaternion
  add,
  sub,
  neg,
  scale,     // args: scalar, x -> s x (x of any shape)
  div,       // args: x, scalar -> x / s
  matmul,    // matrix products incl. matrix-vector, outer and inner products
  hamilton,  // quaternion product
  power,     // args: base; n: the integer exponent
  transpose,
  dot,
  cross,
  skew,
  normalize,
  pure,
  promote,
  conj,
  inv,
  re,
  vec,
  norm,
  norm2,
  det,
  trace,
  identity,  // I3
  sin,
  cos,
  tan,
  sqrt,
  abs,
  matrix_of,  // args: vector e, vector of symbols p -> M with e = M p
  entry,  // args: x (vector, row, matrix or quaternion); n: the component, in Value's order -> scalar
  matinv,  // args: square matrix -> its inverse, adj(M) / det M (det M != 0 recorded)
  exp,     // args: scalar -> e^x
  log,     // args: scalar -> ln x (x > 0 recorded)
  acos,    // args: scalar -> arccos x in [0, pi] (1 - x^2 >= 0 recorded)
  atan2,  // args: scalar y, scalar x -> the angle of (x, y) in (-pi, pi) (not on the ray y = 0, x <= 0)
  qexp,  // args: quaternion (w, v) -> e^w (cos|v|, sin|v| v/|v|) (v != 0 recorded unless v is 0)
  qlog,  // args: quaternion (w, v) -> (ln|q|, acos(w/|q|) v/|v|) (q != 0 and v != 0 recorded)
};

struct Term;
using TermPtr = std::shared_ptr<const Term>;

struct Term {
  Op op;
  Type type;
  std::vector<TermPtr> args;
  GiNaC::ex atom;  // number or symbol
  long n = 0;      // exponent of power

  static TermPtr make(Op op, Type type, std::vector<TermPtr> args = {}, GiNaC::ex atom = 0,
                      long n = 0) {
    return std::make_shared<const Term>(Term{op, type, std::move(args), std::move(atom), n});
  }
};

/// The symbols a term mentions, in first-occurrence order.
std::vector<GiNaC::symbol> symbols_of(const Term& t);

}  // namespace dc::core
