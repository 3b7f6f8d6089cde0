#include "core/statement.h"

#include <stdexcept>

#include "core/side_cache.h"

namespace dc::core {

namespace {

Premise evaluate_premise(const PremiseTerm& p, Domain& domain, const Limits& limits) {
  if (!p.lhs || !p.rhs) throw std::logic_error("state: a premise without a side");
  return {p.name, p.relation, evaluate(*p.lhs, domain, limits), evaluate(*p.rhs, domain, limits)};
}

}  // namespace

Statement state(const TermPtr& lhs, const TermPtr& rhs, const std::vector<PremiseTerm>& premises,
                const Limits& limits) {
  if (!lhs || !rhs) throw std::logic_error("state: a claim without a side");
  auto d = std::make_shared<Statement::Data>();
  d->lhs_term = lhs;
  d->rhs_term = rhs;
  d->lhs = evaluate_side(lhs, d->domain, limits);
  d->rhs = evaluate_side(rhs, d->domain, limits);
  for (const auto& p : premises) d->premises.push_back(evaluate_premise(p, d->domain, limits));
  return Statement(std::move(d));
}

Statement state_order(const TermPtr& lhs, Premise::Relation relation, const TermPtr& rhs,
                      const std::vector<PremiseTerm>& premises, const Limits& limits) {
  if (relation == Premise::Relation::ne) throw std::logic_error("state_order: != is not an order");
  if (!lhs || !rhs || !lhs->type.is_scalar() || !rhs->type.is_scalar())
    throw std::logic_error("state_order: scalar sides");
  const Statement s = state(lhs, rhs, premises, limits);
  auto d = std::make_shared<Statement::Data>(*s.d_);
  d->relation = relation;
  return Statement(std::move(d));
}

Statement with_premise(const Statement& s, const PremiseTerm& premise, const Limits& limits) {
  auto d = std::make_shared<Statement::Data>(*s.d_);
  d->premises.push_back(evaluate_premise(premise, d->domain, limits));
  return Statement(std::move(d));
}

}  // namespace dc::core
