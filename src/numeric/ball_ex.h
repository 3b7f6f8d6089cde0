#pragma once
// A number GiNaC leaves unevaluated (rationals with roots, pi, sin/cos/tan, exp/log, the
// inverse trig functions of such) as a ball at the current GiNaC::Digits: the value and a
// bound on its error that follows the expression, so that a difference of 10^80-sized terms
// is not mistaken for a small number, nor its rounding noise for a nonzero one.
#include <ginac/ginac.h>

#include "numeric/ball.h"

namespace dc::numeric {

using BigBall = Ball<GiNaC::numeric>;

/// !ok when e contains a symbol, a non-real number, or a function not listed above.
BigBall ball_of(const GiNaC::ex& e);

}  // namespace dc::numeric
