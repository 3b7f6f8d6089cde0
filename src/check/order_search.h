#pragma once
// Untrusted search for an inequality's certificate (core/inequality.h): the polynomial the core
// will check, n d, written as a sum of squares (search/sum_of_squares.h) after taking away, in
// turn, nothing, its part in the ideal of the premises (the normal form modulo their Groebner
// basis, with cofactors), and one non-negative premise or root, or divided by one. The
// candidates come back in that order; the caller gives each to core::prove_order until one is accepted.
#include <vector>

#include "core/inequality.h"
#include "search/groebner.h"

namespace dc::check {

std::vector<core::OrderCertificate> order_certificates(const core::Setting& setting,
                                                       const search::Budget& budget = {});

/// The same candidates for any polynomial p of the setting's variables (p >= 0).
std::vector<core::OrderCertificate> certificates_for(const core::Setting& setting,
                                                     const GiNaC::ex& p,
                                                     const search::Budget& budget = {});

/// Candidates for squaring both sides (core::prove_squared_order): the sides' own certificates
/// when found, and each candidate for larger^2 - smaller^2. Empty for sides that are no
/// polynomials after translation.
std::vector<core::SquaredSides> squared_certificates(const core::Setting& setting,
                                                     const search::Budget& budget = {});

}  // namespace dc::check
