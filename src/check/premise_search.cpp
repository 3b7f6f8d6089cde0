#include "check/premise_search.h"

#include <algorithm>

#include "core/fraction.h"
#include "core/symbol_order.h"
#include "search/factor.h"
#include "search/sum_of_squares.h"

namespace dc::check {

namespace {

using core::ZeroProof;

// f has degree 1 in t. GiNaC's degree() throws on powers it cannot read as polynomials (a
// non-integer exponent) and on exponents past 32 bits (x^(2^36)): those are not of this form.
bool linear_in(const GiNaC::ex& f, const GiNaC::symbol& t) {
  try {
    return f.degree(t) == 1;
  } catch (const std::exception&) {
    return false;
  }
}

struct Searcher {
  const core::Setting& s;
  const search::Budget& budget;
  bool hit_limit = false;
  // derived equations t = u (sign cases) usable as extra generators
  std::vector<std::pair<GiNaC::ex, std::shared_ptr<const ZeroProof>>> lemmas;

  std::optional<ZeroProof> ideal(const GiNaC::ex& f, bool with_lemmas = false) {
    std::vector<GiNaC::ex> gens = s.generators();
    if (with_lemmas)
      for (const auto& l : lemmas) gens.push_back(l.first);
    const auto r = search::ideal_membership(f, gens, vars, budget);
    if (r.status == search::Membership::limit) hit_limit = true;
    if (r.status != search::Membership::member) return std::nullopt;
    ZeroProof p;
    p.kind = ZeroProof::Kind::ideal;
    p.cofactors = r.cofactors;
    if (with_lemmas) p.lemmas = lemmas;
    return p;
  }

  // t = u for a non-negative variable t and a non-negative u with t^2 = u^2: candidates for u
  // are the premises' non-negative expressions, the other non-negative variables, and 1
  void derive_lemmas() {
    std::vector<GiNaC::ex> us = s.nonnegative();
    for (const auto& v : s.nonnegative_variables()) us.push_back(v);
    us.push_back(1);
    for (const auto& t : s.nonnegative_variables())
      for (const auto& u : us) {
        if (u.is_equal(t) || u.has(t)) continue;
        auto p = sign_case(t, u);
        if (!p) continue;
        lemmas.push_back({GiNaC::expand(t - u), std::make_shared<const ZeroProof>(*p)});
        break;
      }
  }

  // f(a) = f(u), a congruence (core/zero_proof.h), for a statement's atom acos(a), log(a) or
  // exp(a) where a - u vanishes, u the plain argument of another such atom or 0, 1, -1:
  // acos(q0/|q|) = acos(q0) and log(|q|) = 0 where |q| = 1 (by the sign lemma |q| = 1); and for
  // cos(a), sin(a) with u an acos atom (exp(log(q)): cos(|V|) = cos(acos(q0/|q|)), |V| the
  // angle of log(q)). One lemma per atom, after the sign lemmas, which it may use.
  void derive_congruences() {
    std::vector<std::pair<GiNaC::ex, GiNaC::ex>> atoms;  // (variable, atom), copied: translating
                                                         // below may add variables
    const auto& made = s.abstraction().variables();
    for (std::size_t i = 0; i < std::min(s.built_variables(), made.size()); ++i)
      if (is_a<GiNaC::function>(made[i].atom) && made[i].atom.nops() == 1 &&
          name_of(made[i].atom) != "")
        atoms.push_back({made[i].var, made[i].atom});
    const bool limit_before = hit_limit;
    for (const auto& [var, atom] : atoms) {
      std::vector<GiNaC::ex> us;
      const bool trig = name_of(atom) == "cos" || name_of(atom) == "sin";
      for (const auto& [other, b] : atoms) {
        if (trig && name_of(b) == "acos") us.push_back(b);  // cos(|V|) = cos(acos(x))
        if (!trig && name_of(b) == name_of(atom) && !b.is_equal(atom) && plain(b.op(0)))
          us.push_back(b.op(0));
      }
      if (!trig)
        for (int k : {0, 1, -1}) us.push_back(k);
      for (const auto& u : us)
        if (congruence(var, atom, u)) break;
    }
    hit_limit = limit_before;  // a candidate that ran out of budget says nothing about the step
  }

  static std::string name_of(const GiNaC::ex& atom) {
    const std::string n = GiNaC::ex_to<GiNaC::function>(atom).get_name();
    return n == "acos" || n == "log" || n == "exp" || n == "cos" || n == "sin" ? n : "";
  }

  // a polynomial with rational coefficients in the file's symbols (the core's test)
  static bool plain(const GiNaC::ex& u) {
    if (!u.info(GiNaC::info_flags::rational_polynomial)) return false;
    std::vector<GiNaC::symbol> symbols;
    core::add_symbols(u, symbols);
    return std::none_of(symbols.begin(), symbols.end(),
                        [](const GiNaC::symbol& x) { return x.get_name()[0] == '%'; });
  }

  bool congruence(const GiNaC::ex& var, const GiNaC::ex& atom, const GiNaC::ex& u) {
    const GiNaC::ex d = GiNaC::expand(core::lowest_terms(s.translate(atom.op(0) - u)).first);
    if (d.is_zero()) return false;
    auto sub = ideal(d, !lemmas.empty());
    if (!sub) return false;
    const GiNaC::ex image = GiNaC::function(GiNaC::ex_to<GiNaC::function>(atom).get_serial(), u);
    const auto [n, den] = core::lowest_terms(s.translate(image));
    ZeroProof p;
    p.kind = ZeroProof::Kind::congruence;
    p.t = var;
    p.u = u;
    p.sub = std::make_shared<const ZeroProof>(*sub);
    lemmas.push_back({GiNaC::expand(var * den - n), std::make_shared<const ZeroProof>(p)});
    return true;
  }

  // a_i = 0 for every square of a premise sum_i c_i a_i^2 = 0 (the reals' positivity, checked
  // by the core as a `squares` proof); once per setting, and only after the plain search failed,
  // so that it changes no proof found without it. True if it added lemmas.
  bool squares_derived = false;
  const std::vector<GiNaC::symbol> vars = search_variables(s);  // the monomial order
  bool derive_square_lemmas() {
    if (squares_derived) return false;
    squares_derived = true;
    const std::size_t before = lemmas.size();
    const auto& g = s.generators();
    for (std::size_t k = 0; k < g.size(); ++k) {
      if (s.generator_premise()[k] < 0) continue;
      for (const int sign : {1, -1}) {
        const auto found = search::sum_of_squares(sign * g[k]);
        if (!found) continue;
        add_square_lemmas(*found, k, sign);
        break;
      }
    }
    return lemmas.size() > before;
  }

  void add_square_lemmas(const std::vector<search::WeightedSquare>& found, std::size_t k,
                         int sign) {
    ZeroProof total;  // the sum is sign * generator k
    total.cofactors.assign(s.generators().size(), 0);
    total.cofactors[k] = sign;
    const auto sum = std::make_shared<const ZeroProof>(total);
    ZeroProof p;
    p.kind = ZeroProof::Kind::squares;
    for (const auto& w : found) p.squares.push_back({w.weight, w.base});
    p.sub = sum;
    for (std::size_t i = 0; i < found.size(); ++i) {
      p.which = i;
      lemmas.push_back({GiNaC::expand(found[i].base), std::make_shared<const ZeroProof>(p)});
    }
  }

  // f = +-(t - u) with t a non-negative variable: prove t^2 - u^2 vanishes
  std::optional<ZeroProof> sign(const GiNaC::ex& f) {
    for (const auto& t : s.nonnegative_variables()) {
      if (!linear_in(f, t)) continue;
      const GiNaC::ex a = f.coeff(t, 1);
      if (!(a.is_equal(GiNaC::ex(1)) || a.is_equal(GiNaC::ex(-1)))) continue;
      const GiNaC::ex u = GiNaC::expand(-(f - a * t) / a);  // f = a (t - u)
      if (u.has(t)) continue;
      if (auto p = sign_case(t, u)) return p;
    }
    return std::nullopt;
  }

  // t = u by the sign case, when t^2 - u^2 vanishes (the core checks that u >= 0)
  std::optional<ZeroProof> sign_case(const GiNaC::ex& t, const GiNaC::ex& u) {
    auto sub = ideal(GiNaC::expand(t * t - u * u));
    if (!sub) return std::nullopt;
    ZeroProof p;
    p.kind = ZeroProof::Kind::sign;
    p.t = t;
    p.u = u;
    p.sub = std::make_shared<const ZeroProof>(*sub);
    return p;
  }

  std::optional<ZeroProof> prove(const GiNaC::ex& target) {
    const GiNaC::ex f = GiNaC::expand(target);
    if (f.is_zero()) {
      ZeroProof p;
      p.cofactors.assign(s.generators().size(), 0);
      return p;
    }
    // with lemmas (derived t = u) in the ideal when there are any: one Groebner run, not two
    if (auto p = ideal(f, !lemmas.empty())) return p;
    if (auto p = sign(f)) return p;
    if (derive_square_lemmas())
      if (auto p = ideal(f, true)) return p;
    // factoring is expensive for large polynomials, and pays off only for small ones
    if (f.nops() > 400) return std::nullopt;
    // one factor that vanishes is enough (FLINT's factors, checked by the core as it multiplies
    // them back; GiNaC's factor() throws on exponents past 32 bits)
    const auto flint = search::numerator_factors({f});
    if (!flint[0]) return std::nullopt;
    for (GiNaC::ex g : *flint[0]) {
      g = GiNaC::expand(g);
      // f itself, up to a constant: nothing new to try
      if (flint[0]->size() == 1 && is_a<GiNaC::numeric>(GiNaC::normal(f / g))) return std::nullopt;
      std::optional<ZeroProof> sub = ideal(g);
      if (!sub) sub = sign(g);
      if (!sub) continue;
      GiNaC::ex h;
      if (!GiNaC::divide(f, g, h)) continue;
      ZeroProof p;
      p.kind = ZeroProof::Kind::factor;
      p.factor = g;
      p.cofactor = GiNaC::expand(h);
      p.sub = std::make_shared<const ZeroProof>(*sub);
      return p;
    }
    return std::nullopt;
  }
};

}  // namespace

std::vector<GiNaC::symbol> search_variables(const core::Setting& setting) {
  std::vector<GiNaC::symbol> vars;
  for (const auto& t : setting.targets()) core::add_symbols(t, vars);
  for (const auto& g : setting.generators()) core::add_symbols(g, vars);
  core::sort_by_name(vars);
  return vars;
}

ProofSearch search_zero_proofs(const core::Setting& setting, const search::Budget& budget) {
  ProofSearch out;
  Searcher searcher{setting, budget, false, {}, false};
  try {
    // premises that contradict each other prove anything: say so instead
    if (!setting.generators().empty()) {
      const auto one = search::ideal_membership(1, setting.generators(), searcher.vars, budget);
      if (one.status == search::Membership::member) {
        out.inconsistent = true;
        return out;
      }
    }
    std::vector<ZeroProof> proofs;
    bool derived = false;
    for (const auto& t : setting.targets()) {
      if (!derived && !setting.nonnegative_variables().empty() && !GiNaC::expand(t).is_zero()) {
        searcher.derive_lemmas();
        if (!setting.premises().empty()) searcher.derive_congruences();
        derived = true;
      }
      auto p = searcher.prove(t);
      if (!p) {
        out.hit_limit = searcher.hit_limit;
        return out;
      }
      proofs.push_back(std::move(*p));
    }
    out.proofs = std::move(proofs);
  } catch (const std::invalid_argument&) {
    // not polynomial after translation (an atom the abstraction left alone): no proof here
  }
  out.hit_limit = searcher.hit_limit;
  return out;
}

}  // namespace dc::check
