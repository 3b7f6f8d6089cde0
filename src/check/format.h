#pragma once
// Printing exact expressions and points for reports (plain text). Polynomials are printed with
// their terms in the one order of every printer (check/monomial_order.h: by degree, then the
// order the file declared its symbols in), so the same input always prints the same way, the
// same as on the slides: q0^2 + q1^2 - ...
#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "check/form.h"
#include "check/monomial_order.h"
#include "check/result.h"
#include "check/sampler.h"
#include "core/value.h"
#include "sema/program.h"

namespace dc::check {

class TextPrinter {
 public:
  explicit TextPrinter(const sema::Program& program);

  std::string print(const GiNaC::ex& e) const;
  /// A value as the author would write it: a scalar, [a, b, c], (w, [x, y, z]) or [[...], ...].
  std::string print(const core::Value& v) const;
  std::vector<std::string> components(const core::Value& v) const;
  /// A presentation form in the file language: |q|^2 - 1, (|q|^2 - 1)/|q|^2*I3, dot(m, n).
  std::string print(const Form& f) const;

 private:
  std::string print_polynomial(const GiNaC::ex& e) const;
  std::string print_term(const Monomial& t) const;
  std::string print_factor(const Monomial::Factor& f) const;
  std::string print_atom(const GiNaC::ex& e) const;

  MonomialOrder order_;
};

/// GiNaC's own printing, for values outside any program.
std::string to_text(const GiNaC::ex& e);

/// The point grouped the way the file declared it: x = [1, 0, 2] rather than x1, x2, x3.
std::vector<Assignment> describe_point(const ExactPoint& p, const sema::Program& program);

/// A value's shape and its printed components joined the way TextPrinter::print(Value) does.
std::string join_value(const core::Type& type, const std::vector<std::string>& components);

}  // namespace dc::check
