#pragma once
// The condition of a matrix inverse in the user's terms (issue 14): inv(M) and M^-k record
// det(M) != 0, which the core states as the polynomial the determinant expands to
// (a1^2 + a2^2 + a3^2 + 1 for Cayley's I3 - S(a)). Reports print it as det(M) != 0, with M as
// the source wrote it. Presentation only: the Theorem and the exact lists keep the polynomial.
#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "core/term.h"
#include "sema/program.h"

namespace dc::check {

struct InverseLabel {
  GiNaC::ex determinant;  // det(M), expanded numerator (the condition the core records)
  std::string text;       // "det(I3 - S(a))"
};

/// The inverted matrices of the terms (inv(M), M^-k), each once, with their determinants.
std::vector<InverseLabel> inverse_labels(const std::vector<const core::Term*>& terms,
                                         const sema::Program& program);

/// The label of a condition c != 0 that is, up to a constant factor, one of the determinants;
/// nullptr when none is.
const InverseLabel* label_for(const std::vector<InverseLabel>& labels, const GiNaC::ex& c);

}  // namespace dc::check
