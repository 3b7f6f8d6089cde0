#pragma once
// The recogniser: a component-level exact value read back in the file's vocabulary, for
// reports. A polynomial becomes a combination of the invariants of the file's declared
// vectors and quaternions (|q|^2, dot(m, n), |cross(n, m)|^2, |x|^2*|y|^2) and what is left;
// a vector, matrix or quaternion becomes a scalar times I3, S(x), x*x^T, x, cross(x, y),
// pure(x) or a declared name. Presentation only: every form it returns has been evaluated back
// (check/form.h) and equals the input exactly; otherwise it returns what it was given.
#include <ginac/ginac.h>

#include <vector>

#include "check/form.h"
#include "core/value.h"
#include "sema/program.h"

namespace dc::check {

class Recogniser {
 public:
  explicit Recogniser(const sema::Program& program);

  /// A scalar: a combination of invariants, or a quotient of two; the polynomial itself (a
  /// poly form) when none applies.
  FormPtr scalar(const GiNaC::ex& e) const;
  /// A value as a scalar times a value of its shape (or a pair for a quaternion); nullptr when
  /// nothing reads better than its components.
  FormPtr value(const core::Value& v) const;

  /// Whether a form uses anything of the file's vocabulary (not only written-out polynomials).
  static bool uses_vocabulary(const Form& f);

 private:
  struct Invariant {
    FormPtr form;
    GiNaC::ex expanded;
    std::size_t terms = 0;
    std::vector<std::pair<GiNaC::ex, GiNaC::numeric>> monomials;  // with their coefficients
  };
  FormPtr polynomial(const GiNaC::ex& expanded) const;
  FormPtr unverified_value(const core::Value& v) const;
  FormPtr scaled(const core::Value& v, const std::vector<FormPtr>& bases) const;

  const sema::Program& program_;
  std::vector<std::string> vectors_, quaternions_;  // declared names with non-constant values
  std::vector<Invariant> invariants_;               // most terms first
};

/// The program's recogniser, built once per program (its invariants cost more than most steps)
/// and shared by every step of it.
const Recogniser& recogniser_for(const sema::Program& program);

}  // namespace dc::check
