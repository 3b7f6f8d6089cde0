#include "cli/report_request.h"

#include "report/json_report.h"
#include "report/junit_report.h"

namespace dc::cli {

std::variant<ReportRequest, std::string> parse_report_request(std::string_view spec) {
  const auto eq = spec.find('=');
  if (eq == std::string_view::npos)
    return "expected KIND=FILE (json=FILE or junit=FILE), found '" + std::string(spec) + "'";
  const std::string_view kind = spec.substr(0, eq), file = spec.substr(eq + 1);
  ReportRequest r{ReportKind::json, std::filesystem::path(std::string(file))};
  if (kind == "json") {
    r.kind = ReportKind::json;
  } else if (kind == "junit") {
    r.kind = ReportKind::junit;
  } else {
    return "unknown report kind '" + std::string(kind) + "' in '" + std::string(spec) +
           "'; expected json or junit";
  }
  if (file.empty()) return "no file name after '" + std::string(kind) + "='";
  return r;
}

std::string check_distinct_files(const std::vector<ReportRequest>& requests) {
  for (std::size_t i = 0; i < requests.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (requests[i].file.lexically_normal() == requests[k].file.lexically_normal())
        return "--report: two reports would be written to " + requests[i].file.string();
  return "";
}

std::string render_report(ReportKind kind, const check::RunResult& run) {
  switch (kind) {
    case ReportKind::json: return report::json_report(run);
    case ReportKind::junit: return report::junit_report(run);
  }
  return "";
}

}  // namespace dc::cli
