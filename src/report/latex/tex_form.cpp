#include "report/latex/tex_form.h"

#include "report/latex/escape.h"
#include "report/latex/tex_source_condition.h"
#include "report/latex/tex_text.h"

namespace dc::report::latex {

namespace {

using check::Form;
using K = Form::Kind;

bool is_number(const Form& f) { return f.kind == K::poly && GiNaC::is_a<GiNaC::numeric>(f.leaf); }

// a term of a sum or a factor that needs parentheses as a factor
bool is_sum(const Form& f, const std::string& tex) {
  return f.kind == K::sum ||
         (f.kind == K::poly && (has_top_level(tex, '+') || tex.find(" - ") != std::string::npos));
}

bool is_zero_vector(const Form& f) {
  if (f.kind != K::vector) return false;
  for (const auto& a : f.args)
    if (!(is_number(*a) && a->leaf.is_zero())) return false;
  return true;
}

// A product as a slide writes it: factors juxtaposed, a leading number as the coefficient
// (-1 as a sign), \cdot before a factor that starts with a digit, sums, dots and crosses and
// negative factors in parentheses.
std::string tex_product(const Form& f, const TexNames& names, const TexPoly& poly) {
  std::string s;
  for (std::size_t i = 0; i < f.args.size(); ++i) {
    const Form& a = *f.args[i];
    if (i == 0 && is_number(a)) {
      const GiNaC::numeric c = GiNaC::ex_to<GiNaC::numeric>(a.leaf);
      s = c == -1 ? "-" : tex_number(c);
      continue;
    }
    std::string t = tex_form(a, names, poly);
    const bool first = s.empty() || s == "-";
    const bool wrap = is_sum(a, t) || a.kind == K::dot || a.kind == K::cross ||
                      (!first && !t.empty() && t[0] == '-') ||
                      (s == "-" && !t.empty() && t[0] == '-');
    if (wrap) t = parens(t);
    if (!s.empty() && s != "-" && !t.empty() && t[0] >= '0' && t[0] <= '9') s += " \\cdot ";
    s = juxtapose(s, t);
  }
  return s;
}

}  // namespace

std::string tex_form(const Form& f, const TexNames& names, const TexPoly& poly) {
  auto arg = [&](std::size_t i) { return tex_form(*f.args.at(i), names, poly); };
  // an operand of \cdot or \times that is not a name is parenthesised
  auto operand = [&](std::size_t i) {
    return f.args[i]->kind == K::name ? arg(i) : parens(arg(i));
  };
  switch (f.kind) {
    case K::poly: return poly.scalar(f.leaf);
    case K::name: return names.name(f.name);
    case K::identity: return "I_3";
    case K::norm2: return bars(arg(0)) + "^2";
    case K::dot: return operand(0) + " \\cdot " + operand(1);
    case K::cross: return operand(0) + " \\times " + operand(1);
    case K::skew: return "S_{" + arg(0) + "}";
    case K::outer: {
      const std::string a = operand(0);
      return juxtapose(a, a + "^{\\mathsf{T}}");
    }
    case K::pure: {
      if (f.args[0]->kind == K::name)
        if (auto n = names.call("pure", f.args[0]->name)) return *n;
      return "(0, " + arg(0) + ")";
    }
    case K::pair: {
      const std::string s = arg(0),
                        v = is_zero_vector(*f.args[1]) ? std::string("\\boldsymbol{0}") : arg(1);
      return is_tall(s) || is_tall(v) ? "\\left(" + s + ",\\ " + v + "\\right)"
                                      : "(" + s + ", " + v + ")";
    }
    case K::vector: {
      if (is_zero_vector(f)) return "\\boldsymbol{0}";
      return "[" + arg(0) + ", " + arg(1) + ", " + arg(2) + "]^{\\mathsf{T}}";
    }
    case K::sum: {
      std::vector<std::string> terms;
      for (std::size_t i = 0; i < f.args.size(); ++i) terms.push_back(arg(i));
      return check::join_signed_terms(terms);
    }
    case K::product: return tex_product(f, names, poly);
    case K::quotient: {
      std::string n = arg(0);
      std::string sign;
      if (!n.empty() && n[0] == '-' && !is_sum(*f.args[0], n)) sign = "-", n = n.substr(1);
      return sign + "\\frac{" + n + "}{" + arg(1) + "}";
    }
  }
  return "?";
}

std::string elided_condition(const check::ShownCondition& c) {
  return "a condition of " + std::to_string(c.text.size()) + " characters (" +
         (c.nonzero ? "$\\neq " : "$\\geq ") + tex_number(c.rhs) + "$; whole in the JSON report)";
}

std::string tex_condition(const check::ShownCondition& c, const TexNames& names,
                          const TexPoly& poly) {
  if (c.text.size() > kConditionWidth) return "\\text{" + elided_condition(c) + "}";
  if (auto det = tex_source_condition(c, names)) return *det;  // det(M) != 0, M as written
  std::string lhs;
  try {
    lhs = tex_form(*check::resolve_leaves(*c.lhs, names.program()), names, poly);
  } catch (const std::exception&) {
    return "\\text{" + escape_text(c.text) + "}";
  }
  return lhs + (c.nonzero ? " \\neq " : " \\geq ") + tex_number(c.rhs);
}

}  // namespace dc::report::latex
