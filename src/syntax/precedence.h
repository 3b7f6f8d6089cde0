#pragma once
// How tightly the file language's operators bind, loosest first: the levels of the grammar
// (docs/language.md: expression -> term -> unary -> postfix -> primary). One table for every
// printer of the file language, so that the same tree prints with the same parentheses whether
// it is a syntax tree (expand/print.cpp) or a typed term (check/term_text.cpp).
#include <string>

#include "syntax/ast.h"

namespace dc::syntax {

enum class Precedence { sum = 1, product = 2, unary = 3, postfix = 4, primary = 5 };

inline Precedence precedence(Expr::Kind k) {
  using K = Expr::Kind;
  switch (k) {
    case K::add:
    case K::sub: return Precedence::sum;
    case K::mul:
    case K::div: return Precedence::product;
    case K::neg: return Precedence::unary;
    case K::power:
    case K::transpose: return Precedence::postfix;
    default: return Precedence::primary;
  }
}

/// text, in parentheses when its own level binds looser than the place it stands in needs.
inline std::string at_least(std::string text, Precedence own, Precedence needed) {
  return own < needed ? "(" + text + ")" : text;
}

}  // namespace dc::syntax
