#include "core/inequality.h"

#include <algorithm>

namespace dc::core {

namespace {

using R = Premise::Relation;

bool nonnegative_rational(const GiNaC::ex& c) {
  if (!is_a<GiNaC::numeric>(c)) return false;
  const auto& n = GiNaC::ex_to<GiNaC::numeric>(c);
  return n.is_rational() && !n.is_negative();
}

bool strict(R r) { return r == R::lt || r == R::gt; }

// the factor f of a term, and whether it is > 0 (1, or a strict premise); the premise it uses
std::optional<std::pair<GiNaC::ex, bool>> factor_of(const Setting& s, int k,
                                                    std::vector<int>& used) {
  if (k < 0) return std::make_pair(GiNaC::ex(1), true);
  const std::size_t i = std::size_t(k), n = s.nonnegative().size();
  if (i < n) {
    const int premise = s.nonnegative_premise()[i];
    used.push_back(premise);
    return std::make_pair(s.nonnegative()[i], strict(s.premises()[std::size_t(premise)].relation));
  }
  if (i - n >= s.nonnegative_variables().size()) return std::nullopt;
  const GiNaC::symbol& v = s.nonnegative_variables()[i - n];
  const auto positive = s.abstraction().positive();  // pi/2 -+ atan(e) > 0 by definition
  return std::make_pair(GiNaC::ex(v),
                        std::find(positive.begin(), positive.end(), v) != positive.end());
}

// p >= 0 (p > 0 when strict) by the certificate: p = sum_k w_k b_k^2 f_k + sum_i h_i g_i
bool certifies(const Setting& s, const GiNaC::ex& p, const OrderCertificate& c, bool strict,
               std::vector<int>& used) {
  if (c.cofactors.size() != s.generators().size()) return false;
  GiNaC::ex rest = p;
  bool positive = false;
  std::vector<int> local;
  for (const auto& t : c.terms) {
    const auto f = factor_of(s, t.factor, local);
    if (!f || !nonnegative_rational(t.weight) ||
        !GiNaC::expand(t.base).info(GiNaC::info_flags::rational_polynomial))
      return false;
    const GiNaC::ex b = GiNaC::expand(t.base);
    positive =
        positive || (f->second && !t.weight.is_zero() && is_a<GiNaC::numeric>(b) && !b.is_zero());
    rest -= t.weight * GiNaC::pow(b, 2) * f->first;
  }
  for (std::size_t i = 0; i < c.cofactors.size(); ++i) {
    rest -= c.cofactors[i] * s.generators()[i];
    if (!c.cofactors[i].is_zero() && s.generator_premise()[i] >= 0)
      local.push_back(s.generator_premise()[i]);
  }
  if (!GiNaC::expand(rest).is_zero() || (strict && !positive)) return false;
  used.insert(used.end(), local.begin(), local.end());
  return true;
}

// p >= 0 term by term: every term of its expansion a positive rational times a product of
// variables >= 0 by definition, of premises' expressions that are one symbol (x for x >= 0),
// and of even powers
bool termwise_nonnegative(const Setting& s, const GiNaC::ex& p, std::vector<int>& used) {
  const GiNaC::ex e = GiNaC::expand(p);
  if (e.is_zero()) return true;
  std::vector<int> local;
  const auto atom_ok = [&](const GiNaC::ex& x) {
    if (is_a<GiNaC::numeric>(x)) return nonnegative_rational(x);
    GiNaC::ex base = x;
    if (is_a<GiNaC::power>(x)) {
      if (!is_a<GiNaC::numeric>(x.op(1))) return false;
      const auto& k = GiNaC::ex_to<GiNaC::numeric>(x.op(1));
      if (k.is_even()) return true;
      if (!k.is_pos_integer()) return false;
      base = x.op(0);
    }
    for (const auto& v : s.nonnegative_variables())
      if (base.is_equal(v)) return true;
    for (std::size_t i = 0; i < s.nonnegative().size(); ++i)
      if (is_a<GiNaC::symbol>(base) && base.is_equal(s.nonnegative()[i])) {
        local.push_back(s.nonnegative_premise()[i]);
        return true;
      }
    return false;
  };
  const auto term_ok = [&](const GiNaC::ex& t) {
    if (!is_a<GiNaC::mul>(t)) return atom_ok(t);
    for (std::size_t i = 0; i < t.nops(); ++i)
      if (!atom_ok(t.op(i))) return false;
    return true;
  };
  if (is_a<GiNaC::add>(e)) {
    for (std::size_t i = 0; i < e.nops(); ++i)
      if (!term_ok(e.op(i))) return false;
  } else if (!term_ok(e)) {
    return false;
  }
  used.insert(used.end(), local.begin(), local.end());
  return true;
}

// the side's one component, translated: a polynomial, or nullopt
std::optional<GiNaC::ex> polynomial_side(const Setting& s, const Value& side) {
  if (side.c.size() != 1) return std::nullopt;
  const GiNaC::ex e = GiNaC::normal(s.translate(side.c[0]));
  if (!e.denom().is_equal(GiNaC::ex(1)) ||
      !GiNaC::expand(e).info(GiNaC::info_flags::rational_polynomial))
    return std::nullopt;
  return GiNaC::expand(e);
}

// the names of the premises used, once each, in the order of the premises
std::vector<std::string> names_of(const Setting& s, std::vector<int> used) {
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::vector<std::string> out;
  for (int i : used) out.push_back(s.premises()[std::size_t(i)].name);
  return out;
}

}  // namespace

GiNaC::ex order_target(const Setting& s) {
  const R r = s.statement().relation();
  const int sign = r == R::le || r == R::lt ? -1 : 1;  // rhs - lhs, or lhs - rhs
  return GiNaC::expand(sign * s.targets().at(0) * s.denominators().at(0));
}

std::optional<Theorem> prove_order(const Setting& s, const OrderCertificate& c) {
  const R r = s.statement().relation();
  if (r == R::eq || r == R::ne || s.targets().size() != 1) return std::nullopt;
  std::vector<int> used;
  if (!certifies(s, order_target(s), c, strict(r), used)) return std::nullopt;
  Domain cleared = s.statement().domain();  // the denominator d != 0, in the original atoms
  GiNaC::exmap back;
  for (const auto& v : s.abstraction().variables()) back[v.var] = v.atom;
  cleared.require_nonzero(s.denominators()[0].subs(back));
  Theorem t(s.statement());
  t.nonzero_ = nonzero_conditions(cleared);
  t.nonnegative_ = s.statement().domain().nonnegative;
  t.hypotheses_ = names_of(s, used);
  return t;
}

std::optional<Theorem> prove_squared_order(const Setting& s, const SquaredSides& c) {
  const R r = s.statement().relation();
  if (r == R::eq || r == R::ne || s.targets().size() != 1) return std::nullopt;
  const bool up = r == R::le || r == R::lt;  // u REL v with u the smaller side
  const auto u = polynomial_side(s, up ? s.statement().lhs() : s.statement().rhs());
  const auto v = polynomial_side(s, up ? s.statement().rhs() : s.statement().lhs());
  if (!u || !v) return std::nullopt;
  std::vector<int> used;
  if (!termwise_nonnegative(s, *v, used) && !certifies(s, *v, c.larger, false, used))
    return std::nullopt;
  if (!certifies(s, GiNaC::expand(*v * *v - *u * *u), c.squares, strict(r), used))
    return std::nullopt;
  Theorem t(s.statement());
  t.nonzero_ = nonzero_conditions(s.statement().domain());
  t.nonnegative_ = s.statement().domain().nonnegative;
  t.hypotheses_ = names_of(s, used);
  return t;
}

}  // namespace dc::core
