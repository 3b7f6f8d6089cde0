#pragma once
// The trusted core's one door. A Theorem can only be made by the checks below, each a few lines
// over GiNaC's expand/normal; everything else in derivcheck (parsing, search, counterexamples,
// the Eigen path, printing) may propose, but only these functions say `proved`.
//
// A Theorem states: lhs = rhs, componentwise, for all real values of the symbols where every
// `nonzero` condition holds (the divisors the two sides used), every `nonnegative` condition
// holds (arguments of sqrt), and every hypothesis it names holds.
#include <optional>
#include <string>
#include <vector>

#include "core/domain.h"
#include "core/value.h"

namespace dc::core {

/// A polynomial hypothesis g = 0 with the name a derivation cites it by.
struct Hypothesis {
  std::string name;
  GiNaC::ex g;
};

/// Cofactors proposed by an (untrusted) search: for component k of lhs - rhs, with numerator
/// n_k after normal(), the claim n_k = sum_i cofactors[k][i] * hypotheses[i].g.
using Certificate = std::vector<std::vector<GiNaC::ex>>;

class Theorem {
 public:
  const std::vector<GiNaC::ex>& nonzero() const { return nonzero_; }
  const std::vector<GiNaC::ex>& nonnegative() const { return nonnegative_; }
  const std::vector<std::string>& hypotheses() const { return hypotheses_; }

 private:
  Theorem() = default;
  std::vector<GiNaC::ex> nonzero_, nonnegative_;
  std::vector<std::string> hypotheses_;

  friend std::optional<Theorem> prove_equal(const Value&, const Value&, const Domain&);
  friend std::optional<Theorem> prove_by_certificate(const Value&, const Value&, const Domain&,
                                                     const std::vector<Hypothesis>&,
                                                     const Certificate&);
};

/// lhs - rhs is identically zero as a rational function, component by component.
std::optional<Theorem> prove_equal(const Value& lhs, const Value& rhs, const Domain& domain);

/// lhs - rhs lies in the ideal of the hypotheses, witnessed by the certificate: every
/// numerator equals the combination of hypotheses its cofactors give, checked by expansion.
/// The denominators the numerators were cleared of are added to the theorem's conditions.
std::optional<Theorem> prove_by_certificate(const Value& lhs, const Value& rhs, const Domain& domain,
                                            const std::vector<Hypothesis>& hypotheses,
                                            const Certificate& certificate);

/// The difference of two values, component by component, brought to normal form
/// (numerator/denominator, expanded). Used by the checks above and by reports as the residual.
std::vector<GiNaC::ex> normal_difference(const Value& lhs, const Value& rhs);

}  // namespace dc::core
