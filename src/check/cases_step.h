#pragma once
// A step `by cases e >= 0` (issue 14): checked under the premises in force and the case, then
// under them and its complement (e < 0; e <= 0 for e > 0), each by check_step. It is proved
// when both cases are and core::prove_by_cases accepts their two Theorems; refuted when one
// case is (a counterexample there satisfies the step's own premises too); otherwise not proved,
// with the case that failed named.
#include "check/step_checker.h"

namespace dc::check {

StepResult check_cases_step(const sema::CheckedStep& step, const sema::Program& program,
                            const std::vector<sema::Assumption>& premises,
                            const CheckOptions& options);

}  // namespace dc::check
