#include "check/infeasibility_search.h"

#include <stdexcept>

namespace dc::check {

namespace {

// p as a member of the ideal, with its cofactors, checked by the core
std::optional<core::Infeasibility> certify(const core::RealSystem& sys, const GiNaC::ex& p, const search::Budget& budget) {
  const auto m = search::ideal_membership(p, sys.generators(), sys.variables(), budget);
  if (m.status != search::Membership::member) return std::nullopt;
  return core::prove_infeasible(sys, {p, m.cofactors});
}

// a candidate p that is positive term by term, or whose negative is
std::optional<GiNaC::ex> positive_form(const GiNaC::ex& g, const core::SignFacts& facts) {
  if (core::termwise_positive(g, facts)) return g;
  if (core::termwise_positive(-g, facts)) return GiNaC::expand(-g);
  return std::nullopt;
}

}  // namespace

std::optional<core::Infeasibility> find_infeasibility(const core::RealSystem& sys, const search::Budget& budget,
                                                      bool cheap) {
  try {
    // a generator that is positive (x^2 + 1 = 0): its cofactor is 1
    const auto& g = sys.generators();
    for (std::size_t i = 0; i < g.size(); ++i)
      if (const auto p = positive_form(g[i], sys.facts())) {
        std::vector<GiNaC::ex> cofactors(g.size(), 0);
        cofactors[i] = p->is_equal(g[i]) ? 1 : -1;
        if (auto why = core::prove_infeasible(sys, {*p, cofactors})) return why;
      }
    if (cheap) return std::nullopt;
    if (auto why = certify(sys, 1, budget)) return why;
    const auto basis = search::groebner_basis(g, sys.variables(), budget);
    if (!basis) return std::nullopt;
    for (const auto& b : *basis)
      if (const auto p = positive_form(b, sys.facts()))
        if (auto why = certify(sys, *p, budget)) return why;
  } catch (const std::invalid_argument&) {
    // not polynomial after translation (an atom the abstraction left alone): nothing to say
  }
  return std::nullopt;
}

}  // namespace dc::check
