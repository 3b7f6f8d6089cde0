#pragma once
// The trusted core's one door. A Theorem can only be made by the checks below, each a few lines
// over GiNaC's expand/normal; everything else in derivcheck (parsing, search, counterexamples,
// the Eigen path, printing) may propose, but only these functions say `proved`.
//
// A Theorem states, like HOL Light's Sequent(hyps, concl): its statement's lhs = rhs,
// componentwise, for all real values of the symbols where every `nonzero` condition holds (the
// divisors the evaluation met), every `nonnegative` condition holds (arguments of sqrt), and
// every premise it names holds; lhs REL rhs instead when the statement is an inequality
// (Statement::relation, core/inequality.h). The statement (terms and values) is the core's own
// evaluation.
#include <optional>
#include <string>
#include <vector>

#include "core/abstraction.h"
#include "core/statement.h"
#include "core/zero_proof.h"

namespace dc::core {

/// The translated polynomial setting of a claim under premises, built only by the core
/// (make_setting) and immutable afterwards, so that the search proposes proofs over exactly the
/// variables and generators the core then checks them against.
class Setting {
 public:
  /// Generators a ZeroProof's ideal cofactors refer to, in order: the components of every
  /// equality premise (numerators of lhs - rhs, translated), one 1 - t g for each premise
  /// e != 0 (core/nonzero_premise.h), then the definitional relations.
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
  const std::vector<Premise>& premises() const { return premises_; }
  const Abstraction& abstraction() const { return abstraction_; }
  /// What the setting translates: the claim, and the premises it was given from it.
  const Statement& statement() const { return statement_; }
  /// Translates another expression built from the same atoms (e.g. a candidate condition).
  GiNaC::ex translate(const GiNaC::ex& e) const;
  /// How many of the abstraction's variables the build made: the atoms of the statement, which
  /// are defined wherever it is (translate() may add others).
  std::size_t built_variables() const { return built_variables_; }

 private:
  Setting(Statement s, const std::vector<GiNaC::ex>& all)
      : statement_(std::move(s)), abstraction_(all) {}
  Statement statement_;
  mutable Abstraction abstraction_;  // translate() may add variables for atoms seen later
  std::vector<GiNaC::ex> generators_, targets_, denominators_, nonnegative_;
  std::vector<int> generator_premise_, nonnegative_premise_;
  std::vector<GiNaC::symbol> nonnegative_vars_;
  std::vector<Premise> premises_;
  std::size_t built_variables_ = 0;
  friend Setting make_setting(const Statement&, const std::vector<std::size_t>&);
  friend Setting make_premise_setting(const Statement&, const std::vector<GiNaC::ex>&);
  static Setting build(const Statement& s, bool claim, const std::vector<std::size_t>& premises,
                       const std::vector<GiNaC::ex>& also);
};

/// Builds the setting: translates lhs - rhs and the chosen premises of the statement (indices
/// into statement.premises(), in order) with one abstraction.
Setting make_setting(const Statement& statement, const std::vector<std::size_t>& premises);

/// A setting of all the statement's premises and no targets, whose abstraction also knows the
/// atoms of `also` (a proof's conditions, to be translated with it).
Setting make_premise_setting(const Statement& statement, const std::vector<GiNaC::ex>& also);

/// A condition the core removed from a Theorem (real_system.h, discharge), and the premises
/// that imply it (none: it never fails).
struct Discharge {
  bool nonzero = true;  // c != 0; false: c >= 0
  GiNaC::ex condition;
  std::vector<std::string> premises;
};

class Infeasibility;
struct OrderCertificate;
struct SquaredSides;

class Theorem {
 public:
  const Statement& statement() const { return statement_; }
  const TermPtr& lhs_term() const { return statement_.lhs_term(); }
  const TermPtr& rhs_term() const { return statement_.rhs_term(); }
  const Value& lhs() const { return statement_.lhs(); }
  const Value& rhs() const { return statement_.rhs(); }
  const std::vector<GiNaC::ex>& nonzero() const { return nonzero_; }
  const std::vector<GiNaC::ex>& nonnegative() const { return nonnegative_; }
  /// The premises the proof used, by name.
  const std::vector<std::string>& hypotheses() const { return hypotheses_; }
  const std::vector<Discharge>& discharges() const { return discharges_; }

 private:
  explicit Theorem(Statement s) : statement_(std::move(s)) {}
  Statement statement_;
  std::vector<GiNaC::ex> nonzero_, nonnegative_;
  std::vector<std::string> hypotheses_;
  std::vector<Discharge> discharges_;
  // The theorem of the setting's statement once the rule proved its targets: the conditions
  // are the domain and the denominators the targets were cleared of, the hypotheses the
  // premises of `used` (indices into setting.premises()). Private: it checks nothing.
  static Theorem proved_in(const Setting& setting, std::vector<int> used);

  friend std::optional<Theorem> prove_equal(const Statement&);
  friend std::optional<Theorem> prove_under_premises(const Setting&, const std::vector<ZeroProof>&);
  friend std::optional<Theorem> discharge(const Theorem&, const Infeasibility&);
  // core/inequality.h, core/cases.h, instance.cpp (a claim cited as an instance)
  friend std::optional<Theorem> prove_order(const Setting&, const OrderCertificate&);
  friend std::optional<Theorem> prove_squared_order(const Setting&, const SquaredSides&);
  friend std::optional<Theorem> prove_by_cases(const Statement&, const Theorem&, const Theorem&);
  friend struct InstanceRule;
  friend Theorem factor_conditions(const Theorem&, const std::vector<std::optional<Factoring>>&);
};

/// lhs - rhs is identically zero as a rational function, component by component. The
/// conditions are the statement's domain (nonzero_conditions: the divisors' numerators, whole).
std::optional<Theorem> prove_equal(const Statement& statement);

/// The same for two terms without premises, evaluated here.
std::optional<Theorem> prove_equal(const TermPtr& lhs, const TermPtr& rhs,
                                   const Limits& limits = {});

/// lhs = rhs wherever the setting's premises hold: one ZeroProof per component of lhs - rhs,
/// each checked against the setting. The theorem names the premises the proofs used; its
/// conditions are the statement's domain and the denominators the numerators were cleared of.
std::optional<Theorem> prove_under_premises(const Setting& setting,
                                            const std::vector<ZeroProof>& proofs);

/// The same theorem with each condition c != 0 (in the order of nonzero()) split into the
/// factors its proposal names, where they multiply back to c (domain.h, split_conditions).
Theorem factor_conditions(const Theorem& theorem,
                          const std::vector<std::optional<Factoring>>& proposals);

}  // namespace dc::core
