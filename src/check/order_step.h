#pragma once
// The parts of checking a step that differ for an inequality lhs REL rhs (issue 14): the proof
// (a certificate from check/order_search.h, checked by core::prove_order) and what a
// counterexample is (a point where the relation fails, exactly). The rest of a step's check
// (premises, settling the conditions, reporting) is step_checker's.
#include <optional>

#include "check/format.h"
#include "check/sampler.h"
#include "core/inequality.h"

namespace dc::check {

/// A Theorem lhs REL rhs under the statement's premises, or nullopt. When proved, `certificate`
/// gets the accepted certificate's terms as printed ("1*(x - y)^2", "(1)*(1)^2 * pos",
/// "(h) * unit" for an equation's multiple).
std::optional<core::Theorem> prove_order_step(const core::Statement& statement,
                                              const TextPrinter& printer,
                                              std::vector<std::string>& certificate);

/// The relation fails at the point for these values of lhs - rhs: exactly (`exact` stays true)
/// or by certified balls (`exact` cleared). An undecided sign is no failure.
bool order_fails_at(core::Premise::Relation relation, const GiNaC::ex& difference,
                    const ExactPoint& point, bool& exact);

}  // namespace dc::check
