#pragma once
// Every step is checked in a forked child process with a time and a memory budget, so that one
// step can neither kill the run (a crash, an abort inside GMP or FLINT, a stack overflow) nor
// hang it (GiNaC's expand and FLINT's multiplication cannot be interrupted from inside). The
// child sends its StepResult back as JSON; past the budget the parent kills it and the step's
// verdict is `limit`, and a child that dies any other way gives the verdict `error`.
//
// Why a process and not deadline checks: on R(q1...q8) = R(q1)...R(q8) a single FLINT
// multiplication runs for minutes, and a GiNaC expand allocates gigabytes before returning
// control; only the kernel can stop those.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "check/result.h"
#include "diag/codes.h"

namespace dc::check {

struct StepBudget {
  double seconds = 10;                              // wall clock per step (--step-timeout)
  std::size_t memory_bytes = std::size_t(2) << 30;  // resident memory per step (--step-memory)
  bool isolate = true;  // false: run in-process, without budgets (the fuzzer; debugging)
};

/// What checking a step produced: a result, or bad input found while evaluating it.
struct StepOutcome {
  StepResult result;
  bool input_error = false;
  diag::Code code = diag::Code::none;
  std::string message;
};

using StepJob = std::function<StepResult()>;

/// Runs the jobs in order, each under the budget, and returns their outcomes. One child process
/// runs them one after another (a fork per file, not per step: forking costs milliseconds
/// here); a child that overruns a job's budget is killed, or dies, and that job's outcome says
/// so, and a new child takes the rest. Exceptions thrown by a job become outcomes too: a
/// core::LimitError or std::bad_alloc the verdict `limit`, StepInputError an input error, any
/// other exception the verdict `error` with its message.
std::vector<StepOutcome> run_isolated(const std::vector<StepJob>& jobs, const StepBudget& budget);

/// One job in this process (no budgets): what the child does for each job.
StepOutcome run_guarded(const StepJob& check);

/// StepResult to and from the JSON the child sends (exposed for tests).
std::string serialize(const StepOutcome& o);
StepOutcome deserialize(const std::string& text);

}  // namespace dc::check
