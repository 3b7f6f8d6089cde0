#include "sema/raw_tex.h"

#include <algorithm>

namespace dc::sema {

namespace {

bool letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

const char* const kWhy =
    "notation strings and emit titles are pasted into the generated LaTeX; commands that read or write "
    "files or change how TeX reads its input are refused";

}  // namespace

const std::vector<std::string_view>& forbidden_control_words() {
  static const std::vector<std::string_view> words = {
      // the list: file input and output, catcodes
      "input", "include", "write", "openout", "read", "catcode", "immediate",
      // the other ways to the same: open/close/read streams, build a control sequence from
      // letters (\csname input\endcsname), re-read tokens with new catcodes, load packages
      "openin", "closein", "closeout", "readline", "includeonly", "endinput", "csname", "endcsname",
      "ifcsname", "scantokens", "everyeof", "special", "InputIfFileExists", "IfFileExists", "usepackage",
      "RequirePackage", "documentclass", "makeatletter", "makeatother", "ExplSyntaxOn", "ExplSyntaxOff",
      "directlua", "luaexec", "shipout", "output"};
  return words;
}

std::optional<RawTexProblem> check_raw_tex(std::string_view tex) {
  auto problem = [](std::size_t at, std::size_t len, std::string msg, std::vector<std::string> notes = {}) {
    return std::optional<RawTexProblem>(RawTexProblem{at, len, std::move(msg), std::move(notes)});
  };
  if (tex.find_first_not_of(" ") == std::string_view::npos)
    return problem(0, 1, "empty TeX string", {"write the TeX for the name, e.g. \"\\mathbf{q}\""});
  std::vector<std::size_t> open;  // offsets of unclosed '{'
  for (std::size_t i = 0; i < tex.size(); ++i) {
    const char c = tex[i];
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x80) {
      std::size_t n = 1;
      while (i + n < tex.size() && (static_cast<unsigned char>(tex[i + n]) & 0xC0) == 0x80) ++n;
      return problem(i, n, "non-ASCII character in TeX",
                     {"write it as a TeX command (\\alpha for the Greek letter, \\prime or ' for a prime), so the "
                      "document compiles with pdflatex"});
    }
    if (u < 0x20 || u == 0x7f) return problem(i, 1, "control character in TeX");
    if (c == '^' && i + 1 < tex.size() && tex[i + 1] == '^')
      return problem(i, 2, "'^^' escapes are not allowed in TeX strings", {kWhy});
    switch (c) {
      case '%': return problem(i, 1, "'%' would comment out the rest of the line", {"write \\% for a percent sign"});
      case '#': return problem(i, 1, "'#' is not allowed in TeX strings", {"write \\# for a hash sign"});
      case '$': return problem(i, 1, "'$' is not allowed in TeX strings", {"the string is already set in math mode"});
      case '&': return problem(i, 1, "'&' is not allowed in TeX strings", {"it would break the alignment of the derivation"});
      case '{': open.push_back(i); continue;
      case '}':
        if (open.empty()) return problem(i, 1, "unbalanced '}' in TeX");
        open.pop_back();
        continue;
      case '\\': break;
      default: continue;
    }
    // a control sequence
    if (i + 1 >= tex.size()) return problem(i, 1, "TeX string ends with a lone backslash");
    if (!letter(tex[i + 1])) {  // a control symbol: \, \{ \% ...
      if (tex[i + 1] == '\\') return problem(i, 2, "'\\\\' (a line break) is not allowed in TeX strings");
      if (static_cast<unsigned char>(tex[i + 1]) >= 0x80 || static_cast<unsigned char>(tex[i + 1]) < 0x20) continue;
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < tex.size() && letter(tex[j])) ++j;
    const std::string_view word = tex.substr(i + 1, j - i - 1);
    const auto& bad = forbidden_control_words();
    if (std::find(bad.begin(), bad.end(), word) != bad.end() || word.substr(0, 3) == "pdf")
      return problem(i, j - i, "'\\" + std::string(word) + "' is not allowed in TeX strings", {kWhy});
    i = j - 1;
  }
  if (!open.empty()) return problem(open.back(), 1, "unbalanced '{' in TeX");
  return std::nullopt;
}

diag::Span span_in_string(std::string_view token_text, diag::Span token_span, std::size_t offset,
                          std::size_t length) {
  // walk the token as lexer.cpp's string_value does, mapping value bytes to token bytes
  std::size_t value_pos = 0, begin = 1, end = token_text.size() > 1 ? token_text.size() - 1 : token_text.size();
  bool have_begin = false;
  for (std::size_t i = 1; i + 1 < token_text.size(); ++i) {
    const std::size_t at = i;
    if (token_text[i] == '\\' && i + 2 < token_text.size() && (token_text[i + 1] == '"' || token_text[i + 1] == '\\')) ++i;
    if (value_pos == offset && !have_begin) begin = at, have_begin = true;
    ++value_pos;
    if (value_pos == offset + length) {
      end = i + 1;
      break;
    }
  }
  if (!have_begin) return token_span;
  return {token_span.begin + static_cast<std::uint32_t>(begin), token_span.begin + static_cast<std::uint32_t>(end)};
}

}  // namespace dc::sema
