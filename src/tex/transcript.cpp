#include "tex/transcript.h"

#include <algorithm>
#include <cctype>

#include "tex/math_reader.h"
#include "tex/vocabulary.h"

namespace dc::tex {

namespace {

unsigned line_at(const std::string& text, std::uint32_t offset) {
  return unsigned(1 + std::count(text.begin(),
                                 text.begin() + std::min<std::size_t>(offset, text.size()), '\n'));
}

// `macro \RQ{1} = R(#1)` or `macro \half = 1/2`: added to the vocabulary, or why not.
std::string add_macro(const std::string& statement, Vocabulary& v) {
  std::string s = statement.substr(6);
  const auto eq = s.find('=');
  if (s.empty() || s[0] != '\\' || eq == std::string::npos)
    return "expected: macro \\NAME{N} = EXPRESSION";
  std::string head = s.substr(0, eq);
  head.erase(head.find_last_not_of(" \t") + 1);
  Macro m;
  if (const auto brace = head.find('{'); brace != std::string::npos) {
    try {
      m.arity = unsigned(std::stoul(head.substr(brace + 1)));
    } catch (const std::exception&) {
      return "the number of arguments goes in braces: \\NAME{2}";
    }
    head = head.substr(0, brace);
  }
  if (m.arity > 9) return "a macro takes at most 9 arguments";
  m.body = s.substr(eq + 1);
  m.body.erase(0, m.body.find_first_not_of(" \t"));
  v.macros[head] = m;
  return "";
}

// A frame title as a block title: TeX commands and braces dropped (`Rules for \emph{pure}
// quaternions` reads "Rules for pure quaternions"), quotes and backslashes escaped, no math.
std::string quoted(const std::string& title) {
  std::string plain;
  for (std::size_t i = 0; i < title.size(); ++i) {
    const char c = title[i];
    if (c == '\\') {
      while (i + 1 < title.size() && std::isalpha(static_cast<unsigned char>(title[i + 1]))) ++i;
      continue;
    }
    if (c == '{' || c == '}' || c == '$' || c == '"') continue;
    plain += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
  }
  std::string out = "\"";
  bool space = false;
  for (char c : plain) {
    if (c == ' ') {
      space = out.size() > 1;
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += c;
  }
  return out + "\"";
}

class Writer {
 public:
  explicit Writer(Transcript& t) : t_(t) {}
  void line(const std::string& text, std::uint32_t origin, bool verbatim = false,
            std::vector<std::string> implied = {}, bool sidecar = false) {
    t_.text += text + "\n";
    t_.lines.push_back({origin, verbatim, std::move(implied), sidecar});
  }
  unsigned next_line() const { return unsigned(t_.lines.size() + 1); }

 private:
  Transcript& t_;
};

// The readings of a display's expressions, or the first ReadError.
std::vector<std::string> readings(const Display& d, const Vocabulary& v) {
  std::vector<std::string> out;
  for (const auto& e : d.expressions) out.push_back(read_math_tokens(e.tokens, v));
  return out;
}

// The names a star cites beyond those cited by name: every assumption of the header.
std::vector<std::string> implied_by_star(const Relation& r,
                                         const std::vector<std::string>& assumptions) {
  std::vector<std::string> implied;
  if (r.starred)
    for (const auto& a : assumptions)
      if (std::find(r.cited.begin(), r.cited.end(), a) == r.cited.end()) implied.push_back(a);
  return implied;
}

std::string citations(const Relation& r, const std::vector<std::string>& assumptions) {
  std::vector<std::string> names = r.cited;
  for (const auto& a : implied_by_star(r, assumptions)) names.push_back(a);
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : " by ") + names[i];
  return out;
}

// One relation: a claim, which later displays may cite by name; a chain: a derivation.
void write_display(Writer& w, const Display& d, const std::vector<std::string>& reading,
                   const std::vector<std::string>& assumptions, const std::string& text) {
  // the first equation of a display stands at the display; a later one at its own first line
  const std::uint32_t at = d.part == 0 ? d.begin : d.chain_begin;
  const unsigned line = line_at(text, at);
  const std::string title =
      d.frame_title.empty() ? "display at line " + std::to_string(line) : d.frame_title;
  const std::string name = d.name.empty() ? "display_L" + std::to_string(line) : d.name;
  const bool claim = d.relations.size() == 1;
  w.line(std::string(claim ? "claim " : "derivation ") + name + " " + quoted(title) + ":", at);
  if (d.expect_refuted) w.line("  expect refuted", at);
  if (claim) {
    w.line("  " + reading[0] + " = " + reading[1] + citations(d.relations[0], assumptions),
           d.relations[0].offset, false, implied_by_star(d.relations[0], assumptions));
  } else {
    w.line("    " + reading[0], d.expressions[0].offset);
    for (std::size_t k = 0; k < d.relations.size(); ++k)
      w.line("  = " + reading[k + 1] + citations(d.relations[k], assumptions),
             d.relations[k].offset, false, implied_by_star(d.relations[k], assumptions));
  }
  w.line("end", d.end);
}

void transcribe_display(Writer& w, Transcript& t, const std::vector<Display>& parts,
                        const Vocabulary& names, const std::vector<std::string>& assumptions,
                        const std::string& text) {
  const Display& d = parts.front();
  ++t.count.found;
  if (d.skipped) {
    ++t.count.skipped;
    return;
  }
  Unread problem{d.problem_offset, d.not_understood, {}};
  std::vector<std::vector<std::string>> read(parts.size());
  for (std::size_t k = 0; k < parts.size() && problem.why.empty(); ++k) {
    try {
      read[k] = readings(parts[k], names);
    } catch (const ReadError& e) {
      problem = {e.offset, e.what(), e.notes};
    }
  }
  if (!problem.why.empty()) {
    ++t.count.not_understood;
    t.unread_lines.push_back(w.next_line());
    t.unread.push_back(problem);
    w.line("# display at line " + std::to_string(line_at(text, d.begin)) + ": not understood",
           problem.offset);
    return;
  }
  ++t.count.checked;
  for (std::size_t k = 0; k < parts.size(); ++k)
    write_display(w, parts[k], read[k], assumptions, text);
}

}  // namespace

Transcript transcribe(const TexDocument& doc, const std::string& text) {
  Transcript t;
  Writer w(t);
  Vocabulary vocabulary;
  std::string header;
  for (const auto& h : doc.header) {
    if (h.text.rfind("macro ", 0) == 0) {
      if (const std::string why = add_macro(h.text, vocabulary); !why.empty()) {
        t.unread_lines.push_back(w.next_line());
        t.unread.push_back({h.offset, "this macro is not understood: " + why, {}});
        w.line("# a macro not understood", h.offset);
      }
      continue;
    }
    header += h.text + "\n";
    w.line(h.text, h.offset, true, {}, h.sidecar);
  }
  // the header alone, type-checked, says what the names are
  std::vector<std::string> assumptions;
  Vocabulary names = header_vocabulary(header, &assumptions);
  names.macros = vocabulary.macros;
  names.tex_macros = doc.macros;

  for (const auto& s : doc.stray) {
    t.unread_lines.push_back(w.next_line());
    t.unread.push_back({s.offset, s.message, {}, true});
    w.line("# a directive that applies to nothing", s.offset);
  }
  // a display at a time: all its equations (parts) are read, or none is written
  for (std::size_t first = 0; first < doc.displays.size();) {
    std::size_t end = first + 1;
    while (end < doc.displays.size() && doc.displays[end].begin == doc.displays[first].begin) ++end;
    transcribe_display(w, t, {doc.displays.begin() + long(first), doc.displays.begin() + long(end)},
                       names, assumptions, text);
    first = end;
  }
  return t;
}

}  // namespace dc::tex
