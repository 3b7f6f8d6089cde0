#pragma once
// How tightly printed operators bind, loosest first: the levels of the grammar (docs/language.md:
// expression -> term -> unary -> postfix -> primary). One table for every printer of expressions:
// the file language's, of a syntax tree (syntax/print.cpp) and of a typed term
// (check/term_text.cpp), and LaTeX's (report/latex/tex_expr.cpp). Each back end says only where
// its forms sit: LaTeX's `\cdot` and `\times` (dot and cross) are the `infix` level, which the
// file language, where they are calls, never prints, and its `\frac` is postfix, because the
// fraction bar delimits it where the file language's `/` is a product.
#include <string>

#include "syntax/ast.h"

namespace dc::syntax {

enum class Precedence { sum = 1, infix = 2, product = 3, unary = 4, postfix = 5, primary = 6 };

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
