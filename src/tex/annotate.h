#pragma once
// derivcheck tex --annotate: the LaTeX source again, with each checked row of a display marked
// in its equation-number column (proved √, refuted ×, otherwise ?) and a footnote under each
// display that holds a step not proved, saying why (the counterexample). The copy compiles as
// the original does; nothing else in it changes.
#include <string>

#include "check/result.h"

namespace dc::tex {

/// The annotated source. `checked` is the result of check_tex_source on the same text.
std::string annotate(const std::string& text, const check::FileResult& checked);

}  // namespace dc::tex
