#include "check/format.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "check/canonical_form.h"

namespace dc::check {

std::string to_text(const GiNaC::ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

std::string join_value(const core::Type& t, const std::vector<std::string>& c) {
  if (t.is_scalar()) return c.at(0);
  if (t.is_quaternion()) return "(" + c[0] + ", [" + c[1] + ", " + c[2] + ", " + c[3] + "])";
  auto row = [&](unsigned r) {
    std::string s = "[";
    for (unsigned j = 0; j < t.cols; ++j) s += (j ? ", " : "") + c[r * t.cols + j];
    return s + "]";
  };
  if (t.is_vector()) return "[" + c[0] + ", " + c[1] + ", " + c[2] + "]";
  if (t.rows == 1) return row(0);
  std::string s = "[";
  for (unsigned r = 0; r < t.rows; ++r) s += (r ? ", " : "") + row(r);
  return s + "]";
}

TextPrinter::TextPrinter(const sema::Program& program) : order_(program) {}

std::vector<std::string> TextPrinter::components(const core::Value& v) const {
  std::vector<std::string> out;
  for (const auto& c : v.c) out.push_back(print(c));
  return out;
}

std::string TextPrinter::print(const core::Value& v) const {
  return join_value(v.type, components(v));
}

namespace {

bool needs_parens(const std::string& s) {
  int depth = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '(' || c == '[')
      ++depth;
    else if (c == ')' || c == ']')
      --depth;
    else if (depth == 0 && i > 0 && (c == '+' || (c == '-' && s[i - 1] == ' ')))
      return true;
  }
  return false;
}

std::string wrap(const std::string& s) { return needs_parens(s) ? "(" + s + ")" : s; }

// whether s is one factor: no sum, product or quotient outside brackets
bool one_factor(const std::string& s) {
  if (needs_parens(s)) return false;
  int depth = 0;
  for (const char c : s) {
    if (c == '(' || c == '[') ++depth;
    if (c == ')' || c == ']') --depth;
    if (depth == 0 && (c == '*' || c == '/')) return false;
  }
  return true;
}

}  // namespace

std::string TextPrinter::print_atom(const GiNaC::ex& e) const {
  if (e.is_equal(GiNaC::Pi)) return "pi";  // the file language's name, not GiNaC's "Pi"
  if (is_a<GiNaC::symbol>(e) || is_a<GiNaC::numeric>(e) || is_a<GiNaC::constant>(e))
    return to_text(e);
  if (is_a<GiNaC::power>(e)) {
    const GiNaC::ex b = e.op(0), x = e.op(1);
    if (x.is_equal(GiNaC::ex(GiNaC::numeric(1, 2)))) return "sqrt(" + print(b) + ")";
    const std::string base = print(b), ex = to_text(x);
    const bool simple =
        is_a<GiNaC::symbol>(b) || is_a<GiNaC::function>(b) ||
        (is_a<GiNaC::numeric>(b) && GiNaC::ex_to<GiNaC::numeric>(b).is_pos_integer());
    return (simple ? base : "(" + base + ")") + "^" +
           (is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x).is_integer() &&
                    GiNaC::ex_to<GiNaC::numeric>(x).is_positive()
                ? ex
                : "(" + ex + ")");
  }
  if (is_a<GiNaC::function>(e)) {
    std::string s = GiNaC::ex_to<GiNaC::function>(e).get_name() + "(";
    for (size_t i = 0; i < e.nops(); ++i) s += (i ? ", " : "") + print(e.op(i));
    return s + ")";
  }
  return to_text(e);
}

// One factor atom^exp of a term: q1^2, sin(t)^2, (x^(1/3))^2.
std::string TextPrinter::print_factor(const Monomial::Factor& f) const {
  std::string atom = print_atom(f.atom);
  if (f.exp == 1) return atom;
  const bool simple = is_a<GiNaC::symbol>(f.atom) || is_a<GiNaC::function>(f.atom) ||
                      is_a<GiNaC::constant>(f.atom) ||
                      (is_a<GiNaC::power>(f.atom) && atom.rfind("sqrt(", 0) == 0);
  if (!simple) atom = "(" + atom + ")";
  atom += "^";
  atom += std::to_string(f.exp);
  return atom;
}

// A term without its sign: 2*q1^2*q2, q1, 1/2.
std::string TextPrinter::print_term(const Monomial& t) const {
  const GiNaC::numeric mag = t.coeff.is_negative() ? -t.coeff : t.coeff;
  std::string factors;
  for (const auto& f : t.factors) {
    if (!factors.empty()) factors += "*";
    factors += print_factor(f);
  }
  if (factors.empty()) return to_text(mag);
  if (mag.is_equal(1)) return factors;
  std::string body = to_text(mag);
  body += "*";
  body += factors;
  return body;
}

// The terms in the one order of every printer (check/monomial_order.h).
std::string TextPrinter::print_polynomial(const GiNaC::ex& poly) const {
  const auto terms = order_.terms(GiNaC::expand(poly));
  std::string out;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const bool neg = terms[i].coeff.is_negative();
    out += i == 0 ? (neg ? "-" : "") : (neg ? " - " : " + ");
    out += print_term(terms[i]);
  }
  return out.empty() ? "0" : out;
}

// num/den in the fraction every printer shows (check/canonical_form.h). The denominator is
// bracketed unless it is one factor: x/(y*t), not x/y*t, which reads as (x/y)*t.
std::string TextPrinter::print(const GiNaC::ex& e) const {
  if (is_a<GiNaC::numeric>(e)) return to_text(e);
  const auto [num, den] = printed_fraction(e, order_);
  const std::string top = print_polynomial(num);
  if (den.is_equal(GiNaC::ex(1))) return top;
  const std::string bottom = print_polynomial(den);
  return wrap(top) + "/" + (one_factor(bottom) ? bottom : "(" + bottom + ")");
}

namespace {

bool is_sum_like(const Form& f, const std::string& text) {
  return f.kind == Form::Kind::sum || (f.kind == Form::Kind::poly && needs_parens(text));
}

}  // namespace

std::string TextPrinter::print(const Form& f) const {
  using K = Form::Kind;
  auto arg = [&](std::size_t i) { return print(*f.args.at(i)); };
  switch (f.kind) {
    case K::poly: return print(f.leaf);
    case K::name: return f.name;
    case K::identity: return "I3";
    case K::norm2: return "|" + arg(0) + "|^2";
    case K::dot: return "dot(" + arg(0) + ", " + arg(1) + ")";
    case K::cross: return "cross(" + arg(0) + ", " + arg(1) + ")";
    case K::skew: return "S(" + arg(0) + ")";
    case K::outer: {
      const std::string a = f.args[0]->kind == K::name ? arg(0) : "(" + arg(0) + ")";
      return a + "*" + a + "^T";
    }
    case K::pure: return "pure(" + arg(0) + ")";
    case K::pair: return "(" + arg(0) + ", " + arg(1) + ")";
    case K::vector: return "[" + arg(0) + ", " + arg(1) + ", " + arg(2) + "]";
    case K::sum: {
      std::vector<std::string> terms;
      for (std::size_t i = 0; i < f.args.size(); ++i) terms.push_back(arg(i));
      return join_signed_terms(terms);
    }
    case K::product: {
      std::string s;
      for (std::size_t i = 0; i < f.args.size(); ++i) {
        const Form& a = *f.args[i];
        const std::string t = arg(i);
        if (i == 0 && a.kind == K::poly && GiNaC::is_a<GiNaC::numeric>(a.leaf)) {
          const GiNaC::numeric c = GiNaC::ex_to<GiNaC::numeric>(a.leaf);
          s = c == -1 ? "-" : c.is_integer() ? t + "*" : "(" + t + ")*";
          continue;
        }
        const bool wrap_it =
            is_sum_like(a, t) || a.kind == K::quotient || (i > 0 && !t.empty() && t[0] == '-');
        s += (i == 0 || s.empty() || s == "-" || s.back() == '*' ? "" : "*") +
             (wrap_it ? "(" + t + ")" : t);
      }
      return s;
    }
    case K::quotient: {
      const std::string n = arg(0), d = arg(1);
      const bool wrap_n = is_sum_like(*f.args[0], n),
                 wrap_d = is_sum_like(*f.args[1], d) || f.args[1]->kind == K::product ||
                          d.find('*') != std::string::npos || d.find('/') != std::string::npos;
      return (wrap_n ? "(" + n + ")" : n) + "/" + (wrap_d ? "(" + d + ")" : d);
    }
  }
  return "?";
}

std::vector<Assignment> describe_point(const ExactPoint& p, const sema::Program& program) {
  std::vector<Assignment> out;
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> groups;
  std::vector<std::string> order;
  // a coordinate as every value is printed (pi - acos(38/51), 3*pi/11: the TextPrinter's
  // reproducible order of terms, and the file language's pi); numbers as GiNaC prints them
  const TextPrinter printer(program);
  auto value_text = [&](const GiNaC::ex& v) {
    return is_a<GiNaC::numeric>(v) ? to_text(v) : printer.print(v);
  };
  for (const auto& info : program.symbols) {
    auto it = p.find(info.symbol);
    if (it == p.end()) continue;
    if (info.group_kind == sema::SymbolInfo::Group::none) {
      out.push_back({info.name, value_text(it->second)});
      continue;
    }
    if (!groups.count(info.group)) order.push_back(info.group);
    groups[info.group].push_back({info.name, value_text(it->second)});
  }
  for (const auto& g : order) {
    const auto& members = groups[g];
    const sema::SymbolInfo* first = nullptr;
    for (const auto& info : program.symbols)
      if (info.group == g) {
        first = &info;
        break;
      }
    const bool quat = first && first->group_kind == sema::SymbolInfo::Group::quaternion;
    const std::size_t full = quat ? 4 : 3;
    if (members.size() != full) {  // only some components occur: list them
      for (const auto& [n, v] : members) out.push_back({n, v});
      continue;
    }
    std::string s = quat ? "(" + members[0].second + ", [" : "[";
    for (std::size_t i = quat ? 1 : 0; i < full; ++i)
      s += (i > (quat ? 1u : 0u) ? ", " : "") + members[i].second;
    s += quat ? "])" : "]";
    out.push_back({g, s});
  }
  return out;
}

}  // namespace dc::check
