#pragma once
// Real infeasibility: a certificate that no real point satisfies a system of premises and
// constraints. It settles three questions about a proof, all the same question underneath:
//   - do the premises contradict each other?                  (premises alone)
//   - can a condition c != 0 of a proof fail where they hold? (premises and c = 0)
//   - can the proof's conditions hold at all where they hold? (premises and every condition)
//
// The core builds the system itself from a Setting (make_real_system): equations as they are,
// and each other relation as an equation in a fresh variable, which is exact over the reals:
//   e != 0  ->  e r - 1 = 0          (r = 1/e)
//   e >= 0  ->  e - w = 0, w >= 0     (w = e)
//   e > 0   ->  e w - 1 = 0, w >= 0   (w = 1/e)
// plus the abstraction's definitional relations (t^2 = e, c^2 + s^2 = 1). Any real point of the
// originals extends to a real point of the system. The certificate is a polynomial p with
// cofactors, p = sum c_i g_i, and p > 0 everywhere by the term-by-term sign argument of
// positivity.h: then p would vanish and be positive at such a point, so there is none. Over the
// complex numbers this includes 1 in the ideal (p = 1); the sign argument adds what the
// reals know: sqrt(x) = -1 gives t + 1 with t >= 0, x^2 = -1 gives x^2 + 1.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/positivity.h"
#include "core/theorem.h"

namespace dc::core {

/// A constraint on the originals (symbols and atoms): e = 0, e != 0, e >= 0 or e > 0.
struct Constraint {
  enum class Kind { zero, nonzero, nonnegative, positive } kind;
  GiNaC::ex e;
};

class Infeasibility;
struct InfeasibilityProof;

class RealSystem {
 public:
  const std::vector<GiNaC::ex>& generators() const { return generators_; }
  const SignFacts& facts() const { return facts_; }
  /// What each fresh variable stands for (w = e for e >= 0, w = 1/e for e > 0, r = 1/e for
  /// e != 0), in the translated variables: for printing a certificate.
  const std::vector<std::pair<GiNaC::symbol, GiNaC::ex>>& fresh() const { return fresh_; }

 private:
  explicit RealSystem(Statement s) : statement_(std::move(s)) {}
  Statement statement_;  // whose premises the system holds
  std::vector<std::pair<GiNaC::symbol, GiNaC::ex>> fresh_;
  std::vector<GiNaC::ex> generators_;
  std::vector<int> origin_;  // premise index, -1 definitional, -2 - k for extra constraint k
  SignFacts facts_;
  std::vector<Constraint> extra_;
  std::vector<std::string> premise_names_;
  friend RealSystem make_real_system(const Setting&, const std::vector<Constraint>&);
  friend std::optional<Infeasibility> prove_infeasible(const RealSystem&,
                                                       const InfeasibilityProof&);
};

/// The system of the setting's premises (all of them) and the extra constraints.
RealSystem make_real_system(const Setting& setting, const std::vector<Constraint>& extra);

/// What the search proposes: p and its cofactors, one per generator. When p is only
/// non-negative term by term (w1 + w2 for x > 0 and x < 0), every term of p vanishes where p
/// does: `then` proves the infeasibility of the system with the monomials of p added as
/// generators (after the system's own, in the order of p's terms as GiNaC expands it).
struct InfeasibilityProof {
  GiNaC::ex p;
  std::vector<GiNaC::ex> cofactors;
  std::shared_ptr<const InfeasibilityProof> then;
};

/// No real point satisfies the premises it names together with the extra constraints it names.
class Infeasibility {
 public:
  /// Whose generators it used; the system's extra constraints.
  const std::vector<std::string>& premises() const { return premises_; }
  const std::vector<Constraint>& constraints() const { return constraints_; }
  const std::vector<std::size_t>& used_constraints() const { return used_; }
  /// The certificate's p: an expression in the system's variables that the system forces to 0
  /// and that is positive term by term.
  const GiNaC::ex& certificate() const { return p_; }
  /// Whose premises these are.
  const Statement& statement() const { return statement_; }

 private:
  explicit Infeasibility(Statement s) : statement_(std::move(s)) {}
  Statement statement_;
  GiNaC::ex p_;
  std::vector<std::string> premises_;
  std::vector<Constraint> constraints_;
  std::vector<std::size_t> used_;
  friend std::optional<Infeasibility> prove_infeasible(const RealSystem&,
                                                       const InfeasibilityProof&);
};

/// The monomials of an expanded polynomial, without their coefficients, in its term order.
std::vector<GiNaC::ex> monomials_of(const GiNaC::ex& p);

/// Checks the certificate: p = sum c_i g_i by expansion, and p > 0 term by term (or p >= 0
/// term by term and `then` checks with p's monomials as generators).
std::optional<Infeasibility> prove_infeasible(const RealSystem& system,
                                              const InfeasibilityProof& proof);

/// The theorem without one of its conditions, which the premises imply: `why` must show that
/// the premises of the theorem's own statement and the condition's negation, its one extra
/// constraint (`c = 0` for `c != 0`, `-c > 0` for `c >= 0`), have no real point. The premises
/// it used join the theorem's hypotheses, and the new theorem records the discharge. nullopt
/// when `why` is not about a condition of the theorem, or about other premises.
std::optional<Theorem> discharge(const Theorem& theorem, const Infeasibility& why);

}  // namespace dc::core
