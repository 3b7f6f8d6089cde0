#pragma once
// An inverse's condition as TeX in the author's notation: check/inverse_labels writes it as
// file-language text, det(M) != 0 with M as the source wrote it (det(I3 - S(a)) != 0), while
// its form stays the polynomial the determinant expands to. The text is parsed back here and
// printed like a source expression: \det(I_3 - S_{\boldsymbol{a}}) \neq 0. Presentation only.
#include <optional>
#include <string>

#include "check/form.h"
#include "report/latex/tex_names.h"

namespace dc::report::latex {

/// The TeX of a condition whose text is "det(...) != 0" (no other condition's text starts with
/// det(: the recogniser has no determinant form); nullopt for any other, or a text that does
/// not parse.
std::optional<std::string> tex_source_condition(const check::ShownCondition& c,
                                                const TexNames& names);

}  // namespace dc::report::latex
