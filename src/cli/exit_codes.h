#pragma once
// derivcheck's exit codes (documented in README, docs/ci.md, docs/report-format.md and
// `derivcheck check --help`), and the one function that decides a run's code.
#include "check/result.h"

namespace dc::cli {

enum ExitCode : int {
  ok = 0,          // every block met its expectation
  not_met = 1,     // some block did not (a step refuted or unknown, an expected refutation missing)
  usage = 2,       // bad command line
  limit_only = 3,  // the only blocks that did not are those with steps that hit a limit (verdict
                   // limit): raising a budget may decide them; nothing was found wrong
  bad_input = 65,  // parse, type or evaluation errors in a derivation file, unreadable files, or
                   // an output that could not be written
  internal_error =
      70,  // a bug in derivcheck: the exact verdict and the Eigen cross-check disagree,
           // or checking a step failed inside derivcheck (verdict error)
};

/// The run's exit code when several apply: the most severe, 70 > 65 > 1 > 3 > 0. A run without
/// any input file is bad input. `strict` is --strict (an uncited assumption fails a block).
ExitCode exit_code_of(const check::RunResult& run, bool strict);

}  // namespace dc::cli
