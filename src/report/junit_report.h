#pragma once
// The JUnit XML rendering of a run, for CI test views (Jenkins, GitLab, GitHub annotations):
// a <testsuite> per file, a <testcase> per block; a block that did not meet its expectation
// has a <failure> naming its first wrong step, with the step's sides, counterexample, residual
// and hints; errors in the input are <error>s. Documented in docs/report-format.md.
#include <string>

#include "check/result.h"

namespace dc::report {

/// The report as a UTF-8 XML document. Text that XML 1.0 cannot hold (invalid UTF-8, control
/// characters from a file of arbitrary bytes) is written as U+FFFD.
std::string junit_report(const check::RunResult& run);

/// "slides/rotation.deriv" -> "slides.rotation": the classname CI tools group test cases by.
std::string junit_classname(const std::string& path);

}  // namespace dc::report
