#pragma once
// derivcheck expand: rewrites a quaternion product such as q*pure(p)*conj(q) in small, named
// steps (unfold, product rule, vector algebra on abstract vectors, matrix form, collect, claims
// and assumptions) and prints them as a derivation block of the file language. The rewriting
// is untrusted: the driver checks the generated block with the ordinary checker (check_source),
// and only the checker's verdicts count.
#include <stdexcept>
#include <string>
#include <vector>

#include "check/options.h"
#include "check/result.h"
#include "sema/program.h"
#include "syntax/ast.h"

namespace dc::expand {

/// The input cannot be expanded (not a product of quaternions the rules cover, unknown names,
/// an expression that does not parse): exit 65.
struct ExpandError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Step {
  syntax::ExprPtr expr;
  std::string rule;             // the comment after the step: which rule was applied
  std::vector<std::string> by;  // the claims and assumptions cited
};

struct ExpandOptions {
  std::string target;  // "" or the vector p of `towards matrix_of p`: bring the vector part to (M) p
};

/// The steps from e (steps[0], rule empty) to its expanded form. `file` and `program` are the
/// file the expression is read in (names, declared values, claims, assumptions).
std::vector<Step> expand_steps(const syntax::File& file, const sema::Program& program, const syntax::Expr& e,
                               const ExpandOptions& options);

/// The vector-algebra normal form of a scalar or vector expression on abstract vectors, like
/// terms combined, printed (for the rule tests): cross(a, a) -> 0, cross(a, cross(b, c)) ->
/// dot(a, c)*b - dot(a, b)*c (kept as a x (b x p) towards a target p).
std::string normal_form(const syntax::File& file, const sema::Program& program, const syntax::Expr& e,
                        const ExpandOptions& options);

/// `derivation NAME "title":` … `end`, one step per line with `# rule` comments.
std::string format_block(const std::vector<Step>& steps, const std::string& name, const std::string& title);

/// Parses one expression of the file language (errors: ExpandError with the rendered diagnostics).
syntax::ExprPtr parse_expression(const std::string& text);

struct Request {
  std::string expr;    // the expression to expand
  std::string target;  // "" or the vector of matrix_of
  std::string name;    // the block's name; "" picks one that is free ("expansion", "expansion2", ...)
  std::string title;
  std::string version;  // derivcheck's, for the LaTeX header comment
};

struct Outcome {
  std::string name;        // the block's name
  std::string block;       // its text, to paste after the file's declarations
  check::FileResult checked;  // the file with the block appended, checked
  std::size_t block_index = 0;  // the generated block's verdicts: checked.blocks[block_index]
  bool proved = false;     // every generated step was proved
  std::string latex;       // the block's LaTeX fragment, in the file's notation

  const check::BlockResult& result() const { return checked.blocks.at(block_index); }
};

/// Checks the file, expands the request in it, appends the block and checks the combined text.
/// ExpandError when the file has errors or the expression cannot be expanded.
Outcome expand_in_file(const std::string& path, const std::string& text, const Request& request,
                       const check::CheckOptions& options);

}  // namespace dc::expand
