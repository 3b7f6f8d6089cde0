#include "numeric/compare.h"

#include <cmath>
#include <stdexcept>

namespace dc::numeric {

std::vector<double> evalf_at(const core::Value& v, const Point& at) {
  GiNaC::exmap subs;
  for (const auto& [sym, x] : at) subs[sym] = GiNaC::numeric(x);
  std::vector<double> out;
  for (const auto& e : v.c) {
    const GiNaC::ex f = GiNaC::evalf(e.subs(subs));
    if (!is_a<GiNaC::numeric>(f))
      throw std::runtime_error("evalf_at: not a number after substitution");
    const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(f);
    if (!n.is_real()) return std::vector<double>(v.c.size(), NAN);
    out.push_back(n.to_double());
  }
  return out;
}

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return INFINITY;
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i]) || std::isnan(b[i])) return INFINITY;
    const double scale = std::max({1.0, std::fabs(a[i]), std::fabs(b[i])});
    worst = std::max(worst, std::fabs(a[i] - b[i]) / scale);
  }
  return worst;
}

bool agrees(const core::Value& exact, const NumValue& twin, const Point& at, double tolerance) {
  if (!(exact.type == twin.type)) return false;
  return max_relative_difference(evalf_at(exact, at), twin.components()) <= tolerance;
}

}  // namespace dc::numeric
