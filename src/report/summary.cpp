#include "report/summary.h"

namespace dc::report {

Summary summarize(const check::RunResult& run) {
  Summary s;
  s.files = run.files.size();
  for (const auto& f : run.files) {
    s.files_with_errors += f.bad_input;
    s.internal_errors += f.internal_errors.size();
    for (const auto& b : f.blocks) {
      ++s.blocks;
      s.blocks_met += b.met;
      for (const auto& st : b.steps) {
        switch (st.verdict()) {
          case check::Verdict::proved: ++s.proved; break;
          case check::Verdict::refuted: ++s.refuted; break;
          case check::Verdict::unknown: ++s.unknown; break;
          case check::Verdict::vacuous: ++s.vacuous; break;
          case check::Verdict::limit: ++s.limit; break;
          case check::Verdict::error: ++s.error; break;
        }
      }
    }
  }
  return s;
}

}  // namespace dc::report
