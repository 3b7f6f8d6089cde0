#pragma once
// Validation of the raw TeX a derivation file may contain: `notation` strings and `emit`
// titles (and the LaTeX report's --mark). They are pasted into generated documents, and a
// course's CI may typeset files from students, so by default a string is accepted only if it
// parses as math built from an allowlist: letters, digits, operator characters, spaces,
// balanced braces, `^`, `_`, primes and the commands of tex_allowlist.h, each with the
// arguments it takes. Such a string cannot read or write a file, define a macro, change a
// catcode, loop, or break the math around it, and it compiles with pdflatex. Anything else is
// refused at its exact position (E213). Trusted sources may lift the allowlist (--unsafe-tex,
// TexTrust::trusted): only what would break the generated document is refused then.
//
// This lives in sema, not in the LaTeX report, because a bad notation is an error in the file
// for every subcommand (E213, with a caret inside the string), and layers only depend downward.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "diag/diagnostic.h"
#include "diag/source.h"

namespace dc::sema {

enum class TexTrust {
  untrusted,  // the default: the allowlist
  trusted,    // --unsafe-tex: any TeX whose braces balance, without % and control characters
};

struct RawTexProblem {
  std::size_t offset = 0, length = 1;  // bytes of the TeX string (an offset == size: at its end)
  std::string message;
  std::vector<std::string> notes;
};

/// The first problem of a raw TeX string, if any.
std::optional<RawTexProblem> check_raw_tex(std::string_view tex,
                                           TexTrust trust = TexTrust::untrusted);

/// Where a raw TeX string is in a source file: inside the value of the string token at
/// `token`, from byte `offset_in_value` of the value on (non-zero when the TeX is part of a
/// string, such as a `$...$` segment of a title).
struct TexOrigin {
  const diag::SourceFile& source;
  diag::Span token;  // the string token, quotes included
  std::size_t offset_in_value = 0;
};

/// Validates `tex` and reports its first problem into `sink` as E213
/// "invalid WHAT: MESSAGE", with the span of the culprit's bytes inside the string token (so
/// that file:line:col and the caret point at them). True if `tex` is accepted.
bool validate_raw_tex(std::string_view tex, const TexOrigin& origin, std::string_view what,
                      TexTrust trust, diag::Sink& sink);

/// The source span of bytes [offset, offset + length) of a string token's value, undoing the
/// \" and \\ escapes, so a caret can point inside the string. An offset at the end of the
/// value is the closing quote.
diag::Span span_in_string(std::string_view token_text, diag::Span token_span, std::size_t offset,
                          std::size_t length);

}  // namespace dc::sema
