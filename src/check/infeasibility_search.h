#pragma once
// Untrusted search for real-infeasibility certificates (core/real_system.h): 1 in the ideal, or
// an element of the ideal that is positive term by term (t + 1 for sqrt(x) = -1, x^2 + 1 for
// x^2 = -1, s^2 + 3 for cos(t) = 2): first among the generators, then in the reduced Groebner
// basis. The core checks whatever this proposes.
#include <optional>

#include "core/real_system.h"
#include "search/groebner.h"

namespace dc::check {

/// A certificate that the system has no real point, checked by the core; nullopt if none was
/// found within the budget (which says nothing either way).
/// cheap: only the generators themselves (no Groebner basis).
std::optional<core::Infeasibility> find_infeasibility(const core::RealSystem& system,
                                                      const search::Budget& budget,
                                                      bool cheap = false);

}  // namespace dc::check
