#pragma once
// Hints for the mistakes people make when they copy a formula from a slide into the language:
// what to write instead. Each returns the notes for one diagnostic ("" / empty: no hint). The
// lexer, parser and type checker ask here, so that the advice is in one table
// (tests/golden/errors/hints.tsv tests every entry through the binary).
#include <string>
#include <string_view>
#include <vector>

namespace dc::diag {

/// For a character the language does not have (one UTF-8 character): a Greek letter (`θ` ->
/// "write theta"), a mathematical sign (`≠`, `≤`, `√`, `∥`, `ᵀ`, ...), a quote mark.
std::string character_hint(std::string_view character);

/// For an unknown name or function: `I` -> "the identity is I3", `transpose` -> "x^T", ...
/// Empty if there is no specific advice (the caller may still suggest a similar name).
std::string unknown_name_hint(std::string_view name);

/// The token before and the token found, for a syntax error "expected WHAT, found ...":
/// `S(n)x` (an expression followed by a name, at the end of a step) -> "add '*'", `x^T y` ->
/// "dot(x, y)", `x**2` -> "x^2", `==` -> one '='. Kinds are "name", "number", "(" or the
/// token's text.
struct TokenView {
  std::string_view kind, text;
};
std::vector<std::string> syntax_hints(std::string_view expected, TokenView before2,
                                      TokenView before, TokenView found);

}  // namespace dc::diag
