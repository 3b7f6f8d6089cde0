#pragma once
// derivcheck expand: rewrites a quaternion product such as q*pure(p)*conj(q) in small, named
// steps (unfold, product rule, vector algebra on abstract vectors, matrix form, collect, claims
// and assumptions), as derivation steps of the file language. The rewriting is untrusted: its
// steps are checked like any derivation's (an expand block's by check_source, through
// block_expander.h; `derivcheck expand`'s by command.h), and only the checker's verdicts count.
#include <string>
#include <vector>

#include "expand/error.h"
#include "sema/program.h"
#include "syntax/ast.h"

namespace dc::expand {

struct Step {
  syntax::ExprPtr expr;
  std::string rule;             // the comment after the step: which rule was applied
  std::vector<std::string> by;  // the claims and assumptions cited
};

struct ExpandOptions {
  std::string
      target;  // "" or the vector p of `towards matrix_of p`: bring the vector part to (M) p
};

/// The steps from e (steps[0], rule empty) to its expanded form, among the program's names,
/// declarations, claims and assumptions.
std::vector<Step> expand_steps(const sema::Program& program, const syntax::Expr& e,
                               const ExpandOptions& options);

/// The vector-algebra normal form of a scalar or vector expression on abstract vectors, like
/// terms combined, printed (for the rule tests): cross(a, a) -> 0, cross(a, cross(b, c)) ->
/// dot(a, c)*b - dot(a, b)*c (kept as a x (b x p) towards a target p).
std::string normal_form(const sema::Program& program, const syntax::Expr& e,
                        const ExpandOptions& options);

/// `derivation NAME "title":` … `end`, one step per line with `# rule` comments.
std::string format_block(const std::vector<Step>& steps, const std::string& name,
                         const std::string& title);

/// Parses one expression of the file language (errors: ExpandError with the rendered diagnostics).
syntax::ExprPtr parse_expression(const std::string& text);

}  // namespace dc::expand
