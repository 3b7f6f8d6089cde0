#include "report/latex/tex_poly.h"

#include <algorithm>
#include <functional>
#include <sstream>

#include "check/canonical_form.h"
#include "core/algebra.h"
#include "core/evaluate.h"
#include "report/latex/tex_text.h"

namespace dc::report::latex {

namespace {

using GiNaC::ex;

using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

std::string numeral(const numeric& n) {
  std::ostringstream os;
  os << n;
  return os.str();
}

std::string braced(const std::string& s) { return s.size() == 1 ? s : "{" + s + "}"; }

bool leads_with_minus(const std::string& s) { return !s.empty() && s[0] == '-'; }

}  // namespace

std::string tex_number(const numeric& n) {
  if (n.is_integer()) return numeral(n);
  if (n.is_rational()) {
    const numeric a = GiNaC::abs(n);
    return std::string(n.is_negative() ? "-" : "") + "\\frac{" + numeral(a.numer()) + "}{" +
           numeral(a.denom()) + "}";
  }
  return numeral(n);
}

std::vector<check::Monomial> TexPoly::terms(const ex& expanded) const {
  return order_.terms(expanded);
}

std::string TexPoly::atom(const ex& a, bool& open_function) const {
  open_function = false;
  if (is_a<GiNaC::symbol>(a)) return names_.symbol(ex_to<GiNaC::symbol>(a));
  if (is_a<GiNaC::constant>(a)) {
    if (a.is_equal(GiNaC::Pi)) return "\\pi";
  }
  if (is_a<GiNaC::function>(a)) {
    const std::string f = ex_to<GiNaC::function>(a).get_name();
    if (f == "abs" && a.nops() == 1) return bars(scalar(a.op(0)));
    if ((f == "sin" || f == "cos" || f == "tan") && a.nops() == 1) {
      const ex& x = a.op(0);
      const std::string arg = scalar(x);
      open_function = true;
      if (is_a<GiNaC::symbol>(x) || (is_a<numeric>(x) && !leads_with_minus(arg)) ||
          (arg.rfind("\\frac", 0) == 0 && arg.find(" + ") == std::string::npos &&
           arg.find(" - ") == std::string::npos))
        return "\\" + f + " " + arg;  // the space is trimmed by juxtaposition rules below
      open_function = false;
      return "\\" + f + parens(arg);
    }
    std::string args;
    for (std::size_t i = 0; i < a.nops(); ++i) args += (i ? ", " : "") + scalar(a.op(i));
    return "\\operatorname{" + f + "}" + parens(args);
  }
  if (is_a<GiNaC::power>(a) && is_a<numeric>(a.op(1))) {
    const numeric n = ex_to<numeric>(a.op(1));
    if (n == numeric(1, 2)) {
      for (const auto& k : known_)  // sqrt(|x|^2) is |x|
        if (GiNaC::expand(a.op(0) - k.value).is_zero()) return k.tex;
      return "\\sqrt{" + scalar(a.op(0)) + "}";
    }
    std::string base = is_a<GiNaC::symbol>(a.op(0)) ||
                               (is_a<numeric>(a.op(0)) && ex_to<numeric>(a.op(0)).is_pos_integer())
                           ? scalar(a.op(0))
                           : parens(scalar(a.op(0)));
    if (has_top_level(base, '^')) base = "{" + base + "}";
    return base + "^{" + tex_number(n) + "}";
  }
  if (is_a<GiNaC::add>(a)) return parens(polynomial(a));
  std::ostringstream os;
  os << GiNaC::latex << a;
  return os.str();
}

std::string TexPoly::term_tex(const check::Monomial& t, bool with_sign) const {
  std::string body;
  bool open = false;
  for (const auto& f : t.factors) {
    bool f_open = false;
    std::string piece = atom(f.atom, f_open);
    if (f.exp != 1) {
      const std::string e = braced(std::to_string(f.exp));
      if (f_open) {  // \sin^2\theta
        const auto sp = piece.find(' ');
        piece = piece.substr(0, sp) + "^" + e + piece.substr(sp);
      } else {
        if (has_top_level(piece, '^')) piece = "{" + piece + "}";
        piece += "^" + e;
      }
    }
    if (f_open) {  // "\sin \theta" -> "\sin\theta" when the argument starts with a backslash
      const auto sp = piece.find(' ');
      if (sp != std::string::npos && sp + 1 < piece.size() && piece[sp + 1] == '\\')
        piece.erase(sp, 1);
    }
    if (open) body += "\\,";
    body = juxtapose(body, piece);
    open = f_open;
  }
  const numeric c = with_sign ? t.coeff : GiNaC::abs(t.coeff);
  const numeric a = GiNaC::abs(c);
  std::string sign = c.is_negative() ? "-" : "";
  if (body.empty()) return sign + tex_number(a);
  if (a == 1) return sign + body;
  const std::string num = tex_number(a);
  if (!body.empty() && body[0] >= '0' && body[0] <= '9') return sign + num + " \\cdot " + body;
  return sign + juxtapose(num, body);
}

std::string TexPoly::sum(const ex& expanded) const {
  const auto ts = terms(expanded);
  if (ts.empty()) return "0";
  std::string s;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (i == 0)
      s += term_tex(ts[i], true);
    else
      s += std::string(ts[i].coeff.is_negative() ? " - " : " + ") + term_tex(ts[i], false);
  }
  return s;
}

std::string TexPoly::polynomial(const ex& expanded) const {
  const auto ts = terms(expanded);
  if (ts.size() < 2) return sum(expanded);
  numeric num_gcd = 0, den_lcm = 1;
  for (const auto& t : ts) {
    if (!t.coeff.is_rational()) return sum(expanded);
    num_gcd = GiNaC::gcd(num_gcd, GiNaC::abs(t.coeff.numer()));
    den_lcm = GiNaC::lcm(den_lcm, t.coeff.denom());
  }
  numeric content = num_gcd / den_lcm;
  if (content == 1) return sum(expanded);
  if (ts[0].coeff.is_negative())
    content = -content;  // the first term inside is positive: -2(a + b)
  const std::string inner = sum(GiNaC::expand(expanded / content));
  std::string c = tex_number(content);
  if (c == "-1") c = "-";
  return c + parens(inner);
}

std::string TexPoly::named_polynomial(const ex& den) const {
  for (const auto& k : known_) {
    for (int p = 1; p <= 3; ++p) {
      const ex ratio = GiNaC::normal(den / GiNaC::pow(k.value, p));
      if (!is_a<numeric>(ratio) || !ex_to<numeric>(ratio).is_rational() || ratio.is_zero())
        continue;
      const std::string power = k.tex + "^" + braced(std::to_string(2 * p));
      if (ratio.is_equal(1)) return power;
      return tex_number(ex_to<numeric>(ratio)) + power;
    }
  }
  return polynomial(den);
}

std::string TexPoly::scalar(const ex& e) const {
  auto [num, den] = check::printed_fraction(e, order_);
  if (is_a<numeric>(num) && is_a<numeric>(den))
    return tex_number(ex_to<numeric>(num) / ex_to<numeric>(den));
  if (den.is_equal(1)) return polynomial(num);
  std::string sign;
  if (terms(num).size() == 1 && order_.leads_negative(num)) sign = "-", num = -num;
  return sign + "\\frac{" + polynomial(num) + "}{" + named_polynomial(den) + "}";
}

std::string TexPoly::value(const core::Value& v) const {
  if (v.type.is_scalar()) return scalar(v.s());
  std::vector<std::pair<ex, ex>> parts;
  for (const auto& c : v.c) parts.push_back(check::printed_fraction(c, order_));
  // a denominator shared by every non-zero entry goes in front
  const ex* shared = nullptr;
  bool same = true;
  for (const auto& [num, den] : parts) {
    if (num.is_zero()) continue;
    if (!shared)
      shared = &den;
    else if (!GiNaC::expand(den - *shared).is_zero())
      same = false;
  }
  const bool in_front = shared && same && !shared->is_equal(1);
  std::vector<std::string> entries;
  for (std::size_t i = 0; i < parts.size(); ++i)
    entries.push_back(in_front ? (parts[i].first.is_zero() ? "0" : polynomial(parts[i].first))
                               : scalar(v.c[i]));
  std::string body;
  auto column = [&](std::size_t from, std::size_t n) {
    std::string s = "\\begin{bmatrix} ";
    for (std::size_t i = 0; i < n; ++i) s += (i ? " \\\\ " : "") + entries[from + i];
    return s + " \\end{bmatrix}";
  };
  if (v.type.is_quaternion()) {
    body = "\\left(" + entries[0] + ",\\ " + column(1, 3) + "\\right)";
  } else {
    const unsigned rows = v.type.rows, cols = v.type.cols;
    body = "\\begin{bmatrix} ";
    for (unsigned r = 0; r < rows; ++r) {
      if (r) body += " \\\\ ";
      for (unsigned c = 0; c < cols; ++c) body += (c ? " & " : "") + entries[r * cols + c];
    }
    body += " \\end{bmatrix}";
  }
  if (!in_front) return body;
  return "\\frac{1}{" + named_polynomial(*shared) + "}" + body;
}

std::vector<KnownSquare> known_squares(const sema::Program& program, const TexNames& names) {
  std::vector<KnownSquare> out;
  auto consider = [&](const sema::NamedValue& nv) {
    const core::Type& t = nv.term->type;
    if (!t.is_vector() && !t.is_quaternion()) return;
    ex n2;
    try {
      core::Domain d;
      n2 = GiNaC::expand(core::alg::norm2(core::evaluate(*nv.term, d)));
    } catch (const std::exception&) {
      return;
    }
    if (is_a<numeric>(n2)) return;
    for (const auto& k : out)
      if (GiNaC::expand(k.value - n2).is_zero()) return;
    out.push_back({n2, bars(names.name(nv.name))});
  };
  for (const auto& nv : program.names)
    if (nv.declared) consider(nv);
  for (const auto& nv : program.names)
    if (!nv.declared) consider(nv);
  return out;
}

}  // namespace dc::report::latex
