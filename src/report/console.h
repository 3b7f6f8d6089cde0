#pragma once
// The console rendering of a run: a line per block and per step with a mark and the verdict,
// the conditions a proof used, and for a refuted step the counterexample and residual.
#include <ostream>

#include "check/result.h"

namespace dc::report {

struct ConsoleOptions {
  bool color = false;
  bool quiet = false;        // only blocks that did not meet their expectation, and the summary
  bool certificates = false; // print the cofactors of proofs under assumptions
};

void print_console(std::ostream& out, const check::RunResult& run, const ConsoleOptions& options);

/// "3 files, 12 blocks: 12 as expected, 0 not; ..." — also used by other reports.
std::string summary_line(const check::RunResult& run);

}  // namespace dc::report
