#include "report/latex/escape.h"

#include <cstdint>
#include <iterator>
#include <map>
#include <utility>

namespace dc::report::latex {

namespace {

// Characters outside Latin-1 that titles on slides use, as text-mode LaTeX that needs no package.
constexpr std::pair<std::uint32_t, std::string_view> kSymbols[] = {
    {0x00D7, "\\ensuremath{\\times}"},
    {0x00F7, "\\ensuremath{\\div}"},
    {0x00B0, "\\ensuremath{^\\circ}"},
    {0x00B1, "\\ensuremath{\\pm}"},
    {0x00B7, "\\ensuremath{\\cdot}"},
    {0x00AC, "\\ensuremath{\\neg}"},
    {0x00A0, "~"},
    {0x00AB, "<<"},
    {0x00BB, ">>"},
    {0x2013, "--"},
    {0x2014, "---"},
    {0x2018, "`"},
    {0x2019, "'"},
    {0x201C, "``"},
    {0x201D, "''"},
    {0x2026, "\\ldots{}"},
    {0x2212, "\\ensuremath{-}"},
    {0x2260, "\\ensuremath{\\neq}"},
    {0x2264, "\\ensuremath{\\leq}"},
    {0x2265, "\\ensuremath{\\geq}"},
    {0x2248, "\\ensuremath{\\approx}"},
    {0x2192, "\\ensuremath{\\rightarrow}"},
    {0x21D2, "\\ensuremath{\\Rightarrow}"},
    {0x2190, "\\ensuremath{\\leftarrow}"},
    {0x2194, "\\ensuremath{\\leftrightarrow}"},
    {0x221E, "\\ensuremath{\\infty}"},
    {0x2218, "\\ensuremath{\\circ}"},
    {0x2202, "\\ensuremath{\\partial}"},
    {0x2207, "\\ensuremath{\\nabla}"},
    {0x2208, "\\ensuremath{\\in}"},
    {0x221A, "\\ensuremath{\\surd}"},
    {0x2225, "\\ensuremath{\\parallel}"},
    {0x22A5, "\\ensuremath{\\perp}"},
    {0x2713, "\\ensuremath{\\checkmark}"},
    {0x2717, "\\ensuremath{\\times}"},
    // Greek
    {0x03B1, "\\ensuremath{\\alpha}"},
    {0x03B2, "\\ensuremath{\\beta}"},
    {0x03B3, "\\ensuremath{\\gamma}"},
    {0x03B4, "\\ensuremath{\\delta}"},
    {0x03B5, "\\ensuremath{\\varepsilon}"},
    {0x03B6, "\\ensuremath{\\zeta}"},
    {0x03B7, "\\ensuremath{\\eta}"},
    {0x03B8, "\\ensuremath{\\theta}"},
    {0x03B9, "\\ensuremath{\\iota}"},
    {0x03BA, "\\ensuremath{\\kappa}"},
    {0x03BB, "\\ensuremath{\\lambda}"},
    {0x03BC, "\\ensuremath{\\mu}"},
    {0x03BD, "\\ensuremath{\\nu}"},
    {0x03BE, "\\ensuremath{\\xi}"},
    {0x03C0, "\\ensuremath{\\pi}"},
    {0x03C1, "\\ensuremath{\\rho}"},
    {0x03C3, "\\ensuremath{\\sigma}"},
    {0x03C4, "\\ensuremath{\\tau}"},
    {0x03C5, "\\ensuremath{\\upsilon}"},
    {0x03C6, "\\ensuremath{\\varphi}"},
    {0x03C7, "\\ensuremath{\\chi}"},
    {0x03C8, "\\ensuremath{\\psi}"},
    {0x03C9, "\\ensuremath{\\omega}"},
    {0x0393, "\\ensuremath{\\Gamma}"},
    {0x0394, "\\ensuremath{\\Delta}"},
    {0x0398, "\\ensuremath{\\Theta}"},
    {0x039B, "\\ensuremath{\\Lambda}"},
    {0x039E, "\\ensuremath{\\Xi}"},
    {0x03A0, "\\ensuremath{\\Pi}"},
    {0x03A3, "\\ensuremath{\\Sigma}"},
    {0x03A6, "\\ensuremath{\\Phi}"},
    {0x03A8, "\\ensuremath{\\Psi}"},
    {0x03A9, "\\ensuremath{\\Omega}"},
    {0x03D5, "\\ensuremath{\\phi}"},
};

const std::map<std::uint32_t, std::string_view>& symbol_table() {
  static const std::map<std::uint32_t, std::string_view> t(std::begin(kSymbols),
                                                           std::end(kSymbols));
  return t;
}

// Decodes one UTF-8 sequence at s[i]; returns its length (0: invalid).
std::size_t decode(std::string_view s, std::size_t i, std::uint32_t& cp) {
  const auto c = static_cast<unsigned char>(s[i]);
  std::size_t n = c >= 0xF0 && c < 0xF8 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  cp = n == 2 ? (c & 0x1Fu) : n == 3 ? (c & 0x0Fu) : (c & 0x07u);
  for (std::size_t k = 1; k < n; ++k) {
    const auto d = static_cast<unsigned char>(s[i + k]);
    if ((d & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (d & 0x3Fu);
  }
  return n;
}

}  // namespace

std::string escape_text(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x80) {
      switch (c) {
        case '\\': out += "\\textbackslash{}"; break;
        case '{': out += "\\{"; break;
        case '}': out += "\\}"; break;
        case '$': out += "\\$"; break;
        case '&': out += "\\&"; break;
        case '#': out += "\\#"; break;
        case '%': out += "\\%"; break;
        case '_': out += "\\_"; break;
        case '^': out += "\\textasciicircum{}"; break;
        case '~': out += "\\textasciitilde{}"; break;
        case '<': out += "\\textless{}"; break;
        case '>': out += "\\textgreater{}"; break;
        case '|': out += "\\textbar{}"; break;
        case '"': out += "''"; break;
        case '-':
          out += i + 1 < s.size() && s[i + 1] == '-' ? "-{}" : "-";
          break;  // -- is not an en dash: --width
        default:
          if (u < 0x20 || u == 0x7f)
            out += ' ';
          else
            out += c;
      }
      continue;
    }
    std::uint32_t cp = 0;
    const std::size_t n = decode(s, i, cp);
    if (n == 0) {  // invalid UTF-8: skip the byte
      out += '?';
      continue;
    }
    if (auto it = symbol_table().find(cp); it != symbol_table().end())
      out += it->second;
    else if (cp >= 0xC0 && cp <= 0xFF)
      out += s.substr(i, n);  // Latin-1 letters: pdflatex reads UTF-8
    else
      out += '?';
    i += n - 1;
  }
  return out;
}

std::string comment_text(std::string_view s) {
  std::string out;
  for (char c : s) out += (c == '\n' || c == '\r') ? ' ' : c;
  return out;
}

}  // namespace dc::report::latex
