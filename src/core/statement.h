#pragma once
// A claim as the core states it: lhs = rhs under named premises, every side evaluated here from
// its term. No caller chooses the values a proof is checked against, nor the domain (what the
// evaluation divided by or took a root of) that becomes the proof's conditions: a Statement is
// made only by `state` and `with_premise`, and is immutable afterwards.
#include <memory>
#include <string>
#include <vector>

#include "core/domain.h"
#include "core/evaluate.h"
#include "core/term.h"
#include "core/value.h"

namespace dc::core {

/// An assumption as the core sees it: its name, its relation and its two sides, evaluated.
struct Premise {
  std::string name;
  enum class Relation { eq, ne, gt, ge, lt, le } relation = Relation::eq;
  Value lhs, rhs;
};

/// An assumption as terms, before the core evaluates it.
struct PremiseTerm {
  std::string name;
  Premise::Relation relation = Premise::Relation::eq;
  TermPtr lhs, rhs;
};

class Statement {
 public:
  const TermPtr& lhs_term() const { return d_->lhs_term; }
  const TermPtr& rhs_term() const { return d_->rhs_term; }
  const Value& lhs() const { return d_->lhs; }
  const Value& rhs() const { return d_->rhs; }
  /// How the sides compare: eq (an equation, componentwise), or le, lt, ge, gt (scalars:
  /// core/inequality.h). Only the rules for that relation prove the statement.
  Premise::Relation relation() const { return d_->relation; }
  /// Every divisor and root argument met evaluating the sides and the premises.
  const Domain& domain() const { return d_->domain; }
  const std::vector<Premise>& premises() const { return d_->premises; }
  /// The same statement (not merely an equal one): settings and infeasibilities remember theirs.
  bool same(const Statement& o) const { return d_ == o.d_; }

 private:
  struct Data {
    TermPtr lhs_term, rhs_term;
    Value lhs, rhs;
    Premise::Relation relation = Premise::Relation::eq;
    Domain domain;
    std::vector<Premise> premises;
  };
  explicit Statement(std::shared_ptr<const Data> d) : d_(std::move(d)) {}
  std::shared_ptr<const Data> d_;
  friend Statement state(const TermPtr&, const TermPtr&, const std::vector<PremiseTerm>&,
                         const Limits&);
  friend Statement with_premise(const Statement&, const PremiseTerm&, const Limits&);
  friend Statement state_order(const TermPtr&, Premise::Relation, const TermPtr&,
                               const std::vector<PremiseTerm>&, const Limits&);
  friend struct InstanceRule;  // instance.cpp: a step's statement, its sides not evaluated
};

/// Evaluates lhs, rhs and the premises, in that order, into one domain. Throws what evaluate
/// throws (EvalError, LimitError).
Statement state(const TermPtr& lhs, const TermPtr& rhs, const std::vector<PremiseTerm>& premises,
                const Limits& limits);

/// The same for lhs REL rhs with REL one of le, lt, ge, gt (scalar sides); eq as `state`.
/// Throws std::logic_error for ne or sides that are not scalars.
Statement state_order(const TermPtr& lhs, Premise::Relation relation, const TermPtr& rhs,
                      const std::vector<PremiseTerm>& premises, const Limits& limits);

/// The statement with one more premise, evaluated into a copy of its domain.
Statement with_premise(const Statement& s, const PremiseTerm& premise, const Limits& limits);

}  // namespace dc::core
