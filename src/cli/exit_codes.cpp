#include "cli/exit_codes.h"

#include <algorithm>

namespace dc::cli {

namespace {

using check::Verdict;

bool has_verdict(const check::BlockResult& b, Verdict v) {
  return std::any_of(b.steps.begin(), b.steps.end(),
                     [&](const check::StepResult& s) { return s.verdict() == v; });
}

/// A block that did not meet its expectation only because some of its steps hit a limit: with
/// a larger budget those steps could still be decided either way, so nothing is known wrong.
bool unmet_only_by_limit(const check::BlockResult& b, bool strict) {
  if (!b.well_typed || b.steps.empty() || !has_verdict(b, Verdict::limit)) return false;
  if (strict &&
      std::any_of(b.steps.begin(), b.steps.end(), [](const auto& s) { return !s.uncited.empty(); }))
    return false;
  // expect refuted: no step was refuted (else it would be met); a limit step may hide one
  if (b.expect == syntax::Expectation::refuted) return true;
  return std::all_of(b.steps.begin(), b.steps.end(), [](const auto& s) {
    return s.verdict() == Verdict::proved || s.verdict() == Verdict::limit;
  });
}

/// The order of precedence: 70 > 65 > 1 > 3 > 0 (2, usage, never comes from a run).
int severity(ExitCode c) {
  switch (c) {
    case ok: return 0;
    case limit_only: return 1;
    case not_met: return 2;
    case usage: return 3;
    case bad_input: return 4;
    case internal_error: return 5;
  }
  return 5;
}

void escalate(ExitCode& code, ExitCode c) {
  if (severity(c) > severity(code)) code = c;
}

ExitCode file_code(const check::FileResult& f, bool strict) {
  ExitCode code = ok;
  if (!f.internal_errors.empty()) escalate(code, internal_error);
  if (f.bad_input) escalate(code, bad_input);
  // a LaTeX display found but not understood: listed always, a failure with --strict
  if (strict && f.displays && f.displays->not_understood > 0) escalate(code, not_met);
  if (strict &&
      std::any_of(f.diagnostics.begin(), f.diagnostics.end(), [](const diag::Diagnostic& d) {
        return d.code == diag::Code::tex_stray_directive;
      }))
    escalate(code, not_met);  // a `% derivcheck: by` that cites nothing
  for (const auto& b : f.blocks) {
    if (has_verdict(b, Verdict::error)) escalate(code, internal_error);
    if (!b.met) escalate(code, unmet_only_by_limit(b, strict) ? limit_only : not_met);
  }
  return code;
}

}  // namespace

ExitCode exit_code_of(const check::RunResult& run, bool strict) {
  if (run.files.empty()) return bad_input;
  ExitCode code = ok;
  for (const auto& f : run.files) escalate(code, file_code(f, strict));
  return code;
}

}  // namespace dc::cli
