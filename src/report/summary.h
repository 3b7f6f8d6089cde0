#pragma once
// The counts of a run that every report prints, computed in one place so that the console
// summary line, the JSON "summary" object and the JUnit totals cannot drift apart.
#include <cstddef>

#include "check/result.h"

namespace dc::report {

struct Summary {
  std::size_t files = 0, files_with_errors = 0;
  std::size_t blocks = 0, blocks_met = 0;
  std::size_t proved = 0, refuted = 0, vacuous = 0, unknown = 0, limit = 0,
              error = 0;  // steps by verdict
  std::size_t internal_errors = 0;
};

Summary summarize(const check::RunResult& run);

}  // namespace dc::report
