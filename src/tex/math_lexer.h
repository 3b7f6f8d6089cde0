#pragma once
// The tokens of TeX math as slides write it: commands (\frac, \mathbf, \,), single letters,
// numbers, braces and one-character symbols, each with its byte offset in the math text.
// Sizing commands (\left, \bigl, ...) are dropped here: they never change what an expression
// means, and the reader then sees `\left(` as `(`.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace dc::tex {

struct MathToken {
  enum class Kind { command, letter, number, symbol, end };
  Kind kind = Kind::end;
  std::string text;          // "\frac", "q", "12", "(", "{", "−" (a UTF-8 character)
  std::uint32_t offset = 0;  // in the math text
  bool spaced = false;       // an explicit space (\, \; \quad ...) stands before it
  bool is(std::string_view t) const { return kind != Kind::end && text == t; }
};

/// The tokens of `math`, ending with one Kind::end token at its size. Spaces and `~` are
/// dropped; `%` comments must have been removed by the caller.
std::vector<MathToken> lex_math(std::string_view math);

}  // namespace dc::tex
