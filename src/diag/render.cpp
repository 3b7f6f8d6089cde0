#include "diag/render.h"

#include <algorithm>

namespace dc::diag {

namespace {

// Source lines are shown as they are, except that bytes which would garble a terminal (control
// characters, invalid UTF-8 lead bytes) are shown as '?'. Long lines are cut around the caret.
std::string printable(std::string_view line) {
  std::string out;
  for (std::size_t i = 0; i < line.size();) {
    const std::size_t n = utf8_char_length(line, i);
    const unsigned char ch = static_cast<unsigned char>(line[i]);
    if (n == 1 && ch >= 0x80)
      out += '?';  // not valid UTF-8: one '?' per character, as columns count
    else if (ch == '\t')
      out += ' ';
    else if (ch < 0x20 || ch == 0x7f)
      out += '?';
    else
      out.append(line.substr(i, n));
    i += n;
  }
  return out;
}

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::error: return "error";
    case Severity::warning: return "warning";
    case Severity::note: return "note";
  }
  return "error";
}

}  // namespace

std::string position(const SourceFile& file, Span span) {
  const auto loc = file.location(span.begin);
  return file.path() + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column);
}

std::string render(const Diagnostic& d, const SourceFile& file, bool color) {
  const char* bold = color ? "\033[1m" : "";
  const char* red = color ? (d.severity == Severity::error ? "\033[1;31m" : "\033[1;35m") : "";
  const char* green = color ? "\033[1;32m" : "";
  const char* reset = color ? "\033[0m" : "";
  std::string out = std::string(bold) + position(file, d.span) + ": " + reset + red +
                    severity_name(d.severity) + ": " + reset + bold + d.message + reset;
  const auto code = code_name(d.code);
  if (!code.empty()) out += " [" + std::string(code) + "]";
  out += "\n";

  const auto begin = file.location(d.span.begin);
  const auto end = file.location(std::max(d.span.end, d.span.begin + 1));
  std::string text = printable(file.line_text(begin.line));
  // columns are code points; the caret line is built from the same prefix so it lines up
  unsigned col = begin.column - 1;
  unsigned width =
      (end.line == begin.line && end.column > begin.column) ? end.column - begin.column : 1;
  constexpr unsigned max_shown = 160;
  std::string prefix;
  if (text.size() > max_shown) {  // show a window around the culprit
    std::size_t byte = 0;
    for (unsigned c = 0; byte < text.size() && c < (col > 40 ? col - 40 : 0); ++c)
      byte += utf8_char_length(text, byte);
    const unsigned skipped = col > 40 ? col - 40 : 0;
    text = text.substr(byte);
    std::size_t keep = 0;
    for (unsigned c = 0; keep < text.size() && c < max_shown; ++c)
      keep += utf8_char_length(text, keep);
    text = (skipped ? "..." : "") + text.substr(0, keep) + "...";
    col = col - skipped + (skipped ? 3 : 0);
    width = std::min(width, max_shown);
  }
  const std::string num = std::to_string(begin.line);
  const std::string gutter(num.size(), ' ');
  out += " " + num + " | " + text + "\n";
  out += " " + gutter + " | " + std::string(col, ' ') + green + "^" +
         std::string(width > 1 ? width - 1 : 0, '~') + reset + "\n";
  for (const auto& n : d.notes) out += std::string(bold) + "note: " + reset + n + "\n";
  return out;
}

}  // namespace dc::diag
