#include "check/cases_step.h"

#include <algorithm>

#include "core/cases.h"
#include "syntax/print.h"

namespace dc::check {

namespace {

using RK = syntax::Relation::Kind;

sema::Assumption complement(const sema::Assumption& a) {
  sema::Assumption c = a;
  c.name = "case 2";
  c.relation = a.relation == RK::ge   ? RK::lt
               : a.relation == RK::gt ? RK::le
               : a.relation == RK::le ? RK::gt
                                      : RK::ge;
  return c;
}

// "in the first case (>=)": the split's own relation, then its complement
std::string case_name(std::size_t i, const sema::Assumption& c) {
  std::string s = i == 0 ? "in the first case (" : "in the second case (";
  s += syntax::relation_text(c.relation);
  s += ")";
  return s;
}

// both cases' printed conditions, each once, sorted as every report prints them
std::vector<std::string> merged(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  a.erase(std::unique(a.begin(), a.end()), a.end());
  return a;
}

std::optional<core::Theorem> combine(const sema::CheckedStep& step,
                                     const std::vector<sema::Assumption>& premises,
                                     const CheckOptions& options, const StepResult& first,
                                     const StepResult& second) {
  if (!first.theorem() || !second.theorem()) return std::nullopt;
  const core::Premise::Relation rel = relation_of(step.relation);
  const core::Statement s =
      rel == core::Premise::Relation::eq
          ? core::state(step.lhs, step.rhs, premise_terms(premises), options.limits)
          : core::state_order(step.lhs, rel, step.rhs, premise_terms(premises), options.limits);
  return core::prove_by_cases(s, *first.theorem(), *second.theorem());
}

}  // namespace

StepResult check_cases_step(const sema::CheckedStep& step, const sema::Program& program,
                            const std::vector<sema::Assumption>& premises,
                            const CheckOptions& options) {
  const std::vector<sema::Assumption> cases{*step.cases, complement(*step.cases)};
  std::vector<StepResult> results;
  for (const auto& c : cases) {
    std::vector<sema::Assumption> with = premises;
    with.push_back(c);
    results.push_back(
        check_step(step.lhs, step.rhs, program, with, {}, options, relation_of(step.relation)));
  }
  for (std::size_t i = 0; i < 2; ++i)
    if (results[i].verdict() == check::Verdict::refuted) {
      std::string message = case_name(i, cases[i]);
      if (!results[i].message.empty()) message += ": " + results[i].message;
      results[i].message = message;
      return results[i];
    }
  if (results[0].verdict() == check::Verdict::proved &&
      results[1].verdict() == check::Verdict::proved)
    if (const auto t = combine(step, premises, options, results[0], results[1])) {
      StepResult r = results[0];  // its evidence, with the theorem of both cases
      if (!r.set_proved(*t))
        throw std::logic_error("check_cases_step: a theorem about another step");
      r.nonzero = merged(r.nonzero, results[1].nonzero);
      r.nonnegative = merged(r.nonnegative, results[1].nonnegative);
      r.discharged = merged(r.discharged, results[1].discharged);
      r.used = t->hypotheses();
      r.no_admissible_point = r.no_admissible_point && results[1].no_admissible_point;
      r.seconds += results[1].seconds;
      return r;
    }
  const std::size_t failed = results[0].verdict() != check::Verdict::proved ? 0 : 1;
  StepResult r = StepResult::for_step(step.lhs, step.rhs, relation_of(step.relation));
  const auto v = unproved_of(results[failed].verdict());
  r.set_unproved(v && *v != Unproved::vacuous ? *v : Unproved::unknown);
  r.message = case_name(failed, cases[failed]);
  r.message += ": ";
  r.message +=
      results[failed].message.empty() ? std::string("not proved") : results[failed].message;
  r.type = results[failed].type;
  r.seconds = results[0].seconds + results[1].seconds;
  return r;
}

}  // namespace dc::check
