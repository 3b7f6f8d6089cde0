#pragma once
// GiNaC's exact numbers to FLINT's and back: the one conversion, for the core's fractions
// (core/fraction.cpp, which defines it) and the search's polynomials (search/polynomial.cpp).
#include <ginac/ginac.h>
// after GiNaC's headers: FLINT defines `ulong` as a macro, which must not leak into GiNaC's
#include <flint/fmpq.h>

namespace dc::core {

bool fits_long(const GiNaC::numeric& n);

/// out = n; n must be rational (throws std::logic_error if FLINT cannot read it).
void set_fmpq(fmpq* out, const GiNaC::numeric& n);

GiNaC::numeric to_numeric(const fmpz* z);

}  // namespace dc::core
