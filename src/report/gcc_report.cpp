#include "report/gcc_report.h"

#include <algorithm>
#include <sstream>
#include <string_view>

#include "report/console.h"

namespace dc::report {

namespace {

using check::Verdict;

constexpr std::size_t kMaxDetail = 240;  // one line each: a long counterexample is cut

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  // resize, not substr + " ...": GCC 12 warns (-Warray-bounds, falsely) about the temporary
  if (s.size() > kMaxDetail) {
    s.resize(kMaxDetail);
    s += " ...";
  }
  return s;
}

/// The length of "path:line:col" at the start of a rendered diagnostic's first line, or of
/// "path" when it has no position (a file that cannot be read): everything before ": error: ",
/// ": warning: " or ": note: ".
std::size_t location_length(std::string_view first_line) {
  std::size_t best = std::string_view::npos;
  for (std::string_view sev : {": error: ", ": warning: ", ": note: "})
    best = std::min(best, first_line.find(sev));
  return best == std::string_view::npos ? 0 : best;
}

/// A rendered diagnostic (first line, source excerpt, caret, notes) as its first line and one
/// located note line per note.
void print_diagnostic(std::ostream& out, const std::string& rendered) {
  std::istringstream lines(rendered);
  std::string first, line;
  std::getline(lines, first);
  out << first << "\n";
  const std::string where = first.substr(0, location_length(first));
  while (std::getline(lines, line))
    if (line.rfind("note: ", 0) == 0 && !where.empty()) out << where << ": " << line << "\n";
}

/// An internal error is "path:line:col: message" (check_file.cpp): as an error at that place.
void print_internal_error(std::ostream& out, const std::string& path, const std::string& e) {
  // the position ends at the first ": " after path:digits:digits
  std::size_t at = std::string::npos;
  if (e.rfind(path + ":", 0) == 0) at = e.find(": ", path.size());
  if (at == std::string::npos)
    out << path << ": error: internal error: " << one_line(e) << "\n";
  else
    out << e.substr(0, at) << ": error: internal error: " << one_line(e.substr(at + 2)) << "\n";
}

std::string what_failed(const check::StepResult& s) {
  std::string t(check::verdict_name(s.verdict()));
  if (s.counterexample) {
    std::string at;
    for (const auto& a : s.counterexample->point)
      at += (at.empty() ? "" : ", ") + a.name + " = " + a.value;
    t += (s.counterexample->exact ? "" : " (numerically)") + std::string(" at ") +
         (at.empty() ? "any point" : at);
  } else if (!s.message.empty()) {
    t += ": " + s.message;
  }
  return one_line(t);
}

void print_failing_block(std::ostream& out, const std::string& path, const check::BlockResult& b) {
  const std::string block = b.kind + " " + b.name;
  if (b.expect == syntax::Expectation::refuted) {
    out << path << ":" << b.line << ":1: error: " << block
        << ": expected a refutation, but no step was refuted\n";
    return;
  }
  bool any = false;
  for (const auto& s : b.steps) {
    if (s.verdict() == Verdict::proved) continue;
    any = true;
    out << step_location(path, s) << ": error: " << block << ", step " << s.index << ": "
        << what_failed(s) << "\n";
  }
  if (any) return;
  // every step proved, not met: --strict and an uncited assumption (W401 says which)
  for (const auto& s : b.steps)
    if (!s.uncited.empty()) {
      out << step_location(path, s) << ": error: " << block << ", step " << s.index
          << ": needs an assumption it does not cite (--strict)\n";
      return;
    }
  out << path << ":" << b.line << ":1: error: " << block << ": did not meet its expectation\n";
}

}  // namespace

void print_gcc(std::ostream& out, const check::RunResult& run) {
  for (const auto& f : run.files) {
    for (const auto& d : f.rendered_diagnostics) print_diagnostic(out, d);
    for (const auto& b : f.blocks)
      if (b.well_typed && !b.met) print_failing_block(out, f.path, b);
    for (const auto& e : f.internal_errors) print_internal_error(out, f.path, e);
  }
}

}  // namespace dc::report
