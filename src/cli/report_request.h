#pragma once
// `--report KIND=FILE`: which machine reports a run writes, and where.
#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "check/result.h"

namespace dc::cli {

enum class ReportKind { json, junit };

struct ReportRequest {
  ReportKind kind;
  std::filesystem::path file;
};

/// "json=out/report.json" -> {json, "out/report.json"}; otherwise the message of a usage error.
std::variant<ReportRequest, std::string> parse_report_request(std::string_view spec);

/// A usage error if two requests name the same file (the second would silently replace the
/// first), else "".
std::string check_distinct_files(const std::vector<ReportRequest>& requests);

/// The report's text: a rendering of the run, nothing is re-checked.
std::string render_report(ReportKind kind, const check::RunResult& run);

}  // namespace dc::cli
