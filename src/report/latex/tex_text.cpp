#include "report/latex/tex_text.h"

namespace dc::report::latex {

namespace {
bool letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
}  // namespace

std::string juxtapose(std::string_view a, std::string_view b) {
  std::string out(a);
  if (a.empty() || b.empty() || !letter(b.front()) || !letter(a.back())) return out += b;
  std::size_t i = a.size();
  while (i > 0 && letter(a[i - 1])) --i;
  // a control word ends a: "\lambda" (an escaped backslash "\\" before it does not count)
  std::size_t slashes = 0;
  for (std::size_t k = i; k > 0 && a[k - 1] == '\\'; --k) ++slashes;
  if (slashes % 2 == 1) out += ' ';
  return out += b;
}

bool is_tall(std::string_view x) {
  return x.find("\\frac") != std::string_view::npos || x.find("\\begin") != std::string_view::npos;
}

std::string parens(std::string_view x) {
  if (is_tall(x)) return "\\left(" + std::string(x) + "\\right)";
  return "(" + std::string(x) + ")";
}

std::string bars(std::string_view x) {
  if (is_tall(x)) return "\\left|" + std::string(x) + "\\right|";
  return "|" + std::string(x) + "|";
}

bool has_top_level(std::string_view x, char c) {
  int depth = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] == '\\') {
      ++i;
      continue;
    }
    if (x[i] == '{')
      ++depth;
    else if (x[i] == '}')
      --depth;
    else if (x[i] == c && depth == 0)
      return true;
  }
  return false;
}

}  // namespace dc::report::latex
