#pragma once
// TeX for exact values (GiNaC expressions), as computed by `emit` and as found in
// counterexamples and conditions. A slide prints a polynomial expanded, with its terms in an
// order a reader recognises, and with the common factors in front; so:
//
//   - entries are brought to normal form num/den and the numerator expanded;
//   - terms are ordered (docs/latex.md, "Monomial order"):
//       1. higher total degree first;
//       2. powers of a single symbol (q_0^2, q_1^2, ...) before products of several;
//       3. powers of one symbol in declared symbol order;
//       4. products: those with fewer factors from scalar symbols (plain reals and the scalar
//          part q0 of a quaternion) first, then in declared order (earlier symbols, higher
//          powers first). This is how the slides write 2(q_1q_2 - q_0q_3): the vector-part
//          product from q q^T first, the scalar-part term from q S_q last;
//     and within a term the factors are in declared order;
//   - the integer (or rational) content of a polynomial is factored: 2(q_1q_2 - q_0q_3);
//   - a vector, matrix or quaternion whose entries share a denominator gets it in front, as
//     \frac{1}{den}, and a denominator equal to |x|^2 of a vector or quaternion the file named
//     prints as |\mathbf{q}|^2.
#include <ginac/ginac.h>

#include <string>
#include <vector>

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
      : names_(names), known_(std::move(known)) {}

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

  /// One term of an expanded polynomial, as the monomial order sees it.
  struct Term;

 private:
  std::string sum(const GiNaC::ex& expanded) const;  // the terms, ordered, without factoring
  std::string atom(const GiNaC::ex& a, bool& open_function) const;
  /// A plain real that is a component of a declared vector (q1 in vector v = [q1, q2, q3]):
  /// ordered like a vector's component, not like a scalar such as q0.
  bool is_vector_component(const GiNaC::symbol& s) const;

  std::vector<Term> terms(const GiNaC::ex& expanded) const;
  void collect(Term& t, const GiNaC::ex& e) const;
  void add_factor(Term& t, const GiNaC::ex& a, long n) const;
  std::string term_tex(const Term& t, bool with_sign) const;

  const TexNames& names_;
  std::vector<KnownSquare> known_;
};

/// TeX for a number: 3, -\frac{1}{2}.
std::string tex_number(const GiNaC::numeric& n);

}  // namespace dc::report::latex
