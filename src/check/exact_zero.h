#pragma once
// Deciding exactly whether a number that GiNaC left irrational is zero, for the values sample
// points produce: sums of rational multiples of square roots of rationals (norms at rational
// points, sin and cos of multiples of pi/4 and pi/6). Such a sum is zero iff, after writing
// each root as c*sqrt(k) with k a square-free integer, the coefficients of every k cancel:
// square roots of distinct square-free integers are linearly independent over Q.
#include <ginac/ginac.h>

#include <optional>

namespace dc::check {

/// true/false when decided exactly; nullopt when v is not of the supported form.
std::optional<bool> exact_is_zero(const GiNaC::ex& v);

}  // namespace dc::check
