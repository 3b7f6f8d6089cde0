#pragma once
// A step that cites claims (issue 15): `by NAME[x := EXPR, ...]` is checked by the core's rule
// `instantiate` (core/instance.h) against the cited claim's Theorem, never by expanding the
// step; `by NAME` alone first tries to match the claim's sides against the step's subterms,
// then is checked as any other step. The search (matching, which claim step) is untrusted: the
// core decides.
#include <functional>
#include <map>

#include "check/options.h"
#include "check/result.h"
#include "sema/program.h"

namespace dc::check {

/// The results of the claims' steps in this process, each checked once: a step citing a claim
/// uses its Theorem. A claim whose step has not been checked here (a new child process after a
/// crash) is checked when first cited.
class Lemmas {
 public:
  using Check = std::function<StepResult(const sema::CheckedBlock&, const sema::CheckedStep&)>;
  explicit Lemmas(Check check) : check_(std::move(check)) {}
  const StepResult& result(const sema::CheckedBlock& claim, const sema::CheckedStep& step);
  void store(const sema::CheckedStep& step, const StepResult& r) {
    results_.insert_or_assign(&step, r);
  }

 private:
  Check check_;
  std::map<const sema::CheckedStep*, StepResult> results_;
};

/// Checks a step with claims among its citations (st.instances is not empty). `ordinary` checks
/// it as check_step does, for a claim cited by name that does not match. A cited instance that
/// does not give the step is refuted by a counterexample, or unknown with `instance_error` set
/// (E410). A cited claim that is not proved leaves the step unknown.
StepResult check_cited(const sema::Program& program, const sema::CheckedStep& st,
                       const std::vector<sema::Assumption>& premises, const CheckOptions& options,
                       Lemmas& lemmas, const std::function<StepResult()>& ordinary);

}  // namespace dc::check
