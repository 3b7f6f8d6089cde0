#include "report/latex/tex_width.h"

#include <algorithm>
#include <string>
#include <vector>

namespace dc::report::latex {

namespace {

// Glyph and spacing widths in em (Computer Modern, roughly): a binary operator carries a
// medium space on each side, a relation a thick one.
constexpr double kLetter = 0.52, kCapital = 0.75, kDigit = 0.5, kDelimiter = 0.39;
constexpr double kBinary = 0.78 + 0.44, kRelation = 0.78 + 0.56, kComma = 0.28 + 0.17;
constexpr double kScript = 0.7;  // scriptstyle relative to the text

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

class Scanner {
 public:
  explicit Scanner(std::string_view s) : s_(s) {}

  // the width of everything up to the end (or a closing brace at depth 0, which is consumed)
  double sequence() {
    double w = 0;
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '}') {
        ++i_;
        return w;
      }
      w += item();
    }
    return w;
  }

 private:
  double item() {
    const char c = s_[i_];
    if (c == '{') {
      ++i_;
      return sequence();
    }
    if (c == '\\') return control();
    ++i_;
    if (c == '^' || c == '_') return kScript * argument();
    if (c == ' ' || c == '&' || c == '\x01') return 0;
    if (c == '+' || c == '-') return kBinary;
    if (c == '=' || c == '<' || c == '>') return kRelation;
    if (c == ',' || c == ';') return kComma;
    if (c == '(' || c == ')' || c == '[' || c == ']' || c == '|') return kDelimiter;
    if (c >= '0' && c <= '9') return kDigit;
    if (c >= 'A' && c <= 'Z') return kCapital;
    if (is_letter(c)) return kLetter;
    if (static_cast<unsigned char>(c) >= 0x80)
      return (static_cast<unsigned char>(c) & 0xC0) == 0x80 ? 0 : kCapital;
    return kLetter;
  }

  // one argument: a braced group or a single token
  double argument() {
    while (i_ < s_.size() && s_[i_] == ' ') ++i_;
    if (i_ >= s_.size()) return 0;
    if (s_[i_] == '{') {
      ++i_;
      return sequence();
    }
    return item();
  }

  std::string word() {
    std::size_t b = ++i_;  // after the backslash
    if (i_ < s_.size() && !is_letter(s_[i_])) return std::string(1, s_[i_++]);
    while (i_ < s_.size() && is_letter(s_[i_])) ++i_;
    return std::string(s_.substr(b, i_ - b));
  }

  double control() {
    const std::string w = word();
    if (w == "frac" || w == "dfrac" || w == "tfrac") {
      const double n = argument(), d = argument();
      return std::max(n, d) * (w == "tfrac" ? kScript : 1.0) + 0.3;
    }
    if (w == "sqrt") return argument() + 0.9;
    if (w == "overset" || w == "underset" || w == "stackrel") {
      const double over = kScript * argument(), base = argument();
      return std::max(over, base) + 0.56;
    }
    if (w == "begin") return environment();
    if (w == "left" || w == "right" || w == "bigl" || w == "bigr" || w == "Bigl" || w == "Bigr" ||
        w == "big" || w == "Big") {
      const double d = i_ < s_.size() && s_[i_] == '.' ? (++i_, 0.0) : item();
      return d + 0.1;
    }
    if (w == "mathbf" || w == "boldsymbol" || w == "mathsf" || w == "mathrm" || w == "mathit" ||
        w == "mathbb" || w == "mathcal" || w == "overline" || w == "bar" || w == "hat" ||
        w == "tilde" || w == "vec" || w == "widehat" || w == "widetilde" || w == "text" ||
        w == "textrm" || w == "mathstrut")
      return argument() * (w == "mathbf" || w == "boldsymbol" ? 1.1 : 1.0);
    if (w == "operatorname") return argument() + 0.17;
    if (w == "quad") return 1;
    if (w == "qquad") return 2;
    if (w == ",") return 0.17;
    if (w == ":" || w == ">") return 0.22;
    if (w == ";") return 0.28;
    if (w == "!") return -0.17;
    if (w == "\\") return 0;  // a line break inside a cell: the caller measures lines
    if (w == "cdot" || w == "times" || w == "pm" || w == "mp") return kBinary;
    if (w == "neq" || w == "leq" || w == "geq" || w == "approx" || w == "equiv" || w == "mapsto" ||
        w == "to")
      return kRelation;
    if (w == "sin" || w == "cos" || w == "tan" || w == "det" || w == "exp" || w == "log")
      return 1.3 + 0.17;
    if (w == "top" || w == "prime" || w == "partial" || w == "ldots" || w == "cdots")
      return w.size() > 5 ? 1.2 : 0.7;
    if (w == "checkmark") return 0.9;
    return 0.6;  // a Greek letter or another symbol
  }

  // \begin{name} ... \end{name}: a matrix is as wide as its widest cells per column
  double environment() {
    const std::size_t name_begin = i_;
    argument();
    const std::string_view name = s_.substr(name_begin, i_ - name_begin);
    const std::string end = "\\end" + std::string(name);
    const std::size_t close = s_.find(end, i_);
    const std::string_view body =
        s_.substr(i_, close == std::string_view::npos ? s_.size() - i_ : close - i_);
    i_ = close == std::string_view::npos ? s_.size() : close + end.size();
    std::vector<double> columns;
    std::size_t row_begin = 0;
    while (row_begin <= body.size()) {
      std::size_t row_end = body.find("\\\\", row_begin);
      if (row_end == std::string_view::npos) row_end = body.size();
      std::size_t cell_begin = row_begin, col = 0;
      while (true) {
        std::size_t cell_end = body.find('&', cell_begin);
        if (cell_end == std::string_view::npos || cell_end > row_end) cell_end = row_end;
        const double w = tex_width_em(body.substr(cell_begin, cell_end - cell_begin));
        if (columns.size() <= col) columns.push_back(0);
        columns[col] = std::max(columns[col], w);
        ++col;
        if (cell_end == row_end) break;
        cell_begin = cell_end + 1;
      }
      row_begin = row_end + 2;
    }
    const bool small = name.find("small") != std::string_view::npos;
    double w = 0;
    for (double c : columns) w += c * (small ? kScript : 1.0);
    return w + (columns.empty() ? 0 : double(columns.size() - 1)) * (small ? 0.33 : 1.0) + 0.8;
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

}  // namespace

double tex_width_em(std::string_view tex) { return Scanner(tex).sequence(); }

}  // namespace dc::report::latex
