#pragma once
// A proof's side conditions as a report prints them: c != 0 split into its factors (c != 0
// exactly where every factor is non-zero), each factor once, those that can never vanish left
// out, and each read back in the file's vocabulary (check/recognise.h): |q|^2 != 0 and
// |cross(n, m)|^2 != 0 instead of 8,000 characters of expanded polynomial. Presentation only:
// the Theorem and the reports' exact lists (StepResult::nonzero) keep the conditions as the
// core states them.
#include <ginac/ginac.h>

#include <functional>
#include <vector>

#include "check/form.h"
#include "check/format.h"
#include "check/recognise.h"

namespace dc::check {

/// The distinct factors f of the numerators of the conditions, with  (all c != 0) <=> (all
/// f != 0): sqrt(x) != 0 becomes x != 0, f^k != 0 becomes f != 0, constants are dropped, and
/// factors equal up to a constant factor are kept once. Factoring is FLINT's, checked (it must
/// multiply back, search/factor.h), with square roots as variables; a condition past the size
/// cap is kept whole.
std::vector<GiNaC::ex> condition_factors(const std::vector<GiNaC::ex>& nonzero);

/// Whether a and b differ by a non-zero constant factor.
bool proportional(const GiNaC::ex& a, const GiNaC::ex& b);

/// The conditions to print: the factors of the `!= 0` ones that `implied` does not discharge
/// and that are not positive or negative everywhere (core/positivity.h), then the `>= 0` ones
/// that are not non-negative term by term, each read back by the recogniser, sorted as printed.
std::vector<ShownCondition> show_conditions(
    const std::vector<GiNaC::ex>& nonzero, const std::vector<GiNaC::ex>& nonnegative,
    const Recogniser& recogniser, const TextPrinter& printer,
    const std::function<bool(const GiNaC::ex&)>& implied = {});

/// One condition, lhs != 0 or lhs >= 0, read back: a constant term moves to the right
/// (dot(m, n) != -1).
ShownCondition show_condition(const GiNaC::ex& lhs, bool nonzero, const Recogniser& recogniser,
                              const TextPrinter& printer);

}  // namespace dc::check
