#pragma once
// TeX math to the language's expression text: `2q\mathsf{S}_{\boldsymbol{q}}` becomes
// `2*q0*S(v)` in a file with `notation q0 "q"` and `notation v "\boldsymbol{q}"`. The reading is
// explicit (every product written, every grouping parenthesised), so that printing it beside
// the TeX shows a misreading at once; the type checker then decides what each `*` is
// (scalar, matrix, Hamilton). Where TeX allows two readings that differ (`\sin\theta x`), the
// reader refuses and shows both, never guessing.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "tex/math_lexer.h"
#include "tex/vocabulary.h"

namespace dc::tex {

/// Why a piece of math could not be read: where (offset in the math text), what, and hints.
struct ReadError : std::runtime_error {
  ReadError(std::uint32_t at, const std::string& what, std::vector<std::string> hints = {})
      : std::runtime_error(what), offset(at), notes(std::move(hints)) {}
  std::uint32_t offset;
  std::vector<std::string> notes;
};

/// The reading of a whole expression (throws ReadError).
std::string read_math(const std::string& math, const Vocabulary& vocabulary);

/// The same for tokens already lexed (their offsets are kept in a ReadError); the last token
/// must be Kind::end.
std::string read_math_tokens(const std::vector<MathToken>& tokens, const Vocabulary& vocabulary);

/// The canonical key of the atom the tokens hold, "" unless they are exactly one atom
/// (a letter, a command, a font command with its argument, each with an optional subscript).
std::string atom_key(const std::vector<MathToken>& tokens);

}  // namespace dc::tex
