#pragma once
// Checks one step (or claim): the strongest verdict the strategies reach, with its evidence,
// cross-checked by the Eigen twin. Strategies search; only core::prove_* say `proved`.
#include "check/constrained_sampler.h"
#include "check/options.h"
#include "check/result.h"
#include "sema/program.h"

namespace dc::check {

/// A user error found while evaluating (division by zero, matrix_of of a non-linear vector).
struct StepInputError : std::runtime_error {
  StepInputError(diag::Code c, const std::string& what) : std::runtime_error(what), code(c) {}
  diag::Code code;
};

/// The diagnostic code of an evaluation error: E301, E302, E304, E305 by its kind.
diag::Code eval_error_code(core::EvalError::Kind kind);

/// The core's name for a relation of the language.
core::Premise::Relation relation_of(syntax::Relation::Kind kind);

/// The assumptions as the core evaluates them with a step.
std::vector<core::PremiseTerm> premise_terms(const std::vector<sema::Assumption>& assumptions);

/// A condition tried when a step fails: "holds if |q| = 1" (label), as an assumption.
struct Candidate {
  std::string label;
  sema::Assumption premise;
};

/// Checks lhs = rhs under the premises in force. When it fails, tries each candidate
/// condition and reports those under which it would hold. Throws StepInputError for bad input.
/// result.cross_check.agrees == false means the exact and numeric paths disagree: a bug.
/// With another relation (le, lt, ge, gt: scalar sides) it checks that inequality instead
/// (check/order_step.h): no candidates, and no twin (the note says so).
StepResult check_step(const core::TermPtr& lhs, const core::TermPtr& rhs,
                      const sema::Program& program, const std::vector<sema::Assumption>& premises,
                      const std::vector<Candidate>& candidates, const CheckOptions& options,
                      core::Premise::Relation relation = core::Premise::Relation::eq);

/// The premises the core evaluates with a step: the assumptions in force.
std::vector<core::PremiseTerm> premise_terms(const std::vector<sema::Assumption>& assumptions);

/// An evaluated premise as the samplers take it: one condition per component.
std::vector<Condition> premise_conditions(const core::Premise& p);

}  // namespace dc::check
