#pragma once
// Evaluating exact values numerically, and comparing them with the twin's results.
#include <ginac/ginac.h>

#include "core/value.h"
#include "numeric/evaluate.h"
#include "numeric/num_value.h"

namespace dc::numeric {

/// The components of an exact value at a point, in double precision (GiNaC evalf).
std::vector<double> evalf_at(const core::Value& v, const Point& at);

/// Largest |a_i - b_i| / max(1, |a_i|, |b_i|): a relative error that stays meaningful near zero.
double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b);

/// The exact value at the point agrees with the twin's value to the tolerance.
bool agrees(const core::Value& exact, const NumValue& twin, const Point& at,
            double tolerance = 1e-9);

}  // namespace dc::numeric
