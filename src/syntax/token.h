#pragma once
#include <string_view>

#include "diag/source.h"

namespace dc::syntax {

using diag::SourceFile;
using diag::Span;

enum class Tok {
  eof,
  newline,
  ident,
  number,
  string,
  lparen,
  rparen,
  lbracket,
  rbracket,
  comma,
  colon,
  bar,
  equals,
  not_equals,
  greater,
  greater_equal,
  less,
  less_equal,
  plus,
  minus,
  star,
  slash,
  caret,
  line_break,  // \\ inside a step: the author's line break for LaTeX (it continues the step)
  invalid,
};

struct Token {
  Tok kind = Tok::eof;
  Span span;
  std::string_view text;  // the source text (for strings: including the quotes)
};

/// "')'", "a name", "end of line": the words diagnostics use for what was expected.
std::string_view describe(Tok t);

}  // namespace dc::syntax
