#pragma once
// Vector algebra on abstract vectors: scalar and vector expressions as polynomials in named
// vectors, dot, cross and triple products, with linearity, a x a = 0, a.(a x b) = 0,
// a x (b x c) = b(a.c) - c(a.b), (a x b).(c x d) = (a.c)(b.d) - (a.d)(b.c), and the normal forms
// printed back as the file language.
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "expand/build.h"
#include "expand/polynomial.h"
#include "expand/types.h"

namespace dc::expand {

/// A vector monomial: a named vector, or the cross product of two monomials.
struct Monomial;
using MonomialPtr = std::shared_ptr<const Monomial>;
struct Monomial {
  std::string atom;  // the vector's name; empty for a cross product
  MonomialPtr l, r;
  bool is_atom() const { return !atom.empty(); }
};

MonomialPtr atom_m(const std::string& name);
MonomialPtr cross_m(MonomialPtr a, MonomialPtr b);
/// An order on monomials by their structure (named vectors before cross products).
std::strong_ordering compare(const Monomial& a, const Monomial& b);
bool mentions(const Monomial& m, const std::string& name);
ExprPtr monomial_e(const Monomial& m);

/// A scalar term times a vector monomial.
struct VectorTerm {
  ScalarTerm scalar;
  MonomialPtr monomial;
};
using VectorSum = std::vector<VectorTerm>;

inline GiNaC::numeric& coefficient_of(VectorTerm& t) { return t.scalar.coefficient; }

VectorSum times(const ScalarSum& a, const VectorSum& b);
/// Like terms added, a x b meeting -(b x a); zero terms dropped.
VectorSum combine(const VectorSum& in);

/// The rules applied to expressions of one program, towards an optional target vector p (whose
/// a x (b x p) is kept for the matrix form S_a S_b p). It remembers how each factor was first
/// written, to print it that way.
class VectorAlgebra {
 public:
  VectorAlgebra(const Types& types, std::string target)
      : types_(types), target_(std::move(target)) {}

  ScalarSum scalar(const Expr& e);
  VectorSum vector(const Expr& e);
  ScalarSum dot(const MonomialPtr& a, const MonomialPtr& b);
  VectorSum cross(const MonomialPtr& a, const MonomialPtr& b, bool keep_target = true);

  ExprPtr print(const ScalarSum& s) const;
  ExprPtr print(const VectorSum& v) const;
  /// The term's coefficient and factors, then tail's factors.
  Signed signed_term(const ScalarTerm& t, std::vector<ExprPtr> tail) const;

  const std::string& target() const { return target_; }
  const Types& types() const { return types_; }

 private:
  ScalarTerm factor(const Factor& f, const ExprPtr& shown);
  ScalarTerm opaque(const Expr& e);
  ScalarSum scalar_power(const Expr& e);
  ScalarSum scalar_call(const Expr& e);
  ScalarSum triple(const std::string& a, const std::string& b, const std::string& c);
  VectorSum without_nested_cross(const MonomialPtr& m);
  VectorSum cross_of_cross(const MonomialPtr& a, const MonomialPtr& b, bool keep_target);
  ExprPtr shown_power(const Factor& f, int n) const;

  const Types& types_;
  std::string target_;
  std::map<Factor, ExprPtr> shown_;  // how each factor is printed: as first written
};

}  // namespace dc::expand
