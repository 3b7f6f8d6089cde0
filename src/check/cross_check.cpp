#include "check/cross_check.h"

#include <cmath>
#include <random>

#include "numeric/compare.h"
#include "numeric/evaluate.h"

namespace dc::check {

namespace {

constexpr double kAgree = 1e-8;

double to_double(const GiNaC::ex& e) {
  const GiNaC::ex f = GiNaC::evalf(e);
  if (!is_a<GiNaC::numeric>(f)) return NAN;
  const auto n = GiNaC::ex_to<GiNaC::numeric>(f);
  return n.is_real() ? n.to_double() : NAN;
}

numeric::Point to_point(const GiNaC::exmap& at) {
  numeric::Point p;
  for (const auto& [s, v] : at)
    if (is_a<GiNaC::symbol>(s)) p[s] = to_double(v);  // cos(a)/sin(a) entries are for exact evaluation only
  return p;
}

bool inside(const core::Domain& d, const GiNaC::exmap& at) {
  for (const auto& e : d.nonzero) {
    const double v = to_double(substitute(e, at));
    if (!std::isfinite(v) || std::fabs(v) < 1e-3) return false;
  }
  for (const auto& e : d.nonnegative) {
    const double v = to_double(substitute(e, at));
    if (!std::isfinite(v) || v < 1e-9) return false;
  }
  return true;
}

}  // namespace

CrossCheck twin_agrees(const core::Term& lhs, const core::Term& rhs, const std::vector<GiNaC::symbol>& symbols,
                       const core::Domain& domain, std::uint64_t seed, unsigned points,
                       const std::function<std::optional<GiNaC::exmap>(std::uint64_t)>& draw) {
  CrossCheck cc;
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  for (unsigned attempt = 0; cc.points < points && attempt < points * 20; ++attempt) {
    GiNaC::exmap at;
    if (draw) {
      auto p = draw(rng());
      if (!p) continue;
      at = *p;
    } else {
      for (const auto& s : symbols) at[s] = GiNaC::numeric(double(rng() >> 11) * 0x1.0p-53 * 4 - 2);
    }
    if (!inside(domain, at)) continue;
    const numeric::Point p = to_point(at);
    const auto l = numeric::evaluate(lhs, p).components();
    const auto r = numeric::evaluate(rhs, p).components();
    const double diff = numeric::max_relative_difference(l, r);
    if (!std::isfinite(diff)) continue;  // outside the real domain of a root, say
    cc.max_difference = std::max(cc.max_difference, diff);
    ++cc.points;
  }
  cc.agrees = cc.max_difference <= kAgree;
  return cc;
}

CrossCheck twin_confirms_difference(const core::Term& lhs, const core::Term& rhs, const ExactPoint& at,
                                    const core::Value& exact_lhs, const core::Value& exact_rhs) {
  CrossCheck cc;
  cc.points = 1;
  const numeric::Point p = to_point(at);
  const numeric::NumValue l = numeric::evaluate(lhs, p), r = numeric::evaluate(rhs, p);
  std::vector<double> el, er;
  for (const auto& c : exact_lhs.c) el.push_back(to_double(c));
  for (const auto& c : exact_rhs.c) er.push_back(to_double(c));
  const double lhs_err = numeric::max_relative_difference(l.components(), el);
  const double rhs_err = numeric::max_relative_difference(r.components(), er);
  const double twin_diff = numeric::max_relative_difference(l.components(), r.components());
  const double exact_diff = numeric::max_relative_difference(el, er);
  cc.max_difference = twin_diff;
  cc.agrees = lhs_err <= kAgree && rhs_err <= kAgree && (twin_diff > kAgree || exact_diff <= 1e-6);
  return cc;
}

}  // namespace dc::check
