#pragma once
// Escaping of user text (titles, messages, paths) for LaTeX. Titles are text, not TeX: every
// special character is printed as itself, so no title can inject a command. Raw TeX (notation
// strings, emit titles) is validated instead, in sema/raw_tex.h.
#include <string>
#include <string_view>

namespace dc::report::latex {

/// Text-mode LaTeX for a UTF-8 string. ASCII specials are escaped; Latin-1 letters pass through
/// (pdflatex reads UTF-8); Greek letters and common symbols become commands; any other character
/// becomes '?' (so that the document still compiles with pdflatex); control characters a space.
std::string escape_text(std::string_view text);

/// A string safe inside a TeX comment line (no line breaks).
std::string comment_text(std::string_view text);

}  // namespace dc::report::latex
