#pragma once
// An estimate of how wide a piece of math TeX comes out, in em of the surrounding font, for
// choosing where to break a long step. It knows the shapes derivcheck prints (fractions,
// scripts, matrices, fonts, accents, operators with their spacing) and guesses a glyph width
// for everything else; it never has to be exact, since the generated documents are compiled
// in the tests and checked for overfull boxes, but it must not underestimate by much.
#include <string_view>

namespace dc::report::latex {

/// The estimated width of math-mode TeX, in em.
double tex_width_em(std::string_view tex);

}  // namespace dc::report::latex
