#pragma once
// A source file held in memory, and spans into it. Every AST node carries a span so that every
// diagnostic and every report line can point at the text the author wrote.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace dc::diag {

struct Span {
  std::uint32_t begin = 0, end = 0;  // byte offsets, end exclusive
  Span to(Span other) const { return {begin, other.end > end ? other.end : end}; }
};

struct Location {
  unsigned line = 1, column = 1;  // 1-based; columns count characters (UTF-8 code points)
};

/// Length of the character at s[i]: a valid UTF-8 sequence, or 1 for a byte that is not part of
/// one. Columns, carets and the lexer all step through text with this, so they agree.
std::size_t utf8_char_length(std::string_view s, std::size_t i);

/// Offset of the first byte of `s` that is not part of well-formed UTF-8 (RFC 3629: no overlong
/// forms, no surrogates, nothing above U+10FFFF), or std::string_view::npos if it is all UTF-8.
/// Stricter than utf8_char_length, which only has to step through text consistently.
std::size_t first_invalid_utf8(std::string_view s);

class SourceFile {
 public:
  SourceFile(std::string path, std::string text);

  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }
  std::string_view slice(Span s) const;
  Location location(std::uint32_t offset) const;
  /// The full text of a 1-based line, without its newline.
  std::string_view line_text(unsigned line) const;

 private:
  std::string path_, text_;
  std::vector<std::uint32_t> line_starts_;
};

}  // namespace dc::diag
