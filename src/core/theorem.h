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

#include "core/abstraction.h"
#include "core/domain.h"
#include "core/value.h"
#include "core/zero_proof.h"

namespace dc::core {

/// A polynomial hypothesis g = 0 with the name a derivation cites it by.
struct Hypothesis {
  std::string name;
  GiNaC::ex g;
};

/// Cofactors proposed by an (untrusted) search: for component k of lhs - rhs, with numerator
/// n_k after normal(), the claim n_k = sum_i cofactors[k][i] * hypotheses[i].g.
using Certificate = std::vector<std::vector<GiNaC::ex>>;

/// An assumption as the core sees it: its name, its relation and its two sides.
struct Premise {
  std::string name;
  enum class Relation { eq, ne, gt, ge, lt, le } relation = Relation::eq;
  Value lhs, rhs;
};

/// The translated polynomial setting of a claim under premises, built only by the core
/// (make_setting) and immutable afterwards, so that the search proposes proofs over exactly the
/// variables and generators the core then checks them against.
class Setting {
 public:
  /// Generators a ZeroProof's ideal cofactors refer to, in order: the components of every
  /// equality premise (numerators of lhs - rhs, translated), then the definitional relations.
  const std::vector<GiNaC::ex>& generators() const { return generators_; }
  /// For each generator, the index of its premise, or -1 for a definitional relation.
  const std::vector<int>& generator_premise() const { return generator_premise_; }
  /// Numerator of each component of lhs - rhs, translated; and its denominator.
  const std::vector<GiNaC::ex>& targets() const { return targets_; }
  const std::vector<GiNaC::ex>& denominators() const { return denominators_; }
  /// Expressions that are >= 0: premises e >= 0 and e > 0 (as lhs - rhs), translated.
  const std::vector<GiNaC::ex>& nonnegative() const { return nonnegative_; }
  const std::vector<int>& nonnegative_premise() const { return nonnegative_premise_; }
  /// Variables that are >= 0 by definition (roots, absolute values).
  const std::vector<GiNaC::symbol>& nonnegative_variables() const { return nonnegative_vars_; }
  /// Every variable the polynomials may contain: the symbols of the claim, then the new ones.
  const std::vector<GiNaC::symbol>& variables() const { return variables_; }
  const std::vector<Premise>& premises() const { return premises_; }
  const Abstraction& abstraction() const { return abstraction_; }
  /// Translates another expression built from the same atoms (e.g. a candidate condition).
  GiNaC::ex translate(const GiNaC::ex& e) const;

 private:
  Setting(const std::vector<GiNaC::ex>& all) : abstraction_(all) {}
  mutable Abstraction abstraction_;  // translate() may add variables for atoms seen later
  std::vector<GiNaC::ex> generators_, targets_, denominators_, nonnegative_;
  std::vector<int> generator_premise_, nonnegative_premise_;
  std::vector<GiNaC::symbol> nonnegative_vars_, variables_;
  std::vector<Premise> premises_;
  friend Setting make_setting(const Value&, const Value&, const std::vector<Premise>&);
  friend Setting make_premise_setting(const std::vector<Premise>&, const std::vector<GiNaC::ex>&);
  static Setting build(const Value* lhs, const Value* rhs, const std::vector<Premise>& premises,
                       const std::vector<GiNaC::ex>& also);
};

/// Builds the setting: translates lhs - rhs and the premises with one abstraction.
Setting make_setting(const Value& lhs, const Value& rhs, const std::vector<Premise>& premises);

/// A setting of premises alone (no targets), whose abstraction also knows the atoms of `also`
/// (a proof's conditions, to be translated with it).
Setting make_premise_setting(const std::vector<Premise>& premises, const std::vector<GiNaC::ex>& also);

class Infeasibility;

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
  friend std::optional<Theorem> prove_under_premises(const Setting&, const Domain&,
                                                     const std::vector<ZeroProof>&);
  friend std::optional<Theorem> discharge(const Theorem&, const Infeasibility&);
};

/// lhs - rhs is identically zero as a rational function, component by component.
std::optional<Theorem> prove_equal(const Value& lhs, const Value& rhs, const Domain& domain);

/// lhs - rhs lies in the ideal of the hypotheses, witnessed by the certificate: every
/// numerator equals the combination of hypotheses its cofactors give, checked by expansion.
/// The denominators the numerators were cleared of are added to the theorem's conditions.
std::optional<Theorem> prove_by_certificate(const Value& lhs, const Value& rhs, const Domain& domain,
                                            const std::vector<Hypothesis>& hypotheses,
                                            const Certificate& certificate);

/// lhs = rhs wherever the premises hold: one ZeroProof per component of lhs - rhs, each checked
/// against the setting. The theorem names the premises the proofs used.
std::optional<Theorem> prove_under_premises(const Setting& setting, const Domain& domain,
                                            const std::vector<ZeroProof>& proofs);

/// The difference of two values, component by component, brought to normal form
/// (numerator/denominator, expanded). Used by the checks above and by reports as the residual.
std::vector<GiNaC::ex> normal_difference(const Value& lhs, const Value& rhs);

}  // namespace dc::core
