#include "core/domain.h"

#include <algorithm>

#include "core/fraction.h"

namespace dc::core {

namespace {

bool contains(const std::vector<GiNaC::ex>& v, const GiNaC::ex& e) {
  return std::any_of(v.begin(), v.end(), [&](const GiNaC::ex& x) { return x.is_equal(e); });
}

// c once, up to sign; a non-zero number is no condition (the number 0 is kept: it never holds)
void add_condition(std::vector<GiNaC::ex>& conditions, const GiNaC::ex& c) {
  if (is_a<GiNaC::numeric>(c) && !c.is_zero()) return;
  if ((is_a<GiNaC::mul>(c) || is_a<GiNaC::add>(c)) && contains(conditions, GiNaC::expand(-c)))
    return;
  if (!contains(conditions, c)) conditions.push_back(c);
}

// c != 0 wherever every factor f is defined and non-zero: c^m = prod f^(m k) for the m that
// makes every m k an integer (a root's branch then plays no part: sqrt(1 - x^2)^2 is
// (1 - x)(1 + x)). By FLINT for rational functions, GiNaC's expansion otherwise.
bool multiplies_back(const GiNaC::ex& c, const Factoring& factors) {
  GiNaC::numeric m = 1;
  for (const auto& [f, k] : factors) {
    if (!k.is_rational() || !k.is_positive()) return false;
    m = GiNaC::lcm(m, k.denom());
  }
  if (m > 4) return false;  // no proposal needs more than square roots
  GiNaC::ex product = 1;
  for (const auto& [f, k] : factors) product *= GiNaC::pow(f, k * m);
  const GiNaC::ex power = GiNaC::pow(c, m);
  if (const auto same = equal_rational_functions(power, product)) return *same;
  return GiNaC::expand(power - product).is_zero();
}

}  // namespace

// a constant needs no condition: a non-zero one holds, and zero is refused by the evaluator
void Domain::require_nonzero(const GiNaC::ex& e) {
  if (!is_a<GiNaC::numeric>(e) && !contains(nonzero, e)) nonzero.push_back(e);
}

void Domain::require_nonnegative(const GiNaC::ex& e) {
  if (!is_a<GiNaC::numeric>(e) && !contains(nonnegative, e)) nonnegative.push_back(e);
}

std::vector<GiNaC::ex> nonzero_conditions(const Domain& d) {
  std::vector<GiNaC::ex> out;
  for (const auto& e : d.nonzero) add_condition(out, numerator(e));
  return out;
}

std::vector<GiNaC::ex> split_conditions(const std::vector<GiNaC::ex>& conditions,
                                        const std::vector<std::optional<Factoring>>& proposals) {
  std::vector<GiNaC::ex> out;
  for (std::size_t i = 0; i < conditions.size(); ++i) {
    const std::optional<Factoring>* p = i < proposals.size() ? &proposals[i] : nullptr;
    if (p && *p && multiplies_back(conditions[i], **p))
      for (const auto& [f, k] : **p) add_condition(out, f);
    else
      add_condition(out, conditions[i]);
  }
  return out;
}

}  // namespace dc::core
