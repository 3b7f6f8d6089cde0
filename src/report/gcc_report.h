#pragma once
// The one-line-per-problem rendering of a run (`derivcheck check --format gcc`), in the form
// compilers print, for editors' error lists and CI annotators (docs/ci.md's problem matcher):
//   derivations/x.deriv:12:3: error: derivation qpq, step 2: refuted at q0 = 1, q1 = 0
//   derivations/x.deriv:4:9: error: unknown name 'g0' [E201]
//   derivations/x.deriv:4:9: note: did you mean 'g'?
// Only diagnostics and what did not meet its expectation: a clean run prints nothing.
#include <ostream>

#include "check/result.h"

namespace dc::report {

void print_gcc(std::ostream& out, const check::RunResult& run);

}  // namespace dc::report
