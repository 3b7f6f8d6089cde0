#include "core/theorem.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "core/fraction.h"
#include "core/nonzero_premise.h"
#include "core/sum_of_squares.h"
#include "core/symbol_order.h"

namespace dc::core {

std::optional<Theorem> prove_equal(const Statement& statement) {
  const Value &lhs = statement.lhs(), &rhs = statement.rhs();
  if (statement.relation() != Premise::Relation::eq || !(lhs.type == rhs.type)) return std::nullopt;
  for (size_t i = 0; i < lhs.c.size(); ++i) {
    // the fast path for rational functions (FLINT); GiNaC's normal() for everything else
    const auto same = equal_rational_functions(lhs.c[i], rhs.c[i]);
    if (same ? !*same : !GiNaC::normal(GiNaC::expand(lhs.c[i] - rhs.c[i])).is_zero())
      return std::nullopt;
  }
  Theorem t(statement);
  t.nonzero_ = nonzero_conditions(statement.domain());
  t.nonnegative_ = statement.domain().nonnegative;
  return t;
}

std::optional<Theorem> prove_equal(const TermPtr& lhs, const TermPtr& rhs, const Limits& limits) {
  return prove_equal(state(lhs, rhs, {}, limits));
}

namespace {

std::vector<GiNaC::ex> component_differences(const Value& lhs, const Value& rhs) {
  std::vector<GiNaC::ex> d;
  for (size_t i = 0; i < lhs.c.size(); ++i) d.push_back(lhs.c[i] - rhs.c[i]);
  return d;
}

// u >= 0 by a syntactic argument: a non-negative number, a variable that is a root or an
// absolute value, a premise's expression, an even power, or a sum or product of such terms.
bool provably_nonnegative(const GiNaC::ex& u, const Setting& s, std::vector<int>& used) {
  const GiNaC::ex e = GiNaC::expand(u);
  if (is_a<GiNaC::numeric>(e))
    return GiNaC::ex_to<GiNaC::numeric>(e).is_real() &&
           !GiNaC::ex_to<GiNaC::numeric>(e).is_negative();
  for (const auto& v : s.nonnegative_variables())
    if (e.is_equal(v)) return true;
  for (size_t i = 0; i < s.nonnegative().size(); ++i)
    if (GiNaC::expand(e - s.nonnegative()[i]).is_zero()) {
      used.push_back(s.nonnegative_premise()[i]);
      return true;
    }
  if (is_a<GiNaC::power>(e) && is_a<GiNaC::numeric>(e.op(1))) {
    const GiNaC::numeric& k = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
    if (k.is_even() || (k.is_pos_integer() && provably_nonnegative(e.op(0), s, used))) return true;
  }
  if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
    std::vector<int> local;
    for (size_t i = 0; i < e.nops(); ++i)
      if (!provably_nonnegative(e.op(i), s, local)) return false;
    used.insert(used.end(), local.begin(), local.end());
    return true;
  }
  return false;
}

// u is a polynomial with rational coefficients in the file's symbols (no variable of the
// core's, whose names start with %): defined everywhere
bool plain_polynomial(const GiNaC::ex& u) {
  if (!u.info(GiNaC::info_flags::rational_polynomial)) return false;
  std::vector<GiNaC::symbol> symbols;
  add_symbols(u, symbols);
  return std::none_of(symbols.begin(), symbols.end(),
                      [](const GiNaC::symbol& x) { return x.get_name()[0] == '%'; });
}

// For a congruence proof: t - f(u) translated, with f(u) = n/d in lowest terms as t d - n, and
// the numerator of a - u translated, where t is the variable of a statement's atom f(a), f a
// function of one argument or a power with a numeric exponent, and u a plain polynomial or a
// statement's atom. u is then defined where the statement is, and a - u has a's and u's
// denominators, which do not vanish there: a = u where the numerator vanishes.
std::optional<std::pair<GiNaC::ex, GiNaC::ex>> congruent(const ZeroProof& proof, const Setting& s) {
  const auto& vars = s.abstraction().variables();
  const std::size_t built = std::min(s.built_variables(), vars.size());
  bool defined = plain_polynomial(proof.u);
  for (std::size_t i = 0; i < built; ++i) defined = defined || vars[i].atom.is_equal(proof.u);
  for (std::size_t i = 0; defined && i < built; ++i) {
    if (!proof.t.is_equal(vars[i].var)) continue;
    const GiNaC::ex f = vars[i].atom;  // a copy: translate() below may add variables
    GiNaC::ex image;
    if (is_a<GiNaC::function>(f) && f.nops() == 1)
      image = GiNaC::function(GiNaC::ex_to<GiNaC::function>(f).get_serial(), proof.u);
    else if (is_a<GiNaC::power>(f) && is_a<GiNaC::numeric>(f.op(1)))
      image = GiNaC::pow(proof.u, f.op(1));
    else
      return std::nullopt;
    const auto [n, d] = lowest_terms(s.translate(image));
    const GiNaC::ex difference = lowest_terms(s.translate(f.op(0) - proof.u)).first;
    return std::make_pair(GiNaC::expand(proof.t * d - n), GiNaC::expand(difference));
  }
  return std::nullopt;
}

// Checks that p vanishes on the premises' real solutions, per the proof. Records the
// premises it relied on.
bool verify_zero(const GiNaC::ex& p, const ZeroProof& proof, const Setting& s,
                 std::vector<int>& used, int depth = 0) {
  if (depth > 8) return false;
  switch (proof.kind) {
    case ZeroProof::Kind::ideal: {
      const auto& g = s.generators();
      if (proof.cofactors.size() != g.size() + proof.lemmas.size()) return false;
      for (const auto& [l, lp] : proof.lemmas)
        if (!lp || !verify_zero(l, *lp, s, used, depth + 1)) return false;
      GiNaC::ex rest = GiNaC::expand(p);
      for (size_t i = 0; i < g.size(); ++i) rest -= proof.cofactors[i] * g[i];
      for (size_t j = 0; j < proof.lemmas.size(); ++j)
        rest -= proof.cofactors[g.size() + j] * proof.lemmas[j].first;
      if (!GiNaC::expand(rest).is_zero()) return false;
      for (size_t i = 0; i < g.size(); ++i)
        if (!proof.cofactors[i].is_zero() && s.generator_premise()[i] >= 0)
          used.push_back(s.generator_premise()[i]);
      return true;
    }
    case ZeroProof::Kind::factor: {
      if (!proof.sub || proof.factor.is_zero()) return false;
      if (!GiNaC::expand(p - proof.cofactor * proof.factor).is_zero()) return false;
      return verify_zero(proof.factor, *proof.sub, s, used, depth + 1);
    }
    case ZeroProof::Kind::sign: {
      const auto& nonneg = s.nonnegative_variables();
      const bool t_nonneg = std::any_of(nonneg.begin(), nonneg.end(), [&](const GiNaC::symbol& v) {
        return proof.t.is_equal(v);
      });
      if (!proof.sub || !is_a<GiNaC::symbol>(proof.t) || !t_nonneg || proof.u.has(proof.t))
        return false;
      const GiNaC::ex diff = proof.t - proof.u;
      if (!GiNaC::expand(p - diff).is_zero() && !GiNaC::expand(p + diff).is_zero()) return false;
      std::vector<int> local;
      if (!provably_nonnegative(proof.u, s, local)) return false;
      if (!verify_zero(GiNaC::expand(proof.t * proof.t - proof.u * proof.u), *proof.sub, s, local,
                       depth + 1))
        return false;
      used.insert(used.end(), local.begin(), local.end());
      return true;
    }
    case ZeroProof::Kind::squares: {
      const auto sum = square_sum_for(p, proof);
      return sum && proof.sub && verify_zero(*sum, *proof.sub, s, used, depth + 1);
    }
    case ZeroProof::Kind::congruence: {
      const auto c = proof.sub ? congruent(proof, s) : std::nullopt;
      if (!c || (!GiNaC::expand(p - c->first).is_zero() && !GiNaC::expand(p + c->first).is_zero()))
        return false;
      return verify_zero(c->second, *proof.sub, s, used, depth + 1);
    }
  }
  return false;
}

}  // namespace

GiNaC::ex Setting::translate(const GiNaC::ex& e) const { return abstraction_.translate(e); }

Setting make_setting(const Statement& statement, const std::vector<std::size_t>& premises) {
  return Setting::build(statement, true, premises, {});
}

Setting make_premise_setting(const Statement& statement, const std::vector<GiNaC::ex>& also) {
  std::vector<std::size_t> all(statement.premises().size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return Setting::build(statement, false, all, also);
}

Setting Setting::build(const Statement& statement, bool claim,
                       const std::vector<std::size_t>& chosen, const std::vector<GiNaC::ex>& also) {
  using R = Premise::Relation;
  std::vector<Premise> premises;
  for (std::size_t i : chosen) premises.push_back(statement.premises().at(i));
  const Value &lhs = statement.lhs(), &rhs = statement.rhs();
  if (claim && !(lhs.type == rhs.type))
    throw std::logic_error("make_setting: the sides' shapes differ");
  std::vector<GiNaC::ex> all = also;
  if (claim) all = component_differences(lhs, rhs), all.insert(all.end(), also.begin(), also.end());
  for (const auto& p : premises)
    for (const auto& d : component_differences(p.lhs, p.rhs)) all.push_back(d);
  Setting s(statement, all);
  s.premises_ = premises;
  if (claim)
    for (const auto& d : component_differences(lhs, rhs)) {
      const auto [num, den] = lowest_terms(s.abstraction_.translate(d));
      s.targets_.push_back(GiNaC::expand(num));
      s.denominators_.push_back(den);
    }
  for (size_t i = 0; i < premises.size(); ++i) {
    const auto& p = premises[i];
    if (p.relation == R::ne) {  // 1 - t g, t fresh (core/nonzero_premise.h)
      std::vector<GiNaC::ex> numerators;
      for (const auto& d : component_differences(p.lhs, p.rhs))
        numerators.push_back(GiNaC::expand(lowest_terms(s.abstraction_.translate(d)).first));
      std::string name = "%n";  // "%": apart from every name a file can declare
      name += std::to_string(i + 1);
      s.generators_.push_back(nonzero_generator(numerators, GiNaC::symbol(name)));
      s.generator_premise_.push_back(int(i));
      continue;
    }
    for (const auto& d : component_differences(p.lhs, p.rhs)) {
      const auto [num, den] = lowest_terms(s.abstraction_.translate(d));
      if (p.relation == R::eq) {
        s.generators_.push_back(GiNaC::expand(num));
        s.generator_premise_.push_back(int(i));
      } else if (p.relation != R::ne && den.is_equal(GiNaC::ex(1))) {
        // e >= 0 with e = lhs - rhs (or rhs - lhs for <=, <); only usable when e is a polynomial
        const bool flip = p.relation == R::le || p.relation == R::lt;
        s.nonnegative_.push_back(GiNaC::expand(flip ? -num : num));
        s.nonnegative_premise_.push_back(int(i));
      }
    }
  }
  for (const auto& r : s.abstraction_.relations()) {
    s.generators_.push_back(r);
    s.generator_premise_.push_back(-1);
  }
  s.nonnegative_vars_ = s.abstraction_.nonnegative();
  s.built_variables_ = s.abstraction_.variables().size();
  return s;
}

std::optional<Theorem> prove_under_premises(const Setting& setting,
                                            const std::vector<ZeroProof>& proofs) {
  if (setting.statement().relation() != Premise::Relation::eq ||
      proofs.size() != setting.targets().size())
    return std::nullopt;
  std::vector<int> used;
  for (size_t k = 0; k < proofs.size(); ++k)
    if (!verify_zero(setting.targets()[k], proofs[k], setting, used)) return std::nullopt;
  return Theorem::proved_in(setting, std::move(used));
}

Theorem Theorem::proved_in(const Setting& setting, std::vector<int> used) {
  const Domain& domain = setting.statement().domain();
  Domain cleared = domain;
  // the numerators were cleared of these denominators: back in terms of the original atoms
  GiNaC::exmap back;
  for (const auto& v : setting.abstraction().variables()) back[v.var] = v.atom;
  for (const auto& d : setting.denominators()) {
    // atoms may hold variables (sqrt(%a4^2) for |V| = sqrt(acos(x)^2)): until none is left
    GiNaC::ex e = d, next = d.subs(back);
    for (std::size_t k = 0; k < back.size() && !next.is_equal(e); ++k)
      e = next, next = e.subs(back);
    cleared.require_nonzero(next);
  }
  Theorem t(setting.statement());
  t.nonzero_ = nonzero_conditions(cleared);
  t.nonnegative_ = domain.nonnegative;
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  for (int i : used) t.hypotheses_.push_back(setting.premises()[size_t(i)].name);
  return t;
}

Theorem factor_conditions(const Theorem& theorem,
                          const std::vector<std::optional<Factoring>>& proposals) {
  Theorem t = theorem;
  t.nonzero_ = split_conditions(theorem.nonzero_, proposals);
  return t;
}

}  // namespace dc::core
