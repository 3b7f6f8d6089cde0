#include "expand/print.h"

namespace dc::expand {

namespace {

using K = syntax::Expr::Kind;

// Binding strength, loosest first: sums 1, products 2, unary minus 3, powers/transposes 4, atoms 5.
int prec(const syntax::Expr& e) {
  switch (e.kind) {
    case K::add:
    case K::sub: return 1;
    case K::mul:
    case K::div: return 2;
    case K::neg: return 3;
    case K::power:
    case K::transpose: return 4;
    default: return 5;
  }
}

std::string at_least(const syntax::Expr& e, int p) {
  std::string s = print_expr(e);
  return prec(e) >= p ? s : "(" + s + ")";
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
    case K::neg: return "-" + at_least(*e.args[0], 3);
    case K::add: return at_least(*e.args[0], 1) + " + " + at_least(*e.args[1], 2);
    case K::sub: return at_least(*e.args[0], 1) + " - " + at_least(*e.args[1], 2);
    // the parser reads `a*-b` as a*(-b), but a product of a negation reads better bracketed
    case K::mul:
      return at_least(*e.args[0], 2) + "*" +
             at_least(*e.args[1], e.args[1]->kind == K::neg ? 4 : 3);
    case K::div: return at_least(*e.args[0], 2) + "/" + at_least(*e.args[1], 4);
    case K::power: {
      const syntax::Expr& x = *e.args[1];
      // the exponent is a primary, or '-' primary
      const std::string exp = x.kind == K::neg ? "-" + at_least(*x.args[0], 5) : at_least(x, 5);
      return at_least(*e.args[0], 4) + "^" + exp;
    }
    case K::transpose: return at_least(*e.args[0], 4) + "^T";
    case K::vector: return "[" + list(e.args) + "]";
    case K::matrix: return "[" + list(e.args) + "]";
    case K::pair: return "(" + list(e.args) + ")";
    case K::group: return "(" + print_expr(*e.args[0]) + ")";
    case K::bars: return "|" + print_expr(*e.args[0]) + "|";
    case K::index: {
      const std::vector<syntax::ExprPtr> at(e.args.begin() + 1, e.args.end());
      return at_least(*e.args[0], 5) + "[" + list(at) + "]";
    }
  }
  return {};
}

}  // namespace dc::expand
