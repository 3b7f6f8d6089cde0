#include "tex/math_lexer.h"

#include <array>
#include <cctype>

#include "diag/source.h"

namespace dc::tex {

namespace {

bool is_letter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// \left( and \bigl( mean (: the size is presentation. \left. is an invisible delimiter.
bool is_sizing(std::string_view command) {
  static constexpr std::array<std::string_view, 18> sizing{
      "\\left",  "\\right", "\\middle", "\\big",  "\\Big",  "\\bigg",
      "\\Bigg",  "\\bigl",  "\\bigr",   "\\Bigl", "\\Bigr", "\\biggl",
      "\\biggr", "\\Biggl", "\\Biggr",  "\\bigm", "\\Bigm", "\\biggm"};
  for (auto s : sizing)
    if (s == command) return true;
  return false;
}

}  // namespace

std::vector<MathToken> lex_math(std::string_view s) {
  std::vector<MathToken> out;
  std::size_t i = 0;
  bool after_sizing = false;
  while (i < s.size()) {
    const char c = s[i];
    const auto at = static_cast<std::uint32_t>(i);
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '~') {
      ++i;
      continue;
    }
    if (c == '\\') {
      std::size_t j = i + 1;
      if (j < s.size() && is_letter(s[j]))
        while (j < s.size() && is_letter(s[j])) ++j;
      else if (j < s.size())
        j += diag::utf8_char_length(s, j);
      std::string command(s.substr(i, j - i));
      if (command.size() == 2 && (command[1] == '\n' || command[1] == '\t' || command[1] == '\r'))
        command = "\\ ";
      i = j;
      if (is_sizing(command)) {
        after_sizing = true;
        continue;
      }
      after_sizing = false;
      out.push_back({MathToken::Kind::command, std::move(command), at});
      continue;
    }
    if (after_sizing && c == '.') {  // \left. and \right.
      after_sizing = false;
      ++i;
      continue;
    }
    after_sizing = false;
    if (is_letter(c)) {
      out.push_back({MathToken::Kind::letter, std::string(1, c), at});
      ++i;
    } else if (is_digit(c)) {
      std::size_t j = i;
      while (j < s.size() && is_digit(s[j])) ++j;
      if (j + 1 < s.size() && s[j] == '.' && is_digit(s[j + 1])) {
        ++j;
        while (j < s.size() && is_digit(s[j])) ++j;
      }
      out.push_back({MathToken::Kind::number, std::string(s.substr(i, j - i)), at});
      i = j;
    } else {
      const std::size_t n = diag::utf8_char_length(s, i);
      out.push_back({MathToken::Kind::symbol, std::string(s.substr(i, n)), at});
      i += n;
    }
  }
  out.push_back({MathToken::Kind::end, "", static_cast<std::uint32_t>(s.size())});
  return out;
}

}  // namespace dc::tex
