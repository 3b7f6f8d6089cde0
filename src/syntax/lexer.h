#pragma once
// The lexer: source text to tokens. Newlines are tokens (statements and derivation steps are
// line-based); the parser ignores them inside brackets. Comments run from '#' to the end of the
// line. Lexical errors go to the sink and yield an `invalid` token, so lexing never stops early.
#include <vector>

#include "diag/diagnostic.h"
#include "syntax/token.h"

namespace dc::syntax {

std::vector<Token> lex(const SourceFile& file, diag::Sink& sink);

/// The tokens of file's text in [begin, end), with spans in the whole file, ending in eof at
/// end: the math written inside a title string ("... $R_Q(q)$ ...").
std::vector<Token> lex_range(const SourceFile& file, std::size_t begin, std::size_t end,
                             diag::Sink& sink);

/// The contents of a string token with its escapes (\" and \\) resolved.
std::string string_value(std::string_view token_text);

}  // namespace dc::syntax
