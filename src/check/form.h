#pragma once
// A presentation form: how a report writes an exact value the checker computed component by
// component, in the vocabulary of the file (|q|^2, dot(m, n), cross(n, m), I3, S(x), x*x^T,
// pure(p)) instead of expanded components. A form is presentation only: nothing is decided
// from it. It is evaluated back with the one definition of every operation (core/algebra.h),
// and a recogniser (check/recognise.h) keeps a form only if that value equals, exactly, what
// it stands for.
#include <ginac/ginac.h>

#include <memory>
#include <string>
#include <vector>

#include "core/value.h"
#include "sema/program.h"

namespace dc::check {

struct Form;
using FormPtr = std::shared_ptr<const Form>;

struct Form {
  enum class Kind {
    poly,      // a scalar written out: `leaf` (a polynomial, a number, or anything GiNaC holds)
    name,      // a vector, quaternion or matrix the file named: `name`
    identity,  // I3
    norm2,     // |a|^2
    dot,       // dot(a, b)
    cross,     // cross(a, b)
    skew,      // S(a)
    outer,     // a*a^T
    pure,      // pure(a) = (0, a)
    pair,      // (s, v)
    sum,       // args[0] + args[1] + ...
    product,   // args[0] * args[1] * ...: scalars first, at most one non-scalar last
    quotient,  // args[0] / args[1], both scalars
    vector,    // [args[0], args[1], args[2]], scalar forms
  };
  Kind kind = Kind::poly;
  GiNaC::ex leaf;
  std::string
      leaf_text;  // the leaf as GiNaC prints it (exact, parseable): what survives serialization
  std::string name;
  std::vector<FormPtr> args;

  static FormPtr make_poly(const GiNaC::ex& e);
  static FormPtr make_name(const std::string& n);
  static FormPtr make(Kind k, std::vector<FormPtr> args);
};

/// A side condition as a report prints it: lhs != rhs, or lhs >= rhs.
struct ShownCondition {
  FormPtr lhs;
  bool nonzero = true;
  GiNaC::numeric rhs = 0;
  std::string text;  // in the file language: "|q|^2 != 0", "dot(m, n) != -1"
};

/// The value a form stands for, computed with core/algebra.h from the program's names.
/// Throws std::runtime_error for a name the program does not bind.
core::Value evaluate_form(const Form& f, const sema::Program& program);

/// Whether the form's value equals v exactly (component by component, as rational functions).
bool form_equals(const Form& f, const core::Value& v, const sema::Program& program);

/// A form as text and back, for the results a step's child process sends (check/isolation.h).
/// Leaves come back as leaf_text only (leaf 0): resolve_leaves() parses them in a program.
std::string serialize_form(const Form& f);
FormPtr deserialize_form(const std::string& text);
/// The form with every leaf parsed from its text with the program's symbols.
FormPtr resolve_leaves(const Form& f, const sema::Program& program);

/// A leading numeric coefficient (product whose first factor is a number, or a number): the
/// sign a printer puts in front of a term. 1 when there is none.
GiNaC::numeric leading_coefficient(const Form& f);
/// The form without its leading numeric coefficient (nullptr when the form is that number).
FormPtr without_coefficient(const FormPtr& f);

/// The printed terms of a sum joined as a reader writes them: "a", "-b", "c" -> "a - b + c".
/// Shared by the text and the TeX printer of forms.
std::string join_signed_terms(const std::vector<std::string>& terms);

}  // namespace dc::check
