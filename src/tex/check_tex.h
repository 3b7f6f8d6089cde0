#pragma once
// derivcheck tex: the equations of a LaTeX source, checked where they stand. The displays are
// transcribed into the derivation language (the header's declarations, then one derivation per
// display, each step read from the TeX), checked like any .deriv file, and every location is
// mapped back to the .tex file, so verdicts and errors point at the slide's own lines.
#include <string>

#include "check/options.h"
#include "check/result.h"

namespace dc::tex {

/// The header's declarations, when the .tex file has no `% derivcheck:` lines of its own: a
/// sidecar file in the derivation language (slides.deriv next to slides.tex), one statement
/// per line.
struct Sidecar {
  std::string path, text;
};

check::FileResult check_tex_source(const std::string& path, const std::string& text,
                                   const check::CheckOptions& options,
                                   const Sidecar* sidecar = nullptr);

/// Reads the file (E501 if it cannot be read) and checks it; slides.deriv next to slides.tex is
/// its header if slides.tex has none.
check::FileResult check_tex_file(const std::string& path, const check::CheckOptions& options);

}  // namespace dc::tex
