#include "check/infeasibility_search.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "check/premise_products.h"
#include "core/symbol_order.h"

namespace dc::check {

namespace {

using Proof = core::InfeasibilityProof;

// p as a member of the ideal of gens, with its cofactors (proposed, not yet checked)
std::optional<Proof> member(const std::vector<GiNaC::ex>& gens,
                            const std::vector<GiNaC::symbol>& vars, const GiNaC::ex& p,
                            const search::Budget& budget) {
  const auto m = search::ideal_membership(p, gens, vars, budget);
  if (m.status != search::Membership::member) return std::nullopt;
  return Proof{p, m.cofactors, nullptr};
}

// g or -g, when it is non-negative term by term
std::optional<GiNaC::ex> signed_form(const GiNaC::ex& g, const core::SignFacts& facts) {
  if (core::termwise_nonnegative(g, facts)) return GiNaC::expand(g);
  if (core::termwise_nonnegative(-g, facts)) return GiNaC::expand(-g);
  return std::nullopt;
}

struct Search {
  const std::vector<GiNaC::symbol>& vars;
  const core::SignFacts& facts;
  const search::Budget& budget;
  bool cheap;

  // a proof for gens; depth counts the levels of "each term of a zero sum vanishes"
  std::optional<Proof> run(const std::vector<GiNaC::ex>& gens, int depth) {
    std::vector<GiNaC::ex> candidates = gens;  // a generator that is positive: cofactor 1
    if (!cheap) {
      if (auto p = member(gens, vars, 1, budget)) return p;
      const auto basis = search::groebner_basis(gens, vars, budget);
      if (basis) candidates.insert(candidates.end(), basis->begin(), basis->end());
    }
    for (const auto& g : candidates) {
      const auto p = signed_form(g, facts);
      if (!p) continue;
      const bool positive = core::termwise_positive(*p, facts);
      if (!positive && (cheap || depth >= 2)) continue;
      auto proof = cofactors_of(gens, *p);
      if (!proof) continue;
      if (positive) return proof;
      std::vector<GiNaC::ex> more = gens;
      for (const auto& m : core::monomials_of(*p)) more.push_back(m);
      if (auto then = run(more, depth + 1)) {
        proof->then = std::make_shared<const Proof>(*then);
        return proof;
      }
    }
    return std::nullopt;
  }

  std::optional<Proof> cofactors_of(const std::vector<GiNaC::ex>& gens, const GiNaC::ex& p) {
    for (std::size_t i = 0; i < gens.size(); ++i) {
      std::vector<GiNaC::ex> c(gens.size(), 0);
      if (GiNaC::expand(gens[i] - p).is_zero())
        c[i] = 1;
      else if (GiNaC::expand(gens[i] + p).is_zero())
        c[i] = -1;
      else
        continue;
      return Proof{p, c, nullptr};
    }
    if (cheap) return std::nullopt;
    return member(gens, vars, p, budget);
  }
};

// The search's monomial order (the core checks a certificate in any order): the originals by
// name, then the roots and absolute values by name (y - sqrt(x) then rewrites y as the root),
// then the system's fresh variables (%w slack, then %r reciprocals, each in the order the core
// made them), the smallest, so that the basis expresses the originals by them (x - w: x = w).
std::vector<GiNaC::symbol> search_order(const core::RealSystem& sys) {
  auto fresh = [](const GiNaC::symbol& v, char kind) {
    const std::string& n = v.get_name();
    return n.size() > 1 && n[0] == '%' && n[1] == kind;
  };
  std::vector<GiNaC::symbol> found, originals, roots, slack, reciprocals;
  for (const auto& g : sys.generators()) core::add_symbols(g, found);
  for (const auto& v : sys.facts().nonnegative) (fresh(v, 'w') ? slack : roots).push_back(v);
  for (const auto& v : found) {
    const bool root = std::any_of(roots.begin(), roots.end(),
                                  [&](const GiNaC::symbol& r) { return r.is_equal(v); });
    if (fresh(v, 'r')) reciprocals.push_back(v);
    if (!fresh(v, 'r') && !fresh(v, 'w') && !root) originals.push_back(v);
  }
  core::sort_by_name(originals), core::sort_by_name(roots);
  for (const auto* part : {&roots, &slack, &reciprocals})
    originals.insert(originals.end(), part->begin(), part->end());
  return originals;
}

}  // namespace

std::optional<core::Infeasibility> find_infeasibility(const core::RealSystem& sys,
                                                      const search::Budget& budget, bool cheap) {
  try {
    const auto vars = search_order(sys);
    Search search{vars, sys.facts(), budget, cheap};
    if (auto proof = search.run(sys.generators(), 0)) return core::prove_infeasible(sys, *proof);
    // tried after the basis, so that it changes no certificate found without it
    if (auto proof = premise_product_certificate(sys)) return core::prove_infeasible(sys, *proof);
  } catch (const std::invalid_argument&) {
    // not polynomial after translation (an atom the abstraction left alone): nothing to say
  }
  return std::nullopt;
}

}  // namespace dc::check
