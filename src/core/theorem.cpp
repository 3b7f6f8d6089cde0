#include "core/theorem.h"

#include <stdexcept>

namespace dc::core {

std::vector<GiNaC::ex> normal_difference(const Value& lhs, const Value& rhs) {
  if (!(lhs.type == rhs.type)) throw std::logic_error("normal_difference: shapes differ");
  std::vector<GiNaC::ex> out;
  out.reserve(lhs.c.size());
  for (size_t i = 0; i < lhs.c.size(); ++i) out.push_back(GiNaC::normal(GiNaC::expand(lhs.c[i] - rhs.c[i])));
  return out;
}

std::optional<Theorem> prove_equal(const Value& lhs, const Value& rhs, const Domain& domain) {
  if (!(lhs.type == rhs.type)) return std::nullopt;
  for (const auto& d : normal_difference(lhs, rhs))
    if (!d.is_zero()) return std::nullopt;
  Theorem t;
  t.nonzero_ = nonzero_conditions(domain);
  t.nonnegative_ = domain.nonnegative;
  return t;
}

std::optional<Theorem> prove_by_certificate(const Value& lhs, const Value& rhs, const Domain& domain,
                                            const std::vector<Hypothesis>& hypotheses,
                                            const Certificate& certificate) {
  if (!(lhs.type == rhs.type) || certificate.size() != lhs.c.size()) return std::nullopt;
  Domain cleared = domain;
  const auto diffs = normal_difference(lhs, rhs);
  for (size_t k = 0; k < diffs.size(); ++k) {
    if (certificate[k].size() != hypotheses.size()) return std::nullopt;
    GiNaC::ex rest = GiNaC::expand(diffs[k].numer());
    for (size_t i = 0; i < hypotheses.size(); ++i) rest -= certificate[k][i] * hypotheses[i].g;
    if (!GiNaC::expand(rest).is_zero()) return std::nullopt;
    cleared.require_nonzero(diffs[k].denom());
  }
  Theorem t;
  t.nonzero_ = nonzero_conditions(cleared);
  t.nonnegative_ = domain.nonnegative;
  for (size_t i = 0; i < hypotheses.size(); ++i) {
    bool used = false;
    for (const auto& row : certificate) used = used || !row[i].is_zero();
    if (used) t.hypotheses_.push_back(hypotheses[i].name);
  }
  return t;
}

}  // namespace dc::core
