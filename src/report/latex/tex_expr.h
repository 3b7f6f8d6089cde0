#pragma once
// TeX for source expressions, following what the author wrote (not the checker's expanded
// form): products as juxtaposition ((q, v)(0, p), q p conj(q) -> \mathbf{q}\mathbf{p}\overline{\mathbf{q}}),
// dot as \cdot, cross as \times, S(v) as S_v, v^T as v^{\mathsf{T}}, conj as an overline,
// inv(q) as q^{-1}, |x|, I3 as I_3, a/b as \frac{a}{b}.
//
// Parentheses: the author's grouping parentheses are dropped and exactly those that precedence
// needs are printed, from lowest to highest binding: sums; \cdot and \times; products and unary
// minus; powers, transposes and inverses; atoms. An operand of \cdot or \times that is itself a
// \cdot or \times product, or a juxtaposed product containing one, gets parentheses, since
// (x \cdot y) z and x \cdot (y z) differ.
#include <string>

#include "report/latex/tex_names.h"
#include "syntax/ast.h"

namespace dc::report::latex {

std::string tex_expr(const syntax::Expr& e, const TexNames& names);

/// lhs = rhs, lhs \neq rhs, lhs \geq rhs ...
std::string tex_relation(const syntax::Relation& r, const TexNames& names);

/// The TeX of a relation operator.
std::string tex_relation_op(syntax::Relation::Kind k);

}  // namespace dc::report::latex
