#pragma once
// The numeric twin of core::evaluate: the same typed terms, interpreted in double precision with
// Eigen's operations. It shares no arithmetic with the exact path, so agreement between the two
// is evidence that neither has a bug; disagreement is an internal error.
#include <ginac/ginac.h>

#include <map>

#include "core/term.h"
#include "numeric/num_value.h"

namespace dc::numeric {

using Point = std::map<GiNaC::ex, double, GiNaC::ex_is_less>;

/// Throws std::out_of_range if a symbol has no value in the point.
NumValue evaluate(const core::Term& t, const Point& at);

}  // namespace dc::numeric
