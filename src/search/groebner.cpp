#include "search/groebner.h"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "search/polynomial.h"

namespace dc::search {

namespace {

// Thrown inside the search when a Budget limit is reached; the public functions turn it into
// `limit` / nullopt, so a half-finished basis is never mistaken for a Groebner basis.
struct OutOfBudget {};

class Deadline {
 public:
  explicit Deadline(double seconds) : start_(Clock::now()), seconds_(seconds) {}
  void check() const {
    if (std::chrono::duration<double>(Clock::now() - start_).count() > seconds_)
      throw OutOfBudget{};
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
  double seconds_;
};

// Exponent vectors of leading monomials, in the ring's variable order.
using Exp = std::vector<ulong>;

Exp leading_exp(const Poly& p) {
  // Exponents beyond a machine word are no identity from a lecture slide; give up, do not abort.
  if (fmpq_mpoly_term_exp_fits_ui(p.get(), 0, p.ctx()) == 0) throw OutOfBudget{};
  Exp e(p.ring().flint_nvars());
  fmpq_mpoly_get_term_exp_ui(e.data(), p.get(), 0, p.ctx());
  return e;
}

bool divides(const Exp& a, const Exp& b) {  // a | b
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] > b[i]) return false;
  return true;
}

bool coprime(const Exp& a, const Exp& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != 0 && b[i] != 0) return false;
  return true;
}

Exp lcm(const Exp& a, const Exp& b) {
  Exp m(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) m[i] = std::max(a[i], b[i]);
  return m;
}

ulong degree(const Exp& a) {
  ulong d = 0;
  for (const ulong x : a) d += x;
  return d;
}

// The monomial x^(b - a), for a | b.
Poly monomial_quotient(const PolyRing& ring, const Exp& b, const Exp& a) {
  Exp q(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) q[i] = b[i] - a[i];
  Poly m(ring);
  fmpq_mpoly_push_term_ui_ui(m.get(), 1, q.data(), ring.ctx());
  return m;
}

void scale(Poly& p, fmpq* c) { fmpq_mpoly_scalar_mul_fmpq(p.get(), p.get(), c, p.ctx()); }

// p = sum q[j] * divisors[j] + r with no term of r divisible by a leading monomial of a
// divisor (FLINT's full multi-divisor division). Divisors must be non-zero.
Poly divrem(const Poly& p, const std::vector<const Poly*>& divisors, std::vector<Poly>& q) {
  const PolyRing& ring = p.ring();
  q.assign(divisors.size(), Poly(ring));
  if (divisors.empty()) return p;
  std::vector<fmpq_mpoly_struct*> qs, ds;
  for (std::size_t j = 0; j < divisors.size(); ++j) {
    qs.push_back(q[j].get());
    // FLINT takes the divisors through non-const pointers but only reads them.
    ds.push_back(const_cast<fmpq_mpoly_struct*>(divisors[j]->get()));
  }
  Poly r(ring);
  fmpq_mpoly_divrem_ideal(qs.data(), r.get(), p.get(), ds.data(), static_cast<slong>(ds.size()),
                          ring.ctx());
  return r;
}

std::size_t total_terms(const std::vector<Poly>& v) {
  std::size_t n = 0;
  for (const auto& p : v) n += p.length();
  return n;
}

// How a basis element was made: element = sum mult * (generator or earlier element).
struct Source {
  bool generator;  // index into the generators, else into the elements
  std::size_t index;
  Poly mult;
};

struct Element {
  Poly p;  // monic
  Exp lm;
  ulong sugar;  // the degree p would have if the input were homogenised
  std::vector<Source> sources;
};

struct Pair {
  std::size_t a, b;
  Exp lcm;
  ulong degree;  // of lcm
  ulong sugar;
  std::size_t seq;  // creation order, to break ties first-in first-out
};

ulong total_degree(const Poly& p) {
  const slong d = fmpq_mpoly_total_degree_si(p.get(), p.ctx());
  return d < 0 ? 0 : static_cast<ulong>(d);
}

// Whether a term of p other than the leading one is divisible by the monomial m.
bool tail_divisible(const Poly& p, const Exp& m) {
  Exp e(m.size());
  for (slong i = 1; i < fmpq_mpoly_length(p.get(), p.ctx()); ++i) {
    if (fmpq_mpoly_term_exp_fits_ui(p.get(), i, p.ctx()) == 0) return true;
    fmpq_mpoly_get_term_exp_ui(e.data(), p.get(), i, p.ctx());
    if (divides(m, e)) return true;
  }
  return false;
}

// Buchberger's algorithm with the Gebauer-Moeller installation of Buchberger's two criteria,
// the sugar selection strategy, and a basis kept inter-reduced: over Q, reducing by unreduced
// tails lets the coefficients of intermediate polynomials grow to thousands of digits.
class Engine {
 public:
  Engine(const PolyRing& ring, std::size_t ngens, const Budget& budget, const Deadline& deadline)
      : ring_(ring), ngens_(ngens), budget_(budget), deadline_(deadline) {}

  void add_generator(std::size_t i, const Poly& g) {
    std::vector<Source> sources;
    sources.push_back({true, i, one()});
    insert(g, total_degree(g), std::move(sources));
  }

  void run() {
    std::size_t reduced = 0;
    while (!pairs_.empty()) {
      deadline_.check();
      if (reduced++ >= budget_.max_pairs) throw OutOfBudget{};
      const auto best =
          std::min_element(pairs_.begin(), pairs_.end(), [](const Pair& x, const Pair& y) {
            if (x.sugar != y.sugar) return x.sugar < y.sugar;
            return x.degree != y.degree ? x.degree < y.degree : x.seq < y.seq;
          });
      const Pair pair = *best;
      pairs_.erase(best);
      const Element& a = elements_[pair.a];
      const Element& b = elements_[pair.b];
      Poly ma = monomial_quotient(ring_, pair.lcm, a.lm),
           mb = monomial_quotient(ring_, pair.lcm, b.lm);
      Poly s = ma * a.p - mb * b.p;
      std::vector<Source> sources;
      sources.push_back({false, pair.a, std::move(ma)});
      fmpq_mpoly_neg(mb.get(), mb.get(), ring_.ctx());
      sources.push_back({false, pair.b, std::move(mb)});
      insert(s, pair.sugar, std::move(sources));
    }
  }

  /// The current basis (a Groebner basis once run() returned): reduced, each element monic.
  std::vector<const Poly*> basis() const {
    std::vector<const Poly*> out;
    for (const std::size_t i : active_) out.push_back(&elements_[i].p);
    return out;
  }

  /// The cofactors, with respect to the generators, of sum q[j] * basis()[j].
  std::vector<Poly> cofactors(const std::vector<Poly>& q) {
    std::vector<char> needed(elements_.size(), 0);
    std::vector<std::size_t> stack;
    for (std::size_t j = 0; j < q.size(); ++j)
      if (!q[j].is_zero()) stack.push_back(active_[j]);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      if (needed[i] || reps_[i]) continue;
      needed[i] = 1;
      for (const auto& s : elements_[i].sources)
        if (!s.generator) stack.push_back(s.index);
    }
    // Sources only ever name earlier elements, so ascending order has every input ready.
    for (std::size_t i = 0; i < elements_.size(); ++i) {
      if (!needed[i]) continue;
      std::vector<Poly> rep(ngens_, Poly(ring_));
      for (const auto& s : elements_[i].sources) {
        deadline_.check();  // these products are where a hard ideal spends its time
        if (s.generator) {
          rep[s.index] += s.mult;
          continue;
        }
        const auto& from = *reps_[s.index];
        for (std::size_t k = 0; k < ngens_; ++k)
          if (!from[k].is_zero()) rep[k] += s.mult * from[k];
      }
      reps_[i] = std::move(rep);
    }
    std::vector<Poly> out(ngens_, Poly(ring_));
    for (std::size_t j = 0; j < q.size(); ++j) {
      if (q[j].is_zero()) continue;
      const auto& from = *reps_[active_[j]];
      for (std::size_t k = 0; k < ngens_; ++k)
        if (!from[k].is_zero()) out[k] += q[j] * from[k];
    }
    return out;
  }

 private:
  Poly one() const {
    Poly p(ring_);
    fmpq_mpoly_one(p.get(), ring_.ctx());
    return p;
  }

  // Divides p by the basis, optionally leaving one basis element out; the quotients become
  // sources (negated), so the remainder stays expressed in earlier elements.
  Poly reduce(const Poly& p, std::vector<Source>& sources,
              std::size_t skip = static_cast<std::size_t>(-1)) {
    std::vector<std::size_t> by;
    std::vector<const Poly*> divisors;
    for (const std::size_t i : active_)
      if (i != skip) {
        by.push_back(i);
        divisors.push_back(&elements_[i].p);
      }
    std::vector<Poly> q;
    Poly r = divrem(p, divisors, q);
    for (std::size_t j = 0; j < q.size(); ++j) {
      if (q[j].is_zero()) continue;
      fmpq_mpoly_neg(q[j].get(), q[j].get(), ring_.ctx());
      sources.push_back({false, by[j], std::move(q[j])});
    }
    return r;
  }

  // Appends an element; r must be non-zero.
  std::size_t push(Poly r, ulong sugar, std::vector<Source> sources) {
    Rational inv;
    fmpq_mpoly_get_term_coeff_fmpq(inv.get(), r.get(), 0, ring_.ctx());
    fmpq_inv(inv.get(), inv.get());
    scale(r, inv.get());
    for (auto& s : sources) scale(s.mult, inv.get());
    Exp lm = leading_exp(r);
    elements_.push_back({std::move(r), std::move(lm), sugar, std::move(sources)});
    reps_.emplace_back();
    return elements_.size() - 1;
  }

  // Reduces p (= sum of its sources) by the basis and, if something is left, adds it.
  void insert(const Poly& p, ulong sugar, std::vector<Source> sources) {
    deadline_.check();
    Poly r = reduce(p, sources);
    if (r.is_zero()) return;
    if (added_++ >= budget_.max_basis) throw OutOfBudget{};
    const bool unit = r.is_unit();
    const std::size_t h = push(std::move(r), sugar, std::move(sources));
    update(h);
    if (unit) {
      pairs_.clear();  // the ideal is everything; every S-polynomial reduces to 0 by 1
      return;
    }
    // Keep the other elements' tails reduced by h. Their leading monomials stay (h is reduced
    // by them, and those LM(h) divides have left the basis), so the pairs queued for the old
    // version serve the new one as they are.
    for (std::size_t& g : active_) {
      if (g == h || !tail_divisible(elements_[g].p, elements_[h].lm)) continue;
      deadline_.check();
      std::vector<Source> from;
      from.push_back({false, g, one()});
      Poly t = reduce(elements_[g].p, from, g);
      const std::size_t old = g;
      const std::size_t fresh = push(std::move(t), elements_[old].sugar, std::move(from));
      g = fresh;
      for (auto& pair : pairs_) {
        if (pair.a == old) pair.a = fresh;
        if (pair.b == old) pair.b = fresh;
      }
    }
  }

  // Gebauer-Moeller: install h, dropping the pairs Buchberger's criteria make redundant.
  void update(std::size_t h) {
    const Exp& lh = elements_[h].lm;
    const ulong hdeg = degree(lh);
    std::vector<Pair> fresh;
    for (const std::size_t g : active_) {
      Exp m = lcm(elements_[g].lm, lh);
      const ulong d = degree(m);
      const ulong sugar = std::max(elements_[g].sugar + (d - degree(elements_[g].lm)),
                                   elements_[h].sugar + (d - hdeg));
      fresh.push_back({g, h, std::move(m), d, sugar, 0});
    }
    // Chain criterion among the new pairs: (h, g) is redundant if another new pair's lcm
    // divides its lcm (of equal ones, one survives). Pairs with coprime leading monomials are
    // kept at this stage, since they may make others redundant.
    std::vector<Pair> kept;
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      const Pair& p = fresh[i];
      bool keep = coprime(elements_[p.a].lm, lh);
      if (!keep) {
        const auto divides_p = [&](const Pair& o) { return divides(o.lcm, p.lcm); };
        keep = std::none_of(fresh.begin() + static_cast<std::ptrdiff_t>(i) + 1, fresh.end(),
                            divides_p) &&
               std::none_of(kept.begin(), kept.end(), divides_p);
      }
      if (keep) kept.push_back(p);
    }
    // Old pairs (a, b) are redundant if LM(h) divides lcm(a, b) and neither (a, h) nor (b, h)
    // has that same lcm (chain criterion through h).
    std::erase_if(pairs_, [&](const Pair& p) {
      return divides(lh, p.lcm) && lcm(elements_[p.a].lm, lh) != p.lcm &&
             lcm(elements_[p.b].lm, lh) != p.lcm;
    });
    // Buchberger's first criterion: coprime leading monomials give an S-polynomial reducing to 0.
    for (auto& p : kept) {
      if (coprime(elements_[p.a].lm, lh)) continue;
      p.seq = next_seq_++;
      pairs_.push_back(std::move(p));
    }
    // h is fully reduced by the basis, so its LM is divisible by none of theirs; elements whose
    // LM it divides leave the basis (their pairs stay queued).
    std::erase_if(active_, [&](std::size_t g) { return divides(lh, elements_[g].lm); });
    active_.push_back(h);
  }

  const PolyRing& ring_;
  std::size_t ngens_;
  const Budget& budget_;
  const Deadline& deadline_;
  std::vector<Element> elements_;  // every polynomial ever made, old versions included
  std::vector<std::optional<std::vector<Poly>>> reps_;  // cofactors of elements_, made on demand
  std::vector<std::size_t> active_;
  std::vector<Pair> pairs_;
  std::size_t added_ = 0;  // genuinely new elements, what Budget::max_basis counts
  std::size_t next_seq_ = 0;
};

Poly require_poly(const GiNaC::ex& e, const PolyRing& ring, const std::string& what) {
  auto p = to_poly(e, ring);
  if (!p) {
    std::ostringstream os;
    os << what << " is not a polynomial with rational coefficients in the given symbols: " << e;
    throw std::invalid_argument(os.str());
  }
  return std::move(*p);
}

// No input past the budget's degree: a single division by x^3 - 2 of x^(2^36) would run for
// hours inside one FLINT call, where no deadline is checked.
bool within_degree(const Poly& p, const Budget& budget) {
  if (!fmpq_mpoly_total_degree_fits_si(p.get(), p.ctx())) return false;
  return fmpq_mpoly_total_degree_si(p.get(), p.ctx()) <= budget.max_degree;
}

bool within_degree(const std::vector<Poly>& ps, const Budget& budget) {
  for (const auto& p : ps)
    if (!within_degree(p, budget)) return false;
  return true;
}

std::vector<Poly> require_polys(const std::vector<GiNaC::ex>& gens, const PolyRing& ring) {
  std::vector<Poly> out;
  for (std::size_t i = 0; i < gens.size(); ++i)
    out.push_back(require_poly(gens[i], ring, "generator " + std::to_string(i)));
  return out;
}

// Cofactors are far from unique (any syzygy may be added). One cheap normalisation: move from
// each c_i the part divisible by the later generators onto them, using the trivial syzygies
// g_j e_i - g_i e_j (c_i g_i = r g_i + sum_j (a_j g_i) g_j). It often undoes the bloat the
// S-polynomial bookkeeping leaves behind; the caller keeps whichever version is smaller.
std::vector<Poly> koszul_normalise(std::vector<Poly> c, const std::vector<Poly>& gens,
                                   const Deadline& deadline) {
  std::vector<std::size_t> nonzero;
  for (std::size_t i = 0; i < gens.size(); ++i)
    if (!gens[i].is_zero()) nonzero.push_back(i);
  for (std::size_t t = 0; t + 1 < nonzero.size(); ++t) {
    deadline.check();
    const std::size_t i = nonzero[t];
    if (c[i].is_zero()) continue;
    std::vector<const Poly*> later;
    for (std::size_t u = t + 1; u < nonzero.size(); ++u) later.push_back(&gens[nonzero[u]]);
    std::vector<Poly> a;
    c[i] = divrem(c[i], later, a);
    for (std::size_t u = t + 1; u < nonzero.size(); ++u)
      if (!a[u - t - 1].is_zero()) c[nonzero[u]] += a[u - t - 1] * gens[i];
  }
  return c;
}

MembershipResult member(std::vector<Poly> c, const Poly& f, const std::vector<Poly>& gens,
                        const Deadline& deadline) {
  std::vector<Poly> tidy = koszul_normalise(c, gens, deadline);
  if (total_terms(tidy) < total_terms(c)) c = std::move(tidy);
  // The core re-checks this anyway; a failure here is a bug in the search, not a verdict.
  Poly sum(f.ring());
  for (std::size_t i = 0; i < gens.size(); ++i)
    if (!c[i].is_zero()) sum += c[i] * gens[i];
  if (!(sum == f))
    throw std::logic_error("ideal_membership: internal error, the cofactors do not add up");
  MembershipResult out{Membership::member, {}, 0};
  for (const auto& p : c) out.cofactors.push_back(to_ex(p));
  return out;
}

}  // namespace

MembershipResult ideal_membership(const GiNaC::ex& f, const std::vector<GiNaC::ex>& gens,
                                  const std::vector<GiNaC::symbol>& vars, const Budget& budget) {
  const PolyRing ring(vars);
  const Poly pf = require_poly(f, ring, "the claim");
  const std::vector<Poly> pg = require_polys(gens, ring);
  if (!within_degree(pf, budget) || !within_degree(pg, budget)) return {Membership::limit, {}, 0};
  const Deadline deadline(budget.max_seconds);
  try {
    std::vector<std::size_t> nonzero;
    std::vector<const Poly*> divisors;
    for (std::size_t i = 0; i < pg.size(); ++i)
      if (!pg[i].is_zero()) {
        nonzero.push_back(i);
        divisors.push_back(&pg[i]);
      }
    if (pf.is_zero()) return member(std::vector<Poly>(pg.size(), Poly(ring)), pf, pg, deadline);
    if (nonzero.empty()) return {Membership::not_member, {}, to_ex(pf)};

    // Often f already divides out by the generators as given: the cheapest certificate, and
    // usually the smallest.
    std::vector<Poly> q;
    if (divrem(pf, divisors, q).is_zero()) {
      std::vector<Poly> c(pg.size(), Poly(ring));
      for (std::size_t j = 0; j < nonzero.size(); ++j) c[nonzero[j]] = std::move(q[j]);
      return member(std::move(c), pf, pg, deadline);
    }

    if (nonzero.size() > budget.max_basis) return {Membership::limit, {}, 0};
    Engine engine(ring, pg.size(), budget, deadline);
    for (const std::size_t i : nonzero) engine.add_generator(i, pg[i]);
    engine.run();
    const Poly r = divrem(pf, engine.basis(), q);
    if (!r.is_zero()) return {Membership::not_member, {}, to_ex(r)};
    return member(engine.cofactors(q), pf, pg, deadline);
  } catch (const OutOfBudget&) {
    return {Membership::limit, {}, 0};
  }
}

std::optional<std::vector<GiNaC::ex>> groebner_basis(const std::vector<GiNaC::ex>& gens,
                                                     const std::vector<GiNaC::symbol>& vars,
                                                     const Budget& budget) {
  const PolyRing ring(vars);
  const std::vector<Poly> pg = require_polys(gens, ring);
  if (!within_degree(pg, budget)) return std::nullopt;
  const Deadline deadline(budget.max_seconds);
  try {
    std::size_t nonzero = 0;
    for (const auto& g : pg) nonzero += g.is_zero() ? 0 : 1;
    if (nonzero > budget.max_basis) return std::nullopt;
    Engine engine(ring, pg.size(), budget, deadline);
    for (std::size_t i = 0; i < pg.size(); ++i)
      if (!pg[i].is_zero()) engine.add_generator(i, pg[i]);
    engine.run();
    // The basis is minimal and monic; reducing every tail by the others makes it reduced
    // (leading monomials do not change, so one pass suffices).
    const auto basis = engine.basis();
    std::vector<Poly> reduced;
    for (std::size_t j = 0; j < basis.size(); ++j) {
      std::vector<const Poly*> others;
      for (std::size_t k = 0; k < basis.size(); ++k)
        if (k != j) others.push_back(basis[k]);
      std::vector<Poly> q;
      reduced.push_back(divrem(*basis[j], others, q));
    }
    std::sort(reduced.begin(), reduced.end(), [](const Poly& a, const Poly& b) {
      return fmpq_mpoly_cmp(a.get(), b.get(), a.ctx()) > 0;
    });
    std::vector<GiNaC::ex> out;
    for (const auto& p : reduced) out.push_back(to_ex(p));
    return out;
  } catch (const OutOfBudget&) {
    return std::nullopt;
  }
}

}  // namespace dc::search
