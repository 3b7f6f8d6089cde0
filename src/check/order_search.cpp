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
  std::vector<OrderCertificate> out;
  const GiNaC::ex e = core::order_target(s);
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
  const std::size_t factors = s.nonnegative().size() + s.nonnegative_variables().size();
  for (const auto& [p, base] : starts) {
    if (auto c = with_squares(p, base)) out.push_back(*c);
    for (std::size_t k = 0; k < factors; ++k) {  // p - f_k: one premise or root taken away
      const GiNaC::ex f = k < s.nonnegative().size()
                              ? s.nonnegative()[k]
                              : GiNaC::ex(s.nonnegative_variables()[k - s.nonnegative().size()]);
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

}  // namespace dc::check
