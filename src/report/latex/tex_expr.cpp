#include "report/latex/tex_expr.h"

#include <algorithm>

#include "report/latex/tex_text.h"
#include "sema/builtins.h"
#include "syntax/precedence.h"

namespace dc::report::latex {

namespace {

using syntax::Expr;
using K = syntax::Expr::Kind;

// binding strength: the one table of every expression printer (syntax/precedence.h); LaTeX
// prints no unary level (a leading minus is a product's, and Printed says it leads)
using syntax::Precedence;
constexpr Precedence sum = Precedence::sum, infix = Precedence::infix,
                     product = Precedence::product, postfix = Precedence::postfix,
                     primary = Precedence::primary;

struct Printed {
  std::string tex;
  Precedence prec = primary;
  bool leading_minus = false;  // the text starts with a unary minus
  bool open_function =
      false;  // \sin\theta, \det M: a juxtaposed factor after it needs a thin space
};

const Expr& strip(const Expr& e) { return e.kind == K::group ? strip(*e.args[0]) : e; }

bool starts_with_digit(std::string_view s) { return !s.empty() && s[0] >= '0' && s[0] <= '9'; }
bool ends_with_digit(std::string_view s) {
  return !s.empty() && s.back() >= '0' && s.back() <= '9';
}

// whether x ends in \overline{...}
bool ends_with_overline(std::string_view x) {
  if (x.empty() || x.back() != '}') return false;
  int depth = 0;
  for (std::size_t i = x.size(); i > 0; --i) {
    const char c = x[i - 1];
    if (c == '}') ++depth;
    if (c == '{' && --depth == 0) {
      constexpr std::string_view head = "\\overline";
      return i - 1 >= head.size() && x.substr(i - 1 - head.size(), head.size()) == head;
    }
  }
  return false;
}

// whether x is scripted by a '_' of its own (S_a, a notation "q_0"), not one inside its
// braces, parentheses or brackets ((w, k_1, k_2, k_3) is not: its index needs no second pair)
bool has_own_subscript(std::string_view x) {
  int depth = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const char c = x[i];
    if (c == '\\') {
      ++i;
      continue;
    }
    if (c == '{' || c == '(' || c == '[') ++depth;
    if (c == '}' || c == ')' || c == ']') --depth;
    if (c == '_' && depth == 0) return true;
  }
  return false;
}

class Printer {
 public:
  Printer(const TexNames& names, ParenStyle parens, const std::vector<std::uint32_t>& breaks)
      : names_(names), parens_(parens), breaks_(breaks) {}

  Printed print(const Expr& e) {
    switch (e.kind) {
      case K::number: return {e.text};
      case K::name: return {names_.name(e.text)};
      case K::group: return group(*e.args[0]);
      case K::neg: {
        Printed a = print(*e.args[0]);
        if (a.prec < infix || a.leading_minus) a = wrap(a);
        return {"-" + a.tex, std::min(a.prec, product), true};
      }
      case K::add:
      case K::sub: {
        Printed l = print(*e.args[0]), r = print(*e.args[1]);
        const bool sub_op = e.kind == K::sub;
        if (r.leading_minus || (sub_op && r.prec <= sum)) r = wrap(r);
        return {l.tex + break_at(e) + (sub_op ? " - " : " + ") + r.tex, sum, l.leading_minus};
      }
      case K::mul: return juxtaposed(print(*e.args[0]), print(*e.args[1]), break_at(e));
      case K::div: {
        const Printed n = bare(*e.args[0]), d = bare(*e.args[1]);
        return {"\\frac{" + n.tex + "}{" + d.tex + "}", postfix};
      }
      case K::power: {
        const Expr& base = strip(*e.args[0]);
        const std::string exponent = bare(*e.args[1]).tex;
        if (base.kind == K::call && is_trig(base.text) && base.args.size() == 1 &&
            !call_notation(base))
          return trig(base, exponent);  // \sin^2\theta
        return {script_base(print(*e.args[0])) + "^" + braced(exponent), postfix};
      }
      case K::transpose: {
        const Expr& base = strip(*e.args[0]);
        if (base.kind == K::vector) return {"[" + list(base.args) + "]"};  // [a, b, c]^T^T: the row
        return {script_base(print(*e.args[0])) + "^{\\mathsf{T}}", postfix};
      }
      case K::vector: return {"[" + list(e.args) + "]^{\\mathsf{T}}", postfix};
      case K::matrix: {
        std::string s = "\\begin{bmatrix} ";
        for (std::size_t r = 0; r < e.args.size(); ++r) {
          if (r) s += " \\\\ ";
          for (std::size_t c = 0; c < e.args[r]->args.size(); ++c)
            s += (c ? " & " : "") + bare(*e.args[r]->args[c]).tex;
        }
        return {s + " \\end{bmatrix}"};
      }
      case K::pair: return pair(e);
      case K::bars: return {bars(bare(*e.args[0]).tex)};
      case K::call: return call(e);
      case K::index: return index(e);
    }
    return {"?"};
  }

 private:
  // Parentheses around a piece with an author's break in it are plain ones: \left( ... \right)
  // cannot span two lines of an align.
  static Printed wrap(const Printed& p) {
    if (p.tex.find(kAuthorBreak) == std::string::npos) return {parens(p.tex)};
    return {is_tall(p.tex) ? "\\Bigl(" + p.tex + "\\Bigr)" : "(" + p.tex + ")"};
  }

  // The author's break between the two operands of a binary node, if there is one.
  std::string break_at(const Expr& e) const {
    const std::uint32_t from = e.args[0]->span.end, to = e.args[1]->span.begin;
    for (auto b : breaks_)
      if (b >= from && b <= to) return std::string(1, kAuthorBreak);
    return {};
  }

  static std::string without_breaks(std::string s) {
    s.erase(std::remove(s.begin(), s.end(), kAuthorBreak), s.end());
    return s;
  }

  // The author's parentheses are kept (a regrouping step m(npn)m = (mn)p(nm) must not print
  // as a repeated line); `--parens minimal` drops them and prints only what precedence needs.
  Printed group(const Expr& inner) {
    if (parens_ == ParenStyle::minimal) return print(inner);
    Printed p = print(inner);
    // (a/b) c: in linear syntax the pair groups the quotient; the fraction bar shows it already
    if (strip(inner).kind == K::div) return p;
    return wrap(p);
  }

  // (s, v), with the author's break after a comma kept: the second part of a long pair often
  // needs a line of its own
  Printed pair(const Expr& e) {
    std::string s;
    for (std::size_t i = 0; i < e.args.size(); ++i) {
      s += print(*e.args[i]).tex;
      if (i + 1 == e.args.size()) break;
      bool broken = false;
      for (auto b : breaks_)
        broken = broken || (b >= e.args[i]->span.end && b <= e.args[i + 1]->span.begin);
      s += broken ? std::string(",") + kAuthorBreak : std::string(", ");
    }
    return wrap({s});
  }

  // An operand whose grouping the layout already shows (a fraction's numerator and
  // denominator, an exponent, a root, bars, a function's argument list, an entry of a
  // vector or matrix): the author's parentheses around it would only add noise.
  // Breaks cannot be honoured inside them.
  Printed bare(const Expr& e) {
    Printed p = print(strip(e));
    p.tex = without_breaks(p.tex);
    return p;
  }

  static std::string braced(const std::string& s) { return s.size() == 1 ? s : "{" + s + "}"; }

  // the base of a superscript: parenthesised unless an atom; braced when it has a superscript
  // of its own (a notation such as "x^*")
  static std::string script_base(const Printed& p) {
    if (p.prec < primary) return parens(p.tex);
    if (has_top_level(p.tex, '^')) return "{" + p.tex + "}";
    return p.tex;
  }

  std::string list(const std::vector<syntax::ExprPtr>& xs) {
    std::string s;
    for (std::size_t i = 0; i < xs.size(); ++i) s += (i ? ", " : "") + bare(*xs[i]).tex;
    return s;
  }

  // l r, or with the author's break (brk) before r
  Printed juxtaposed(Printed l, Printed r, const std::string& brk = {}) {
    if (l.prec < product) l = wrap(l);
    if (r.prec < product || r.leading_minus) r = wrap(r);
    std::string sep;
    if (starts_with_digit(r.tex) || (ends_with_digit(l.tex) && r.tex.rfind("\\frac", 0) == 0))
      sep = " \\cdot ";
    else if (l.open_function)
      sep = "\\,";
    // two overlines side by side would read as one: \overline{x}\,\overline{y}, not conj(xy)
    else if (r.tex.rfind("\\overline", 0) == 0 && ends_with_overline(l.tex))
      sep = "\\,";
    if (!brk.empty())
      return {l.tex + brk + (sep == "\\," ? "" : sep) + r.tex, product, l.leading_minus};
    Printed p{sep.empty() ? juxtapose(l.tex, r.tex) : l.tex + sep + r.tex, product,
              l.leading_minus};
    p.open_function = r.open_function;
    return p;
  }

  Printed infix_op(const Expr& a, const Expr& b, const char* op) {
    Printed l = bare(a), r = bare(b);
    if (l.prec < product) l = wrap(l);
    if (r.prec < product || r.leading_minus) r = wrap(r);
    return {l.tex + " " + op + " " + r.tex, infix, l.leading_minus};
  }

  // x_1, M_{23}, q_0 (M_{10,2} when an index has two digits); a base with a subscript of its own
  // (S_a, a notation such as "q_0") is parenthesised: (S_a)_{32}, not a double subscript
  Printed index(const Expr& e) {
    std::string at;
    bool short_indices = true;
    for (std::size_t i = 1; i < e.args.size(); ++i)
      short_indices = short_indices && bare(*e.args[i]).tex.size() == 1;
    for (std::size_t i = 1; i < e.args.size(); ++i)
      at += (i > 1 && !short_indices ? "," : "") + bare(*e.args[i]).tex;
    const Printed base = print(*e.args[0]);
    std::string b = script_base(base);
    if (base.prec == primary && has_own_subscript(b)) b = parens(b);
    return {b + "_" + braced(at), postfix};
  }

  static bool is_trig(std::string_view f) { return f == "sin" || f == "cos" || f == "tan"; }

  // \sin\theta, \sin\frac{\theta}{2}, \sin(a + b)
  Printed trig(const Expr& call_expr, const std::string& exponent) {
    const Printed a = bare(*call_expr.args[0]);
    std::string head = "\\" + call_expr.text;
    if (!exponent.empty()) head += "^" + braced(exponent);
    if (a.prec >= postfix && !a.leading_minus &&
        (a.prec == primary || a.tex.rfind("\\frac", 0) == 0)) {
      Printed p{juxtapose(head, a.tex), product};
      p.open_function = true;
      return p;
    }
    return {head + parens(a.tex), primary};
  }

  const Expr* name_argument(const Expr& call_expr) {
    if (call_expr.args.size() != 1) return nullptr;
    const Expr& a = strip(*call_expr.args[0]);
    return a.kind == K::name ? &a : nullptr;
  }

  std::optional<std::string> call_notation(const Expr& call_expr) {
    if (const Expr* a = name_argument(call_expr)) return names_.call(call_expr.text, a->text);
    return std::nullopt;
  }

  Printed call(const Expr& e) {
    if (auto n = call_notation(e)) return {*n};
    const sema::Builtin* b = sema::find_builtin(e.text);
    if (!b) {  // a `def`
      return {names_.function(e.text) + parens(list(e.args))};
    }
    if (b->arity < 0 || e.args.empty()) return {names_.name(e.text)};
    auto arg = [&](std::size_t i) { return bare(*e.args[i]); };
    using core::Op;
    switch (b->op) {
      case Op::dot: return infix_op(*e.args[0], *e.args[1], "\\cdot");
      case Op::cross: return infix_op(*e.args[0], *e.args[1], "\\times");
      case Op::skew: {
        const Printed a = arg(0);
        if (a.prec == primary && !has_top_level(a.tex, '_') && !is_tall(a.tex))
          return {"S_{" + a.tex + "}"};
        return {"S" + parens(a.tex)};
      }
      case Op::normalize: return {"N" + parens(arg(0).tex)};
      case Op::pure: return {parens("0, " + arg(0).tex)};
      case Op::conj: return {"\\overline{" + arg(0).tex + "}"};
      case Op::inv: return {script_base(arg(0)) + "^{-1}", postfix};
      case Op::re: return {"\\operatorname{re}" + parens(arg(0).tex)};
      case Op::vec: return {"\\operatorname{vec}" + parens(arg(0).tex)};
      case Op::norm:
      case Op::abs: return {bars(arg(0).tex)};
      case Op::norm2: return {bars(arg(0).tex) + "^2", postfix};
      case Op::sqrt: return {"\\sqrt{" + arg(0).tex + "}"};
      case Op::sin:
      case Op::cos:
      case Op::tan: return trig(e, "");
      case Op::det:
      case Op::trace: {
        const Printed a = arg(0);
        const std::string head = b->op == Op::det ? "\\det" : "\\operatorname{tr}";
        if (a.prec == primary && !is_tall(a.tex)) {
          Printed p{juxtapose(head, a.tex), product};
          p.open_function = true;
          return p;
        }
        return {head + parens(a.tex)};
      }
      case Op::pair:
        return {parens(list(e.args))};  // quat(w, x, y, z): (w, x, y, z)
      // postfix, not primary: cos(acos(c)) prints \cos(\arccos(c)), not \cos\arccos(c)
      case Op::exp: return {"\\exp" + parens(arg(0).tex), postfix};
      case Op::log: return {"\\log" + parens(arg(0).tex), postfix};
      case Op::acos: return {"\\arccos" + parens(arg(0).tex), postfix};
      case Op::atan2: return {"\\operatorname{atan2}" + parens(list(e.args)), postfix};
      case Op::matrix_of: {
        // the matrix of the linear map p -> e: [p \mapsto e]
        return {"\\left[" + arg(1).tex + " \\mapsto " + arg(0).tex + "\\right]"};
      }
      default: break;
    }
    return {"\\operatorname{" + std::string(b->name) + "}" + parens(list(e.args))};
  }

  const TexNames& names_;
  ParenStyle parens_;
  const std::vector<std::uint32_t>& breaks_;
};

}  // namespace

std::string tex_expr(const syntax::Expr& e, const TexNames& names, ParenStyle parens,
                     const std::vector<std::uint32_t>& breaks) {
  return Printer(names, parens, breaks).print(e).tex;
}

std::string tex_relation_op(syntax::Relation::Kind k) {
  using RK = syntax::Relation::Kind;
  switch (k) {
    case RK::eq: return "=";
    case RK::ne: return "\\neq";
    case RK::gt: return ">";
    case RK::ge: return "\\geq";
    case RK::lt: return "<";
    case RK::le: return "\\leq";
  }
  return "=";
}

std::string tex_relation(const syntax::Relation& r, const TexNames& names, ParenStyle parens) {
  return tex_expr(*r.lhs, names, parens) + " " + tex_relation_op(r.kind) + " " +
         tex_expr(*r.rhs, names, parens);
}

}  // namespace dc::report::latex
