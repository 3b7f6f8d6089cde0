#include "syntax/parser.h"

#include <array>
#include <optional>

#include "diag/hints.h"
#include "diag/render.h"
#include "syntax/lexer.h"

namespace dc::syntax {

namespace {

using diag::Code;
using K = Expr::Kind;

constexpr std::array kStatementKeywords = {
    "title",    "source", "real",  "vector",     "quaternion", "let",   "def",
    "notation", "assume", "claim", "derivation", "emit",       "table", "expand"};
constexpr std::array kOtherKeywords = {"end", "by", "expect", "and"};

bool is_statement_keyword(std::string_view w) {
  for (auto k : kStatementKeywords)
    if (w == k) return true;
  return false;
}

// Unwinds to the nearest recovery point; the diagnostic is already in the sink. Constructing
// one counts it, so a block knows whether anything inside it went wrong (including a lexical
// error the lexer reported before parsing began).
inline thread_local std::size_t syntax_errors_thrown = 0;
struct SyntaxError {
  SyntaxError() { ++syntax_errors_thrown; }
};

class Parser {
 public:
  Parser(const SourceFile& f, diag::Sink& sink, const ParseLimits& limits)
      : file_(f), sink_(sink), limits_(limits), toks_(lex(f, sink)) {}
  Parser(const SourceFile& f, diag::Sink& sink, const ParseLimits& limits,
         std::vector<Token> tokens)
      : file_(f), sink_(sink), limits_(limits), toks_(std::move(tokens)) {}

  File parse_file() {
    File out;
    bool reported_junk = false;  // one "expected a declaration" per run of junk lines
    while (true) {
      skip_newlines();
      const Token& t = peek();
      if (t.kind == Tok::eof) break;
      if (t.kind == Tok::ident && is_statement_keyword(t.text)) {
        reported_junk = false;
        try {
          out.items.push_back(statement());
        } catch (const SyntaxError&) {
          sync_to_statement();
        }
        continue;
      }
      if (!reported_junk) {
        if (t.kind == Tok::ident && t.text == "end")
          sink_.error(Code::unexpected_token, t.span, "'end' without a block to close");
        else if (t.kind != Tok::invalid)
          sink_.error(
              Code::unknown_statement, t.span,
              "expected a declaration or a block, found " + found(t),
              {"statements start with title, source, real, vector, quaternion, let, def, notation, "
               "assume, claim, derivation, emit or table"});
        reported_junk = true;
      }
      skip_line();
    }
    report_stray_breaks();
    return out;
  }

 private:
  // ---- tokens ----
  const Token& peek() {
    while (true) {
      if (depth_ > 0)
        while (toks_[pos_].kind == Tok::newline) ++pos_;
      if (toks_[pos_].kind != Tok::line_break) return toks_[pos_];
      pending_breaks_.push_back({toks_[pos_].span, toks_[pos_ + 1].span.begin});
      ++pos_;  // the lexer ends every token list with eof, so pos_ + 1 exists
    }
  }
  const Token& next() {
    const Token& t = peek();
    if (t.kind != Tok::eof) ++pos_;
    last_ = t.span;
    return t;
  }
  bool at(Tok k) { return peek().kind == k; }
  bool at_word(std::string_view w) { return peek().kind == Tok::ident && peek().text == w; }
  bool accept(Tok k) {
    if (!at(k)) return false;
    next();
    return true;
  }
  std::string found(const Token& t) {
    if (t.kind == Tok::eof && !end_name_.empty()) return std::string(end_name_);
    if (t.kind == Tok::ident || t.kind == Tok::number) return "'" + std::string(t.text) + "'";
    return std::string(describe(t.kind));
  }
  [[noreturn]] void fail(Code c, Span s, std::string msg, std::vector<std::string> notes = {}) {
    sink_.error(c, s, std::move(msg), std::move(notes));
    throw SyntaxError{};
  }
  [[noreturn]] void expected(std::string_view what) {
    const Token& t = peek();
    if (t.kind == Tok::invalid) throw SyntaxError{};  // the lexer has reported it
    fail(Code::unexpected_token, t.span, "expected " + std::string(what) + ", found " + found(t),
         diag::syntax_hints(what, view(back(2)), view(back(1)), view(t)));
  }
  // the token n places before the current one (eof's view when there is none), for hints
  const Token& back(std::size_t n) const { return pos_ >= n ? toks_[pos_ - n] : toks_.back(); }
  static diag::TokenView view(const Token& t) {
    if (t.kind == Tok::ident) return {"name", t.text};
    if (t.kind == Tok::number) return {"number", t.text};
    return {t.text, t.text};
  }
  const Token& expect(Tok k, std::string_view what = {}) {
    if (!at(k)) expected(what.empty() ? describe(k) : what);
    return next();
  }
  Name name(std::string_view what = "a name") {
    const Token& t = peek();
    if (t.kind != Tok::ident) expected(what);
    if (is_keyword(t.text))
      fail(Code::reserved_name, t.span,
           "'" + std::string(t.text) + "' is a keyword and cannot name anything");
    next();
    return {std::string(t.text), t.span};
  }
  // NAME { "," NAME }
  std::vector<Name> names(std::string_view what = "a name") {
    std::vector<Name> out{name(what)};
    while (accept(Tok::comma)) out.push_back(name(what));
    return out;
  }
  void skip_newlines() {
    while (toks_[pos_].kind == Tok::newline) ++pos_;
  }
  void skip_line() {
    depth_ = 0;
    pending_breaks_.clear();  // the line had an error already
    while (toks_[pos_].kind != Tok::newline && toks_[pos_].kind != Tok::eof) ++pos_;
  }
  void end_of_line() {
    if (!pending_breaks_.empty() &&
        !at(Tok::newline)) {  // "real a \\" joined the next line to this one
      report_stray_breaks();
      throw SyntaxError{};
    }
    if (at(Tok::eof)) return;
    if (!at(Tok::newline)) expected("end of line");
    next();
  }
  void sync_to_statement() {
    depth_ = 0;
    while (true) {
      skip_line();
      skip_newlines();
      const Token& t = toks_[pos_];
      if (t.kind == Tok::eof || (t.kind == Tok::ident && is_statement_keyword(t.text))) return;
    }
  }
  Span from(Span begin) const { return begin.to(last_); }
  // A one-line statement ends here: its span runs from its keyword, and the line must end.
  template <class Node>
  Node finished(Node node, Span keyword) {
    node.span = from(keyword);
    end_of_line();
    return node;
  }

  // ---- statements ----
  // One method per statement, each under its production (docs/language.md, "Grammar").
  Item statement() {
    const Token kw = next();
    const std::string_view w = kw.text;
    if (w == "title" || w == "source") return meta(kw);
    if (w == "real" || w == "vector" || w == "quaternion") return declaration(kw);
    if (w == "let") return let(kw);
    if (w == "def") return def(kw);
    if (w == "notation") return notation(kw);
    if (w == "assume") {
      Assume a = assume_rest(kw.span);
      end_of_line();
      return a;
    }
    if (w == "emit") return emit(kw);
    if (w == "table") return table(kw);
    if (w == "expand") return expand_block(kw);
    return block(kw);
  }

  // "title" STRING | "source" STRING
  Meta meta(const Token& kw) {
    const Token& s = expect(Tok::string, "a string");
    Meta m{std::string(kw.text), string_value(s.text), from(kw.span)};
    end_of_line();
    return m;
  }

  // ("real" | "vector" | "quaternion") NAME { "," NAME } [ "=" expr ]
  Declaration declaration(const Token& kw) {
    const std::string_view w = kw.text;
    Declaration d;
    d.kind = w == "real"     ? Declaration::Kind::real
             : w == "vector" ? Declaration::Kind::vector
                             : Declaration::Kind::quaternion;
    d.names = names();
    if (accept(Tok::equals)) {
      if (d.names.size() != 1)
        fail(Code::unexpected_token, last_, "only a single name can be given a value",
             {"declare the others on a line of their own"});
      if (d.kind == Declaration::Kind::real)
        fail(Code::unexpected_token, last_, "a real symbol cannot be given a value",
             {"use 'let NAME = expr' for an abbreviation"});
      d.init = expression();
    }
    return finished(std::move(d), kw.span);
  }

  // "let" NAME "=" expr
  Let let(const Token& kw) {
    Let l{name(), nullptr, {}};
    expect(Tok::equals);
    l.value = expression();
    return finished(std::move(l), kw.span);
  }

  // "def" NAME "(" [ NAME { "," NAME } ] ")" "=" expr
  Def def(const Token& kw) {
    Def d{name(), {}, nullptr, {}};
    expect(Tok::lparen);
    ++depth_;
    if (!at(Tok::rparen)) d.params = names("a parameter name");
    expect(Tok::rparen);
    --depth_;
    expect(Tok::equals);
    d.body = expression();
    return finished(std::move(d), kw.span);
  }

  // "notation" NAME STRING | "notation" NAME "(" NAME ")" STRING
  Notation notation(const Token& kw) {
    Notation n;
    n.name = name();
    // notation pure(p) "\mathbf{p}": a notation for a function applied to a name
    if (at(Tok::lparen) && toks_[pos_].kind == Tok::lparen) {
      n.function = n.name;
      next();
      ++depth_;
      n.name = name("the name the function is applied to");
      close(Tok::rparen, n.function.span);
    }
    const Token& s = expect(Tok::string, "a string with the LaTeX for the name");
    n.tex = string_value(s.text);
    n.tex_span = s.span;
    return finished(std::move(n), kw.span);
  }

  // "emit" NAME STRING "=" expr
  Emit emit(const Token& kw) {
    Emit e;
    e.name = name("the emitted value's name");
    const Token& s = expect(Tok::string, "a string with the LaTeX shown left of the value");
    e.title = string_value(s.text);
    e.title_span = s.span;
    expect(Tok::equals);
    e.value = expression();
    return finished(std::move(e), kw.span);
  }

  // "table" NAME [ STRING ] ":" NAME { "," NAME }
  Table table(const Token& kw) {
    Table t;
    t.name = name("the table's name");
    optional_title(t.title, t.title_parts);
    expect(Tok::colon, "':' after the table's name and title");
    t.rows = names("the name of a claim or derivation");
    return finished(std::move(t), kw.span);
  }

  // expand NAME ["title"] ':' NEWLINE EXPR ['towards' 'matrix_of' NAME] NEWLINE 'end'
  // An error inside keeps the block (not expanded) and resumes after its 'end', so that the
  // block stays in the summary and its 'end' is not reported as stray.
  Expand expand_block(const Token& kw) {
    Expand x;
    x.name = name("the block's name");
    optional_title(x.title, x.title_parts);
    try {
      expand_body(x, kw.span);
    } catch (const SyntaxError&) {
      x.has_errors = true;
      skip_past_end();
    }
    if (x.span.end == 0) x.span = from(kw.span);
    return x;
  }

  void expand_body(Expand& x, Span begin) {
    expect(Tok::colon, "':' after the expand block's name and title");
    if (!at(Tok::newline) && !at(Tok::eof))
      fail(Code::unexpected_token, peek().span,
           "the expression of an expand block goes on a line of its own",
           {"write: expand " + x.name.text + ":, the expression on the next line, then end"});
    skip_newlines();
    if (at(Tok::eof) || at_word("end") || (at(Tok::ident) && is_statement_keyword(peek().text)))
      fail(Code::unexpected_token, peek().span,
           "expected the expression to expand, found " + found(peek()));
    x.expr = expression();
    if (at_word("towards")) {
      next();
      if (!at_word("matrix_of")) expected("'matrix_of' after 'towards'");
      next();
      x.target = name("the vector of matrix_of");
    }
    end_of_line();
    skip_newlines();
    if (at(Tok::eof) || (at(Tok::ident) && is_statement_keyword(peek().text))) {
      sink_.error(Code::unclosed_block, x.name.span,
                  "expand block '" + x.name.text + "' is not closed",
                  {"an expand block holds one expression: add 'end' on the line after it"});
      x.has_errors = true;
      return;
    }
    if (!at_word("end")) expected("'end' (an expand block holds one expression)");
    next();
    x.span = from(begin);
    end_of_line();
  }

  // After an error in an expand block: past its 'end', or up to the next statement.
  void skip_past_end() {
    skip_line();
    while (true) {
      skip_newlines();
      const Token& t = toks_[pos_];
      if (t.kind == Tok::eof || (t.kind == Tok::ident && is_statement_keyword(t.text))) return;
      const bool end = t.kind == Tok::ident && t.text == "end";
      skip_line();
      if (end) return;
    }
  }

  Assume assume_rest(Span b) {
    Assume a;
    a.name = name("the assumption's name");
    expect(Tok::colon);
    a.relation = relation();
    a.span = from(b);
    return a;
  }

  Relation relation() {
    Relation r;
    r.lhs = expression();
    const Token& op = peek();
    switch (op.kind) {
      case Tok::equals: r.kind = Relation::Kind::eq; break;
      case Tok::not_equals: r.kind = Relation::Kind::ne; break;
      case Tok::greater: r.kind = Relation::Kind::gt; break;
      case Tok::greater_equal: r.kind = Relation::Kind::ge; break;
      case Tok::less: r.kind = Relation::Kind::lt; break;
      case Tok::less_equal: r.kind = Relation::Kind::le; break;
      default: expected("'=', '!=', '>', '>=', '<' or '<='");
    }
    next();
    r.rhs = expression();
    r.span = r.lhs->span.to(r.rhs->span);
    return r;
  }

  Block block(const Token& kw) {
    Block blk;
    blk.kind = kw.text == "claim" ? Block::Kind::claim : Block::Kind::derivation;
    blk.name = name("the block's name");
    optional_title(blk.title, blk.title_parts);
    const std::size_t errors_before = sink_.error_count(), thrown_before = syntax_errors_thrown;
    header_colon(blk);
    blk.span = from(kw.span);
    auto block_failed = [&] {
      return sink_.error_count() != errors_before || syntax_errors_thrown != thrown_before;
    };
    bool in_chain = false;
    while (true) {
      skip_newlines();
      const Token& t = peek();
      if (t.kind == Tok::eof) {
        sink_.error(Code::unclosed_block, blk.name.span,
                    "block '" + blk.name.text + "' is not closed",
                    {"add 'end' on a line of its own"});
        break;
      }
      if (t.kind == Tok::ident && t.text == "end") {
        next();
        blk.span = from(kw.span);
        try {
          end_of_line();
        } catch (const SyntaxError&) {
          skip_line();
        }
        break;
      }
      if (t.kind == Tok::ident && is_statement_keyword(t.text) && t.text != "assume") {
        sink_.error(Code::unclosed_block, blk.name.span,
                    "block '" + blk.name.text + "' is not closed",
                    {"add 'end' before the next block or declaration"});
        break;  // recover: the keyword starts the next statement
      }
      try {
        block_line(blk, in_chain);
      } catch (const SyntaxError&) {
        skip_line();
      }
    }
    blk.has_errors = block_failed();
    if (blk.has_errors) return blk;
    if (blk.steps.size() == 1)
      sink_.error(Code::unexpected_token, blk.steps[0].span,
                  std::string(blk.kind == Block::Kind::claim ? "a claim" : "a derivation") +
                      " needs at least one '='",
                  {"write 'lhs = rhs'"});
    if (blk.steps.empty())
      sink_.error(Code::unexpected_token, blk.name.span,
                  "block '" + blk.name.text + "' has no equation");
    blk.has_errors = block_failed();
    return blk;
  }

  // The ':' that ends a block's header. Without it the block must not vanish (it would, if
  // the error unwound to the next statement): the error is reported here, the rest of the
  // line skipped, and the block parsed on, so that it stays in the summary as not checked.
  void header_colon(Block& blk) {
    if (accept(Tok::colon)) {
      try {
        end_of_line();
      } catch (const SyntaxError&) {
        skip_line();
      }
      return;
    }
    const Token& t = peek();
    if (t.kind != Tok::invalid)
      sink_.error(
          Code::unexpected_token, t.span,
          "expected ':' after the block's name and title, found " + found(t),
          {"write: " + std::string(blk.kind == Block::Kind::claim ? "claim " : "derivation ") +
           blk.name.text + (blk.title.empty() ? "" : " \"" + blk.title + "\"") + ":"});
    skip_line();
  }

  void block_line(Block& blk, bool& in_chain) {
    const Token& t = peek();
    if (t.kind == Tok::ident && t.text == "expect") {
      const Span b = next().span;
      const Token& v = peek();
      if (v.kind == Tok::ident && (v.text == "refuted" || v.text == "proved")) {
        next();
        blk.expect = v.text == "refuted" ? Expectation::refuted : Expectation::proved;
        blk.expect_span = from(b);
      } else {
        fail(Code::invalid_expectation, v.span,
             "expected 'proved' or 'refuted' after 'expect', found " + found(v));
      }
      end_of_line();
      return;
    }
    if (t.kind == Tok::ident && t.text == "latex" && toks_[pos_ + 1].kind == Tok::colon) {
      next();
      next();
      const Token& v = peek();
      if (!(v.kind == Tok::ident && v.text == "hide"))
        fail(Code::unexpected_token, v.span, "expected 'hide' after 'latex:', found " + found(v),
             {"'latex: hide' leaves the block out of derivcheck latex; it is still checked"});
      next();
      blk.latex_hide = true;
      end_of_line();
      return;
    }
    if (t.kind == Tok::ident && t.text == "assume") {
      const Span b = next().span;
      blk.assumes.push_back(assume_rest(b));
      end_of_line();
      return;
    }
    if (t.kind == Tok::ident && t.text == "and") {
      if (!in_chain)
        fail(Code::unexpected_token, t.span,
             "'and' joins two equations, but there is none before it");
      conjunction(blk);
      end_of_line();
      return;
    }
    if (at_step_relation()) {
      if (!in_chain)
        fail(Code::unexpected_token, t.span,
             "a step starts with '=' but there is nothing before it");
      next_step(blk);
    } else {
      if (in_chain)
        fail(Code::unexpected_token, t.span,
             "expected '=' to start the next step, found " + found(t),
             {"each step of a derivation starts a line with '='"});
      blk.steps.push_back(step());
      in_chain = true;
    }
    // a claim may be written on one line: lhs = rhs
    while (at_step_relation()) next_step(blk);
    while (at_word("and")) conjunction(blk);
    end_of_line();
  }

  // `and lhs = rhs ...`: a further equation of a claim, each of its steps checked on its own
  void conjunction(Block& blk) {
    const Span and_span = next().span;
    if (blk.kind != Block::Kind::claim)
      fail(Code::unexpected_token, and_span,
           "'and' joins the equations of a claim, not the steps of a derivation",
           {"state the conjunction as a claim: claim NAME: a = b and c = d end"});
    Step start = step();
    if (!start.by.empty())
      fail(Code::unexpected_token, start.by.front().span,
           "'by' goes after the right side of an equation, not its left",
           {"write: and lhs = rhs by NAME"});
    start.starts_chain = true;
    start.conjunction = and_span;
    blk.steps.push_back(std::move(start));
    if (!at_step_relation()) expected("'=' (each part of a conjunction is an equation)");
    while (at_step_relation()) next_step(blk);
  }

  // `by cases e >= 0`: the word, then not the end of the citations (a fact named cases)
  bool at_cases() {
    if (!at_word("cases")) return false;
    const Tok after = toks_[pos_ + 1].kind;
    return after != Tok::comma && after != Tok::newline && after != Tok::eof;
  }

  // = or, for an inequality, <=, <, >=, > between two expressions of a chain (not !=)
  bool at_step_relation() {
    const auto r = relation_kind(peek().kind);
    return r && *r != Relation::Kind::ne;
  }

  // the relation and the expression after it, as the next step of the block
  void next_step(Block& blk) {
    const Relation::Kind relation = *relation_kind(peek().kind);
    const Span equals = next().span;
    blk.steps.push_back(step(equals));
    blk.steps.back().relation = relation;
  }

  Step step(Span equals = {}) {
    Step s;
    s.equals = equals;
    s.expr = expression();
    s.span = s.expr->span;
    take_breaks(s);
    if (at_word("by")) {
      next();
      if (at_cases()) {
        next();
        s.cases = relation();
        if (s.cases->kind == Relation::Kind::eq || s.cases->kind == Relation::Kind::ne)
          fail(Code::unexpected_token, s.cases->span, "a case split is an order: by cases t >= 0",
               {"the step is checked where t >= 0 and where t < 0"});
        if (!accept(Tok::comma)) return s;
      }
      citation(s);
      while (accept(Tok::comma)) citation(s);
    }
    return s;
  }

  // by NAME, or by NAME[x := EXPR, ...]: a claim cited as an instance of its generic symbols
  void citation(Step& s) {
    s.by.push_back(name("the name of an assumption or claim"));
    if (!at(Tok::lbracket) || toks_[pos_].kind != Tok::lbracket)
      return;  // '[' right after the name
    Instance inst;
    inst.citation = s.by.size() - 1;
    const Nest n(*this, peek().span);
    const Span b = next().span;
    ++depth_;
    do {
      Replacement r;
      r.symbol = name("the name of one of the claim's symbols");
      expect(Tok::colon, "':=' after the symbol's name");
      expect(Tok::equals, "':=' after the symbol's name");
      r.expr = expression();
      inst.replacements.push_back(std::move(r));
    } while (accept(Tok::comma));
    close(Tok::rbracket, b);
    inst.span = from(b);
    s.instances.push_back(std::move(inst));
  }

  // [ STRING ] after a block's, table's or expand block's name: its title, as text and parsed
  void optional_title(std::string& text, Title& parts) {
    if (!at(Tok::string)) return;
    const Token& title_token = next();
    text = string_value(title_token.text);
    parts = title(title_token);
  }

  // A title string: text, and math between $ signs in the expression syntax. A literal dollar
  // is written \$.
  Title title(const Token& tok) {
    Title out;
    const std::string_view raw = tok.text;  // with its quotes
    auto text = [&](std::size_t b, std::size_t e) {
      std::string t = string_value("\"" + std::string(raw.substr(b, e - b)) + "\"");
      for (std::size_t at = t.find("\\$"); at != std::string::npos; at = t.find("\\$", at))
        t.erase(at, 1);
      if (!t.empty()) out.push_back({t, {}, {}});
    };
    std::size_t i = 1, text_begin = 1;
    while (i + 1 < raw.size()) {
      if (raw[i] == '\\') {
        i += 2;
        continue;
      }
      if (raw[i] != '$') {
        ++i;
        continue;
      }
      std::size_t close = i + 1;
      while (close + 1 < raw.size() && raw[close] != '$') close += raw[close] == '\\' ? 2 : 1;
      const std::uint32_t at = tok.span.begin + std::uint32_t(i);
      if (close + 1 >= raw.size()) {
        sink_.error(Code::unexpected_token, {at, at + 1}, "math in a title needs a closing '$'",
                    {"write a literal dollar as \\$"});
        break;
      }
      text(text_begin, i);
      TitlePart math;
      if (title_math(at + 1, tok.span.begin + std::uint32_t(close), math))
        out.push_back(std::move(math));
      i = text_begin = close + 1;
    }
    text(text_begin, raw.size() - 1);
    return out;
  }

  // $e0 op e1 op e2$ in [begin, end) of the file; false (reported) if it does not parse
  bool title_math(std::uint32_t begin, std::uint32_t end, TitlePart& part) {
    Parser sub(file_, sink_, limits_, lex_range(file_, begin, end, sink_));
    sub.end_name_ = "the closing '$'";
    try {
      if (sub.at(Tok::eof))
        sub.fail(Code::unexpected_token, {begin - 1, end + 1}, "empty math in a title");
      part.math.push_back(sub.expression());
      while (auto k = relation_kind(sub.peek().kind)) {
        sub.next();
        part.relations.push_back(*k);
        part.math.push_back(sub.expression());
      }
      if (!sub.at(Tok::eof)) sub.expected("a relation or the closing '$'");
      sub.report_stray_breaks();
      return true;
    } catch (const SyntaxError&) {
      return false;
    }
  }

  static std::optional<Relation::Kind> relation_kind(Tok t) {
    switch (t) {
      case Tok::equals: return Relation::Kind::eq;
      case Tok::not_equals: return Relation::Kind::ne;
      case Tok::greater: return Relation::Kind::gt;
      case Tok::greater_equal: return Relation::Kind::ge;
      case Tok::less: return Relation::Kind::lt;
      case Tok::less_equal: return Relation::Kind::le;
      default: return std::nullopt;
    }
  }

  // The author's line breaks inside the step's expression belong to it; a break anywhere else
  // (before '=', after 'by', in a declaration) has nothing to break and is an error.
  void take_breaks(Step& s) {
    std::vector<PendingBreak> rest;
    for (const auto& b : pending_breaks_) {
      if (b.before > s.span.begin && b.before < s.span.end)
        s.breaks.push_back(b.before);
      else
        rest.push_back(b);
    }
    pending_breaks_ = std::move(rest);
    report_stray_breaks();
  }
  void report_stray_breaks() {
    for (const auto& b : pending_breaks_)
      sink_.error(
          Code::unexpected_token, b.span,
          "a line break '\\\\' goes inside a step, between two terms",
          {"write it before a '+', '-' or factor of a step's expression: = a + b \\\\ + c"});
    pending_breaks_.clear();
  }

  // ---- expressions ----
  // One level of nesting per bracket the parser is inside: ( ), [ ], | |, and a call's ( ).
  // Each level costs the recursive descent a fixed number of frames (primary -> expression ->
  // term -> unary -> postfix -> primary), so bounding the levels bounds the parser's stack;
  // everything that does not open a bracket is parsed in loops and bounded by height instead.
  struct Nest {
    Parser& p;
    explicit Nest(Parser& parser, Span opening) : p(parser) {
      if (++p.nesting_ > p.limits_.max_nesting) {
        p.nesting_ = 0;
        p.fail(Code::nesting_too_deep, opening,
               "expression nested too deeply: more than " + std::to_string(p.limits_.max_nesting) +
                   " levels of parentheses, brackets and calls",
               {"split it with 'let' abbreviations"});
      }
    }
    ~Nest() {
      if (p.nesting_ > 0) --p.nesting_;
    }
  };

  // Chains (x + x + ... + x, - - x, x^2^2, x^T^T) are built iteratively but make deep trees;
  // later passes recurse over them, so their height is bounded here with a diagnostic instead
  // of a crash.
  ExprPtr bounded(ExprPtr e) {
    if (e->height > limits_.max_height)
      fail(Code::nesting_too_deep, e->span,
           "expression too long: more than " + std::to_string(limits_.max_height) +
               " operations in a row",
           {"split it with 'let' abbreviations"});
    return e;
  }

  // One level of left-associative operators: operand ((a | b) operand)*, built in a loop.
  ExprPtr left_associative(ExprPtr (Parser::*operand)(), Tok a, K a_kind, Tok b, K b_kind) {
    ExprPtr lhs = (this->*operand)();
    while (at(a) || at(b)) {
      const K k = next().kind == a ? a_kind : b_kind;
      ExprPtr rhs = (this->*operand)();
      lhs = bounded(Expr::make(k, lhs->span.to(rhs->span), {lhs, rhs}));
    }
    return lhs;
  }

  // expression := term (("+" | "-") term)*
  ExprPtr expression() {
    return left_associative(&Parser::term, Tok::plus, K::add, Tok::minus, K::sub);
  }

  // term := unary (("*" | "/") unary)*
  ExprPtr term() { return left_associative(&Parser::unary, Tok::star, K::mul, Tok::slash, K::div); }

  // Prefix signs in a loop: a run of them must not recurse once per sign.
  ExprPtr unary() {
    std::vector<Span> minus_signs;
    while (at(Tok::minus) || at(Tok::plus)) {
      const Token& sign = next();
      if (sign.kind == Tok::minus) minus_signs.push_back(sign.span);
    }
    ExprPtr e = postfix();
    for (auto it = minus_signs.rbegin(); it != minus_signs.rend(); ++it)
      e = bounded(Expr::make(K::neg, it->to(e->span), {e}));
    return e;
  }

  // postfix := primary { "[" index "]" | "^T" | "^" exponent }, no power right after a power
  ExprPtr postfix() {
    ExprPtr e = primary();
    bool after_power = false;
    while (true) {
      // x[1], M[2, 3]: an index needs its '[' right after what it indexes, as a call its '('
      if (at(Tok::lbracket) && peek().span.begin == last_.end) {
        e = bounded(index(e));
        after_power = false;
        continue;
      }
      if (!at(Tok::caret)) break;
      next();
      if (at_word("T")) {
        next();
        e = bounded(Expr::make(K::transpose, from(e->span), {e}));
        after_power = false;
        continue;
      }
      // a^b^c is (a^b)^c to some readers and a^(b^c) to most (2^3^2: 64 or 512): refused
      if (after_power)
        fail(Code::unexpected_token, last_,
             "a power of a power: a^b^c could be (a^b)^c or a^(b^c), which differ",
             {"write the parentheses: (a^b)^c or a^(b^c)"});
      after_power = true;
      ExprPtr exponent;
      if (at(Tok::minus)) {
        const Span b = next().span;
        ExprPtr inner = primary();
        exponent = Expr::make(K::neg, b.to(inner->span), {inner});
      } else {
        exponent = primary();
      }
      e = bounded(Expr::make(K::power, e->span.to(exponent->span), {e, exponent}));
    }
    return e;
  }

  ExprPtr index(const ExprPtr& base) {
    const Nest n(*this, peek().span);
    const Span b = next().span;
    ++depth_;
    std::vector<ExprPtr> parts{base, expression()};
    while (accept(Tok::comma)) parts.push_back(expression());
    close(Tok::rbracket, b);
    if (parts.size() > 3)
      fail(Code::unexpected_token, base->span.to(last_),
           "an index is one number (x[1], q[0]) or two (M[2, 3])",
           {"found " + std::to_string(parts.size() - 1) + " indices"});
    return Expr::make(K::index, from(base->span), std::move(parts));
  }

  // primary = NUMBER | NAME | NAME "(" [ expr { "," expr } ] ")" | "(" expr ")"
  //         | "(" expr "," expr ")" | "[" expr { "," expr } "]" | "|" expr "|"
  ExprPtr primary() {
    const Token& t = peek();
    switch (t.kind) {
      case Tok::number: next(); return Expr::make(K::number, t.span, {}, std::string(t.text));
      case Tok::ident: return name_or_call();
      case Tok::lparen: return group_or_pair();
      case Tok::lbracket: return vector_or_matrix();
      case Tok::bar: {
        const Nest n(*this, t.span);
        const Span b = next().span;
        ++depth_;
        ExprPtr e = expression();
        close(Tok::bar, b);
        return Expr::make(K::bars, from(b), {e});
      }
      case Tok::rparen:
      case Tok::rbracket:
        fail(Code::unbalanced_bracket, t.span,
             "unexpected " + std::string(describe(t.kind)) + " without a matching opening bracket");
      case Tok::invalid: throw SyntaxError{};  // already reported by the lexer
      default: expected("an expression");
    }
  }

  // NAME | NAME "(" [ expr { "," expr } ] ")": a call when '(' follows the name directly
  ExprPtr name_or_call() {
    const Token& t =
        peek();  // a keyword is refused before it is consumed: `end` still ends the block
    if (is_keyword(t.text) && t.text != "vector")
      fail(Code::unexpected_token, t.span,
           "expected an expression, found the keyword '" + std::string(t.text) + "'");
    const Token id = next();
    if (!(at(Tok::lparen) && toks_[pos_].kind == Tok::lparen))
      return Expr::make(K::name, id.span, {}, std::string(id.text));
    const Nest n(*this, peek().span);
    next();
    ++depth_;
    std::vector<ExprPtr> args;
    if (!at(Tok::rparen)) {
      args.push_back(expression());
      while (accept(Tok::comma)) args.push_back(expression());
    }
    close(Tok::rparen, id.span);
    return Expr::make(K::call, from(id.span), std::move(args), std::string(id.text));
  }

  // "(" expr ")" | "(" expr "," expr ")": a group or a quaternion (scalar, vector)
  ExprPtr group_or_pair() {
    const Nest n(*this, peek().span);
    const Span b = next().span;
    ++depth_;
    std::vector<ExprPtr> parts{expression()};
    while (accept(Tok::comma)) parts.push_back(expression());
    close(Tok::rparen, b);
    if (parts.size() == 1) return Expr::make(K::group, from(b), std::move(parts));
    if (parts.size() != 2)
      fail(Code::unexpected_token, from(b), "a quaternion is written as a pair (scalar, vector)",
           {"found " + std::to_string(parts.size()) + " parts; a vector is written [a, b, c]"});
    return Expr::make(K::pair, from(b), std::move(parts));
  }

  // "[" expr { "," expr } "]": a vector, or a matrix when its first element is a bracketed row
  ExprPtr vector_or_matrix() {
    const Nest n(*this, peek().span);
    const Span b = next().span;
    ++depth_;
    std::vector<ExprPtr> elems;
    if (!at(Tok::rbracket)) {
      elems.push_back(expression());
      while (accept(Tok::comma)) elems.push_back(expression());
    }
    close(Tok::rbracket, b);
    const bool rows = !elems.empty() && elems[0]->kind == K::vector &&
                      file_.slice(elems[0]->span).substr(0, 1) == "[";
    return Expr::make(rows ? K::matrix : K::vector, from(b), std::move(elems));
  }

  void close(Tok k, Span opened) {
    if (!at(k)) {
      const Token& t = peek();
      sink_.error(Code::unbalanced_bracket, t.span,
                  "expected " + std::string(describe(k)) + " to close the bracket opened at " +
                      diag::position(file_, opened) + ", found " + found(t));
      throw SyntaxError{};
    }
    next();
    --depth_;
  }

  const SourceFile& file_;
  diag::Sink& sink_;
  ParseLimits limits_;
  std::vector<Token> toks_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  unsigned nesting_ = 0;
  Span last_;
  struct PendingBreak {
    Span span;             // of the \\ token
    std::uint32_t before;  // where the token after it begins
  };
  std::vector<PendingBreak> pending_breaks_;
  std::string_view end_name_;  // what the end of the tokens is called: empty for the file's end
};

}  // namespace

bool is_keyword(std::string_view w) {
  if (is_statement_keyword(w)) return true;
  for (auto k : kOtherKeywords)
    if (w == k) return true;
  return false;
}

File parse(const SourceFile& file, diag::Sink& sink, const ParseLimits& limits) {
  return Parser(file, sink, limits).parse_file();
}

}  // namespace dc::syntax
