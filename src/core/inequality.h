#pragma once
// Rule `prove_order`: a scalar inequality lhs REL rhs (REL one of <=, <, >=, >) from a
// sum-of-squares certificate (issue 14). With e the difference that must be >= 0 (rhs - lhs for
// <= and <, lhs - rhs for >= and >), translated by the setting as n/d, the certificate shows
//   n d = sum_k w_k b_k^2 f_k + sum_i h_i g_i
// by expansion: w_k >= 0 rational, b_k polynomials with rational coefficients, f_k = 1, a
// premise's expression that is >= 0 (or > 0), or a variable >= 0 by definition (a root, an
// absolute value, acos and its bound), or a variable > 0 by definition (pi, exp(e), the bounds
// of atan), g_i the setting's generators (which vanish), h_i any polynomials.
//
// Why this is sound: at a real point where the premises hold and the sides are defined, every
// term w_k b_k^2 f_k is >= 0 and every g_i is 0, so n d >= 0, and e = n d / d^2 >= 0 where
// d != 0 (a condition of the Theorem). For a strict relation one term must be > 0 everywhere:
// w_k > 0 and b_k a nonzero constant, with f_k = 1 or a strict premise (e > 0).
#include <memory>
#include <optional>

#include "core/theorem.h"

namespace dc::core {

struct OrderCertificate {
  struct Term {
    GiNaC::ex weight, base;
    // -1: f = 1; 0 .. n-1: setting.nonnegative()[factor]; n .. n+m-1:
    // setting.nonnegative_variables()[factor - n]; then abstraction().positive()[factor - n - m]
    int factor = -1;
  };
  std::vector<Term> terms;
  std::vector<GiNaC::ex> cofactors;  // one per generator of the setting
};

/// The Theorem lhs REL rhs for the setting's statement (an inequality), when the certificate
/// checks; nullopt otherwise, and for a statement that is an equation.
std::optional<Theorem> prove_order(const Setting& setting, const OrderCertificate& certificate);

/// Squaring both sides (issue 14): u <= v follows from v >= 0 and v^2 - u^2 >= 0 (then
/// v >= |u| >= u), and u < v from v >= 0 and v^2 - u^2 > 0 (v > |u|). u and v are the smaller
/// and the larger side (lhs and rhs for <= and <, rhs and lhs for >= and >), each translated
/// to a polynomial; v >= 0 by its certificate, or term by term (a positive rational times
/// variables >= 0 by definition, premises x >= 0 of one symbol x, even powers: |a| |b|,
/// sqrt(a) sqrt(b), (x + y)/2 where x, y >= 0).
///
/// Squaring again (the triangle inequality): with `inner`, `squares` certifies
/// v^2 - u^2 - w (v' - u') >= 0 instead, w >= 0 rational, and v' >= u' by squaring, as `inner`
/// shows for the polynomials u', v' (|a + b|^2 <= (|a| + |b|)^2 needs |a| |b| >= dot(a, b)).
struct SquaredSides {
  OrderCertificate larger, squares;
  struct Inner;
  std::shared_ptr<const Inner> inner;
};

struct SquaredSides::Inner {
  GiNaC::ex u, v, weight;
  SquaredSides sides;
};

/// The Theorem lhs REL rhs by squaring, when the three parts check; nullopt otherwise (and for
/// sides that do not translate to polynomials). The conditions are the statement's domain's.
std::optional<Theorem> prove_squared_order(const Setting& setting, const SquaredSides& c);

/// e's numerator times its denominator, as prove_order checks it: the polynomial whose sign is
/// the inequality's (for the search, which must propose a certificate for exactly this).
GiNaC::ex order_target(const Setting& setting);

}  // namespace dc::core
