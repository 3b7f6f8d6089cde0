#pragma once
// The console rendering of a run: a line per block and per step with a mark and the verdict,
// the conditions a proof used, and for a refuted step the counterexample and residual.
#include <ostream>
#include <string>
#include <vector>

#include "check/result.h"

namespace dc::report {

struct ConsoleOptions {
  bool color = false;
  bool quiet = false;         // only blocks that did not meet their expectation, and the summary
  bool certificates = false;  // print the cofactors of proofs under assumptions
};

void print_console(std::ostream& out, const check::RunResult& run, const ConsoleOptions& options);

/// One block as print_console shows it: its line and the lines of its steps. The JUnit report
/// puts this text in the block's <system-out>, so that CI shows what the console shows.
/// Each step's line names it by `path:line:column` of its '=', the form compilers use, so that
/// editors and CI annotations can jump there. `read_from_tex`: the block was read from LaTeX
/// (derivcheck tex), and each step also shows its reading in the derivation language.
void print_block(std::ostream& out, const check::BlockResult& block, const std::string& path,
                 const ConsoleOptions& options, bool read_from_tex = false);

/// "derivations/x.deriv:12:3": where a step is, at its '='.
std::string step_location(const std::string& path, const check::StepResult& step);

/// "3 files, 12 blocks: 12 as expected, 0 not; ..." — also used by other reports.
std::string summary_line(const check::RunResult& run);

/// "displays: 12 found, 10 checked, 1 not understood, 1 skipped by the author" (derivcheck tex).
std::string display_count_line(const check::DisplayCount& count);

/// A value from its components as the checker prints them: a scalar as itself, a quaternion as
/// "(s, [x, y, z])", anything else as "[a, b, ...]". Shared so every report writes values alike.
std::string value_text(const std::vector<std::string>& components);

}  // namespace dc::report
