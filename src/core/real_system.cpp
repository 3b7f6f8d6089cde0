#include "core/real_system.h"

#include <algorithm>

#include "core/fraction.h"

namespace dc::core {

namespace {

// A fresh variable of the system; "%" keeps it apart from every name a file can declare.
GiNaC::symbol fresh(const char* prefix, std::size_t n) {
  return GiNaC::symbol("%" + std::string(prefix) + std::to_string(n));
}

// 1/e for printing what a fresh variable stands for; e may be the zero a condition reduced to
GiNaC::ex reciprocal(const GiNaC::ex& e) {
  return e.is_zero() ? GiNaC::ex(GiNaC::symbol("undefined")) : 1 / e;
}

struct Builder {
  std::vector<GiNaC::ex>& gens;
  std::vector<int>& origin;
  std::vector<GiNaC::symbol>& slack_nonnegative;
  std::vector<std::pair<GiNaC::symbol, GiNaC::ex>>& meanings;
  std::size_t fresh_count = 0;

  // e (translated) in relation `kind` to 0, as equations; e = n/d with d != 0 where defined, so
  // e != 0 iff n != 0 (n r - 1, r = 1/n), e >= 0 iff n d >= 0 (n d - w, w = e, w >= 0) and
  // e > 0 iff n d > 0 (n d w - 1, w = 1/e, w >= 0)
  void add(Constraint::Kind kind, const GiNaC::ex& translated, int from) {
    using K = Constraint::Kind;
    const auto [num, den] = lowest_terms(translated);
    const GiNaC::ex n = GiNaC::expand(num), nd = GiNaC::expand(num * den);
    if (kind == K::zero) return push(n, from);
    const GiNaC::symbol v = fresh(kind == K::nonzero ? "r" : "w", ++fresh_count);
    if (kind != K::nonzero) slack_nonnegative.push_back(v);
    meanings.push_back({v, kind == K::nonzero       ? reciprocal(n)
                           : kind == K::nonnegative ? translated
                                                    : reciprocal(translated)});
    push(GiNaC::expand(kind == K::nonzero       ? n * v - 1
                       : kind == K::nonnegative ? nd - v
                                                : nd * v - 1),
         from);
  }
  void push(const GiNaC::ex& g, int from) {
    gens.push_back(g);
    origin.push_back(from);
  }
};

Constraint::Kind premise_kind(Premise::Relation r) {
  using R = Premise::Relation;
  using K = Constraint::Kind;
  return r == R::eq                 ? K::zero
         : r == R::ne               ? K::nonzero
         : r == R::ge || r == R::le ? K::nonnegative
                                    : K::positive;
}

// A premise as constraints: componentwise for =; "not every component zero" for != on a
// vector or quaternion (the sum of the squares is not zero); lhs - rhs or rhs - lhs for order.
void add_premise(Builder& b, const Setting& s, const Premise& p, int index) {
  using R = Premise::Relation;
  std::vector<GiNaC::ex> d;
  for (std::size_t i = 0; i < p.lhs.c.size(); ++i)
    d.push_back(s.translate(p.lhs.c[i] - p.rhs.c[i]));
  const Constraint::Kind kind = premise_kind(p.relation);
  if (kind == Constraint::Kind::nonzero && d.size() > 1) {
    GiNaC::ex squares = 0;
    for (const auto& x : d) {
      const auto [num, den] = lowest_terms(x);
      squares += GiNaC::pow(GiNaC::expand(num), 2);
    }
    b.add(kind, squares, index);
    return;
  }
  const bool flip = p.relation == R::le || p.relation == R::lt;
  for (const auto& x : d) b.add(kind, flip ? -x : x, index);
}

}  // namespace

RealSystem make_real_system(const Setting& setting, const std::vector<Constraint>& extra) {
  RealSystem sys(setting.statement());
  std::vector<GiNaC::symbol> slack;
  Builder b{sys.generators_, sys.origin_, slack, sys.fresh_};
  for (std::size_t i = 0; i < setting.premises().size(); ++i) {
    add_premise(b, setting, setting.premises()[i], int(i));
    sys.premise_names_.push_back(setting.premises()[i].name);
  }
  for (std::size_t k = 0; k < extra.size(); ++k)
    b.add(extra[k].kind, setting.translate(extra[k].e), -2 - int(k));
  // the relations last: translating the extra constraints may have met new atoms
  for (const auto& r : setting.abstraction().relations()) b.push(r, -1);
  sys.extra_ = extra;
  sys.facts_.nonnegative = setting.abstraction().nonnegative();
  sys.facts_.nonnegative.insert(sys.facts_.nonnegative.end(), slack.begin(), slack.end());
  sys.facts_.positive = setting.abstraction().positive();
  return sys;
}

std::vector<GiNaC::ex> monomials_of(const GiNaC::ex& p) {
  const GiNaC::ex x = GiNaC::expand(p);
  std::vector<GiNaC::ex> out;
  auto monomial = [](const GiNaC::ex& t) {
    if (!is_a<GiNaC::mul>(t)) return t;
    GiNaC::ex m = 1;
    for (size_t i = 0; i < t.nops(); ++i)
      if (!is_a<GiNaC::numeric>(t.op(i))) m *= t.op(i);
    return m;
  };
  if (is_a<GiNaC::add>(x))
    for (size_t i = 0; i < x.nops(); ++i) out.push_back(monomial(x.op(i)));
  else
    out.push_back(monomial(x));
  return out;
}

namespace {

// p = sum c_i g_i, and p > 0 (or p >= 0 with every monomial of p then vanishing, checked one
// level down with them as generators). Collects the generators with non-zero cofactors.
bool verify_infeasible(const std::vector<GiNaC::ex>& gens, const SignFacts& facts,
                       const InfeasibilityProof& proof, std::vector<std::size_t>& used, int depth) {
  if (depth > 4 || proof.cofactors.size() != gens.size()) return false;
  const bool positive = termwise_positive(proof.p, facts);
  if (!positive && !(proof.then && termwise_nonnegative(proof.p, facts))) return false;
  GiNaC::ex rest = GiNaC::expand(proof.p);
  for (std::size_t i = 0; i < gens.size(); ++i) rest -= proof.cofactors[i] * gens[i];
  if (!GiNaC::expand(rest).is_zero()) return false;
  for (std::size_t i = 0; i < gens.size(); ++i)
    if (!proof.cofactors[i].is_zero()) used.push_back(i);
  if (positive) return true;
  // a sum of non-negative terms is zero: each term is, and so each monomial
  std::vector<GiNaC::ex> more = gens;
  for (const auto& m : monomials_of(proof.p)) more.push_back(m);
  std::vector<std::size_t> deeper;
  if (!verify_infeasible(more, facts, *proof.then, deeper, depth + 1)) return false;
  for (std::size_t i : deeper)
    if (i < gens.size()) used.push_back(i);
  return true;
}

}  // namespace

std::optional<Infeasibility> prove_infeasible(const RealSystem& system,
                                              const InfeasibilityProof& proof) {
  std::vector<std::size_t> used;
  if (!verify_infeasible(system.generators_, system.facts_, proof, used, 0)) return std::nullopt;
  Infeasibility why(system.statement_);
  why.p_ = GiNaC::expand(proof.p);
  why.constraints_ = system.extra_;
  for (std::size_t i : used) {
    const int from = system.origin_[i];
    if (from >= 0) why.premises_.push_back(system.premise_names_[std::size_t(from)]);
    if (from <= -2) why.used_.push_back(std::size_t(-2 - from));
  }
  std::sort(why.premises_.begin(), why.premises_.end());
  why.premises_.erase(std::unique(why.premises_.begin(), why.premises_.end()), why.premises_.end());
  std::sort(why.used_.begin(), why.used_.end());
  why.used_.erase(std::unique(why.used_.begin(), why.used_.end()), why.used_.end());
  return why;
}

std::optional<Theorem> discharge(const Theorem& theorem, const Infeasibility& why) {
  if (why.constraints().size() != 1 || !why.statement().same(theorem.statement()))
    return std::nullopt;
  const Constraint& c = why.constraints()[0];
  Theorem t = theorem;
  auto drop = [](std::vector<GiNaC::ex>& v, const GiNaC::ex& e) {
    const auto it = std::find_if(
        v.begin(), v.end(), [&](const GiNaC::ex& x) { return GiNaC::expand(x - e).is_zero(); });
    if (it == v.end()) return false;
    v.erase(it);
    return true;
  };
  // c != 0 is the negation of c = 0; c >= 0 the negation of -c > 0
  const bool dropped = c.kind == Constraint::Kind::zero       ? drop(t.nonzero_, c.e)
                       : c.kind == Constraint::Kind::positive ? drop(t.nonnegative_, -c.e)
                                                              : false;
  if (!dropped) return std::nullopt;
  t.discharges_.push_back({c.kind == Constraint::Kind::zero,
                           c.kind == Constraint::Kind::zero ? c.e : -c.e, why.premises()});
  for (const auto& p : why.premises())
    if (std::find(t.hypotheses_.begin(), t.hypotheses_.end(), p) == t.hypotheses_.end())
      t.hypotheses_.push_back(p);
  return t;
}

}  // namespace dc::core
