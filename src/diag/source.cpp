#include "diag/source.h"

#include <algorithm>

namespace dc::diag {

std::size_t utf8_char_length(std::string_view s, std::size_t i) {
  const unsigned char ch = static_cast<unsigned char>(s[i]);
  const std::size_t n = ch < 0x80 ? 1 : (ch >= 0xC2 && ch < 0xE0) ? 2 : (ch >= 0xE0 && ch < 0xF0) ? 3 : (ch >= 0xF0 && ch < 0xF5) ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 1;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 1;
  return n;
}

SourceFile::SourceFile(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {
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
  for (std::size_t i = line_starts_[line - 1]; i < offset; ++column) i += utf8_char_length(text_, i);
  return {line, column};
}

std::string_view SourceFile::line_text(unsigned line) const {
  if (line == 0 || line > line_starts_.size()) return {};
  const std::uint32_t b = line_starts_[line - 1];
  std::uint32_t e = line < line_starts_.size() ? line_starts_[line] - 1 : std::uint32_t(text_.size());
  if (e > b && text_[e - 1] == '\r') --e;
  return std::string_view(text_).substr(b, e - b);
}

}  // namespace dc::diag
