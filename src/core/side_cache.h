#pragma once
// A derivation's step n + 1 starts with step n's right side: `state` (statement.cpp) takes the
// sides it evaluated for the last statement from here instead of evaluating them again. Trusted
// code: it gives the Value evaluate would give, and puts into the domain what evaluate would.
#include "core/evaluate.h"

namespace dc::core {

/// evaluate(*t, domain, limits). When t is one of the last two sides this thread evaluated here
/// (the same object, held here so that its address is not reused) under the same limits, its
/// Value is the one kept, and the domain gets the entries that evaluation recorded in a domain
/// of its own, in their order: evaluation only appends to a domain (Domain::require_*, which
/// skip an entry already there), so appending them again leaves the domain as evaluating into
/// it would.
Value evaluate_side(const TermPtr& t, Domain& domain, const Limits& limits);

}  // namespace dc::core
