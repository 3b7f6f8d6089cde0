#include "check/term_text.h"

#include <sstream>

#include "sema/builtins.h"
#include "syntax/precedence.h"

namespace dc::check {

namespace {

using core::Op;

bool same_value(const core::Term& a, const core::Term& b) {
  if (&a == &b) return true;
  if (a.op != b.op || a.args.size() != b.args.size() || !a.atom.is_equal(b.atom) || a.n != b.n)
    return false;
  for (std::size_t i = 0; i < a.args.size(); ++i)
    if (!same_value(*a.args[i], *b.args[i])) return false;
  return true;
}

using P = syntax::Precedence;

// the level of what t prints as, in the file language's one table (syntax/precedence.h)
P precedence(const core::Term& t) {
  switch (t.op) {
    case Op::add:
    case Op::sub: return P::sum;
    case Op::scale:
    case Op::matmul:
    case Op::hamilton:
    case Op::div: return P::product;
    case Op::neg: return P::unary;
    case Op::power:
    case Op::transpose:
    case Op::entry: return P::postfix;
    default: return P::primary;
  }
}

class Writer {
 public:
  explicit Writer(const sema::Program& p) : program_(p) {}

  std::string text(const core::Term& t) {
    for (const auto& nv : program_.names)
      if (nv.declared && same_value(*nv.term, t)) return nv.name;
    if (t.op == Op::symbol) return GiNaC::ex_to<GiNaC::symbol>(t.atom).get_name();
    if (t.op == Op::number) {
      std::ostringstream s;
      s << t.atom;
      return s.str();
    }
    const auto& a = t.args;
    switch (t.op) {
      case Op::pi: return "pi";
      case Op::identity: return "I3";
      case Op::add: return operand(*a[0], P::sum) + " + " + operand(*a[1], P::product);
      case Op::sub: return operand(*a[0], P::sum) + " - " + operand(*a[1], P::product);
      case Op::neg: return "-" + operand(*a[0], P::unary);
      case Op::scale:
      case Op::matmul:
      case Op::hamilton:
        return operand(*a[0], P::product) + "*" +
               operand(*a[1], a[1]->op == Op::neg ? P::postfix : P::unary);
      case Op::div: return operand(*a[0], P::product) + "/" + operand(*a[1], P::postfix);
      case Op::power:  // (a^2)^3: the grammar refuses a^2^3
        return operand(*a[0], a[0]->op == Op::power ? P::primary : P::postfix) + "^" +
               (t.n < 0 ? "(" + std::to_string(t.n) + ")" : std::to_string(t.n));
      case Op::transpose: return operand(*a[0], P::postfix) + "^T";
      case Op::entry:
        return operand(*a[0], P::primary) + "[" +
               std::to_string(a[0]->type.is_vector() ? t.n + 1 : t.n) + "]";
      case Op::vector_lit: return "[" + list(a) + "]";
      case Op::pair: return "(" + list(a) + ")";
      case Op::promote: return text(*a[0]);
      case Op::matinv: return "inv(" + text(*a[0]) + ")";
      case Op::qexp: return "exp(" + text(*a[0]) + ")";
      case Op::qlog: return "log(" + text(*a[0]) + ")";
      default: break;
    }
    for (const auto& b : sema::builtins())
      if (b.op == t.op && b.arity == int(a.size()))
        return std::string(b.name) + "(" + list(a) + ")";
    return "(" + list(a) + ")";  // a matrix literal's entries, row-major
  }

 private:
  const sema::Program& program_;

  std::string operand(const core::Term& t, P needed) {
    return syntax::at_least(text(t), precedence(t), needed);
  }
  std::string list(const std::vector<core::TermPtr>& a) {
    std::string s;
    for (std::size_t i = 0; i < a.size(); ++i) s += (i ? ", " : "") + text(*a[i]);
    return s;
  }
};

}  // namespace

std::string term_text(const core::Term& t, const sema::Program& program) {
  return Writer(program).text(t);
}

}  // namespace dc::check
