#pragma once
// TeX for exact values (GiNaC expressions), as computed by `emit` and as found in
// counterexamples and conditions. A slide prints a polynomial expanded, with its terms in an
// order a reader recognises, and with the common factors in front; so:
//
//   - entries are brought to normal form num/den and the numerator expanded;
//   - terms are in the one order of every printer (check/monomial_order.h, docs/latex.md
//     "Monomial order"), within a term the factors too;
//   - the integer (or rational) content of a polynomial is factored: 2(q_1q_2 - q_0q_3);
//   - a vector, matrix or quaternion whose entries share a denominator gets it in front, as
//     \frac{1}{den}, and a denominator equal to |x|^2 of a vector or quaternion the file named
//     prints as |\mathbf{q}|^2.
#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "check/monomial_order.h"
#include "core/value.h"
#include "report/latex/tex_names.h"

namespace dc::report::latex {

/// A polynomial the printer recognises by its name: |\mathbf{q}|^2 for q0^2+v1^2+v2^2+v3^2.
struct KnownSquare {
  GiNaC::ex value;  // expanded
  std::string tex;  // the norm: |\mathbf{q}|
};

/// |x|^2 for every vector and quaternion name of the program whose value is not constant.
std::vector<KnownSquare> known_squares(const sema::Program& program, const TexNames& names);

class TexPoly {
 public:
  TexPoly(const TexNames& names, std::vector<KnownSquare> known)
      : names_(names), known_(std::move(known)), order_(names.program()) {}

  /// A scalar, vector, matrix or quaternion value, with a shared denominator in front.
  std::string value(const core::Value& v) const;
  /// A rational function: \frac{num}{den}, or the polynomial when den is 1.
  std::string scalar(const GiNaC::ex& e) const;
  /// An expanded polynomial (or anything GiNaC holds: sums of products of atoms), with its
  /// content factored.
  std::string polynomial(const GiNaC::ex& expanded) const;
  /// A polynomial as |x|^2 (or a power or multiple of it) when it is one of the known
  /// squares, else as polynomial(): for denominators and the conditions of a result.
  std::string named_polynomial(const GiNaC::ex& expanded) const;

 private:
  std::string sum(const GiNaC::ex& expanded) const;  // the terms, ordered, without factoring
  std::string atom(const GiNaC::ex& a, bool& open_function) const;
  std::vector<check::Monomial> terms(const GiNaC::ex& expanded) const;
  std::string term_tex(const check::Monomial& t, bool with_sign) const;

  const TexNames& names_;
  std::vector<KnownSquare> known_;
  check::MonomialOrder order_;
};

/// TeX for a number: 3, -\frac{1}{2}.
std::string tex_number(const GiNaC::numeric& n);

}  // namespace dc::report::latex
