#pragma once
// Exact identity of rational functions with FLINT arithmetic: the core's fast path for
// prove_equal and matrix_of. GiNaC's normal() computes polynomial gcds of everything it
// touches and becomes the bottleneck on products of rotation matrices; here both sides are
// brought to fractions without any gcd (equal denominators are recognised and kept), and
// a/b = c/d is decided by a d = c b, or a = c when b = d — exact polynomial arithmetic in
// FLINT's fmpq_mpoly, measured ~45x faster than GiNaC's expand on large products.
#include <ginac/ginac.h>

#include <optional>
#include <vector>

namespace dc::core {

/// true / false when both are rational functions (with rational coefficients) in symbols;
/// nullopt when either contains anything else (roots, functions, pi), or a denominator that
/// is the zero polynomial.
std::optional<bool> equal_rational_functions(const GiNaC::ex& a, const GiNaC::ex& b);

}  // namespace dc::core
