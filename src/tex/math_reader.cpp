#include "tex/math_reader.h"

#include <algorithm>
#include <array>
#include <map>
#include <optional>

namespace dc::tex {

namespace {

using Kind = MathToken::Kind;
using Tokens = std::vector<MathToken>;

constexpr unsigned kMaxDepth = 100;

// A piece of reading. `atomic`: a name, number, call or bracketed text, which a product or a
// power may take as it is; anything else is parenthesised first.
// `shape`: what the reader can tell of its shape (names, S, I, cross, dot, ...), enough to read
// `\cdot` between two vectors as the dot product; the type checker decides everything else.
struct Piece {
  std::string text;
  bool atomic = true;
  Shape shape = Shape::other;
};

// The shape of a product a*b, as the language's type rules give it, where the reader knows both.
Shape product_shape(Shape a, Shape b) {
  if (a == Shape::scalar) return b;
  if (b == Shape::scalar) return a;
  if (a == Shape::matrix && (b == Shape::vector || b == Shape::matrix)) return b;
  if (a == Shape::row && b == Shape::vector) return Shape::scalar;
  if (a == Shape::vector && b == Shape::row) return Shape::matrix;
  if (a == Shape::quaternion && b == Shape::quaternion) return Shape::quaternion;
  return Shape::other;
}

std::string wrap(const Piece& p) { return p.atomic ? p.text : "(" + p.text + ")"; }

bool one_of(std::string_view s, std::initializer_list<std::string_view> list) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

// Commands that style a letter: the styled letter is a different symbol on a slide (bold q is
// the quaternion, bold italic q its vector part), so each is its own atom.
bool is_font(std::string_view c) {
  return one_of(
      c, {"\\mathbf",  "\\boldsymbol", "\\bm",       "\\mathrm", "\\mathsf",   "\\mathit",
          "\\mathcal", "\\mathbb",     "\\mathfrak", "\\vec",    "\\hat",      "\\tilde",
          "\\check",   "\\dot",        "\\ddot",     "\\breve",  "\\mathring", "\\operatorname",
          "\\symbf",   "\\mathbfit",   "\\text",     "\\textrm"});
}

bool is_spacing(std::string_view c) {
  return one_of(
      c, {"\\,", "\\;", "\\:", "\\!", "\\ ", "\\quad", "\\qquad", "\\thinspace", "\\medspace",
          "\\thickspace", "\\enspace", "\\displaystyle", "\\textstyle", "\\nolimits"});
}

// \sin x, \cos(x): TeX's function names, and the language's function each is read as.
const std::map<std::string, std::string>& tex_functions() {
  static const std::map<std::string, std::string> m{{"\\sin", "sin"},
                                                    {"\\cos", "cos"},
                                                    {"\\tan", "tan"},
                                                    {"\\exp", "exp"},
                                                    {"\\ln", "log"},
                                                    {"\\log", "log"},
                                                    {"\\det", "det"},
                                                    {"\\arccos", "acos"},
                                                    {"\\arcsin", "asin"},
                                                    {"\\arctan", "atan"},
                                                    {"\\operatorname{tr}", "trace"},
                                                    {"\\mathrm{tr}", "trace"},
                                                    {"\\operatorname{trace}", "trace"},
                                                    {"\\mathrm{trace}", "trace"},
                                                    {"\\operatorname{atan2}", "atan2"},
                                                    {"\\mathrm{atan2}", "atan2"},
                                                    {"\\operatorname{det}", "det"},
                                                    {"\\mathrm{det}", "det"},
                                                    {"\\operatorname{Re}", "re"},
                                                    {"\\mathrm{Re}", "re"},
                                                    {"\\Re", "re"},
                                                    {"\\operatorname{vec}", "vec"},
                                                    {"\\mathrm{vec}", "vec"}};
  return m;
}

bool is_greek(std::string_view c) {
  return one_of(c, {"\\alpha",  "\\beta",    "\\gamma", "\\delta",    "\\epsilon", "\\varepsilon",
                    "\\zeta",   "\\eta",     "\\theta", "\\vartheta", "\\iota",    "\\kappa",
                    "\\lambda", "\\mu",      "\\nu",    "\\xi",       "\\rho",     "\\sigma",
                    "\\tau",    "\\upsilon", "\\phi",   "\\varphi",   "\\chi",     "\\psi",
                    "\\omega",  "\\Gamma",   "\\Delta", "\\Theta",    "\\Lambda",  "\\Xi",
                    "\\Pi",     "\\Sigma",   "\\Phi",   "\\Psi",      "\\Omega",   "\\pi"});
}

bool is_transpose(std::string_view key) {
  return one_of(key, {"T", "\\top", "\\intercal", "\\mathsf{T}", "\\mathrm{T}", "\\mathbf{T}",
                      "\\mathit{T}", "\\text{T}", "\\textrm{T}", "\\scriptscriptstyle{T}"});
}

bool is_skew(std::string_view key) {
  return one_of(
      key, {"S", "\\mathsf{S}", "\\mathrm{S}", "\\mathbf{S}", "\\boldsymbol{S}", "\\mathit{S}"});
}

bool is_identity(std::string_view key) {
  return one_of(key, {"I", "\\mathbf{I}", "\\mathrm{I}", "\\mathsf{I}", "\\mathbb{I}",
                      "\\boldsymbol{I}", "E"});
}

// The canonical text of tokens: a font command or script without braces gets them, so that
// `\mathbf q`, `\mathbf{q}`, `R_Q` and `R_{Q}` compare as TeX means them.
std::string canonical(Tokens::const_iterator b, Tokens::const_iterator e) {
  std::string out;
  for (auto it = b; it != e; ++it) {
    if (it->kind == Kind::end) break;
    out += it->text;
    const bool takes_argument =
        (it->kind == Kind::command && is_font(it->text)) || it->text == "_" || it->text == "^";
    if (takes_argument && it + 1 != e && !(it + 1)->is("{") && (it + 1)->kind != Kind::end) {
      ++it;
      out += "{" + it->text + "}";
    }
  }
  return out;
}

class Reader {
 public:
  // Spacing commands are dropped, but remembered on the next token: `a\,b` is a product of
  // two names even where `ab` would also spell one.
  Reader(const Tokens& tokens, const Vocabulary& v) : v_(v) {
    bool spaced = false;
    const Tokens plain = without_presentation(expanded(tokens, 0));
    for (const auto& t : plain) {
      if (t.kind == Kind::command && is_spacing(t.text)) {
        spaced = true;
        continue;
      }
      t_.push_back(t);
      t_.back().spaced = t_.back().spaced || spaced;
      spaced = false;
    }
  }

  // The document's \newcommand macros expanded as TeX would (the header's `macro` lines, read
  // in the language, take precedence). Bounded: a macro that uses itself is an error.
  Tokens expanded(const Tokens& in, unsigned depth) const {
    if (v_.tex_macros.empty()) return in;
    if (depth > 20)
      throw ReadError(in.empty() ? 0 : in.front().offset,
                      "macros nested more than 20 deep (one that uses itself?)");
    Tokens out;
    for (std::size_t i = 0; i < in.size(); ++i) {
      const MathToken& t = in[i];
      const auto m = t.kind == Kind::command && !v_.macros.count(t.text)
                         ? v_.tex_macros.find(t.text)
                         : v_.tex_macros.end();
      if (m == v_.tex_macros.end()) {
        out.push_back(t);
        continue;
      }
      std::vector<Tokens> args;
      std::size_t k = i + 1;
      for (unsigned a = 0; a < m->second.arity; ++a) {
        const std::size_t e = group_end(in, k);
        const bool braced = k < in.size() && in[k].is("{");
        args.emplace_back(in.begin() + long(braced ? k + 1 : k),
                          in.begin() + long(braced && e > k ? e - 1 : e));
        k = e;
      }
      Tokens body;
      for (MathToken b : lex_math(m->second.body)) {
        if (b.kind == Kind::end) break;
        b.offset = t.offset;  // errors point at the use
        if (!body.empty() && body.back().is("#") && b.kind == Kind::number) {
          body.pop_back();
          const std::size_t p = std::size_t(b.text[0] - '0');
          if (p >= 1 && p <= args.size())
            body.insert(body.end(), args[p - 1].begin(), args[p - 1].end());
          if (b.text.size() > 1) body.push_back({Kind::number, b.text.substr(1), t.offset});
          continue;
        }
        body.push_back(b);
      }
      body.insert(body.begin(), {Kind::symbol, "{", t.offset});  // a macro's body is one group
      body.push_back({Kind::symbol, "}", t.offset});
      const Tokens inner = expanded(body, depth + 1);
      out.insert(out.end(), inner.begin(), inner.end());
      if (out.size() > 200000)
        throw ReadError(t.offset, "macros expand to more than 200000 tokens");
      i = k - 1;
    }
    return out;
  }

  // What only changes how the math looks, never what it says: Beamer's overlays
  // (\only<2->{x}, \uncover, \visible, \onslide, \alert, \pause), colour (\color{red},
  // \textcolor{red}{x}), \boxed{x}, \underbrace{x}_{note} and \overbrace{x}^{note}; \phantom{x}
  // is nothing. The wrapped x is kept as a {group}.
  static Tokens without_presentation(const Tokens& in) {
    Tokens out;
    for (std::size_t i = 0; i < in.size(); ++i) {
      const MathToken& t = in[i];
      const bool wrapper =
          t.kind == Kind::command &&
          one_of(t.text,
                 {"\\only", "\\uncover", "\\visible", "\\onslide", "\\alert", "\\boxed",
                  "\\textcolor", "\\color", "\\underbrace", "\\overbrace", "\\phantom",
                  "\\hphantom", "\\vphantom", "\\pause", "\\mathstrut", "\\strut", "\\invisible"});
      if (!wrapper) {
        out.push_back(t);
        continue;
      }
      std::size_t k = i + 1;
      if (k < in.size() && in[k].is("<"))  // an overlay specification <2->
        while (k < in.size() && !in[k].is(">")) ++k;
      if (k < in.size() && in[k].is(">")) ++k;
      if (t.is("\\pause") || t.is("\\mathstrut") || t.is("\\strut") ||
          (t.is("\\onslide") && !(k < in.size() && in[k].is("{")))) {
        i = k - 1;
        continue;
      }
      if (t.is("\\textcolor") || t.is("\\color")) k = group_end(in, k);  // the colour
      if (t.is("\\color")) {
        i = k - 1;
        continue;
      }
      const std::size_t body_end = group_end(in, k);
      const bool nothing = t.is("\\phantom") || t.is("\\hphantom") || t.is("\\vphantom");
      if (!nothing) out.insert(out.end(), in.begin() + long(k), in.begin() + long(body_end));
      i = body_end - 1;
      // the note under an \underbrace or over an \overbrace
      if ((t.is("\\underbrace") && body_end < in.size() && in[body_end].is("_")) ||
          (t.is("\\overbrace") && body_end < in.size() && in[body_end].is("^")))
        i = group_end(in, body_end + 1) - 1;
    }
    return out;
  }

  // The index after the {group} or single token at in[k] (never past the end token).
  static std::size_t group_end(const Tokens& in, std::size_t k) {
    if (k >= in.size() || in[k].kind == Kind::end) return k;
    if (!in[k].is("{")) return k + 1;
    int level = 0;
    for (; k < in.size() && in[k].kind != Kind::end; ++k) {
      if (in[k].is("{")) ++level;
      if (in[k].is("}") && --level == 0) return k + 1;
    }
    return k;
  }

  std::string whole() {
    const Piece p = sum();
    if (!at_end()) fail(peek(), "'" + peek().text + "' is not understood here");
    return p.text;
  }

 private:
  Tokens t_;
  std::size_t i_ = 0;
  const Vocabulary& v_;
  unsigned depth_ = 0, bars_ = 0, double_bars_ = 0;

  // ---- tokens ----
  const MathToken& peek(std::size_t k = 0) const { return t_[std::min(i_ + k, t_.size() - 1)]; }
  const MathToken& take() {
    const MathToken& t = t_[i_];
    if (i_ + 1 < t_.size()) ++i_;
    return t;
  }
  bool at(std::string_view s) const { return peek().is(s); }
  bool at_end() const { return peek().kind == Kind::end; }
  [[noreturn]] void fail(const MathToken& t, const std::string& what,
                         std::vector<std::string> notes = {}) const {
    throw ReadError(t.offset, what, std::move(notes));
  }
  void expect(std::string_view s, const std::string& what) {
    if (!at(s))
      fail(peek(),
           "expected " + what + (at_end() ? " before the end" : ", found '" + peek().text + "'"));
    take();
  }

  struct Deeper {
    Reader& r;
    explicit Deeper(Reader& reader) : r(reader) {
      if (++r.depth_ > kMaxDepth) r.fail(r.peek(), "nested too deeply (more than 100 levels)");
    }
    ~Deeper() { --r.depth_; }
  };

  // A script or command argument: the tokens of a {group}, or one token.
  Tokens argument(const std::string& of) {
    if (at_end()) fail(peek(), of + " needs an argument");
    if (!at("{")) {
      const MathToken t = take();
      if (t.kind == Kind::number && t.text.size() > 1)
        fail(t,
             "TeX takes only the digit " + t.text.substr(0, 1) + " here; write {" + t.text + "}");
      if (t.kind == Kind::command && is_font(t.text) && at("{")) {  // x^\mathsf{T}, as LaTeX allows
        Tokens styled{t};
        Tokens inner = argument(t.text);
        styled.push_back({Kind::symbol, "{", t.offset});
        styled.insert(styled.end(), inner.begin(), inner.end() - 1);
        styled.push_back({Kind::symbol, "}", inner.back().offset});
        styled.push_back(inner.back());
        return styled;
      }
      return {t, {Kind::end, "", t.offset + std::uint32_t(t.text.size())}};
    }
    const MathToken& open = take();
    Tokens inner;
    int level = 1;
    while (true) {
      if (at_end()) fail(open, "this '{' is not closed");
      if (at("{")) ++level;
      if (at("}") && --level == 0) break;
      inner.push_back(take());
    }
    inner.push_back({Kind::end, "", take().offset});
    return inner;
  }

  std::string read_tokens(const Tokens& tokens) const {
    Reader sub(tokens, v_);
    sub.depth_ = depth_ + 1;
    if (sub.depth_ > kMaxDepth) fail(tokens.front(), "nested too deeply (more than 100 levels)");
    return sub.whole();
  }

  // ---- sums, products ----
  Piece sum() {
    Deeper guard(*this);
    std::string out;
    bool single = true;
    if (at("+"))
      take();
    else if (at("-") || at("\u2212")) {
      take();
      out = "-";
      single = false;
    }
    const Piece first = term();
    out += first.text;
    while (at("+") || at("-") || at("\u2212")) {
      out += take().is("+") ? " + " : " - ";
      out += term().text;
      single = false;
    }
    return {out, single && first.atomic, first.shape};
  }

  bool starts_factor(const MathToken& t) const {
    switch (t.kind) {
      case Kind::letter:
      case Kind::number: return true;
      case Kind::end: return false;
      case Kind::symbol:
        if (t.text == "|") return bars_ == 0;
        return t.text == "(" || t.text == "[" || t.text == "{";
      case Kind::command:
        if (t.text == "\\|" || t.text == "\\Vert") return double_bars_ == 0;
        return !one_of(t.text,
                       {"\\cdot",   "\\times", "\\\\",         "\\end",      "\\rvert", "\\rVert",
                        "\\neq",    "\\ne",    "\\le",         "\\leq",      "\\ge",    "\\geq",
                        "\\approx", "\\equiv", "\\Rightarrow", "\\implies",  "\\iff",   "\\to",
                        "\\mapsto", "\\pm",    "\\mp",         "\\ldots",    "\\cdots", "\\dots",
                        "\\vdots",  "\\label", "\\tag",        "\\nonumber", "\\notag", "&"});
    }
    return false;
  }

  Piece term() {
    Piece acc = factor();
    bool crossed = false;  // acc ends in a \times b, unbracketed
    while (true) {
      if (crossed && at("\\times"))
        fail(peek(),
             "a \\times b \\times c could be (a \\times b) \\times c or a \\times (b \\times c), "
             "which differ; "
             "write the parentheses");
      crossed = at("\\times");
      if (at("\\cdot") || at("*") || at("\\ast")) {
        take();
        const Piece b = factor();
        // p \cdot q of two vectors is their dot product, as slides write it
        if (acc.shape == Shape::vector && b.shape == Shape::vector)
          acc = {"dot(" + acc.text + ", " + b.text + ")", true, Shape::scalar};
        else
          acc = {acc.text + "*" + wrap(b), false, product_shape(acc.shape, b.shape)};
      } else if (at("\\times")) {
        take();
        acc = {"cross(" + acc.text + ", " + factor().text + ")", true, Shape::vector};
      } else if (at("/")) {
        take();
        const Piece b = factor();
        acc = {acc.text + "/" + wrap(b), false, acc.shape};
        if (starts_factor(peek()))
          fail(peek(),
               "a/b c could be (a/b) c or a/(b c), which differ; write the parentheses or \\frac");
      } else if (starts_factor(peek())) {
        const Piece b = factor();
        acc = {acc.text + "*" + wrap(b), false, product_shape(acc.shape, b.shape)};
      } else {
        return acc;
      }
    }
  }

  Piece factor() {
    if (at("-") || at("\u2212")) {  // after \cdot or in a script: -x
      take();
      const Piece f = factor();
      return {"(-" + wrap(f) + ")", true, f.shape};
    }
    Piece p = primary();
    if (at("^")) {
      const MathToken& hat = take();
      p = superscript(p, hat, argument("'^'"));
    }
    // TeX stops on a second superscript ("Double superscript"); reading 2^3^2 as (2^3)^2 would
    // check 64 where a reader may mean 2^(3^2) = 512
    if (at("^")) fail(peek(), "a second superscript", {"group it: {2^3}^2, or 2^{3^2}"});
    if (at("'"))
      fail(peek(), "primes are not understood: give the primed symbol a name and a notation");
    if (at("_")) fail(peek(), "a subscript here is not understood (only names take subscripts)");
    return p;
  }

  Piece superscript(const Piece& base, const MathToken& hat, const Tokens& s) const {
    const std::string key = canonical(s.begin(), s.end());
    if (is_transpose(key)) {
      const Shape t = base.shape == Shape::vector ? Shape::row
                      : base.shape == Shape::row  ? Shape::vector
                                                  : base.shape;
      return {wrap(base) + "^T", true, t};
    }
    if (key == "*" || key == "\\ast" || key == "\\star")
      return {"conj(" + base.text + ")", true, base.shape};
    if (key.empty()) fail(hat, "an empty superscript");
    const std::string e = read_tokens(s);
    const bool number = std::all_of(e.begin() + (e[0] == '-' ? 1 : 0), e.end(), [](char c) {
      return std::isdigit(static_cast<unsigned char>(c));
    });
    return {wrap(base) + "^" + (number ? e : "(" + e + ")"), true, base.shape};
  }

  // ---- primaries ----
  Piece primary() {
    Deeper guard(*this);
    const MathToken& t = peek();
    if (t.is("(")) return parenthesised();
    if (t.is("[")) return bracketed("]");
    if (t.is("{")) return bracketed("}");
    if (t.is("|") || t.is("\\vert") || t.is("\\lvert"))
      return norm(bars_, {"|", "\\vert", "\\rvert"});
    if (t.is("\\|") || t.is("\\Vert") || t.is("\\lVert"))
      return norm(double_bars_, {"\\|", "\\Vert", "\\rVert"});
    if (t.kind == Kind::number) return {take().text, true, Shape::scalar};
    if (t.is("\\frac") || t.is("\\dfrac") || t.is("\\tfrac")) return fraction();
    if (t.is("\\sqrt")) return root();
    if (t.is("\\bar") || t.is("\\overline")) return conjugate();
    if (t.is("\\begin")) return matrix();
    if (const auto f = function_name(); !f.empty()) return function_call(f);
    if (t.kind == Kind::command && v_.macros.count(t.text)) return macro();
    if (t.kind == Kind::letter || (t.kind == Kind::command &&
                                   (is_font(t.text) || is_greek(t.text) || v_.atoms.count(t.text))))
      return atom();
    if (t.kind == Kind::end) fail(t, "an expression is missing here");
    fail(t, "'" + t.text + "' is not understood here",
         {"derivcheck reads the math of derivations (docs/tex.md); a macro can be given a meaning "
          "with "
          "% derivcheck: macro \\NAME{1} = EXPR"});
  }

  Piece parenthesised() {
    take();
    const Piece a = sum();
    if (at(",")) {
      take();
      const Piece b = sum();
      expect(")", "')' closing the pair");
      return {"(" + a.text + ", " + b.text + ")", true, Shape::quaternion};
    }
    expect(")", "')'");
    return {"(" + a.text + ")", true, a.shape};
  }

  Piece bracketed(std::string_view close) {
    const MathToken& o = take();
    if (at(close)) fail(o, "empty brackets");
    const Piece a = sum();
    expect(close, "'" + std::string(close) + "'");
    return {"(" + a.text + ")", true, a.shape};
  }

  Piece norm(unsigned& open_count, std::initializer_list<std::string_view> closers) {
    take();
    ++open_count;
    const Piece a = sum();
    --open_count;
    if (std::none_of(closers.begin(), closers.end(), [&](std::string_view c) { return at(c); }))
      fail(peek(), "expected the closing bar of the norm");
    take();
    return {"|" + a.text + "|", true, Shape::scalar};
  }

  Piece fraction() {
    const MathToken& f = take();
    const std::string num = read_tokens(argument(f.text));
    const std::string den = read_tokens(argument(f.text));
    return {"(" + num + ")/(" + den + ")", false, Shape::other};
  }

  Piece root() {
    take();
    if (at("[")) fail(peek(), "only square roots are understood");
    return {"sqrt(" + read_tokens(argument("\\sqrt")) + ")", true, Shape::scalar};
  }

  Piece conjugate() {
    const std::size_t start = i_;
    take();
    const Tokens arg = argument("\\bar");
    Tokens whole(t_.begin() + long(start), t_.begin() + long(i_));
    if (const auto p = known_atom(canonical(whole.begin(), whole.end()), whole.front())) return *p;
    return {"conj(" + read_tokens(arg) + ")", true, Shape::other};
  }

  Piece matrix() {
    const MathToken& b = take();
    const std::string env = environment_name();
    if (!one_of(env, {"bmatrix", "pmatrix", "matrix", "Bmatrix"}))
      fail(b, "the environment '" + env +
                  "' is not understood inside math (bmatrix, pmatrix and matrix are)");
    std::vector<std::vector<std::string>> rows(1);
    while (true) {
      rows.back().push_back(sum().text);
      if (at("&"))
        take();
      else if (at("\\\\")) {
        take();
        if (at("\\end")) break;
        rows.emplace_back();
      } else
        break;
    }
    expect("\\end", "'\\end{" + env + "}'");
    if (environment_name() != env)
      fail(b, "this \\begin{" + env + "} is closed by another environment");
    const bool column = rows.front().size() == 1, row = rows.size() == 1;
    return {matrix_text(rows, b), true, column ? Shape::vector : row ? Shape::row : Shape::matrix};
  }

  std::string environment_name() {
    expect("{", "'{'");
    std::string name;
    while (peek().kind == Kind::letter || at("*")) name += take().text;
    expect("}", "'}'");
    return name;
  }

  std::string matrix_text(const std::vector<std::vector<std::string>>& rows,
                          const MathToken& at_begin) const {
    for (const auto& r : rows)
      if (r.size() != rows.front().size())
        fail(at_begin, "the rows of this matrix have different lengths");
    auto join = [](const std::vector<std::string>& xs) {
      std::string out = "[";
      for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + xs[i];
      return out + "]";
    };
    if (rows.front().size() == 1) {  // a column: a vector
      std::vector<std::string> column;
      for (const auto& r : rows) column.push_back(r.front());
      return join(column);
    }
    if (rows.size() == 1) return join(rows.front()) + "^T";  // a row vector
    std::vector<std::string> joined;
    for (const auto& r : rows) joined.push_back(join(r));
    return join(joined);
  }

  // \sin, or \operatorname{tr}: the language's function, or "".
  std::string function_name() const {
    const MathToken& t = peek();
    if (t.kind != Kind::command) return "";
    const auto& fs = tex_functions();
    if (auto it = fs.find(t.text); it != fs.end()) return it->second;
    if ((t.is("\\operatorname") || t.is("\\mathrm")) && peek(1).is("{")) {
      std::string word;
      for (std::size_t k = 2; peek(k).kind == Kind::letter || peek(k).kind == Kind::number; ++k)
        word += peek(k).text;
      if (auto it = fs.find(t.text + "{" + word + "}"); it != fs.end()) return it->second;
    }
    return "";
  }

  Piece function_call(const std::string& name) {
    const MathToken& f = take();
    if (f.is("\\operatorname") || f.is("\\mathrm")) argument(f.text);
    std::optional<MathToken> hat;
    Tokens power;
    if (at("^")) {
      hat = take();
      power = argument("'^'");
    }
    Piece call;
    if (at("(")) {
      take();
      std::string args = sum().text;
      while (at(",")) {
        take();
        args += ", " + sum().text;
      }
      expect(")", "')' closing the arguments of " + f.text);
      call = {name + "(" + args + ")", true, Shape::scalar};
    } else {
      const Piece arg = factor();
      call = {name + "(" + arg.text + ")", true, Shape::scalar};
      // `\sin\theta x` is ambiguous; `\sin\theta\,x` (an explicit space) and `\sin\theta\cos\theta` are not
      if (starts_factor(peek()) && function_name().empty() && !peek().spaced) {
        const std::size_t save = i_;
        const Piece next = factor();
        i_ = save;
        fail(f,
             "'" + f.text + "' without parentheses could be read two ways: " + call.text + "*" +
                 wrap(next) + " or " + name + "(" + arg.text + "*" + wrap(next) + ")",
             {"write " + f.text + "(...) around its argument"});
      }
    }
    if (hat) {
      if (canonical(power.begin(), power.end()) == "-1")
        fail(*hat, f.text + "^{-1} could be the inverse function or 1/" + f.text +
                       "; write the one you mean");
      const std::string e = read_tokens(power);
      call = {call.text + "^" + e, true, Shape::scalar};
    }
    return call;
  }

  // \RQ{q}: the macro's body with #k replaced by the reading of argument k, parenthesised.
  Piece macro() {
    const MathToken& m = take();
    const Macro& def = v_.macros.at(m.text);
    std::vector<std::string> readings;
    for (unsigned k = 0; k < def.arity; ++k)
      readings.push_back("(" + read_tokens(argument(m.text)) + ")");
    std::string body = def.body;
    for (unsigned k = def.arity; k >= 1; --k) {  // #10 before #1
      const std::string mark = "#" + std::to_string(k);
      for (std::size_t at = body.find(mark); at != std::string::npos;
           at = body.find(mark, at + readings[k - 1].size()))
        body.replace(at, mark.size(), readings[k - 1]);
    }
    return {"(" + body + ")", true};
  }

  // ---- atoms: letters, Greek letters, styled letters, with their scripts ----
  std::optional<Piece> known_atom(const std::string& key, const MathToken& where) const {
    if (auto it = v_.shared.find(key); it != v_.shared.end())
      fail(where, "'" + key + "' is the notation of " + it->second + ", so it cannot be read back",
           {"give each name its own notation in the header"});
    if (auto it = v_.atoms.find(key); it != v_.atoms.end())
      return Piece{it->second, true, shape_of_text(it->second)};
    return std::nullopt;
  }

  // The shape of a notation's text: a declared name's, a pure(..) is a quaternion.
  Shape shape_of_text(const std::string& text) const {
    if (auto it = v_.shapes.find(text); it != v_.shapes.end()) return it->second;
    if (text.rfind("pure(", 0) == 0 || text.rfind("conj(", 0) == 0) return Shape::quaternion;
    return Shape::other;
  }

  // The base of an atom and its canonical key: a letter, a command, or a font command with its argument.
  std::string atom_base() {
    const MathToken& t = take();
    if (t.kind == Kind::command && is_font(t.text)) {
      const Tokens arg = argument(t.text);
      return t.text + "{" + canonical(arg.begin(), arg.end()) + "}";
    }
    return t.text;
  }

  Piece atom() {
    const MathToken start = peek();
    std::string key = atom_base();
    if (start.kind == Kind::letter) key = longest_plain_name(key, start);
    std::optional<Tokens> sub, sup;
    std::optional<MathToken> hat;
    while (at("_") || at("^")) {
      const MathToken& op = take();
      auto& slot = op.is("_") ? sub : sup;
      if (slot) fail(op, std::string("a second ") + (op.is("_") ? "subscript" : "superscript"));
      if (op.is("^")) hat = op;
      slot = argument(op.is("_") ? "'_'" : "'^'");
    }
    if (key == "N" && !sub && !sup && at("(") && !v_.shapes.count("N")) return builtin_call("N");
    Piece p = resolve(key, sub, start);
    if (v_.functions.count(p.text)) p = application(p.text, start);
    if (sup) p = superscript(p, *hat, *sup);
    return p;
  }

  // Letters that spell a declared name (`lam`, unstyled): that name, unless the letters are
  // names one by one too; then TeX's reading (a product) and the name differ: refused.
  std::string longest_plain_name(const std::string& first, const MathToken& start) {
    std::string word = first;
    std::size_t k = 0, best = 0;
    std::string best_word;
    while (peek(k).kind == Kind::letter && !peek(k).spaced) {
      word += peek(k).text;
      ++k;
      if (v_.plain_name(word)) best = k, best_word = word;
    }
    if (best == 0) return first;
    bool letters_are_names = v_.atoms.count(first) || v_.plain_name(first);
    for (std::size_t j = 0; j < best && letters_are_names; ++j)
      letters_are_names = v_.atoms.count(peek(j).text) || v_.plain_name(peek(j).text);
    if (letters_are_names)
      fail(start,
           "'" + best_word + "' could be the name " + best_word + " or the product of its letters",
           {"write \\mathrm{" + best_word +
            "} for the name, or put \\, between the letters for the product"});
    for (std::size_t j = 0; j < best; ++j) take();
    return best_word;
  }

  Piece resolve(const std::string& key, const std::optional<Tokens>& sub, const MathToken& where) {
    if (sub) {
      const std::string with_sub = key + "_{" + canonical(sub->begin(), sub->end()) + "}";
      if (const auto p = known_atom(with_sub, where)) return *p;
      if (is_skew(key)) return {"S(" + read_tokens(*sub) + ")", true, Shape::matrix};
      if (is_identity(key) && with_sub == key + "_{3}") return {"I3", true, Shape::matrix};
      const std::string digits = canonical(sub->begin(), sub->end());
      // q_1: the component q1 (by the letter's spelling first: with `notation q0 "q"`, q_1 is q1)
      if (std::all_of(digits.begin(), digits.end(),
                      [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
        if (const auto it = v_.shapes.find(plain(key) + digits); it != v_.shapes.end())
          return {it->first, true, it->second};
        if (const auto base = known_atom(key, where); base && v_.shapes.count(base->text + digits))
          return {base->text + digits, true, v_.shapes.at(base->text + digits)};
        // \boldsymbol{q}_1, M_{32}, \mathbf{q}_0: the language's indexing, v[1], M[3, 2], q[0]
        const auto base = known_atom(key, where);
        const std::string* plain_base = base ? nullptr : v_.plain_name(plain(key));
        const std::string name = base ? base->text : plain_base ? *plain_base : std::string();
        const Shape shape = base         ? base->shape
                            : plain_base ? v_.shapes.at(*plain_base)
                                         : Shape::other;
        if (!name.empty() &&
            (shape == Shape::vector || shape == Shape::row || shape == Shape::quaternion) &&
            digits.size() == 1)
          return {name + "[" + digits + "]", true, Shape::scalar};
        if (!name.empty() && shape == Shape::matrix && digits.size() == 2)
          return {name + "[" + digits.substr(0, 1) + ", " + digits.substr(1) + "]", true,
                  Shape::scalar};
      }
      fail(where, "'" + with_sub + "' is not a name of this file", not_a_name_notes());
    }
    if (const auto p = known_atom(key, where)) return *p;
    if (is_identity(key)) return {"I3", true, Shape::matrix};
    if (key == "\\pi") return {"pi", true, Shape::scalar};
    if (const std::string* name = v_.plain_name(plain(key)))
      return {*name, true, v_.shapes.at(*name)};
    if (is_skew(key)) fail(where, "S needs its vector as a subscript: S_{x}");
    if (key.rfind("\\text", 0) == 0)
      fail(where, "text inside a display (" + key + ") is not read",
           {"move the words out of the math, or put '% derivcheck: skip' before the display"});
    if (v_.shapes.count(plain(key)) && v_.noted.count(plain(key)))
      fail(where,
           "'" + key + "' is not a name of this file: the name " + plain(key) +
               " is written as its notation",
           {"write the TeX the header's notation gives it"});
    fail(where, "'" + key + "' is not a name of this file", not_a_name_notes());
  }

  // The spelling a plain symbol has as a name: \theta is theta, \mathrm{lam} is lam.
  static std::string plain(const std::string& key) {
    for (std::string_view font : {"\\mathrm{", "\\mathit{", "\\operatorname{", "\\text{"})
      if (key.rfind(font, 0) == 0 && key.back() == '}')
        return key.substr(font.size(), key.size() - font.size() - 1);
    return key[0] == '\\' ? key.substr(1) : key;
  }

  static std::vector<std::string> not_a_name_notes() {
    return {
        "declare it in the header (% derivcheck: real x) and, if its TeX is not its name, give it "
        "a "
        "notation (% derivcheck: notation x \"\\mathbf{x}\")"};
  }

  // N(x), the language's own function, where the file has no name N.
  Piece builtin_call(const std::string& name) {
    take();
    const Piece arg = sum();
    expect(")", "')' closing the argument of " + name);
    return {name + "(" + arg.text + ")", true, arg.shape};
  }

  Piece application(const std::string& name, const MathToken& where) {
    if (!at("(")) fail(where, name + " is a function: its arguments go in parentheses");
    take();
    std::string args = sum().text;
    unsigned n = 1;
    while (at(",")) {
      take();
      args += ", " + sum().text;
      ++n;
    }
    expect(")", "')' closing the arguments of " + name);
    if (n != v_.functions.at(name))
      fail(where, name + " takes " + std::to_string(v_.functions.at(name)) + " arguments, found " +
                      std::to_string(n));
    return {name + "(" + args + ")", true};
  }
};

}  // namespace

std::string atom_key(const std::vector<MathToken>& tokens) {
  return canonical(tokens.begin(), tokens.end());
}

std::string read_math(const std::string& math, const Vocabulary& vocabulary) {
  return Reader(lex_math(math), vocabulary).whole();
}

std::string read_math_tokens(const std::vector<MathToken>& tokens, const Vocabulary& vocabulary) {
  return Reader(tokens, vocabulary).whole();
}

}  // namespace dc::tex
