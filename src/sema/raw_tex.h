#pragma once
// Validation of the raw TeX a derivation file may contain: `notation` strings, `emit` titles
// and the LaTeX report's --mark. They are pasted into generated documents unchanged, so they
// must not be able to read or write files or change how TeX reads the rest of the document
// (\input, \write, \catcode, ^^ escapes, ...), and must not break the surrounding math (an
// unbalanced brace, a stray $, & or %). Everything else is the author's business.
//
// This lives in sema, not in the LaTeX report, because a bad notation is an error in the file
// (E213, with a caret) for every subcommand, and layers only depend downward.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "diag/source.h"

namespace dc::sema {

struct RawTexProblem {
  std::size_t offset = 0, length = 1;  // bytes of the (unescaped) string value
  std::string message;
  std::vector<std::string> notes;
};

/// The first problem with a raw TeX string, if any.
std::optional<RawTexProblem> check_raw_tex(std::string_view tex);

/// The control words refused in raw TeX (without the backslash); every word starting with
/// "pdf" (pdfTeX's primitives, which can read files) is refused too.
const std::vector<std::string_view>& forbidden_control_words();

/// The source span of bytes [offset, offset + length) of a string token's value, undoing the
/// \" and \\ escapes, so a caret can point inside the string.
diag::Span span_in_string(std::string_view token_text, diag::Span token_span, std::size_t offset,
                          std::size_t length);

}  // namespace dc::sema
