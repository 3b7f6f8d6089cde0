#include "core/abstraction.h"

#include "core/symbol_order.h"

#include <algorithm>
#include <initializer_list>

namespace dc::core {

namespace {

using GiNaC::ex;
using GiNaC::numeric;

// sin, cos, abs, ...: the name of a function, "" for anything else
std::string function_name(const ex& e) {
  return is_a<GiNaC::function>(e) ? GiNaC::ex_to<GiNaC::function>(e).get_name() : "";
}

bool is_function_named(const ex& e, std::initializer_list<const char*> names) {
  const std::string n = function_name(e);
  return !n.empty() &&
         std::any_of(names.begin(), names.end(), [&](const char* m) { return n == m; });
}

bool is_trig(const ex& e) { return is_function_named(e, {"sin", "cos", "tan"}); }

// An angle atom: a symbol, or anything else that is not a number (sqrt(x), |x|, sin(t), pi-free
// functions): sin(|x|) and sin(2|x|) share the base angle |x| as sin(t) and sin(2t) share t.
bool is_angle_atom(const ex& e) {
  if (is_a<GiNaC::symbol>(e)) return true;
  if (is_a<GiNaC::numeric>(e) || is_a<GiNaC::constant>(e)) return false;
  if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) return false;
  return !GiNaC::evalf(e).info(GiNaC::info_flags::numeric);
}

// arg = sum_j k_j theta_j + rest, with k_j rational, theta_j angle atoms and rest a real number
// (pi/7, sqrt(2), 1): nothing in it varies
bool linear_form(const ex& arg, std::vector<std::pair<ex, numeric>>& terms, ex& rest) {
  const ex a = GiNaC::expand(arg);
  rest = 0;
  auto one = [&](const ex& t) {
    if (is_angle_atom(t)) {
      terms.push_back({t, 1});
      return true;
    }
    if (is_a<GiNaC::mul>(t) && t.nops() == 2) {
      for (int i = 0; i < 2; ++i) {
        const ex k = t.op(i), atom = t.op(1 - i);
        if (is_a<GiNaC::numeric>(k) && GiNaC::ex_to<numeric>(k).is_rational() &&
            is_angle_atom(atom)) {
          terms.push_back({atom, GiNaC::ex_to<numeric>(k)});
          return true;
        }
      }
    }
    // a rational angle is a multiple of the angle 1: sin(1) and cos(2) share a base
    if (is_a<numeric>(t) && GiNaC::ex_to<numeric>(t).is_rational()) {
      if (!t.is_zero()) terms.push_back({ex(1), GiNaC::ex_to<numeric>(t)});  // sin(0): no angle
      return true;
    }
    const ex v = GiNaC::evalf(t);
    if (v.info(GiNaC::info_flags::numeric) && GiNaC::ex_to<numeric>(v).is_real()) {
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

// every symbol derivcheck makes is real: conjugate(e) is e (GiNaC writes |x|^2 as x conjugate(x))
bool is_conjugate(const ex& e) { return function_name(e) == "conjugate"; }

struct WithoutConjugate : GiNaC::map_function {
  ex operator()(const ex& e) override { return is_conjugate(e) ? (*this)(e.op(0)) : e.map(*this); }
};

ex without_conjugate(const ex& e) {
  WithoutConjugate strip;
  return strip(e);
}

// k |u| -> k u; anything else unchanged
ex without_abs(const ex& arg) {
  auto is_abs = [](const ex& x) { return function_name(x) == "abs"; };
  if (is_abs(arg)) return arg.op(0);
  if (is_a<GiNaC::mul>(arg) && arg.nops() == 2)
    for (int i = 0; i < 2; ++i)
      if (is_a<numeric>(arg.op(i)) && is_abs(arg.op(1 - i))) return arg.op(i) * arg.op(1 - i).op(0);
  return arg;
}

numeric rational_gcd(const numeric& a, const numeric& b) {
  // gcd(p/q, r/s) = gcd(p s, r q) / (q s)
  const numeric p = a.numer(), q = a.denom(), r = b.numer(), s = b.denom();
  return GiNaC::gcd(GiNaC::abs(p * s), GiNaC::abs(r * q)) / (q * s);
}

void collect_angles(const ex& e, GiNaC::exmap& base) {
  if (is_trig(e)) {
    std::vector<std::pair<ex, numeric>> terms;
    ex rest;
    if (linear_form(e.op(0), terms, rest)) {
      for (const auto& [sym, k] : terms) {
        auto it = base.find(sym);
        if (it == base.end())
          base[sym] = GiNaC::abs(k);
        else
          it->second = rational_gcd(GiNaC::ex_to<numeric>(it->second), k);
        // the angle of an inverse function is a multiple of itself: cos(2 acos x) expands
        // through cos(acos x) = x
        if (is_function_named(sym, {"acos", "asin", "atan"}))
          base[sym] = rational_gcd(GiNaC::ex_to<numeric>(base[sym]), numeric(1));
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
  // %t3: a root or an absolute value, %c1 and %s2 cos and sin, %a acos, %e exp, %v a bound, %u the rest
  // the bounds of acos and atan (%v) sort after the variables they bound, so that a normal form
  // modulo their relations writes pi - acos(e) as the bound, not the reverse
  constexpr const char* prefix[] = {"t", "t", "c", "s", "u",
                                    "u", "a", "e", "v", "v"};  // in the order of Kind
  GiNaC::symbol v(std::string("%") + prefix[int(kind)] + std::to_string(vars_.size() + 1));
  vars_.push_back({v, atom, kind, argument});
  return v;
}

std::pair<ex, ex> Abstraction::cos_sin_of_base(const ex& base) {
  const ex cos_atom = GiNaC::cos(base), sin_atom = GiNaC::sin(base);
  const std::size_t before = vars_.size();
  const ex c = variable_for(cos_atom, AbstractVariable::Kind::cosine, base);
  const ex s = variable_for(sin_atom, AbstractVariable::Kind::sine, base);
  if (vars_.size() > before) {
    record_known_value(c, cos_atom);
    record_known_value(s, sin_atom);
  }
  return {c, s};
}

// GiNaC evaluates cos and sin of an inverse function (cos(acos x) = x, sin(acos x) =
// sqrt(1 - x^2), cos(atan x) = 1/sqrt(1 + x^2)): the variable then has that value, which holds
// wherever the atom is defined (GiNaC's simplifications are trusted, src/core/README.md)
void Abstraction::record_known_value(const ex& var, const ex& atom) {
  if (is_function_named(atom, {"cos", "sin"})) return;
  const ex v = GiNaC::normal(translate(atom));
  if (v.is_equal(var)) return;
  known_values_.push_back(GiNaC::expand(var * v.denom() - v.numer()));
}

// cos and sin of n phi by the addition formulas, n an integer
std::pair<ex, ex> Abstraction::multiple_angle(const numeric& n, const ex& c, const ex& s) {
  ex Cn = 1, Sn = 0;
  const long m = GiNaC::abs(n).to_long();  // fits: the caller bounds n
  for (long i = 0; i < m; ++i) {
    const ex c2 = Cn * c - Sn * s, s2 = Sn * c + Cn * s;
    Cn = GiNaC::expand(c2), Sn = GiNaC::expand(s2);
  }
  if (n.is_negative()) Sn = -Sn;
  return {Cn, Sn};
}

ex Abstraction::translate_trig(bool sine, const ex& arg) {
  std::vector<std::pair<ex, numeric>> terms;
  ex rest;
  if (!linear_form(arg, terms, rest)) {
    // not a linear form in angle atoms: the argument itself is the base angle
    const auto [c, s] = cos_sin_of_base(arg);
    return sine ? s : c;
  }
  // cos and sin of sum_j n_j phi_j + rest, by the addition formulas
  ex C = GiNaC::cos(rest), S = GiNaC::sin(rest);  // GiNaC evaluates multiples of pi/6, pi/4 exactly
  if (!is_a<GiNaC::numeric>(C) || !is_a<GiNaC::numeric>(S)) {
    const auto [c, s] = cos_sin_of_base(rest);  // pi/7, sqrt(2): a base angle of its own
    C = c, S = s;
  }
  std::sort(terms.begin(), terms.end(), [](const auto& a, const auto& b) {  // the same every run
    return canonical_key(a.first) < canonical_key(b.first);
  });
  for (const auto& [atom, k] : terms) {
    const auto it = angle_base_.find(atom);
    // an atom the constructor did not see (built later): it is its own base
    numeric base = it == angle_base_.end() ? GiNaC::abs(k) : GiNaC::ex_to<numeric>(it->second);
    // a multiple past the limit (sin((2^64 + 1) t) beside sin(t)) is not expanded, and never
    // truncated: k t is then a base angle of its own, exact but unrelated to t
    if (!(k / base).is_integer() || GiNaC::abs(k / base) > numeric(kMaxAngleMultiple))
      base = GiNaC::abs(k);
    const auto [c, s] = cos_sin_of_base(base * atom);
    const auto [Cn, Sn] = multiple_angle(k / base, c, s);
    const ex C2 = C * Cn - S * Sn, S2 = S * Cn + C * Sn;
    C = GiNaC::expand(C2), S = GiNaC::expand(S2);
  }
  return sine ? S : C;
}

// a sum or product: its operands translated; those that make variables are met in an order that
// is the same in every run (the variables are numbered as they are made, and GiNaC's operand
// order moves between runs)
ex Abstraction::translate_operands(const ex& e) {
  std::vector<std::pair<std::string, size_t>> order;
  for (size_t i = 0; i < e.nops(); ++i)
    order.push_back({has_atoms(e.op(i)) ? canonical_key(e.op(i)) : std::string(), i});
  std::sort(order.begin(), order.end());
  GiNaC::exvector parts(e.nops());
  for (const auto& [key, i] : order) parts[i] = translate(e.op(i));
  if (is_a<GiNaC::add>(e)) return GiNaC::add(parts);
  return GiNaC::mul(parts);
}

ex Abstraction::translate(const ex& e) {
  if (is_a<GiNaC::symbol>(e) || is_a<GiNaC::numeric>(e)) return e;
  const std::string name = function_name(e);
  if (is_trig(e)) {
    // the argument is not translated: its atoms are angles (cos |x| is a variable of its own,
    // with cos^2 |x| + sin^2 |x| = 1), and translating pi or |x| first would hide them
    const ex arg = without_conjugate(e.op(0));  // cos(conjugate(c)), from |cos c|^2
    if (name == "sin") return translate_trig(true, arg);
    if (name == "cos") return translate_trig(false, arg);
    return translate_trig(true, arg) /
           translate_trig(false, arg);  // tan = sin/cos; cos != 0 is in the domain
  }
  // every symbol derivcheck makes stands for a real number, and so does every expression in
  // them where it is defined: GiNaC's conjugate (from abs(x)^2 = x conjugate(x)) is the identity
  if (is_conjugate(e)) return translate(e.op(0));
  if (name == "abs") {
    const ex arg = GiNaC::normal(translate(e.op(0)));
    if (is_a<GiNaC::numeric>(arg)) return GiNaC::abs(GiNaC::ex_to<numeric>(arg));
    return variable_for(GiNaC::abs(arg), AbstractVariable::Kind::absolute, arg);
  }
  if (is_a<GiNaC::power>(e)) {
    const ex base = translate(e.op(0));
    const ex x = e.op(1);
    if (is_a<GiNaC::numeric>(x) && GiNaC::ex_to<numeric>(x).is_integer())
      return GiNaC::pow(base, x);
    if (is_a<GiNaC::numeric>(x) && (GiNaC::ex_to<numeric>(x) * 2).is_integer()) {
      // base^(k/2) = sqrt(base)^k
      const ex arg = GiNaC::normal(base);
      const numeric k = GiNaC::ex_to<numeric>(x) * 2;
      const ex root = GiNaC::sqrt(arg);
      if (is_a<GiNaC::numeric>(root) && GiNaC::ex_to<numeric>(root).is_rational())
        return GiNaC::pow(root, k);
      return GiNaC::pow(variable_for(root, AbstractVariable::Kind::root, arg), k);
    }
    return variable_for(GiNaC::pow(base, x), AbstractVariable::Kind::opaque, 0);
  }
  if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) return translate_operands(e);
  // acos(e) in [0, pi], atan(e) in (-pi/2, pi/2); exp(e): a variable known to be > 0
  if (name == "acos") return arccos(e);
  if (name == "atan") return arctan(e);
  if (name == "exp") return variable_for(e, AbstractVariable::Kind::exponential, e.op(0));
  if (name == "log") {  // its argument's atoms now, as acos's (below)
    const ex v = variable_for(e, AbstractVariable::Kind::opaque, 0);
    translate(e.op(0));
    return v;
  }
  if (is_a<GiNaC::constant>(e)) {
    // pi (and GiNaC's other constants, all positive): a variable known to be > 0
    const GiNaC::ex v = GiNaC::evalf(e);
    const bool positive = is_a<numeric>(v) && GiNaC::ex_to<numeric>(v).is_positive();
    return variable_for(
        e, positive ? AbstractVariable::Kind::positive_constant : AbstractVariable::Kind::opaque,
        0);
  }
  return variable_for(e, AbstractVariable::Kind::opaque, 0);
}

// acos(e) is in [0, pi] wherever it is defined (-1 <= e <= 1, a condition of the step): the
// variable a >= 0, and a second variable b >= 0 with b = pi - a
ex Abstraction::arccos(const ex& e) {
  const std::size_t before = vars_.size();
  const ex a = variable_for(e, AbstractVariable::Kind::arccos, e.op(0));
  if (vars_.size() == before) return a;
  const ex pi = translate(GiNaC::Pi);
  const ex b = variable_for(GiNaC::Pi - e, AbstractVariable::Kind::arccos_bound, e.op(0));
  bounds_.push_back(b - pi + a);
  // the atoms of the argument get their variables and relations now (|q| in acos(q0/|q|)), and
  // so do cos and sin of the angle (known values x and sqrt(1 - x^2)), so that a congruence
  // (zero_proof.h) can show the argument equal to another, or an angle equal to this one
  translate(e.op(0));
  cos_sin_of_base(e);
  return a;
}

// atan(e) of a real e is in (-pi/2, pi/2) (atan2 is 2 atan(...), so in (-pi, pi)): two
// variables b1 = pi/2 - a > 0 and b2 = pi/2 + a > 0
ex Abstraction::arctan(const ex& e) {
  const std::size_t before = vars_.size();
  const ex a = variable_for(e, AbstractVariable::Kind::opaque, 0);
  if (vars_.size() == before) return a;
  const ex pi = translate(GiNaC::Pi);
  const ex b1 = variable_for(GiNaC::Pi / 2 - e, AbstractVariable::Kind::arctan_bound, e.op(0));
  const ex b2 = variable_for(GiNaC::Pi / 2 + e, AbstractVariable::Kind::arctan_bound, e.op(0));
  bounds_.push_back(2 * b1 - pi + 2 * a);
  bounds_.push_back(2 * b2 - pi - 2 * a);
  return a;
}

std::vector<ex> Abstraction::relations() const {
  std::vector<ex> out;
  for (const auto& v : vars_) {
    switch (v.kind) {
      case AbstractVariable::Kind::root:
      case AbstractVariable::Kind::absolute: {  // t^2 = e; t^2 = e^2 for |e|
        const ex n = GiNaC::normal(v.argument);
        const int k = v.kind == AbstractVariable::Kind::root ? 1 : 2;
        out.push_back(GiNaC::expand(v.var * v.var * pow(n.denom(), k) - pow(n.numer(), k)));
        break;
      }
      case AbstractVariable::Kind::cosine:
        for (const auto& w : vars_) {
          if (w.kind == AbstractVariable::Kind::sine && w.argument.is_equal(v.argument))
            out.push_back(v.var * v.var + w.var * w.var - 1);
          // cos is even: cos(k |u|) = cos(k u) for real u
          if (w.kind == AbstractVariable::Kind::cosine &&
              without_abs(v.argument).is_equal(w.argument) && !v.argument.is_equal(w.argument))
            out.push_back(v.var - w.var);
        }
        break;
      default: break;  // sine is paired with its cosine; the others have no relation
    }
  }
  out.insert(out.end(), known_values_.begin(), known_values_.end());
  out.insert(out.end(), bounds_.begin(), bounds_.end());
  return out;
}

std::vector<GiNaC::symbol> Abstraction::of_kinds(
    std::initializer_list<AbstractVariable::Kind> kinds) const {
  std::vector<GiNaC::symbol> out;
  for (const auto& v : vars_)
    if (std::find(kinds.begin(), kinds.end(), v.kind) != kinds.end()) out.push_back(v.var);
  return out;
}

std::vector<GiNaC::symbol> Abstraction::nonnegative() const {
  using K = AbstractVariable::Kind;
  return of_kinds({K::root, K::absolute, K::arccos, K::arccos_bound, K::arctan_bound});
}

std::vector<GiNaC::symbol> Abstraction::positive() const {
  using K = AbstractVariable::Kind;
  return of_kinds({K::positive_constant, K::exponential, K::arctan_bound});
}

}  // namespace dc::core
