#include "core/inequality.h"

#include <algorithm>

#include "core/positivity.h"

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
  // then the variables >= 0 by definition, then those > 0 (pi, exp(e), pi/2 -+ atan(e))
  const auto& nonneg = s.nonnegative_variables();
  const auto positive = s.abstraction().positive();
  const auto is_positive = [&](const GiNaC::ex& v) {
    return std::any_of(positive.begin(), positive.end(), [&](const auto& p) { return v == p; });
  };
  if (i - n < nonneg.size())
    return std::make_pair(GiNaC::ex(nonneg[i - n]), is_positive(nonneg[i - n]));
  if (i - n - nonneg.size() < positive.size())
    return std::make_pair(GiNaC::ex(positive[i - n - nonneg.size()]), true);
  return std::nullopt;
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

// v >= 0 term by term (core/positivity.h): roots, absolute values and the other variables >= 0
// by definition; failing that, also the premises x >= 0 of one symbol x (all named as used)
bool termwise_nonnegative(const Setting& s, const GiNaC::ex& v, std::vector<int>& used) {
  SignFacts facts{s.nonnegative_variables(), s.abstraction().positive()};
  if (termwise_nonnegative(v, facts)) return true;
  std::vector<int> premises;
  for (std::size_t i = 0; i < s.nonnegative().size(); ++i)
    if (is_a<GiNaC::symbol>(s.nonnegative()[i])) {
      facts.nonnegative.push_back(GiNaC::ex_to<GiNaC::symbol>(s.nonnegative()[i]));
      premises.push_back(s.nonnegative_premise()[i]);
    }
  if (premises.empty() || !termwise_nonnegative(v, facts)) return false;
  used.insert(used.end(), premises.begin(), premises.end());
  return true;
}

// the side's one component, translated: a polynomial with rational coefficients, or nullopt
std::optional<GiNaC::ex> polynomial_side(const Setting& s, const Value& side) {
  if (side.c.size() != 1) return std::nullopt;
  const GiNaC::ex e = GiNaC::expand(s.translate(side.c[0]));
  if (!e.info(GiNaC::info_flags::rational_polynomial)) return std::nullopt;
  return e;
}

// v >= |u| (> |u| when strict), so v >= u: v >= 0, and v^2 - u^2 = w (v' - u') + C with C >= 0
// by the certificate and, when there is an inner part, v' >= u' by squaring again (w >= 0)
bool squared(const Setting& s, const GiNaC::ex& u, const GiNaC::ex& v, const SquaredSides& c,
             bool strict, std::vector<int>& used, int depth = 0) {
  if (depth > 4) return false;
  if (!termwise_nonnegative(s, v, used) && !certifies(s, v, c.larger, false, used)) return false;
  GiNaC::ex d = GiNaC::expand(v * v - u * u);
  if (const auto& in = c.inner) {
    const GiNaC::ex iu = GiNaC::expand(in->u), iv = GiNaC::expand(in->v);
    if (!nonnegative_rational(in->weight) || !iu.info(GiNaC::info_flags::rational_polynomial) ||
        !iv.info(GiNaC::info_flags::rational_polynomial) ||
        !squared(s, iu, iv, in->sides, false, used, depth + 1))
      return false;
    d = GiNaC::expand(d - in->weight * (iv - iu));
  }
  return certifies(s, d, c.squares, strict, used);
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
  return Theorem::proved_in(s, std::move(used));  // the denominator d != 0 among the conditions
}

std::optional<Theorem> prove_squared_order(const Setting& s, const SquaredSides& c) {
  const R r = s.statement().relation();
  if (r == R::eq || r == R::ne || s.targets().size() != 1) return std::nullopt;
  const bool up = r == R::le || r == R::lt;  // u REL v with u the smaller side
  const auto u = polynomial_side(s, up ? s.statement().lhs() : s.statement().rhs());
  const auto v = polynomial_side(s, up ? s.statement().rhs() : s.statement().lhs());
  if (!u || !v) return std::nullopt;
  std::vector<int> used;
  if (!squared(s, *u, *v, c, strict(r), used)) return std::nullopt;
  Theorem t(s.statement());
  t.nonzero_ = nonzero_conditions(s.statement().domain());
  t.nonnegative_ = s.statement().domain().nonnegative;
  t.hypotheses_ = names_of(s, used);
  return t;
}

}  // namespace dc::core
