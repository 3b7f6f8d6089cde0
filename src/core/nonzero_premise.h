#pragma once
// A premise e != 0 as a generator of the ideal (the Rabinowitsch trick): 1 - t g with a fresh
// variable t, where g is e's numerator for a scalar and the sum of the squares of the
// components' numerators for a vector or quaternion ("not every component is 0").
//
// Why this is sound: at a real point where the premise holds and its sides are defined, g is a
// nonzero real (the numerator of a nonzero value; a sum of real squares that are not all 0), so
// t = 1/g is real and 1 - t g vanishes there. A claim without t that follows from the premises
// and 1 - t g = 0 therefore holds at every such point. The setting builds the generator itself
// from the statement's own premise (make_setting): the search never hands one in.
#include <ginac/ginac.h>

#include <vector>

namespace dc::core {

/// 1 - t g for the components' numerators (translated, expanded) of a premise lhs != rhs.
GiNaC::ex nonzero_generator(const std::vector<GiNaC::ex>& numerators, const GiNaC::symbol& t);

}  // namespace dc::core
