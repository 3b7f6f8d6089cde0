#include "core/abstraction.h"

namespace dc::core {

namespace {

using GiNaC::ex;
using GiNaC::numeric;

bool is_trig(const ex& e, std::string& name) {
  if (!is_a<GiNaC::function>(e)) return false;
  name = GiNaC::ex_to<GiNaC::function>(e).get_name();
  return name == "sin" || name == "cos" || name == "tan";
}

// arg = sum_j k_j theta_j + rest, with k_j rational and rest free of symbols
bool linear_form(const ex& arg, std::vector<std::pair<ex, numeric>>& terms, ex& rest) {
  const ex a = GiNaC::expand(arg);
  rest = 0;
  auto one = [&](const ex& t) {
    if (is_a<GiNaC::symbol>(t)) {
      terms.push_back({t, 1});
      return true;
    }
    if (is_a<GiNaC::mul>(t) && t.nops() == 2 && is_a<GiNaC::numeric>(t.op(1)) && is_a<GiNaC::symbol>(t.op(0)) &&
        GiNaC::ex_to<numeric>(t.op(1)).is_rational()) {
      terms.push_back({t.op(0), GiNaC::ex_to<numeric>(t.op(1))});
      return true;
    }
    if (is_a<GiNaC::mul>(t) && t.nops() == 2 && is_a<GiNaC::numeric>(t.op(0)) && is_a<GiNaC::symbol>(t.op(1)) &&
        GiNaC::ex_to<numeric>(t.op(0)).is_rational()) {
      terms.push_back({t.op(1), GiNaC::ex_to<numeric>(t.op(0))});
      return true;
    }
    if (!t.has(GiNaC::wild()) && GiNaC::evalf(t).info(GiNaC::info_flags::numeric)) {
      rest += t;
      return true;
    }
    return false;
  };
  if (is_a<GiNaC::add>(a)) {
    for (size_t i = 0; i < a.nops(); ++i)
      if (!one(a.op(i))) return false;
    return true;
  }
  return one(a);
}

numeric rational_gcd(const numeric& a, const numeric& b) {
  // gcd(p/q, r/s) = gcd(p s, r q) / (q s)
  const numeric p = a.numer(), q = a.denom(), r = b.numer(), s = b.denom();
  return GiNaC::gcd(GiNaC::abs(p * s), GiNaC::abs(r * q)) / (q * s);
}

void collect_angles(const ex& e, GiNaC::exmap& base) {
  std::string name;
  if (is_trig(e, name)) {
    std::vector<std::pair<ex, numeric>> terms;
    ex rest;
    if (linear_form(e.op(0), terms, rest)) {
      for (const auto& [sym, k] : terms) {
        auto it = base.find(sym);
        if (it == base.end()) base[sym] = GiNaC::abs(k);
        else it->second = rational_gcd(GiNaC::ex_to<numeric>(it->second), k);
      }
    }
  }
  for (size_t i = 0; i < e.nops(); ++i) collect_angles(e.op(i), base);
}

}  // namespace

Abstraction::Abstraction(const std::vector<ex>& all) {
  for (const auto& e : all) collect_angles(e, angle_base_);
}

ex Abstraction::variable_for(const ex& atom, AbstractVariable::Kind kind, const ex& argument) {
  for (const auto& v : vars_)
    if (v.atom.is_equal(atom)) return v.var;
  const char* prefix = kind == AbstractVariable::Kind::root       ? "t"
                       : kind == AbstractVariable::Kind::absolute ? "t"
                       : kind == AbstractVariable::Kind::cosine   ? "c"
                       : kind == AbstractVariable::Kind::sine     ? "s"
                                                                  : "u";
  GiNaC::symbol v(std::string("%") + prefix + std::to_string(vars_.size() + 1));
  vars_.push_back({v, atom, kind, argument});
  return v;
}

std::pair<ex, ex> Abstraction::cos_sin_of_base(const ex& base) {
  const ex c = variable_for(GiNaC::cos(base), AbstractVariable::Kind::cosine, base);
  const ex s = variable_for(GiNaC::sin(base), AbstractVariable::Kind::sine, base);
  return {c, s};
}

ex Abstraction::translate_trig(bool sine, const ex& arg) {
  std::vector<std::pair<ex, numeric>> terms;
  ex rest;
  if (!linear_form(arg, terms, rest)) {
    // not a linear form in angle symbols: the argument itself is the base angle
    const auto [c, s] = cos_sin_of_base(arg);
    return sine ? s : c;
  }
  // cos and sin of sum_j n_j phi_j + rest, by the addition formulas
  ex C = GiNaC::cos(rest), S = GiNaC::sin(rest);  // GiNaC evaluates multiples of pi exactly
  if (!is_a<GiNaC::numeric>(GiNaC::eval(C)) || !is_a<GiNaC::numeric>(GiNaC::eval(S))) {
    if (!rest.is_zero()) {
      const auto [c, s] = cos_sin_of_base(rest);
      C = c, S = s;
    }
  }
  for (const auto& [sym, k] : terms) {
    const numeric base = GiNaC::ex_to<numeric>(angle_base_.at(sym));
    const numeric n = k / base;  // an integer by the choice of base
    const auto [c, s] = cos_sin_of_base(base * sym);
    ex Cn = 1, Sn = 0;
    const long m = GiNaC::abs(n).to_long();
    for (long i = 0; i < m; ++i) {
      const ex c2 = Cn * c - Sn * s, s2 = Sn * c + Cn * s;
      Cn = GiNaC::expand(c2), Sn = GiNaC::expand(s2);
    }
    if (n.is_negative()) Sn = -Sn;
    const ex C2 = C * Cn - S * Sn, S2 = S * Cn + C * Sn;
    C = GiNaC::expand(C2), S = GiNaC::expand(S2);
  }
  return sine ? S : C;
}

ex Abstraction::translate(const ex& e) {
  if (is_a<GiNaC::symbol>(e) || is_a<GiNaC::numeric>(e)) return e;
  std::string name;
  if (is_trig(e, name)) {
    const ex arg = translate(e.op(0));
    if (name == "sin") return translate_trig(true, arg);
    if (name == "cos") return translate_trig(false, arg);
    return translate_trig(true, arg) / translate_trig(false, arg);  // tan = sin/cos; cos != 0 is in the domain
  }
  if (is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == "abs") {
    const ex arg = GiNaC::normal(translate(e.op(0)));
    if (is_a<GiNaC::numeric>(arg)) return GiNaC::abs(GiNaC::ex_to<numeric>(arg));
    return variable_for(GiNaC::abs(arg), AbstractVariable::Kind::absolute, arg);
  }
  if (is_a<GiNaC::power>(e)) {
    const ex base = translate(e.op(0));
    const ex x = e.op(1);
    if (is_a<GiNaC::numeric>(x) && GiNaC::ex_to<numeric>(x).is_integer()) return GiNaC::pow(base, x);
    if (is_a<GiNaC::numeric>(x) && (GiNaC::ex_to<numeric>(x) * 2).is_integer()) {
      // base^(k/2) = sqrt(base)^k
      const ex arg = GiNaC::normal(base);
      const numeric k = GiNaC::ex_to<numeric>(x) * 2;
      const ex root = GiNaC::sqrt(arg);
      if (is_a<GiNaC::numeric>(root) && GiNaC::ex_to<numeric>(root).is_rational()) return GiNaC::pow(root, k);
      return GiNaC::pow(variable_for(root, AbstractVariable::Kind::root, arg), k);
    }
    return variable_for(GiNaC::pow(base, x), AbstractVariable::Kind::opaque, 0);
  }
  if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
    GiNaC::exvector parts;
    for (size_t i = 0; i < e.nops(); ++i) parts.push_back(translate(e.op(i)));
    if (is_a<GiNaC::add>(e)) return GiNaC::add(parts);
    return GiNaC::mul(parts);
  }
  if (is_a<GiNaC::constant>(e)) return variable_for(e, AbstractVariable::Kind::opaque, 0);  // pi: a positive constant
  return variable_for(e, AbstractVariable::Kind::opaque, 0);
}

std::vector<ex> Abstraction::relations() const {
  std::vector<ex> out;
  for (const auto& v : vars_) {
    switch (v.kind) {
      case AbstractVariable::Kind::root: {
        const ex n = GiNaC::normal(v.argument);
        out.push_back(GiNaC::expand(v.var * v.var * n.denom() - n.numer()));
        break;
      }
      case AbstractVariable::Kind::absolute: {
        const ex n = GiNaC::normal(v.argument);
        out.push_back(GiNaC::expand(v.var * v.var * n.denom() * n.denom() - n.numer() * n.numer()));
        break;
      }
      case AbstractVariable::Kind::cosine:
        for (const auto& w : vars_)
          if (w.kind == AbstractVariable::Kind::sine && w.argument.is_equal(v.argument))
            out.push_back(v.var * v.var + w.var * w.var - 1);
        break;
      case AbstractVariable::Kind::sine:
      case AbstractVariable::Kind::opaque: break;
    }
  }
  return out;
}

std::vector<GiNaC::symbol> Abstraction::nonnegative() const {
  std::vector<GiNaC::symbol> out;
  for (const auto& v : vars_)
    if (v.kind == AbstractVariable::Kind::root || v.kind == AbstractVariable::Kind::absolute) out.push_back(v.var);
  return out;
}

}  // namespace dc::core
