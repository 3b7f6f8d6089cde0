#include "check/term_text.h"

#include <sstream>

#include "sema/builtins.h"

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

// the precedence of what t prints as: sums 1, products 2, powers and postfix 3, atoms 4
int level(const core::Term& t) {
  switch (t.op) {
    case Op::add:
    case Op::sub:
    case Op::neg: return 1;
    case Op::scale:
    case Op::matmul:
    case Op::hamilton:
    case Op::div: return 2;
    case Op::power:
    case Op::transpose:
    case Op::entry: return 3;
    default: return 4;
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
      case Op::add: return text(*a[0]) + " + " + text(*a[1]);
      case Op::sub: return text(*a[0]) + " - " + operand(*a[1], 2);
      case Op::neg: return "-" + operand(*a[0], 2);
      case Op::scale:
      case Op::matmul:
      case Op::hamilton: return operand(*a[0], 2) + "*" + operand(*a[1], 3);
      case Op::div: return operand(*a[0], 2) + "/" + operand(*a[1], 3);
      case Op::power:
        return operand(*a[0], 4) + "^" +
               (t.n < 0 ? "(" + std::to_string(t.n) + ")" : std::to_string(t.n));
      case Op::transpose: return operand(*a[0], 4) + "^T";
      case Op::entry:
        return operand(*a[0], 4) + "[" + std::to_string(a[0]->type.is_vector() ? t.n + 1 : t.n) +
               "]";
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

  std::string operand(const core::Term& t, int at_least) {
    return level(t) < at_least ? "(" + text(t) + ")" : text(t);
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
