#pragma once
// Building the syntax trees of generated steps: the shapes that print.h writes back as the file
// language, with the signs where a reader expects them (`p - 2*dot(p, n)*n`, `-2*x`).
#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "syntax/ast.h"

namespace dc::expand {

using syntax::Expr;
using syntax::ExprPtr;
using K = syntax::Expr::Kind;

ExprPtr mk(K k, std::vector<ExprPtr> args = {}, std::string text = {});
ExprPtr name_e(const std::string& n);
ExprPtr call_e(const std::string& f, std::vector<ExprPtr> args);
ExprPtr mul_e(ExprPtr a, ExprPtr b);
ExprPtr pair_e(ExprPtr s, ExprPtr v);
ExprPtr pow_e(ExprPtr a, int n);
/// A non-negative rational: `2`, `1/2` (signs are carried by the sum builder).
ExprPtr number_e(const GiNaC::numeric& n);

bool is_zero(const Expr& e);
/// e without its grouping parentheses.
ExprPtr strip(const ExprPtr& e);
/// -v, bracketed where the grammar needs it; -0 is 0 and -(-v) is v.
ExprPtr negate(const ExprPtr& v);

/// A term of a sum: a product, left to right, and its sign.
struct Signed {
  bool negative = false;
  std::vector<ExprPtr> factors;
};

/// The sum of the terms, a positive one first (`p - 2*dot(p, n)*n` rather than
/// `-2*dot(p, n)*n + p`); a negative first term negates its first factor (`-2*x`, not `-(2*x)`).
ExprPtr sum_of(std::vector<Signed> terms);

/// The factors of a product x, left to right, appended to out.
void append_factors(const ExprPtr& x, std::vector<ExprPtr>& out);

}  // namespace dc::expand
