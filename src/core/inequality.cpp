#include "core/inequality.h"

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
  if (i - n < s.nonnegative_variables().size())
    return std::make_pair(GiNaC::ex(s.nonnegative_variables()[i - n]), false);
  return std::nullopt;
}

}  // namespace

GiNaC::ex order_target(const Setting& s) {
  const R r = s.statement().relation();
  const int sign = r == R::le || r == R::lt ? -1 : 1;  // rhs - lhs, or lhs - rhs
  return GiNaC::expand(sign * s.targets().at(0) * s.denominators().at(0));
}

std::optional<Theorem> prove_order(const Setting& s, const OrderCertificate& c) {
  const R r = s.statement().relation();
  if (r == R::eq || r == R::ne || s.targets().size() != 1 ||
      c.cofactors.size() != s.generators().size())
    return std::nullopt;
  GiNaC::ex rest = order_target(s);
  bool positive = false;
  std::vector<int> used;
  for (const auto& t : c.terms) {
    const auto f = factor_of(s, t.factor, used);
    if (!f || !nonnegative_rational(t.weight) ||
        !GiNaC::expand(t.base).info(GiNaC::info_flags::rational_polynomial))
      return std::nullopt;
    const GiNaC::ex b = GiNaC::expand(t.base);
    positive =
        positive || (f->second && !t.weight.is_zero() && is_a<GiNaC::numeric>(b) && !b.is_zero());
    rest -= t.weight * GiNaC::pow(b, 2) * f->first;
  }
  for (std::size_t i = 0; i < c.cofactors.size(); ++i) {
    rest -= c.cofactors[i] * s.generators()[i];
    if (!c.cofactors[i].is_zero() && s.generator_premise()[i] >= 0)
      used.push_back(s.generator_premise()[i]);
  }
  if (!GiNaC::expand(rest).is_zero() || (strict(r) && !positive)) return std::nullopt;
  return Theorem::proved_in(s, std::move(used));
}

}  // namespace dc::core
