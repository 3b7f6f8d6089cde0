#pragma once
// Rule `instantiate` (issue 15): a proved claim cited as an instance, the way a mathematician
// cites a lemma. Given the cited claim's Theorem L = R, whose generic symbols (fresh symbols,
// so L = R holds for all their values) are replaced by terms (the substitution s), and a step
// lhs = rhs: one side must be the other with one subterm equal to L[s] replaced by R[s] (either
// direction). Equality is structural on the typed terms, with products of one kind
// (quaternion or matrix) flattened, so q1*q2*q3 is g*h both as q1*(q2*q3) and as (q1*q2)*q3.
// Nothing is expanded and the sides are not evaluated: linear in the size of the terms.
//
// Why it is sound: the exact evaluator is compositional, so the value of L[s] is L's value
// with the generic components replaced by those of s's terms (s must not mention a variable
// that a matrix_of of the claim differentiates by); the claim's conditions and premises,
// instantiated, make L[s] = R[s] hold; and every operation above the replaced subterm is a
// total function of it (no division, root or matrix_of there), so equal arguments give equal
// sides wherever the untouched subterms (evaluated here, their divisors recorded) are defined.
#include <optional>
#include <string>
#include <vector>

#include "core/theorem.h"

namespace dc::core {

/// One generic name of the claim and what replaces it: `generic` is its term (a symbol, or a
/// vector or quaternion of distinct symbols), `term` has the same shape.
struct Replacement {
  TermPtr generic, term;
};

/// The term t with the substitution applied: a generic's own node becomes its replacement, one
/// of its component symbols the component of the replacement (entry).
TermPtr substitute(const TermPtr& t, const std::vector<Replacement>& s);

/// A Theorem stating lhs = rhs under the given premises of the step. Its statement's sides are
/// not evaluated (its values are empty); its domain is what the rule evaluated: the untouched
/// subterms, the replacements and the premises. Its conditions are the factors of that domain,
/// then the claim's conditions instantiated (not expanded, not factored); its hypotheses the
/// step's premises that state the premises the claim's proof used, instantiated, and `claim`.
/// nullopt, with `why` set, when the step is not such an instance. Throws what evaluate throws.
std::optional<Theorem> instantiate(const Theorem& lemma, const std::string& claim,
                                   const std::vector<Replacement>& s, const TermPtr& lhs,
                                   const TermPtr& rhs, const std::vector<PremiseTerm>& premises,
                                   const Limits& limits, std::string& why);

}  // namespace dc::core
