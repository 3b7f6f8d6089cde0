#pragma once
// The JSON rendering of a run: the whole result tree, for tools (CI dashboards, the course's
// slide build). Documented field by field in docs/report-format.md; its JSON Schema is
// docs/report.schema.json, against which the tests validate it.
#include <string>

#include "check/result.h"

namespace dc::report {

/// Bumped on every change a consumer could notice (a field removed, renamed or retyped). Adding
/// a field does not bump it, so consumers should ignore fields they do not know.
inline constexpr int json_format_version = 1;

/// The report as an indented UTF-8 JSON document ending in a newline. Text that is not valid
/// UTF-8 (a file of arbitrary bytes quoted in a diagnostic) is written with U+FFFD in place of
/// the bad bytes rather than failing the report.
std::string json_report(const check::RunResult& run);

}  // namespace dc::report
