#pragma once
// Rational functions as fractions of FLINT polynomials: the common ground of the core's fast
// identity check (rational_identity.h), the factoring of divisors into side conditions
// (factor.h) and lowest terms (below). A Fraction num/den denotes the expression wherever
// den != 0; conversion cancels nothing, so equal denominators are recognised and kept as they
// are, and only lowest_terms() pays for gcds (FLINT's, far faster than GiNaC's).
#include "core/polynomial.h"

#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace dc::core {

struct Fraction {
  Poly num, den;
};

struct ExHash {
  std::size_t operator()(const GiNaC::ex& e) const { return e.gethash(); }
};
using ExSet = std::unordered_set<GiNaC::ex, ExHash, GiNaC::ex_is_equal>;

/// Adds the symbols of e to out (once each) and clears ok unless e is a rational function with
/// rational coefficients in symbols. Each distinct node is visited once (seen): the expressions
/// are DAGs with much sharing.
void collect_rational_symbols(const GiNaC::ex& e, std::vector<GiNaC::symbol>& out, bool& ok, ExSet& seen);

/// Converts expressions of one ring to fractions, each distinct subexpression once: a product
/// of quaternions refers to each factor's components many times, and converting every node
/// once keeps the work linear in the size of the DAG.
class FractionConverter {
 public:
  explicit FractionConverter(const PolyRing& ring) : ring_(ring) {}
  /// nullopt if e is not a rational function in the ring's symbols, or divides by the zero
  /// polynomial.
  std::optional<Fraction> convert(const GiNaC::ex& e);

 private:
  std::optional<Fraction> compute(const GiNaC::ex& e);
  Poly one() const;
  Poly power(const Poly& base, long n) const;

  const PolyRing& ring_;
  std::unordered_map<GiNaC::ex, Fraction, ExHash, GiNaC::ex_is_equal> memo_;
};

/// e as numerator and denominator without a common factor (FLINT's gcd), the job of GiNaC's
/// numer_denom() for rational functions, which GiNaC does with much slower gcds; nullopt when e
/// is not a rational function in symbols (the caller uses GiNaC then). The pair is equal to
/// e as a rational function; the constant factor may differ from GiNaC's.
std::optional<std::pair<GiNaC::ex, GiNaC::ex>> reduced_fraction(const GiNaC::ex& e);

/// Numerator and denominator of e without a common factor: reduced_fraction() where e is a
/// rational function in symbols, GiNaC's numer_denom() for anything else (roots, functions).
std::pair<GiNaC::ex, GiNaC::ex> lowest_terms(const GiNaC::ex& e);

}  // namespace dc::core
