#include "core/cases.h"

#include <algorithm>

namespace dc::core {

namespace {

using R = Premise::Relation;

bool same_values(const Value& a, const Value& b) {
  if (!(a.type == b.type)) return false;
  for (std::size_t i = 0; i < a.c.size(); ++i)
    if (!GiNaC::expand(a.c[i] - b.c[i]).is_zero()) return false;
  return true;
}

// The case's statement is the statement with one more premise: the same terms, then the same
// premises (names, relations, values) and the case last. Returns the case, or nullptr.
const Premise* case_of(const Statement& s, const Theorem& t) {
  const Statement& c = t.statement();
  if (c.lhs_term() != s.lhs_term() || c.rhs_term() != s.rhs_term() || c.relation() != s.relation())
    return nullptr;
  if (c.premises().size() != s.premises().size() + 1) return nullptr;
  for (std::size_t i = 0; i < s.premises().size(); ++i) {
    const Premise &p = s.premises()[i], &q = c.premises()[i];
    if (p.name != q.name || p.relation != q.relation || !same_values(p.lhs, q.lhs) ||
        !same_values(p.rhs, q.rhs))
      return nullptr;
  }
  const Premise& last = c.premises().back();
  // its name must be its own: the result leaves it out of the hypotheses by name
  for (const auto& p : s.premises())
    if (p.name == last.name) return nullptr;
  return last.lhs.type.is_scalar() ? &last : nullptr;
}

// A case as f >= 0 or f > 0: f and whether it is strict; nullopt for = and !=.
std::optional<std::pair<GiNaC::ex, bool>> as_sign(const Premise& p) {
  if (p.relation == R::eq || p.relation == R::ne) return std::nullopt;
  const GiNaC::ex d = p.lhs.s() - p.rhs.s();
  const bool below = p.relation == R::le || p.relation == R::lt;  // rhs - lhs
  return std::make_pair(below ? -d : d, p.relation == R::gt || p.relation == R::lt);
}

void add_unique(std::vector<GiNaC::ex>& to, const std::vector<GiNaC::ex>& from) {
  for (const auto& e : from)
    if (std::none_of(to.begin(), to.end(),
                     [&](const GiNaC::ex& x) { return GiNaC::expand(x - e).is_zero(); }))
      to.push_back(e);
}

}  // namespace

std::optional<Theorem> prove_by_cases(const Statement& s, const Theorem& first,
                                      const Theorem& second) {
  const Premise *a = case_of(s, first), *b = case_of(s, second);
  if (!a || !b) return std::nullopt;
  const auto sa = as_sign(*a), sb = as_sign(*b);
  // f >= 0 or -f >= 0 (one of them may be strict): every real number is in one of them
  if (!sa || !sb || (sa->second && sb->second) || !GiNaC::expand(sa->first + sb->first).is_zero())
    return std::nullopt;
  Theorem t(s);
  t.nonzero_ = first.nonzero_;
  add_unique(t.nonzero_, second.nonzero_);
  t.nonnegative_ = first.nonnegative_;
  add_unique(t.nonnegative_, second.nonnegative_);
  for (const auto* from : {&first, &second})
    for (const auto& h : from->hypotheses_)
      if (h != a->name && h != b->name &&
          std::find(t.hypotheses_.begin(), t.hypotheses_.end(), h) == t.hypotheses_.end())
        t.hypotheses_.push_back(h);
  t.discharges_ = first.discharges_;
  t.discharges_.insert(t.discharges_.end(), second.discharges_.begin(), second.discharges_.end());
  return t;
}

}  // namespace dc::core
