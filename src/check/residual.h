#pragma once
// The residual a report shows for a step that is not proved: lhs - rhs per component in lowest
// terms, and the same as a scalar times a value of the step's shape when the recogniser finds
// one. Presentation only: no verdict depends on it.
#include "check/format.h"
#include "check/result.h"
#include "core/value.h"
#include "sema/program.h"

namespace dc::check {

/// The difference of two values of one shape, component by component, in lowest terms
/// (numerator/denominator, expanded).
core::Value normal_difference(const core::Value& lhs, const core::Value& rhs);

/// Sets r.residual_form and r.residual_shown when the recogniser reads the difference back.
void show_residual(StepResult& r, const core::Value& difference, const sema::Program& program,
                   const TextPrinter& printer);

}  // namespace dc::check
