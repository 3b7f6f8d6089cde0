#include "expand/polynomial.h"

#include <algorithm>

#include "expand/error.h"

namespace dc::expand {

void check_size(std::size_t terms) {
  if (terms > kMaxTerms)
    throw ExpandError("the expansion grows beyond " + std::to_string(kMaxTerms) + " terms");
}

ScalarTerm times(const ScalarTerm& a, const ScalarTerm& b) {
  ScalarTerm r{a.coefficient * b.coefficient, a.powers};
  for (const auto& [f, n] : b.powers)
    if ((r.powers[f] += n) == 0) r.powers.erase(f);
  return r;
}

ScalarSum times(const ScalarSum& a, const ScalarSum& b) {
  check_size(a.size() * b.size());
  ScalarSum r;
  for (const auto& x : a)
    for (const auto& y : b) r.push_back(times(x, y));
  return r;
}

ScalarSum combine(const ScalarSum& in) {
  ScalarSum out;
  std::map<std::map<Factor, int>, std::size_t> at;
  for (const auto& t : in) {
    auto [it, fresh] = at.emplace(t.powers, out.size());
    if (fresh)
      out.push_back(t);
    else
      out[it->second].coefficient += t.coefficient;
  }
  out.erase(std::remove_if(out.begin(), out.end(),
                           [](const ScalarTerm& t) { return t.coefficient.is_zero(); }),
            out.end());
  return out;
}

}  // namespace dc::expand
