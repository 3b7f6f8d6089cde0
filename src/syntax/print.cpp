#include "syntax/print.h"

#include "syntax/precedence.h"

namespace dc::syntax {

namespace {

using K = Expr::Kind;

using P = Precedence;

// e's text, in parentheses if it binds looser than p (syntax/precedence.h)
std::string at_least(const syntax::Expr& e, P p) {
  return syntax::at_least(print_expr(e), syntax::precedence(e.kind), p);
}

std::string list(const std::vector<syntax::ExprPtr>& args) {
  std::string s;
  for (std::size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + print_expr(*args[i]);
  return s;
}

}  // namespace

std::string print_expr(const syntax::Expr& e) {
  switch (e.kind) {
    case K::number:
    case K::name: return e.text;
    case K::call: return e.text + "(" + list(e.args) + ")";
    case K::neg: return "-" + at_least(*e.args[0], P::unary);
    case K::add: return at_least(*e.args[0], P::sum) + " + " + at_least(*e.args[1], P::product);
    case K::sub: return at_least(*e.args[0], P::sum) + " - " + at_least(*e.args[1], P::product);
    // the parser reads `a*-b` as a*(-b), but a product of a negation reads better bracketed
    case K::mul:
      return at_least(*e.args[0], P::product) + "*" +
             at_least(*e.args[1], e.args[1]->kind == K::neg ? P::postfix : P::unary);
    case K::div: return at_least(*e.args[0], P::product) + "/" + at_least(*e.args[1], P::postfix);
    case K::power: {
      const syntax::Expr& x = *e.args[1];
      // the exponent is a primary, or '-' primary
      const std::string exp =
          x.kind == K::neg ? "-" + at_least(*x.args[0], P::primary) : at_least(x, P::primary);
      // (a^2)^3: the grammar refuses a^2^3
      const syntax::Expr& base = *e.args[0];
      return at_least(base, base.kind == K::power ? P::primary : P::postfix) + "^" + exp;
    }
    case K::transpose: return at_least(*e.args[0], P::postfix) + "^T";
    case K::vector: return "[" + list(e.args) + "]";
    case K::matrix: return "[" + list(e.args) + "]";
    case K::pair: return "(" + list(e.args) + ")";
    case K::group: return "(" + print_expr(*e.args[0]) + ")";
    case K::bars: return "|" + print_expr(*e.args[0]) + "|";
    case K::index: {
      const std::vector<syntax::ExprPtr> at(e.args.begin() + 1, e.args.end());
      return at_least(*e.args[0], P::primary) + "[" + list(at) + "]";
    }
  }
  return {};
}

const char* relation_text(Relation::Kind k) {
  using RK = Relation::Kind;
  switch (k) {
    case RK::eq: return "=";
    case RK::ne: return "!=";
    case RK::lt: return "<";
    case RK::le: return "<=";
    case RK::gt: return ">";
    case RK::ge: return ">=";
  }
  return "=";
}

}  // namespace dc::syntax
