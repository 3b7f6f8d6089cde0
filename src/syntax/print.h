#pragma once
// Source text for syntax trees: the inverse of the parser, with as few parentheses as the
// grammar needs (`a - (b + c)` keeps them, `a + b*c` needs none). Group nodes print as the
// parentheses they stand for, so print(parse(print(e))) == print(e).
#include <string>

#include "syntax/ast.h"

namespace dc::syntax {

std::string print_expr(const syntax::Expr& e);

/// A relation as the file language writes it: "=", "!=", "<", "<=", ">", ">=".
const char* relation_text(Relation::Kind k);

}  // namespace dc::syntax
