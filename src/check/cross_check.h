#pragma once
// The Eigen cross-check of every verdict. The twin evaluates the same terms in double
// precision with Eigen's operations; a proved step must agree at random points, a refuted one
// must differ at its counterexample, consistently with the exact values there. Anything else is
// a bug in derivcheck (exit 70), never a verdict.
//
// "Agree" and "differ" are judged against an error bound that follows the computation
// (numeric/bounded_evaluate.h), not a fixed tolerance: 10^18 + x - 10^18 in doubles is not a
// disagreement. Where the doubles cannot decide (the bound is not tight, or a value overflows)
// the same point is evaluated again with the same formulas at 30, 60, 120 digits. A point that
// is decided nowhere is counted in `undecided`, never as agreement; with no point decided the
// CrossCheck's `note` says so.
#include <cstdint>
#include <functional>
#include <optional>

#include "check/result.h"
#include "check/sampler.h"
#include "core/domain.h"
#include "core/term.h"
#include "core/value.h"

namespace dc::check {

/// Both sides agree numerically at `points` random points inside the domain. `draw`, when
/// given, proposes the points (e.g. ones that satisfy the assumptions); it may decline.
CrossCheck twin_agrees(const core::Term& lhs, const core::Term& rhs,
                       const std::vector<GiNaC::symbol>& symbols, const core::Domain& domain,
                       std::uint64_t seed, unsigned points,
                       const std::function<std::optional<GiNaC::exmap>(std::uint64_t)>& draw = {});

/// At the counterexample the twin's values match the exact ones and differ from each other.
CrossCheck twin_confirms_difference(const core::Term& lhs, const core::Term& rhs,
                                    const ExactPoint& at, const core::Value& exact_lhs,
                                    const core::Value& exact_rhs);

}  // namespace dc::check
