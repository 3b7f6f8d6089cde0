#include "diag/source.h"

#include <algorithm>

namespace dc::diag {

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
  for (std::uint32_t i = line_starts_[line - 1]; i < offset; ++i)
    if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) ++column;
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
