#pragma once
// Every step is checked in a forked child process with a time and a memory budget, so that one
// step can neither kill the run (a crash, an abort inside GMP or FLINT, a stack overflow) nor
// hang it (GiNaC's expand and FLINT's multiplication cannot be interrupted from inside). The
// child sends its StepResult back as JSON; past the budget the parent kills it and the step's
// verdict is `limit`, and a child that dies any other way gives the verdict `error`.
//
// Why a process and not deadline checks: measured on R(q1...q8) = R(q1)...R(q8), a single
// FLINT multiplication runs for minutes and a GiNaC expand allocates gigabytes before returning
// control; only the kernel can stop those. A fork costs about 0.3 ms here (copy-on-write).
#include <cstddef>
#include <functional>
#include <string>

#include "check/result.h"
#include "diag/codes.h"

namespace dc::check {

struct StepBudget {
  double seconds = 10;                          // wall clock per step (--step-timeout)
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

/// Runs `check` under the budget. Exceptions thrown by `check` become outcomes too: a
/// core::LimitError or std::bad_alloc the verdict `limit`, StepInputError an input error, any
/// other exception the verdict `error` with its message.
StepOutcome run_isolated(const std::function<StepResult()>& check, const StepBudget& budget);

/// The same, in this process (no budgets): what run_isolated does inside the child.
StepOutcome run_guarded(const std::function<StepResult()>& check);

/// StepResult to and from the JSON the child sends (exposed for tests).
std::string serialize(const StepOutcome& o);
StepOutcome deserialize(const std::string& text);

}  // namespace dc::check
