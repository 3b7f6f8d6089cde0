#include "check/order_search.h"

#include <algorithm>
#include <memory>

#include "check/premise_search.h"
#include "search/sum_of_squares.h"

namespace dc::check {

namespace {

using core::OrderCertificate;

// p as squares, plus the fixed terms and cofactors; nullopt when p is no sum of squares found
std::optional<OrderCertificate> with_squares(const GiNaC::ex& p, OrderCertificate base) {
  if (GiNaC::expand(p).is_zero()) return base;
  const auto squares = search::sum_of_squares(p);
  if (!squares) return std::nullopt;
  for (const auto& s : *squares) base.terms.push_back({s.weight, s.base, -1});
  return base;
}

// e = r + sum h_i g_i with r the normal form of e modulo the premises' ideal; nullopt without
// premises, or when the search ran out of budget
std::optional<std::pair<GiNaC::ex, std::vector<GiNaC::ex>>> reduce(const GiNaC::ex& e,
                                                                   const core::Setting& s,
                                                                   const search::Budget& budget,
                                                                   bool reversed = false) {
  if (s.generators().empty()) return std::nullopt;
  auto vars = search_variables(s);
  if (reversed) std::reverse(vars.begin(), vars.end());
  const auto nf = search::ideal_membership(e, s.generators(), vars, budget);
  if (nf.status == search::Membership::member) return std::make_pair(GiNaC::ex(0), nf.cofactors);
  if (nf.status != search::Membership::not_member) return std::nullopt;
  const auto part =
      search::ideal_membership(GiNaC::expand(e - nf.remainder), s.generators(), vars, budget);
  if (part.status != search::Membership::member) return std::nullopt;
  return std::make_pair(nf.remainder, part.cofactors);
}

// GiNaC's exact division, which throws on what it cannot read as polynomials
bool divides(const GiNaC::ex& p, const GiNaC::ex& f, GiNaC::ex& quotient) {
  try {
    return GiNaC::divide(p, f, quotient);
  } catch (const std::exception&) {
    return false;
  }
}

// p + l g a sum of squares for a definitional relation g (l = +-1/2, +-1): then p is those
// squares minus l g. The normal form keeps 1 - s, 1 - s^2 where 1 - s = ((1 - s)^2 + c^2)/2 and
// 1 - s^2 = c^2 modulo c^2 + s^2 - 1: sin(x) <= 1, and |sin(x)| <= 1 by squaring.
void with_relation_multiples(const core::Setting& s,
                             const std::vector<std::pair<GiNaC::ex, OrderCertificate>>& starts,
                             std::vector<OrderCertificate>& out) {
  const auto& g = s.generators();
  for (const auto& [p, base] : starts)
    for (std::size_t i = 0; i < g.size() && out.empty(); ++i) {
      if (s.generator_premise()[i] >= 0) continue;
      for (const GiNaC::numeric& l :
           {GiNaC::numeric(1, 2), GiNaC::numeric(-1, 2), GiNaC::numeric(1), GiNaC::numeric(-1)}) {
        OrderCertificate more = base;
        more.cofactors[i] -= l;
        if (auto c = with_squares(GiNaC::expand(p + l * g[i]), more)) {
          out.push_back(*c);
          break;
        }
      }
    }
}

}  // namespace

std::vector<OrderCertificate> order_certificates(const core::Setting& s,
                                                 const search::Budget& budget) {
  return certificates_for(s, core::order_target(s), budget);
}

std::vector<OrderCertificate> certificates_for(const core::Setting& s, const GiNaC::ex& e,
                                               const search::Budget& budget) {
  std::vector<OrderCertificate> out;
  OrderCertificate none;
  none.cofactors.assign(s.generators().size(), 0);
  std::vector<std::pair<GiNaC::ex, OrderCertificate>> starts{{e, none}};
  try {
    if (const auto r = reduce(e, s, budget)) {
      OrderCertificate reduced = none;
      reduced.cofactors = r->second;
      starts.push_back({r->first, reduced});
    }
  } catch (const std::invalid_argument&) {
    // not polynomial after translation: no reduction
  }
  // the factors as core::prove_order numbers them: premises, variables >= 0, variables > 0
  std::vector<GiNaC::ex> fs(s.nonnegative().begin(), s.nonnegative().end());
  fs.insert(fs.end(), s.nonnegative_variables().begin(), s.nonnegative_variables().end());
  const auto positive = s.abstraction().positive();
  fs.insert(fs.end(), positive.begin(), positive.end());
  for (const auto& [p, base] : starts) {
    if (auto c = with_squares(p, base)) out.push_back(*c);
    for (std::size_t k = 0; k < fs.size(); ++k) {  // p - f_k: one premise or root taken away
      const GiNaC::ex& f = fs[k];
      OrderCertificate more = base;
      more.terms.push_back({1, 1, int(k)});
      if (auto c = with_squares(p - f, more)) out.push_back(*c);
      GiNaC::ex quotient;  // p = f q, q a sum of squares: each square times f
      if (f.is_zero() || !divides(p, f, quotient)) continue;
      const auto squares = search::sum_of_squares(quotient);
      if (!squares) continue;
      OrderCertificate times = base;
      for (const auto& sq : *squares) times.terms.push_back({sq.weight, sq.base, int(k)});
      out.push_back(times);
    }
  }
  if (out.empty()) {
    // the normal form in the other order of the variables too: 1 - |s|^2 is 1 - s^2 = c^2 there
    try {
      if (const auto r = reduce(e, s, budget, true)) {
        OrderCertificate reduced = none;
        reduced.cofactors = r->second;
        if (auto c = with_squares(r->first, reduced)) out.push_back(*c);
        starts.push_back({r->first, reduced});
      }
    } catch (const std::invalid_argument&) {
      // not polynomial after translation: no reduction
    }
  }
  if (out.empty()) with_relation_multiples(s, starts, out);
  return out;
}

namespace {

// the side's one component, translated, when it is a polynomial (as the core reads it)
std::optional<GiNaC::ex> side_polynomial(const core::Setting& s, const core::Value& side) {
  if (side.c.size() != 1) return std::nullopt;
  const GiNaC::ex e = GiNaC::expand(s.translate(side.c[0]));
  if (!e.info(GiNaC::info_flags::rational_polynomial)) return std::nullopt;
  return e;
}

}  // namespace

namespace {

std::vector<core::SquaredSides> squared_for(const core::Setting& s, const GiNaC::ex& u,
                                            const GiNaC::ex& v, const search::Budget& budget,
                                            int depth);

// a term c m of a normal form, c > 0 and m a product of two or more variables >= 0 by
// definition (2 |a| |b|)
bool product_of_nonnegative(const GiNaC::ex& t, const core::Setting& s) {
  if (!is_a<GiNaC::mul>(t)) return false;
  const auto& vars = s.nonnegative_variables();
  int count = 0;
  for (std::size_t i = 0; i < t.nops(); ++i) {
    const GiNaC::ex f = t.op(i);
    if (is_a<GiNaC::numeric>(f)) {
      if (!GiNaC::ex_to<GiNaC::numeric>(f).is_positive()) return false;
      continue;
    }
    const GiNaC::ex base = is_a<GiNaC::power>(f) ? f.op(0) : f;
    if (std::none_of(vars.begin(), vars.end(), [&](const auto& v) { return base.is_equal(v); }))
      return false;
    ++count;
  }
  return count >= 2;
}

// Squaring again: d = v^2 - u^2 = v' - u' + sum h g, v' the terms of d's normal form that are
// products of variables >= 0 (2 |a| |b|), -u' the rest (-2 dot(a, b)); then v' >= u' by
// squaring (Lagrange's identity). The triangle inequality |a + b| <= |a| + |b|.
std::optional<core::SquaredSides> squared_again(const core::Setting& s, const GiNaC::ex& d,
                                                const core::SquaredSides& base,
                                                const search::Budget& budget, int depth) {
  const auto r = reduce(d, s, budget);
  if (!r) return std::nullopt;
  GiNaC::ex larger = 0, rest = 0;
  const GiNaC::ex nf = GiNaC::expand(r->first);
  for (std::size_t i = 0; i < (is_a<GiNaC::add>(nf) ? nf.nops() : 1); ++i) {
    const GiNaC::ex t = is_a<GiNaC::add>(nf) ? nf.op(i) : nf;
    (product_of_nonnegative(t, s) ? larger : rest) += t;
  }
  if (larger.is_zero() || rest.is_zero()) return std::nullopt;
  const auto inner = squared_for(s, -rest, larger, budget, depth + 1);
  if (inner.empty()) return std::nullopt;
  core::SquaredSides out = base;
  out.squares.cofactors = r->second;  // d - (v' - u') = sum h g
  auto in = std::make_shared<core::SquaredSides::Inner>();
  in->u = GiNaC::expand(-rest), in->v = larger, in->weight = 1, in->sides = inner.front();
  out.inner = in;
  return out;
}

std::vector<core::SquaredSides> squared_for(const core::Setting& s, const GiNaC::ex& u,
                                            const GiNaC::ex& v, const search::Budget& budget,
                                            int depth) {
  // the larger side's first candidate, if any (the core also accepts a side that is >= 0
  // term by term without one)
  core::SquaredSides base;
  if (const auto c = certificates_for(s, v, budget); !c.empty()) base.larger = c.front();
  std::vector<core::SquaredSides> out;
  const GiNaC::ex d = GiNaC::expand(v * v - u * u);
  for (const auto& c : certificates_for(s, d, budget)) {
    core::SquaredSides candidate = base;
    candidate.squares = c;
    out.push_back(candidate);
  }
  if (out.empty() && depth < 2)
    if (auto again = squared_again(s, d, base, budget, depth)) out.push_back(*again);
  return out;
}

}  // namespace

std::vector<core::SquaredSides> squared_certificates(const core::Setting& s,
                                                     const search::Budget& budget) {
  using R = core::Premise::Relation;
  const R r = s.statement().relation();
  if (r == R::eq || r == R::ne) return {};
  const bool up = r == R::le || r == R::lt;
  const auto u = side_polynomial(s, up ? s.statement().lhs() : s.statement().rhs());
  const auto v = side_polynomial(s, up ? s.statement().rhs() : s.statement().lhs());
  if (!u || !v) return {};
  return squared_for(s, *u, *v, budget, 0);
}

}  // namespace dc::check
