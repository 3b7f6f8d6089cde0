#include "tex/displays.h"

#include <algorithm>
#include <array>
#include <optional>
#include <cctype>
#include <cstdlib>

namespace dc::tex {

namespace {

using Kind = MathToken::Kind;
using Tokens = std::vector<MathToken>;

struct Comment {
  std::uint32_t offset = 0;  // of the '%'
  std::string text;          // after it, to the end of the line
};

// The source with every comment replaced by spaces (offsets unchanged), and the comments.
std::string blank_comments(const std::string& text, std::vector<Comment>& comments) {
  std::string code = text;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\') {
      ++i;  // \% is a percent sign, \\ a line break
      continue;
    }
    if (text[i] != '%') continue;
    std::size_t e = text.find('\n', i);
    if (e == std::string::npos) e = text.size();
    comments.push_back({std::uint32_t(i), text.substr(i + 1, e - i - 1)});
    std::fill(code.begin() + long(i), code.begin() + long(e), ' ');
    i = e;
  }
  return code;
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// `derivcheck: ...` comments: their text after the colon, and its offset.
struct Directive {
  std::uint32_t offset = 0;
  std::string text;
};

std::vector<Directive> directives(const std::vector<Comment>& comments) {
  std::vector<Directive> out;
  for (const auto& c : comments) {
    const auto b = c.text.find_first_not_of(" \t");
    constexpr std::string_view tag = "derivcheck:";
    if (b == std::string::npos || c.text.compare(b, tag.size(), tag) != 0) continue;
    const std::size_t start = b + tag.size();
    out.push_back({std::uint32_t(c.offset + 1 + start), c.text.substr(start)});
  }
  return out;
}

bool is_display_directive(const std::string& t) {
  return t == "skip" || t == "expect refuted" || t == "expect proved" || t.rfind("by ", 0) == 0 ||
         t.rfind("name ", 0) == 0;
}

// Header statements: a directive's text split at `;` outside "strings".
void add_header_statements(const Directive& d, std::vector<HeaderStatement>& out) {
  std::size_t begin = 0;
  bool in_string = false;
  for (std::size_t i = 0; i <= d.text.size(); ++i) {
    if (i < d.text.size() && d.text[i] == '\\' && in_string) {
      ++i;
      continue;
    }
    if (i < d.text.size() && d.text[i] == '"') in_string = !in_string;
    if (i == d.text.size() || (d.text[i] == ';' && !in_string)) {
      const std::string piece = d.text.substr(begin, i - begin);
      const auto lead = piece.find_first_not_of(" \t");
      if (lead != std::string::npos)
        out.push_back({trim(piece), std::uint32_t(d.offset + begin + lead)});
      begin = i + 1;
    }
  }
}

// The text of a {group} starting at code[at] == '{', and the offset after it.
std::string group_at(const std::string& code, std::size_t at, std::size_t& after) {
  int level = 0;
  for (std::size_t i = at; i < code.size(); ++i) {
    if (code[i] == '\\') {
      ++i;
      continue;
    }
    if (code[i] == '{') ++level;
    if (code[i] == '}' && --level == 0) {
      after = i + 1;
      return code.substr(at + 1, i - at - 1);
    }
  }
  after = code.size();
  return code.substr(at + 1);
}

constexpr std::array<std::string_view, 14> kDisplayEnvironments{
    "align",     "align*",  "equation", "equation*", "gather",    "gather*", "multline",
    "multline*", "flalign", "flalign*", "eqnarray",  "eqnarray*", "alignat", "alignat*"};

bool is_display_environment(std::string_view env) {
  return std::find(kDisplayEnvironments.begin(), kDisplayEnvironments.end(), env) !=
         kDisplayEnvironments.end();
}

// ---- a display's body as a chain ----

bool is_relation_other_than_equals(const MathToken& t) {
  static constexpr std::array<std::string_view, 22> others{
      "\\neq",      "\\ne",      "\\le",    "\\leq",        "\\ge",
      "\\geq",      "\\approx",  "\\equiv", "\\Rightarrow", "\\Leftrightarrow",
      "\\implies",  "\\iff",     "\\to",    "\\mapsto",     "\\coloneqq",
      "\\eqqcolon", "\\sim",     "\\simeq", "\\cong",       "\\propto",
      "\\leqslant", "\\geqslant"};
  if (t.kind == Kind::symbol)
    return t.text == "<" || t.text == ">" || t.text == "\u2260" || t.text == "\u2264";
  return t.kind == Kind::command && std::find(others.begin(), others.end(), t.text) != others.end();
}

bool is_ignorable(const MathToken& t) {
  static constexpr std::array<std::string_view, 11> ignorable{
      "\\,",     "\\;",     "\\:",    "\\!",     "\\ ",    "\\quad",
      "\\qquad", "\\vdots", "\\dots", "\\cdots", "\\ldots"};
  return t.kind == Kind::command &&
         std::find(ignorable.begin(), ignorable.end(), t.text) != ignorable.end();
}

// The index after a {group} (or a single token) that starts at in[k].
std::size_t skip_group(const Tokens& in, std::size_t k) {
  if (k >= in.size() || !in[k].is("{")) return std::min(k + 1, in.size());
  int level = 0;
  for (; k < in.size(); ++k) {
    if (in[k].is("{")) ++level;
    if (in[k].is("}") && --level == 0) return k + 1;
  }
  return in.size();
}

bool is_inner_alignment(const Tokens& in, std::size_t i) {
  if (!(in[i].is("\\begin") || in[i].is("\\end")) || i + 1 >= in.size() || !in[i + 1].is("{"))
    return false;
  std::string name;
  for (std::size_t k = i + 2; k < in.size() && !in[k].is("}"); ++k) name += in[k].text;
  return name == "split" || name == "aligned" || name == "gathered" || name == "alignedat";
}

// An alignment inside the display (\begin{split} in an equation, aligned, gathered) is the
// display's own rows: its \begin and \end go, with [t] and {n} after them, and its rows are
// the display's. So does an alignat's {n}.
Tokens without_inner_alignments(const Tokens& in, bool alignat) {
  Tokens out;
  std::size_t i = 0;
  if (alignat) i = skip_group(in, 0);  // \begin{alignat}{2}: the column count
  for (; i < in.size(); ++i) {
    if (!is_inner_alignment(in, i)) {
      out.push_back(in[i]);
      continue;
    }
    const bool begin = in[i].is("\\begin");
    std::size_t k = skip_group(in, i + 1);
    if (begin && k < in.size() && in[k].is("[")) {  // [t]
      while (k < in.size() && !in[k].is("]")) ++k;
      ++k;
    }
    if (begin && k < in.size() && in[k].is("{") && in[i + 2].text == "alignedat")
      k = skip_group(in, k);
    i = k - 1;
  }
  return out;
}

// Drops \label{..}, \tag{..}, \nonumber and \notag: they number, they do not say anything.
// So do Beamer's \pause and overlay specifications (\only<2->{x} is x).
Tokens without_numbering(const Tokens& in) {
  Tokens out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const auto& t = in[i];
    if (t.is("\\pause")) continue;
    if (t.is("\\intertext") || t.is("\\shortintertext")) {  // words between two rows: a row break
      out.push_back({Kind::command, "\\\\", t.offset});
      i = skip_group(in, i + 1) - 1;
      continue;
    }
    if (t.is("\\nonumber") || t.is("\\notag")) continue;
    if (t.is("\\label") || t.is("\\tag")) {
      std::size_t k = i + 1;
      if (k < in.size() && in[k].is("*")) ++k;
      if (k < in.size() && in[k].is("{")) {
        int level = 0;
        for (; k < in.size(); ++k) {
          if (in[k].is("{")) ++level;
          if (in[k].is("}") && --level == 0) break;
        }
      }
      i = k;
      continue;
    }
    out.push_back(t);
  }
  return out;
}

struct Row {
  Tokens tokens;          // without & and trailing punctuation, no end token
  std::uint32_t end = 0;  // offset of the \\ that ends it, or of the end of the body
  bool tagged = false;    // it has a \tag
};

// The body split at top-level \\ (not inside braces or a nested environment such as bmatrix).
// `tokens` has no end token (the filters above may drop any token, so nothing here relies on
// one): the last row ends at `body_end`.
std::vector<Row> rows_of(const Tokens& tokens, const Tokens& with_numbering,
                         std::uint32_t body_end) {
  std::vector<Row> rows(1);
  int braces = 0, environments = 0;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const auto& t = tokens[i];
    if (t.is("{")) ++braces;
    if (t.is("}")) --braces;
    if (t.is("\\begin")) ++environments;
    if (t.is("\\end")) --environments;
    const bool top = braces == 0 && environments == 0;
    if (top && t.is("\\\\")) {
      rows.back().end = t.offset;
      if (i + 1 < tokens.size() && tokens[i + 1].is("*")) ++i;
      if (i + 1 < tokens.size() && tokens[i + 1].is("[")) {  // \\[2pt]
        while (i + 1 < tokens.size() && !tokens[i + 1].is("]")) ++i;
        ++i;
      }
      rows.emplace_back();
      continue;
    }
    if (top && t.is("&")) continue;
    rows.back().tokens.push_back(t);
  }
  rows.back().end = body_end;
  // a row's own \tag (dropped from its tokens): an annotation must not add a second one
  for (const auto& t : with_numbering)
    if (t.is("\\tag"))
      for (auto& r : rows)
        if (t.offset < r.end) {
          r.tagged = true;
          break;
        }
  return rows;
}

// A relation at tokens[i] (`=`, \stackrel{m}{=}, \overset{m}{=}): how many tokens it spans
// (0 if none), and whether its mark is a star.
std::size_t relation_at(const Tokens& ts, std::size_t i, bool& starred) {
  starred = false;
  if (ts[i].is("=")) return 1;
  if (!(ts[i].is("\\stackrel") || ts[i].is("\\overset"))) return 0;
  // \stackrel{MARK}{=}: the mark's group, then {=} or =
  std::size_t k = i + 1;
  std::string mark;
  if (k < ts.size() && ts[k].is("{")) {
    int level = 0;
    for (; k < ts.size(); ++k) {
      if (ts[k].is("{"))
        ++level;
      else if (ts[k].is("}") && --level == 0)
        break;
      else
        mark += ts[k].text;
    }
    ++k;
  } else if (k < ts.size()) {
    mark = ts[k++].text;
  }
  std::size_t end = 0;
  if (k + 2 < ts.size() + 1 && k < ts.size() && ts[k].is("{") && k + 2 < ts.size() &&
      ts[k + 1].is("=") && ts[k + 2].is("}"))
    end = k + 3;
  else if (k < ts.size() && ts[k].is("="))
    end = k + 1;
  if (end == 0) return 0;
  starred = mark == "*" || mark == "(*)" || mark == "\\ast" || mark == "\\star";
  return end - i;
}

unsigned line_of(const std::vector<std::uint32_t>& line_starts, std::uint32_t offset) {
  return unsigned(std::upper_bound(line_starts.begin(), line_starts.end(), offset) -
                  line_starts.begin());
}

// Cuts a display's rows into chains: each `=` is a step of the current chain; a row without one
// continues the last expression; a row with a left side of its own before its first `=` (not
// one that starts with + - \cdot \times, which continues the last one) starts a new chain.
struct ChainBuilder {
  std::vector<Display> parts;
  Expression current;

  Display& d() { return parts.back(); }

  void fail(std::uint32_t at, std::string why) {
    if (!parts.front().not_understood.empty()) return;
    parts.front().not_understood = std::move(why);
    parts.front().problem_offset = at;
  }

  // An expression ends at a relation or at the end of the display: punctuation there (`= b,`
  // before the next row's `&=`, `= c.` at the end) is the sentence's, not the math's. A comma
  // before a continuation row stays: it belongs to the expression.
  void finish(std::uint32_t at) {
    auto& ts = current.tokens;
    // (spaces too; but never dots: `= b \cdots` is not the claim `= b`)
    auto is_space = [](const MathToken& t) {
      return is_ignorable(t) && t.text.find("dots") == std::string::npos;
    };
    while (!ts.empty() &&
           (ts.back().is(",") || ts.back().is(".") || ts.back().is(";") || is_space(ts.back())))
      ts.pop_back();
    if (current.tokens.empty()) fail(at, "an expression is missing next to '='");
    current.tokens.push_back({Kind::end, "", at});
    d().expressions.push_back(std::move(current));
    current = {};
  }

  void add(const MathToken& t) {
    if (current.tokens.empty()) current.offset = t.offset;
    current.tokens.push_back(t);
  }

  // The row's tokens before its first top-level `=`, if it has one (else nullopt).
  static std::optional<std::size_t> first_relation(const Row& r) {
    int braces = 0, environments = 0;
    for (std::size_t i = 0; i < r.tokens.size(); ++i) {
      const auto& t = r.tokens[i];
      if (t.is("{")) ++braces;
      if (t.is("}")) --braces;
      if (t.is("\\begin")) ++environments;
      if (t.is("\\end")) --environments;
      bool starred = false;
      if (braces == 0 && environments == 0 && relation_at(r.tokens, i, starred) > 0) return i;
    }
    return std::nullopt;
  }

  void start_new_chain_if_needed(const Row& r) {
    const auto at = first_relation(r);
    if (!at || d().relations.empty()) return;
    std::size_t k = 0;
    while (k < *at && is_ignorable(r.tokens[k])) ++k;
    if (k == *at) return;  // `&= ...`: the chain goes on
    const auto& t = r.tokens[k];
    if (t.is("+") || t.is("-") || t.is("\u2212") || t.is("\\cdot") || t.is("\\times")) return;
    finish(t.offset);
    Display next = parts.front();
    next.expressions.clear();
    next.relations.clear();
    next.part = unsigned(parts.size());
    next.chain_begin = t.offset;
    parts.push_back(std::move(next));
  }

  void row(const Row& r) {
    const auto& ts = r.tokens;
    if (std::all_of(ts.begin(), ts.end(), is_ignorable)) return;  // empty, or a \vdots gap
    start_new_chain_if_needed(r);
    int braces = 0, environments = 0;
    for (std::size_t i = 0; i < ts.size(); ++i) {
      if (ts[i].is("{")) ++braces;
      if (ts[i].is("}")) --braces;
      if (ts[i].is("\\begin")) ++environments;
      if (ts[i].is("\\end")) --environments;
      bool starred = false;
      const std::size_t n = braces == 0 && environments == 0 ? relation_at(ts, i, starred) : 0;
      if (n > 0) {
        finish(ts[i].offset);
        d().relations.push_back({ts[i].offset, starred, {}, r.end, r.tagged});
        i += n - 1;
        continue;
      }
      if (braces == 0 && is_relation_other_than_equals(ts[i]))
        fail(ts[i].offset,
             "the relation '" + ts[i].text + "' is not checked (only chains of '=' are)");
      add(ts[i]);
    }
  }
};

// The display's chains: one Display per equation it holds (usually one). A display that is not
// understood is one Display that says why.
std::vector<Display> build_chains(Display d, const std::string& code, std::uint32_t body_begin,
                                  std::uint32_t body_end) {
  Tokens tokens = lex_math(std::string_view(code).substr(body_begin, body_end - body_begin));
  for (auto& t : tokens) t.offset += body_begin;
  if (!tokens.empty() && tokens.back().kind == Kind::end) tokens.pop_back();  // see rows_of
  d.chain_begin = body_begin;
  ChainBuilder chain{{std::move(d)}, {}};
  const Tokens inner =
      without_inner_alignments(tokens, chain.parts.front().environment.rfind("alignat", 0) == 0);
  for (const auto& r : rows_of(without_numbering(inner), inner, body_end)) chain.row(r);
  if (chain.d().relations.empty())
    chain.fail(body_begin, "no '=' in this display: nothing to check");
  else
    chain.finish(body_end);
  if (!chain.parts.front().not_understood.empty()) chain.parts.resize(1);
  return chain.parts;
}

// The step a `by` at `offset` belongs to: in the display that holds it (or that ends on its line,
// as in `\[ a = b \] % derivcheck: by x`), the last `=` before it, or the first one if the
// comment stands before every `=` (on the display's first row).
Relation* relation_for(TexDocument& doc, std::uint32_t offset,
                       const std::vector<std::uint32_t>& line_starts) {
  Relation* first = nullptr;
  Relation* found = nullptr;
  for (auto& d : doc.displays) {
    const bool inside = d.begin <= offset && offset < d.end;
    const bool same_line =
        d.end <= offset && line_of(line_starts, d.end) == line_of(line_starts, offset);
    if ((!inside && !same_line) || d.relations.empty()) continue;
    if (!first) first = &d.relations.front();
    for (auto& r : d.relations)
      if (r.offset <= offset) found = &r;
  }
  return found ? found : first;
}

// Applies the directives: `by` to its step, skip/expect/name to the next display.
void apply_directives(TexDocument& doc, const std::vector<Directive>& ds, const std::string& text) {
  std::vector<std::uint32_t> line_starts{0};
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') line_starts.push_back(std::uint32_t(i + 1));
  for (const auto& dir : ds) {
    const std::string t = trim(dir.text);
    if (!is_display_directive(t)) {
      add_header_statements(dir, doc.header);
      continue;
    }
    if (t.rfind("by ", 0) == 0) {
      if (Relation* r = relation_for(doc, dir.offset, line_starts)) {
        const std::string names = t.substr(3);
        for (std::size_t at = 0; at <= names.size();) {
          std::size_t comma = names.find(',', at);
          if (comma == std::string::npos) comma = names.size();
          if (const std::string n = trim(names.substr(at, comma - at)); !n.empty())
            r->cited.push_back(n);
          at = comma + 1;
        }
      } else {
        doc.stray.push_back(
            {dir.offset, "'% derivcheck: " + t +
                             "' is not inside or on the last line of a display with a step"});
      }
      continue;
    }
    // skip / expect: the first display after the directive
    const auto next = std::find_if(doc.displays.begin(), doc.displays.end(),
                                   [&](const Display& d) { return d.begin > dir.offset; });
    if (next == doc.displays.end()) {
      doc.stray.push_back({dir.offset, "'% derivcheck: " + t + "' is not followed by a display"});
      continue;
    }
    for (auto part = next; part != doc.displays.end() && part->begin == next->begin;
         ++part) {  // every equation of it
      if (t == "skip") part->skipped = true;
      if (t == "expect refuted") part->expect_refuted = true;
      if (t.rfind("name ", 0) == 0)
        part->name = trim(t.substr(5)) + (part->part ? "_" + std::to_string(part->part + 1) : "");
    }
  }
}

Display display_at(std::size_t begin, std::size_t end, std::string environment,
                   std::string frame_title) {
  Display d;
  d.begin = std::uint32_t(begin);
  d.end = std::uint32_t(end);
  d.environment = std::move(environment);
  d.frame_title = std::move(frame_title);
  return d;
}

// \newcommand{\vq}[1]{\boldsymbol{#1}} (also \renewcommand, \providecommand, starred),
// \DeclareMathOperator{\tr}{tr} and \def\vq{...} without parameters: recorded at `at`, and
// the offset after the definition returned (or `at` if it is none of these).
std::size_t read_definition(const std::string& code, std::size_t at,
                            std::map<std::string, TexMacro>& macros) {
  const std::string_view rest = std::string_view(code).substr(at);
  auto command_name = [&](std::size_t& k) {
    while (k < code.size() && (code[k] == ' ' || code[k] == '*')) ++k;
    const bool braced = k < code.size() && code[k] == '{';
    if (braced) ++k;
    std::size_t e = k;
    if (e < code.size() && code[e] == '\\') ++e;
    while (e < code.size() && std::isalpha(static_cast<unsigned char>(code[e]))) ++e;
    std::string name = code.substr(k, e - k);
    k = e;
    if (braced && k < code.size() && code[k] == '}') ++k;
    return name.size() > 1 ? name : std::string();
  };
  for (std::string_view cmd :
       {"\\newcommand", "\\renewcommand", "\\providecommand", "\\DeclareMathOperator", "\\def"}) {
    if (rest.rfind(cmd, 0) != 0 ||
        (rest.size() > cmd.size() && std::isalpha(static_cast<unsigned char>(rest[cmd.size()]))))
      continue;
    std::size_t k = at + cmd.size();
    const std::string name = command_name(k);
    if (name.empty()) return at;
    TexMacro m;
    while (k < code.size() && code[k] == ' ') ++k;
    if (cmd != "\\def" && k < code.size() && code[k] == '[') {  // [n] parameters
      const std::size_t close = code.find(']', k);
      if (close == std::string::npos) return at;
      m.arity = unsigned(std::atoi(code.substr(k + 1, close - k - 1).c_str()));
      k = close + 1;
      while (k < code.size() && code[k] == ' ') ++k;
    }
    if (k >= code.size() || code[k] != '{' || m.arity > 9) return at;
    std::size_t after = k;
    m.body = group_at(code, k, after);
    if (cmd == "\\DeclareMathOperator") m.body = "\\operatorname{" + m.body + "}";
    macros[name] = m;
    return after;
  }
  return at;
}

// A display between two-character delimiters ($$ $$, \[ \]) at `at`, up to its closing one (or
// the end of the file): its chains join the document. The offset after it.
std::size_t add_delimited(TexDocument& doc, const std::string& code, std::size_t at,
                          std::string_view open, std::string_view close, std::string frame_title) {
  const std::size_t found = code.find(close, at + open.size());
  const std::size_t body_end = found == std::string::npos ? code.size() : found;
  const std::size_t end = std::min(code.size(), body_end + close.size());
  for (auto& part : build_chains(display_at(at, end, std::string(open), std::move(frame_title)),
                                 code, std::uint32_t(at + open.size()), std::uint32_t(body_end)))
    doc.displays.push_back(std::move(part));
  return end;
}

// The Beamer frame the scan is in: displays take its title.
struct Frame {
  bool open = false;
  std::string title;
  std::string display_title() const { return open ? title : ""; }
};

// The \begin{...} at `at`: a frame opens (its title read from {…} after any [options]), a
// display environment becomes displays of the document; any other environment is stepped into.
// The offset after what was read.
std::size_t add_environment(TexDocument& doc, const std::string& code, std::size_t at,
                            Frame& frame) {
  std::size_t after = 0;
  const std::string env = group_at(code, at + 6, after);
  if (env == "frame") {
    frame.open = true;
    frame.title.clear();
    std::size_t k = after;
    if (k < code.size() && code[k] == '[')
      k = std::min(code.size(), code.find(']', k) + 1);  // [options]
    if (k < code.size() && code[k] == '{') frame.title = group_at(code, k, k);
    return after;
  }
  if (!is_display_environment(env)) return after;
  const std::string end_tag = "\\end{" + env + "}";
  const std::size_t close = code.find(end_tag, after);
  const std::size_t body_end = close == std::string::npos ? code.size() : close;
  const std::size_t end = std::min(code.size(), body_end + end_tag.size());
  for (auto& part : build_chains(display_at(at, end, env, frame.display_title()), code,
                                 std::uint32_t(after), std::uint32_t(body_end)))
    doc.displays.push_back(std::move(part));
  return end;
}

}  // namespace

TexDocument scan_tex(const std::string& text) {
  std::vector<Comment> comments;
  const std::string code = blank_comments(text, comments);
  TexDocument doc;
  Frame frame;
  for (std::size_t i = 0; i < code.size(); ++i) {
    const std::string_view rest = std::string_view(code).substr(i);
    if (rest.rfind("$$", 0) == 0) {
      i = add_delimited(doc, code, i, "$$", "$$", frame.display_title()) - 1;
      continue;
    }
    if (code[i] == '$') {  // inline math: not a display; skip to its end
      const std::size_t close = code.find('$', i + 1);
      i = close == std::string::npos ? code.size() : close;
      continue;
    }
    if (code[i] != '\\') continue;
    if (rest.rfind("\\[", 0) == 0) {
      i = add_delimited(doc, code, i, "\\[", "\\]", frame.display_title()) - 1;
      continue;
    }
    if (rest.rfind("\\begin{", 0) == 0) {
      i = add_environment(doc, code, i, frame) - 1;
      continue;
    }
    if (const std::size_t after = read_definition(code, i, doc.macros); after != i) {
      i = after - 1;
      continue;
    }
    if (rest.rfind("\\end{frame}", 0) == 0) frame = Frame{};
    if (rest.rfind("\\frametitle{", 0) == 0) {
      std::size_t after = 0;
      frame.title = group_at(code, i + 11, after);
      i = after - 1;
      continue;
    }
    ++i;  // \x: a command or escaped character, never the start of a display
  }
  apply_directives(doc, directives(comments), text);
  return doc;
}

}  // namespace dc::tex
