#pragma once
// Rule `prove_by_cases`: a step proved in two cases that cover every real point (issue 14,
// `by cases t >= 0`). Each case's Theorem must be about this statement with the case as its
// one more premise, last; the two case premises must be e >= 0 (or e > 0) and its complement
// e < 0 (or e <= 0) of the same e, at least one of them not strict, so that every real point
// where e is defined lies in one of them.
//
// The result states the step under the statement's own premises; its conditions are both
// cases' (so it holds where each case's conditions hold), and it names the premises either
// case used, the case premises left out.
#include <optional>

#include "core/theorem.h"

namespace dc::core {

std::optional<Theorem> prove_by_cases(const Statement& statement, const Theorem& first,
                                      const Theorem& second);

}  // namespace dc::core
