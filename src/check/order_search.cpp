#include "check/order_search.h"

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
                                                                   const search::Budget& budget) {
  if (s.generators().empty()) return std::nullopt;
  const auto vars = search_variables(s);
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

std::vector<core::SquaredSides> squared_certificates(const core::Setting& s,
                                                     const search::Budget& budget) {
  using R = core::Premise::Relation;
  const R r = s.statement().relation();
  if (r == R::eq || r == R::ne) return {};
  const bool up = r == R::le || r == R::lt;
  const auto u = side_polynomial(s, up ? s.statement().lhs() : s.statement().rhs());
  const auto v = side_polynomial(s, up ? s.statement().rhs() : s.statement().lhs());
  if (!u || !v) return {};
  // the larger side's first candidate, if any (the core also accepts a side that is >= 0
  // term by term without one)
  core::SquaredSides base;
  if (const auto c = certificates_for(s, *v, budget); !c.empty()) base.larger = c.front();
  std::vector<core::SquaredSides> out;
  for (const auto& c : certificates_for(s, GiNaC::expand(*v * *v - *u * *u), budget)) {
    core::SquaredSides candidate = base;
    candidate.squares = c;
    out.push_back(candidate);
  }
  return out;
}

}  // namespace dc::check
