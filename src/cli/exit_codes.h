#pragma once
// derivcheck's exit codes (documented in README and `derivcheck check --help`).
namespace dc::cli {

enum ExitCode : int {
  ok = 0,              // every block met its expectation
  not_met = 1,         // some block did not (a step not proved, or an expected refutation missing)
  usage = 2,           // bad command line
  bad_input = 65,      // parse, type or evaluation errors in a derivation file, unreadable files, or
                       // a report that could not be written
  internal_error = 70, // the exact verdict and the Eigen cross-check disagree: a bug in derivcheck
};

}  // namespace dc::cli
