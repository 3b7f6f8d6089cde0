#pragma once
// Runs for the report tests. Results come from the real checker on small sources, so the tests
// see what a user would; one hand-made file covers the fields this checker leaves empty
// (certificates, hints, inexact counterexamples, internal errors, non-finite differences).
#include <cstdlib>
#include <limits>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "check/check_file.h"
#include "check/result.h"

namespace dc::test {

/// A proved claim, a claim refuted as expected, a derivation with a wrong step, a proof under a
/// cited assumption, and an `expect refuted` claim that is in fact true.
inline constexpr const char* kMixedSource = R"(title "Report fixtures"
source "tests/unit/report"
real a, b, c
vector x, y
assume c_nz: c != 0

claim square "Binomial square":
  (a+b)^2 = a^2 + 2*a*b + b^2
end

claim wrong_sign "A deliberately wrong line":
  expect refuted
  pure(x)*pure(y) = (dot(x, y), cross(x, y))
end

derivation broken "A derivation with a wrong step":
    (a+b)*(a-b)
  = a^2 - b^2
  = a^2 + b^2
end

claim cancel "Cancel c":
  (a*c)/c = a by c_nz
end

claim not_wrong:
  expect refuted
  a*b = b*a
end
)";

/// A syntax error in one block; the other block is still checked.
inline constexpr const char* kSyntaxErrorSource = R"(real a
claim oops:
  a + = a
end
claim fine:
  a*1 = a
end
)";

inline check::CheckOptions options() { return check::CheckOptions{}; }

inline check::FileResult mixed_file() {
  return check::check_source("slides/mixed.deriv", kMixedSource, options());
}

inline check::FileResult syntax_error_file() {
  return check::check_source("slides/syntax_error.deriv", kSyntaxErrorSource, options());
}

/// A file that cannot be read: no source, no blocks, one E501 diagnostic.
inline check::FileResult unreadable_file() {
  return check::check_file("/nonexistent-derivcheck-dir/missing.deriv", options());
}

/// Bytes that are neither UTF-8 nor allowed in XML, quoted by the diagnostics.
inline check::FileResult bytes_file() {
  return check::check_source(
      "bytes.deriv", std::string("title \"t\x01\xff\"\nreal a\nclaim c:\n  a \x02\xc3 = a\nend\n"),
      options());
}

/// Every StepResult field set, as a search-enabled checker would.
inline check::FileResult every_field_file() {
  check::StepResult s;
  s.index = 2;
  s.line = 9;
  s.column = 5;
  s.lhs_text = "R(q)*R(q)^T";
  s.rhs_text = "I3";
  s.set_unproved(check::Unproved::refuted);
  s.nonzero = {"q0^2+q1^2+q2^2+q3^2 != 0"};
  s.nonnegative = {"lam"};
  s.used = {"unit"};
  s.cited = {"unit", "ortho"};
  s.certificate = {{"1", "q0"}, {"-q1"}};
  check::Counterexample ce;
  ce.point = {{"q0", "sqrt(2)"}, {"x", "[1, 0, 2]"}};
  ce.lhs = {"1.5"};
  ce.rhs = {"1"};
  ce.lhs_value = "1.5";
  ce.rhs_value = "1";
  ce.exact = false;
  s.counterexample = ce;
  s.residual = {std::string(5000, 'x')};
  s.message = "the sides differ at an irrational point";
  s.hints = {"holds if |q| = 1"};
  s.cross_check = check::CrossCheck{3, std::numeric_limits<double>::infinity(), true};
  s.seconds = 0.25;

  check::BlockResult b;
  b.name = "orthogonal";
  b.title = "R is orthogonal";
  b.kind = "derivation";
  b.line = 7;
  b.steps = {s};
  b.met = false;

  check::FileResult f;
  f.path = "./every/field.deriv";
  f.title = "Every field";
  f.source = "hand-made";
  f.blocks = {b};
  f.internal_errors = {
      "every/field.deriv:9:5: the exact verdict 'proved' and the Eigen cross-check disagree"};
  f.seconds = 0.5;
  return f;
}

inline check::RunResult run_of(std::vector<check::FileResult> files) {
  check::RunResult run;
  run.files = std::move(files);
  run.seed = 42;
  run.version = "0.1.0-test";
  run.seconds = 1.25;
  return run;
}

/// The mixed file, the file with a syntax error and the unreadable one: every shape of file.
inline check::RunResult sample_run() {
  return run_of({mixed_file(), syntax_error_file(), unreadable_file()});
}

inline std::filesystem::path source_dir() {
  const char* dir = std::getenv("DERIVCHECK_SOURCE_DIR");
  if (!dir) throw std::runtime_error("DERIVCHECK_SOURCE_DIR is not set (ctest sets it)");
  return dir;
}

}  // namespace dc::test
