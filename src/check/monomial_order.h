#pragma once
// The one order of the terms of an expanded polynomial, for every printer: the console's
// (check/format.h) and the LaTeX's (report/latex/tex_poly.h) print the same terms in the same
// order and differ only in how they write an atom, a product and a power (as GiNaC's print
// contexts do). The order (docs/latex.md, "Monomial order"):
//   1. higher total degree first;
//   2. powers of a single symbol (q0^2, q1^2, ...) before products of several;
//   3. powers of one symbol in declared symbol order;
//   4. products: those with fewer factors from scalar symbols (plain reals and the scalar part
//      q0 of a quaternion) first, then in declared order (earlier symbols, higher powers first).
//      This is how the slides write 2(q1 q2 - q0 q3): the vector-part product from q q^T first,
//      the scalar-part term from q S_q last;
// and within a term the factors are in declared order, constants (sqrt(2), pi) first, other
// atoms (sin(t), sqrt(x)) after every symbol, ordered among themselves by their canonical_key
// (check/canonical_form.h: not GiNaC's text, whose operand order moves from run to run).
// It depends only on the program's declarations, so the same input always prints the same way.
#include <ginac/ginac.h>

#include <cstddef>
#include <string>
#include <vector>

#include "sema/program.h"

namespace dc::check {

/// One term of an expanded polynomial: a coefficient times powers of atoms.
struct Monomial {
  struct Factor {
    GiNaC::ex atom;         // a symbol, or anything GiNaC holds that is not a sum or product
    long exp = 1;           // a positive integer
    std::size_t rank = 0;   // declared symbol order; other atoms after every symbol
    std::string key;        // tie-break among atoms of equal rank: their canonical_key
    bool scalar = true;     // a plain real, the scalar part of a quaternion, or a function
    bool constant = false;  // no symbol inside (sqrt(2), pi): printed with the coefficient
  };
  GiNaC::numeric coeff = 1;
  std::vector<Factor> factors;  // in the order of the factors within a term

  long degree() const;  // of the factors that contain a symbol
  std::size_t variables() const;
  long scalar_degree() const;
};

class MonomialOrder {
 public:
  explicit MonomialOrder(const sema::Program& program) : program_(program) {}

  /// The terms of an expanded polynomial, ordered; empty for 0.
  std::vector<Monomial> terms(const GiNaC::ex& expanded) const;
  /// Whether the first term of the expanded polynomial has a negative coefficient (the sign a
  /// printer moves out of a fraction: -(a - b)/c is written (b - a)/c).
  bool leads_negative(const GiNaC::ex& expanded) const;

 private:
  void collect(Monomial& t, const GiNaC::ex& e) const;
  void add_factor(Monomial& t, const GiNaC::ex& atom, long n) const;
  /// A plain real that is a component of a declared vector (q1 in vector v = [q1, q2, q3]):
  /// ordered like a vector's component, not like a scalar such as q0.
  bool is_vector_component(const GiNaC::symbol& s) const;

  const sema::Program& program_;
};

}  // namespace dc::check
