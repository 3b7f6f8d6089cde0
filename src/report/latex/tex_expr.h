#pragma once
// TeX for source expressions, following what the author wrote (not the checker's expanded
// form): products as juxtaposition ((q, v)(0, p), q p conj(q) -> \mathbf{q}\mathbf{p}\overline{\mathbf{q}}),
// dot as \cdot, cross as \times, S(v) as S_v, v^T as v^{\mathsf{T}}, conj as an overline,
// inv(q) as q^{-1}, |x|, I3 as I_3, a/b as \frac{a}{b}.
//
// Parentheses: every pair the author wrote is kept (ParenStyle::author): on a slide they are
// meaning, and an associativity step such as m(npn)m = (mn)p(nm) exists to show them. Only
// where the layout itself shows the grouping are they dropped: a fraction's numerator and
// denominator, an exponent, a root, bars, a function's arguments, the entries of a vector or
// matrix. On top of those, exactly the parentheses that precedence needs are printed, from
// lowest to highest binding: sums; \cdot and \times; products and unary minus; powers,
// transposes and inverses; atoms. An operand of \cdot or \times that is itself a \cdot or
// \times product, or a juxtaposed product containing one, gets parentheses, since
// (x \cdot y) z and x \cdot (y z) differ. ParenStyle::minimal (`--parens minimal`) drops the
// author's pairs and prints only those.
#include <cstdint>
#include <string>
#include <vector>

#include "report/latex/tex_names.h"
#include "syntax/ast.h"

namespace dc::report::latex {

enum class ParenStyle { author, minimal };

/// Where the author wrote \\ in a step (syntax::Step::breaks), tex_expr's output holds this
/// character; the caller turns each into a new aligned line. A break inside a fraction, root,
/// exponent, bars, function argument or matrix cannot be honoured there and is dropped.
inline constexpr char kAuthorBreak = '\x01';

std::string tex_expr(const syntax::Expr& e, const TexNames& names,
                     ParenStyle parens = ParenStyle::author,
                     const std::vector<std::uint32_t>& breaks = {});

/// lhs = rhs, lhs \neq rhs, lhs \geq rhs ...
std::string tex_relation(const syntax::Relation& r, const TexNames& names,
                         ParenStyle parens = ParenStyle::author);

/// The TeX of a relation operator.
std::string tex_relation_op(syntax::Relation::Kind k);

}  // namespace dc::report::latex
