#pragma once
// The lines of an aligned display for one step: `lhs &= rhs`, continued on lines of their own
// (`&\quad + ...`) where the author wrote \\ and, given a width, wherever the right side would
// run past it, at a top-level + or -.
#include <string>
#include <vector>

namespace dc::report::latex {

struct StepText {
  std::string lhs;       // the start of the chain (first step only), else empty
  std::string relation;  // "=", "\overset{*}{=}", ...
  std::string rhs;       // may hold kAuthorBreak marks (tex_expr.h)
};

/// The align rows for the step, without the trailing \\. width_em <= 0: only the author's breaks.
std::vector<std::string> step_lines(const StepText& step, double width_em);

/// The font size switch that makes the rows of an aligned display fit width_em: "" (they fit
/// as they are, or width_em <= 0), "\\small", "\\footnotesize" or "\\scriptsize" (the smallest
/// size used; a matrix cannot be broken, only made smaller).
std::string fitting_size(const std::vector<std::string>& rows, double width_em);

/// A chain of steps laid out for width_em: its align rows and the font size they need.
struct ChainLayout {
  std::vector<std::string> rows;
  std::string size;  // "" or a size switch (fitting_size)
};

/// The rows of every step (step_lines), or, when that would need a size below \small, the
/// start on a line of its own with the steps under it (`&lhs \\ &\qquad = rhs`), whichever
/// is set larger.
ChainLayout lay_out_chain(const std::vector<StepText>& steps, double width_em);

/// The pieces of tex between its top-level " + " and " - " (outside every brace, bracket,
/// parenthesis and environment), each but the first starting with its operator.
std::vector<std::string> top_level_terms(const std::string& tex);

}  // namespace dc::report::latex
