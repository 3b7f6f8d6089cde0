#include "diag/source.h"

#include <algorithm>

namespace dc::diag {

std::size_t utf8_char_length(std::string_view s, std::size_t i) {
  const unsigned char ch = static_cast<unsigned char>(s[i]);
  const std::size_t n = ch < 0x80                   ? 1
                        : (ch >= 0xC2 && ch < 0xE0) ? 2
                        : (ch >= 0xE0 && ch < 0xF0) ? 3
                        : (ch >= 0xF0 && ch < 0xF5) ? 4
                                                    : 0;
  if (n == 0 || i + n > s.size()) return 1;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 1;
  return n;
}

namespace {

// Length of the well-formed sequence at s[i] (Unicode's table 3-7), or 0.
std::size_t well_formed_length(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) {
    return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0u;
  };
  const unsigned b0 = byte(0);
  if (b0 < 0x80) return 1;
  // the range of the second byte depends on the first; later bytes are always 80..BF
  unsigned lo = 0x80, hi = 0xBF;
  std::size_t n = 0;
  if (b0 >= 0xC2 && b0 <= 0xDF)
    n = 2;
  else if (b0 == 0xE0)
    n = 3, lo = 0xA0;  // no overlong 3-byte forms
  else if (b0 == 0xED)
    n = 3, hi = 0x9F;  // no surrogates
  else if (b0 >= 0xE1 && b0 <= 0xEF)
    n = 3;
  else if (b0 == 0xF0)
    n = 4, lo = 0x90;  // no overlong 4-byte forms
  else if (b0 == 0xF4)
    n = 4, hi = 0x8F;  // nothing above U+10FFFF
  else if (b0 >= 0xF1 && b0 <= 0xF3)
    n = 4;
  else
    return 0;
  if (byte(1) < lo || byte(1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(k) < 0x80 || byte(k) > 0xBF) return 0;
  return n;
}

}  // namespace

std::size_t first_invalid_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = well_formed_length(s, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

SourceFile::SourceFile(std::string path, std::string text)
    : path_(std::move(path)), text_(std::move(text)) {
  line_starts_.push_back(0);
  for (std::uint32_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
}

std::string_view SourceFile::slice(Span s) const {
  const std::uint32_t b = std::min<std::uint32_t>(s.begin, std::uint32_t(text_.size()));
  const std::uint32_t e = std::min<std::uint32_t>(std::max(s.end, b), std::uint32_t(text_.size()));
  return std::string_view(text_).substr(b, e - b);
}

Location SourceFile::location(std::uint32_t offset) const {
  offset = std::min<std::uint32_t>(offset, std::uint32_t(text_.size()));
  const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const unsigned line = unsigned(it - line_starts_.begin());
  unsigned column = 1;
  for (std::size_t i = line_starts_[line - 1]; i < offset; ++column)
    i += utf8_char_length(text_, i);
  return {line, column};
}

std::string_view SourceFile::line_text(unsigned line) const {
  if (line == 0 || line > line_starts_.size()) return {};
  const std::uint32_t b = line_starts_[line - 1];
  std::uint32_t e =
      line < line_starts_.size() ? line_starts_[line] - 1 : std::uint32_t(text_.size());
  if (e > b && text_[e - 1] == '\r') --e;
  return std::string_view(text_).substr(b, e - b);
}

}  // namespace dc::diag
