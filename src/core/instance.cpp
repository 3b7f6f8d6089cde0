#include "core/instance.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

namespace dc::core {

using GiNaC::ex;

// The rule's one way to make its Statement and Theorem (friend of both): the sides are the
// step's terms, not evaluated; the domain holds what the rule evaluated and the conditions.
struct InstanceRule {
  static Theorem make(const TermPtr& lhs, const TermPtr& rhs, const Domain& domain,
                      std::vector<Premise> premises, const std::vector<ex>& nonzero,
                      const std::vector<ex>& nonnegative, std::vector<std::string> hyps) {
    auto d = std::make_shared<Statement::Data>();
    d->lhs_term = lhs, d->rhs_term = rhs;
    d->lhs.type = lhs->type, d->rhs.type = rhs->type;
    d->domain = domain;
    d->premises = std::move(premises);
    Theorem t{Statement(std::move(d))};
    t.nonzero_ = nonzero, t.nonnegative_ = nonnegative, t.hypotheses_ = std::move(hyps);
    return t;
  }
};

namespace {

bool product(Op op) { return op == Op::matmul || op == Op::hamilton; }

// An operation above the replaced subterm must be a total function of it that records nothing
// in the domain: equal arguments, equal values, wherever the other arguments are defined.
bool total(const Term& t) {
  static const std::set<Op> ops = {
      Op::vector_lit, Op::matrix_lit, Op::pair,      Op::add, Op::sub,   Op::neg,  Op::scale,
      Op::matmul,     Op::hamilton,   Op::transpose, Op::dot, Op::cross, Op::skew, Op::pure,
      Op::promote,    Op::conj,       Op::re,        Op::vec, Op::norm2, Op::det,  Op::trace,
      Op::sin,        Op::cos,        Op::abs,       Op::exp, Op::entry};
  return ops.count(t.op) || (t.op == Op::power && t.n >= 0);
}

bool node_like(const Term& a, const Term& b) {
  return a.op == b.op && a.type == b.type && a.n == b.n && a.atom.is_equal(b.atom);
}

// Structural equality with flattened products, and the replacement check. Every visit spends
// from a budget, so that a term DAG shared many times over cannot take exponential time: once
// spent, comparisons fail, which only refuses the instance.
class Matcher {
 public:
  std::vector<TermPtr> siblings;  // the untouched subterms beside the path to the replaced one

  bool exhausted() const { return budget_ < 0; }

  // the arguments, or a product's factors (cut short once the budget is spent)
  std::vector<TermPtr> parts(const TermPtr& t) {
    if (!product(t->op)) return t->args;
    std::vector<TermPtr> out;
    std::function<void(const TermPtr&)> add = [&](const TermPtr& u) {
      if (--budget_ < 0) return;
      if (u->op != t->op) return out.push_back(u);
      for (const auto& a : u->args) add(a);
    };
    for (const auto& a : t->args) add(a);
    return out;
  }
  bool same(const TermPtr& a, const TermPtr& b) {
    if (a == b) return true;
    if (--budget_ < 0 || !node_like(*a, *b)) return false;
    const auto pa = parts(a), pb = parts(b);
    if (pa.size() != pb.size()) return false;
    for (std::size_t i = 0; i < pa.size(); ++i)
      if (!same(pa[i], pb[i])) return false;
    return true;
  }
  // y is x with one subterm that equals `from` replaced by `to`
  bool replaced(const TermPtr& x, const TermPtr& y, const TermPtr& from, const TermPtr& to) {
    if (--budget_ < 0) return false;
    if (same(x, from) && same(y, to)) return true;
    if (!total(*x) || !node_like(*x, *y)) return false;
    const auto px = parts(x), py = parts(y);
    if (product(x->op) && run_replaced(px, py, x->op, from, to)) return true;
    if (px.size() != py.size()) return false;
    std::size_t differ = px.size();
    for (std::size_t i = 0; i < px.size(); ++i)
      if (!same(px[i], py[i])) {
        if (differ != px.size()) return false;
        differ = i;
      }
    if (differ == px.size() || !replaced(px[differ], py[differ], from, to)) return false;
    for (std::size_t i = 0; i < px.size(); ++i)
      if (i != differ) siblings.push_back(px[i]);
    return true;
  }

 private:
  long budget_ = 4'000'000;

  bool runs(const std::vector<TermPtr>& a, std::size_t i, const std::vector<TermPtr>& b,
            std::size_t j, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k)
      if (!same(a[i + k], b[j + k])) return false;
    return true;
  }
  // a run of factors of a product: x's factors [i, i + |from|) are from's, y has to's there
  bool run_replaced(const std::vector<TermPtr>& fx, const std::vector<TermPtr>& fy, Op op,
                    const TermPtr& from, const TermPtr& to) {
    const auto ff = from->op == op ? parts(from) : std::vector<TermPtr>{from};
    const auto ft = to->op == op ? parts(to) : std::vector<TermPtr>{to};
    if (fx.size() < ff.size() || fx.size() - ff.size() + ft.size() != fy.size()) return false;
    for (std::size_t i = 0; i + ff.size() <= fx.size(); ++i) {
      const std::size_t after = fx.size() - i - ff.size();
      if (!runs(fx, 0, fy, 0, i) || !runs(fx, i, ff, 0, ff.size()) ||
          !runs(fy, i, ft, 0, ft.size()) || !runs(fx, i + ff.size(), fy, i + ft.size(), after))
        continue;
      for (std::size_t k = 0; k < fx.size(); ++k)
        if (k < i || k >= i + ff.size()) siblings.push_back(fx[k]);
      return true;
    }
    return false;
  }
};

// A generic's symbols in component order: x; x1, x2, x3; g0, g1, g2, g3. Empty if it is not
// a symbol, a vector or a quaternion of symbols.
std::vector<TermPtr> leaves(const TermPtr& g) {
  std::vector<TermPtr> out;
  if (g->op == Op::symbol) out = {g};
  if (g->op == Op::vector_lit) out = g->args;
  if (g->op == Op::pair && g->args[1]->op == Op::vector_lit)
    out = {g->args[0], g->args[1]->args[0], g->args[1]->args[1], g->args[1]->args[2]};
  if (std::any_of(out.begin(), out.end(), [](const TermPtr& l) { return l->op != Op::symbol; }))
    return {};
  return out;
}

bool same_leaves(const TermPtr& u, const TermPtr& g) {
  const auto a = leaves(u), b = leaves(g);
  if (u->op != g->op || a.size() != b.size() || a.empty()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!a[i]->atom.is_equal(b[i]->atom)) return false;
  return true;
}

// The symbols matrix_of differentiates by, anywhere in t: a replacement mentioning one would
// change what is differentiated, which is not a substitution of values.
void binders(const Term& t, std::set<ex, GiNaC::ex_is_less>& out, std::set<const Term*>& seen) {
  if (!seen.insert(&t).second) return;
  if (t.op == Op::matrix_of)
    for (const auto& x : symbols_of(*t.args[1])) out.insert(x);
  for (const auto& a : t.args) binders(*a, out, seen);
}

// The step's premise that states p instantiated: the same relation and, by expansion, the same
// difference of the sides (for = and != also its negative).
const Premise* stated_by(const Premise& p, const GiNaC::exmap& m,
                         const std::vector<Premise>& step) {
  for (const auto& q : step) {
    bool same = q.relation == p.relation && q.lhs.c.size() == p.lhs.c.size(), negated = same;
    for (std::size_t i = 0; i < p.lhs.c.size() && (same || negated); ++i) {
      const ex d = (p.lhs.c[i] - p.rhs.c[i]).subs(m, GiNaC::subs_options::no_pattern),
               dq = q.lhs.c[i] - q.rhs.c[i];
      same = same && GiNaC::expand(d - dq).is_zero();
      negated = negated && GiNaC::expand(d + dq).is_zero();
    }
    using R = Premise::Relation;
    if (same || (negated && (p.relation == R::eq || p.relation == R::ne))) return &q;
  }
  return nullptr;
}

std::nullopt_t refuse(std::string& why, std::string reason) {
  why = std::move(reason);
  return std::nullopt;
}

}  // namespace

TermPtr substitute(const TermPtr& t, const std::vector<Replacement>& s) {
  std::map<const Term*, TermPtr> memo;
  std::function<TermPtr(const TermPtr&)> go = [&](const TermPtr& u) -> TermPtr {
    if (const auto it = memo.find(u.get()); it != memo.end()) return it->second;
    TermPtr out = u;
    for (const auto& r : s) {
      const auto ls = leaves(r.generic);
      if (same_leaves(u, r.generic)) out = r.term;
      for (std::size_t k = 0; u->op == Op::symbol && out == u && k < ls.size(); ++k)
        if (u->atom.is_equal(ls[k]->atom))
          out =
              ls.size() == 1 ? r.term : Term::make(Op::entry, Type::scalar(), {r.term}, 0, long(k));
    }
    if (out == u && !u->args.empty()) {
      std::vector<TermPtr> args;
      for (const auto& a : u->args) args.push_back(go(a));
      if (!std::equal(args.begin(), args.end(), u->args.begin()))
        out = Term::make(u->op, u->type, args, u->atom, u->n);
    }
    return memo[u.get()] = out;
  };
  return go(t);
}

// The values of the generics' symbols under the substitution (recording the replacements'
// domains), or a reason why it is not one: a generic of distinct symbols, a replacement of its
// shape that mentions no variable a matrix_of of the claim differentiates by.
std::optional<GiNaC::exmap> generic_values(const Theorem& lemma, const std::vector<Replacement>& s,
                                           Domain& domain, const Limits& limits, std::string& why) {
  std::set<ex, GiNaC::ex_is_less> bound, replaced;
  std::set<const Term*> seen;
  binders(*lemma.lhs_term(), bound, seen), binders(*lemma.rhs_term(), bound, seen);
  GiNaC::exmap values;
  for (const auto& r : s) {
    const auto ls = leaves(r.generic);
    why = "the replacement has another shape than the symbol";
    if (ls.empty() || !(r.generic->type == r.term->type)) return std::nullopt;
    why = "a replacement mentions a variable that matrix_of differentiates by in the claim";
    for (const auto& x : symbols_of(*r.term))
      if (bound.count(x)) return std::nullopt;
    const Value v = evaluate(*r.term, domain, limits);
    why = "a symbol is replaced twice, or is a variable matrix_of differentiates by";
    for (std::size_t k = 0; k < ls.size(); ++k) {
      if (bound.count(ls[k]->atom) || !replaced.insert(ls[k]->atom).second) return std::nullopt;
      values[ls[k]->atom] = v.c[k];
    }
  }
  why.clear();
  return values;
}

// The lemma's conditions instantiated, after the step's own: a constant that is not zero is
// no condition, zero stays (the settling then finds the instance vacuous).
void add_instantiated(const std::vector<ex>& lemma, const GiNaC::exmap& values,
                      std::vector<ex>& out) {
  for (const auto& c : lemma) {
    const ex e = c.subs(values, GiNaC::subs_options::no_pattern);
    if ((is_a<GiNaC::numeric>(e) && !e.is_zero()) ||
        std::any_of(out.begin(), out.end(), [&](const ex& o) { return o.is_equal(e); }))
      continue;
    out.push_back(e);
  }
}

std::optional<Theorem> instantiate(const Theorem& lemma, const std::string& claim,
                                   const std::vector<Replacement>& s, const TermPtr& lhs,
                                   const TermPtr& rhs, const std::vector<PremiseTerm>& premises,
                                   const Limits& limits, std::string& why) {
  // replacing a subterm by another is sound only for a claim that states an equality
  if (lemma.statement().relation() != Premise::Relation::eq)
    return refuse(why, "the claim is an inequality: only an equation can be cited as an instance");
  Domain domain;
  const auto values = generic_values(lemma, s, domain, limits, why);
  if (!values) return std::nullopt;
  const TermPtr from = substitute(lemma.lhs_term(), s), to = substitute(lemma.rhs_term(), s);
  // a result found with a spent budget may rest on factor lists cut short: refused
  Matcher forward, backward;
  Matcher* m = forward.replaced(lhs, rhs, from, to) && !forward.exhausted()     ? &forward
               : backward.replaced(lhs, rhs, to, from) && !backward.exhausted() ? &backward
                                                                                : nullptr;
  if (!m) return refuse(why, "the step is not the instance");
  for (const auto& t : m->siblings) evaluate(*t, domain, limits);
  std::vector<Premise> evaluated;
  for (const auto& p : premises)
    evaluated.push_back(
        {p.name, p.relation, evaluate(*p.lhs, domain, limits), evaluate(*p.rhs, domain, limits)});
  // the premises the claim's proof used, instantiated, must be premises of the step
  std::vector<std::string> hyps;
  const auto& ps = lemma.statement().premises();
  for (const auto& h : lemma.hypotheses()) {
    const auto p =
        std::find_if(ps.begin(), ps.end(), [&](const Premise& q) { return q.name == h; });
    if (p == ps.end()) continue;  // a claim the lemma cited in turn: proved, not a premise
    const Premise* mine = stated_by(*p, *values, evaluated);
    if (!mine)
      return refuse(why, "the claim's assumption '" + h +
                             "', instantiated, is not an assumption of the step");
    if (std::find(hyps.begin(), hyps.end(), mine->name) == hyps.end()) hyps.push_back(mine->name);
  }
  std::sort(hyps.begin(), hyps.end());
  hyps.push_back(claim);
  std::vector<ex> nonzero = nonzero_conditions(domain), nonnegative = domain.nonnegative;
  add_instantiated(lemma.nonzero(), *values, nonzero);
  add_instantiated(lemma.nonnegative(), *values, nonnegative);
  return InstanceRule::make(lhs, rhs, domain, std::move(evaluated), nonzero, nonnegative,
                            std::move(hyps));
}

}  // namespace dc::core
