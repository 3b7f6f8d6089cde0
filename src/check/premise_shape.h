#pragma once
// The same premise, however it is spelled: `|x| = c`, `norm(x) = c`, `sqrt(dot(x, x)) = c`
// and `norm2(x) = c^2` are one sphere, and the samplers must build the same points for all of
// them. The first three reach the sampler as a root or an absolute value set equal to a
// constant, which no polynomial shape matches; this rewrites them into the polynomial one.
#include <ginac/ginac.h>

namespace dc::check {

/// For an equation g = 0: when g is a sqrt(E) + b or a |E| + b with rational a != 0, b and
/// c = -b/a >= 0, the equivalent E - c^2 (for sqrt) or E^2 - c^2 (for |E|, E real); otherwise g.
/// Only for building points: the original premise is still what a point is checked against.
GiNaC::ex solving_form(const GiNaC::ex& g);

}  // namespace dc::check
