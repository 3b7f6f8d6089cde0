#pragma once
// The twin's error bound: the same typed terms evaluated in ball arithmetic (ball.h), each
// component with a bound on its error that follows the computation. In doubles it bounds the
// rounding of the Eigen twin's own evaluation (evaluate.h: same operations, possibly another
// order, hence the small factor the comparison allows); with GiNaC::numeric at raised Digits it
// re-evaluates the same point when doubles cannot decide (cancellation, overflow).
//
// The formulas are written out per component here (Hamilton product, cross, det, ...): they
// share no code with core/algebra.cpp nor with Eigen, so agreement stays evidence.
#include <ginac/ginac.h>

#include <map>
#include <vector>

#include "core/term.h"
#include "numeric/ball.h"

namespace dc::numeric {

template <class T>
struct BallValue {
  bool quaternion = false;
  unsigned rows = 1, cols = 1;
  std::vector<Ball<T>> c;  // core::Value's order: row-major; quaternions (w, x, y, z)

  bool finite() const {
    for (const auto& b : c)
      if (!b.finite()) return false;
    return true;
  }
};

template <class T>
using BallPoint = std::map<GiNaC::ex, Ball<T>, GiNaC::ex_is_less>;

/// Throws std::out_of_range if a symbol has no value in the point.
template <class T>
BallValue<T> evaluate_ball(const core::Term& t, const BallPoint<T>& at);

extern template BallValue<double> evaluate_ball(const core::Term&, const BallPoint<double>&);
extern template BallValue<GiNaC::numeric> evaluate_ball(const core::Term&,
                                                        const BallPoint<GiNaC::numeric>&);

}  // namespace dc::numeric
