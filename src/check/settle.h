#pragma once
// After a step is proved under conditions (the divisors != 0, the arguments of roots >= 0) and
// assumptions, settle whether the proof says anything (issue: no vacuous proofs):
//   1. discharge the conditions the assumptions imply, or that can never fail (core-checked);
//   2. look for an exact point where the assumptions and the remaining conditions all hold:
//      the proof's witness;
//   3. without one, look for a certificate that the assumptions contradict each other, or
//      that the conditions never hold where they do: the step is then not proved.
// The search is untrusted; every discharge and every infeasibility is checked by the core.
#include <optional>
#include <string>
#include <vector>

#include "check/constrained_sampler.h"
#include "check/format.h"
#include "check/shown_conditions.h"
#include "core/real_system.h"
#include "core/theorem.h"

namespace dc::check {

// The premises and the domain are the theorem's statement's.
struct SettleInput {
  const sema::Program& program;
  const std::vector<Condition>&
      premise_conditions;  // the statement's premises, as the sampler takes them
  const std::vector<GiNaC::symbol>& symbols;
  const std::set<GiNaC::ex, GiNaC::ex_is_less>& angles;
  std::uint64_t seed;
  const TextPrinter& printer;
};

struct Settled {
  enum class Status { admissible, vacuous, contradiction, unsettled } status = Status::admissible;
  std::optional<core::Theorem> theorem;  // with the discharged conditions removed
  std::vector<std::string> discharged;   // "x >= 0 (by pos)", "a^2 + 1 != 0 (never 0)"
  std::optional<ExactPoint> witness;
  std::string message;  // why vacuous, or which assumptions contradict each other
  // the remaining conditions as reports print them: factored, each factor once, without the
  // factors the assumptions imply (by a discharged condition, or a core-checked certificate
  // that uses only assumptions the proof already names) or that never vanish
  std::vector<ShownCondition> shown;
};

Settled settle(const core::Theorem& theorem, const SettleInput& in);

/// The statement's premises contradict each other: a core-checked reason, printed; nullopt if
/// none found.
std::optional<std::string> contradiction(const core::Statement& statement,
                                         const TextPrinter& printer);

}  // namespace dc::check
