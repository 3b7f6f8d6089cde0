#pragma once
// TeX for presentation forms (check/form.h): the conditions and residuals the recogniser read
// back in the file's vocabulary, printed in the file's notation like the source expressions
// (docs/latex.md): |\mathbf{q}|^2 \neq 0, \boldsymbol{m} \cdot \boldsymbol{n} \neq -1,
// \frac{|\mathbf{q}|^2 - 1}{|\mathbf{q}|^2} I_3. Leaves (written-out polynomials) go through
// TexPoly.
#include <string>

#include "check/form.h"
#include "report/latex/tex_names.h"
#include "report/latex/tex_poly.h"

namespace dc::report::latex {

/// Past this many characters (of the condition's text in the file language) a condition is
/// elided in LaTeX, with a reference to the JSON report, which keeps it whole.
constexpr std::size_t kConditionWidth = 80;

/// A form whose leaves are resolved (check::resolve_leaves).
std::string tex_form(const check::Form& f, const TexNames& names, const TexPoly& poly);

/// Text (not math, so that it wraps in a table cell) that stands for a condition past
/// kConditionWidth: "a condition of 128 characters ($\neq 0$; whole in the JSON report)".
std::string elided_condition(const check::ShownCondition& c);

/// lhs \neq rhs or lhs \geq rhs (math); elided_condition() in \text past kConditionWidth.
/// Leaves are parsed here.
std::string tex_condition(const check::ShownCondition& c, const TexNames& names,
                          const TexPoly& poly);

}  // namespace dc::report::latex
