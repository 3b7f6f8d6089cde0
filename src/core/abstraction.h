#pragma once
// Turning expressions with roots, absolute values and trigonometric functions into
// polynomials (or rational functions) in fresh variables, with the relations those variables
// satisfy by definition:
//   sqrt(e) -> t   with  t^2 = e,  t >= 0        abs(e) -> t  with  t^2 = e^2,  t >= 0
//   sin/cos(n phi) -> polynomials in c = cos(phi), s = sin(phi)   with  c^2 + s^2 = 1
//   acos(e) -> a  with  a >= 0  and  b = pi - a >= 0;   exp(e) -> u  with  u > 0
//   atan(e) -> a  with  b1 = pi/2 - a > 0  and  b2 = pi/2 + a > 0  (atan2's range, issue 14)
//   cos/sin of an inverse function's angle: c = the value GiNaC gives (cos(acos x) = x)
// where phi is one base angle per angle symbol: the largest common divisor of the multiples
// the symbol occurs with (theta and theta/2 give phi = theta/2, so cos(theta) = c^2 - s^2).
//
// Why this is sound: at any real point where the originals are defined, giving every new
// variable the value of the atom it replaces satisfies every relation, and each translated
// expression then has the value of the original. So an identity that follows from the
// relations (and the hypotheses, translated the same way) holds for the originals. Anything
// not recognised becomes a free variable, which is sound too (an identity for all values of a
// variable holds for the value of the atom).
#include <ginac/ginac.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace dc::core {

struct AbstractVariable {
  GiNaC::symbol var;
  GiNaC::ex atom;  // what it stands for: sqrt(e), abs(e), cos(theta/2), sin(theta/2), ...
  enum class Kind {
    root,
    absolute,
    cosine,
    sine,
    positive_constant,
    opaque,
    arccos,
    exponential,
    arccos_bound,  // pi - acos(e) >= 0
    arctan_bound   // pi/2 - atan(e) > 0 and pi/2 + atan(e) > 0
  } kind;
  GiNaC::ex argument;  // e of sqrt/abs; the base angle of cosine/sine
};

class Abstraction {
 public:
  /// sin(n t) is expanded by the addition formulas up to this |n|; beyond it n t is an angle
  /// of its own (exact, but unrelated to t).
  static constexpr long kMaxAngleMultiple = 256;

  /// Prepares the translation of these expressions (and of any other built only from the same
  /// atoms): collects the angle symbols and their base angles.
  explicit Abstraction(const std::vector<GiNaC::ex>& all);

  /// The expression with every atom replaced; polynomial or rational in symbols and new variables.
  GiNaC::ex translate(const GiNaC::ex& e);

  const std::vector<AbstractVariable>& variables() const { return vars_; }
  /// Polynomials that vanish by the definition of the new variables.
  std::vector<GiNaC::ex> relations() const;
  /// The new variables that are >= 0 by definition (roots, absolute values, acos and the
  /// bounds of acos and atan).
  std::vector<GiNaC::symbol> nonnegative() const;
  /// The new variables that are > 0 by definition (pi, exp, the bounds of atan).
  std::vector<GiNaC::symbol> positive() const;
  /// True if the expression needed no new variables.
  bool trivial() const { return vars_.empty(); }

 private:
  GiNaC::ex translate_trig(bool sine, const GiNaC::ex& arg);
  GiNaC::ex translate_operands(const GiNaC::ex& e);
  std::pair<GiNaC::ex, GiNaC::ex> multiple_angle(const GiNaC::numeric& n, const GiNaC::ex& c,
                                                 const GiNaC::ex& s);
  GiNaC::ex variable_for(const GiNaC::ex& atom, AbstractVariable::Kind kind,
                         const GiNaC::ex& argument);
  std::pair<GiNaC::ex, GiNaC::ex> cos_sin_of_base(const GiNaC::ex& base);  // (c, s) variables
  GiNaC::ex arccos(const GiNaC::ex& e);  // acos(e), with pi - acos(e) >= 0
  GiNaC::ex arctan(const GiNaC::ex& e);  // atan(e), with pi/2 -+ atan(e) > 0
  std::vector<GiNaC::symbol> of_kinds(std::initializer_list<AbstractVariable::Kind> kinds) const;

  std::vector<AbstractVariable> vars_;
  GiNaC::exmap angle_base_;  // angle symbol -> its base multiple (a rational)
  // c - v for a cosine or sine variable whose atom GiNaC evaluated to v (cos(acos x) = x,
  // sin(acos x) = sqrt(1 - x^2)), numerators after translation
  std::vector<GiNaC::ex> known_values_;
  void record_known_value(const GiNaC::ex& var, const GiNaC::ex& atom);
  // b - (pi - a) for acos's bound b; 2 b1 - (pi - 2 a) and 2 b2 - (pi + 2 a) for atan's
  std::vector<GiNaC::ex> bounds_;
};

}  // namespace dc::core
