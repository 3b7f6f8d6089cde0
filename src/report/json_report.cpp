#include "report/json_report.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "check/format.h"
#include "check/result_json.h"
#include "report/summary.h"
#include "sema/type_name.h"

namespace dc::report {

namespace {

// Insertion order, so that the document reads in the order docs/report-format.md describes it
// ("format" first) and is the same on every run.
using Json = nlohmann::ordered_json;

std::string_view severity_name(diag::Severity s) {
  switch (s) {
    case diag::Severity::error: return "error";
    case diag::Severity::warning: return "warning";
    case diag::Severity::note: return "note";
  }
  return "error";
}

/// A double as JSON: nlohmann would silently write NaN and infinities as null anyway; saying so
/// here makes it a documented case ("max_difference": null) rather than an accident.
Json number(double d) { return check::finite_or_null<Json>(d); }

Json diagnostic(const diag::Diagnostic& d, const check::FileResult& f) {
  Json j;
  j["code"] = std::string(diag::code_name(d.code));
  j["severity"] = severity_name(d.severity);
  j["message"] = d.message;
  // An unreadable file has no text to point into.
  if (f.parsed) {
    const auto at = f.location(d.span.begin);
    j["line"] = at.line;
    j["column"] = at.column;
  } else {
    j["line"] = nullptr;
    j["column"] = nullptr;
  }
  j["notes"] = d.notes;
  return j;
}

// the conditions as the console and LaTeX print them (check/shown_conditions.h)
Json shown(const std::vector<check::ShownCondition>& conditions) {
  Json j = Json::array();
  for (const auto& c : conditions) j.push_back(c.text);
  return j;
}

// The fields of more appended to j, in more's order.
void append(Json& j, Json more) {
  for (auto& [key, value] : more.items()) j[key] = std::move(value);
}

Json step(const check::StepResult& s) {
  Json j{{"index", s.index},
         {"line", s.line},
         {"column", s.column},
         {"lhs_text", s.lhs_text},
         {"rhs_text", s.rhs_text},
         {"relation", s.relation},
         {"verdict", std::string(check::verdict_name(s.verdict()))},
         {"type", s.type},
         {"nonzero", s.nonzero},
         {"nonnegative", s.nonnegative},
         {"conditions", shown(s.shown_conditions)},
         {"used", s.used},
         {"cited", s.cited},
         {"uncited", s.uncited},
         {"certificate", s.certificate},
         {"counterexample", s.counterexample ? Json(*s.counterexample) : Json(nullptr)},
         {"residual", s.residual},
         {"residual_value", s.residual_value},
         {"residual_shown", s.residual_shown},
         {"message", s.message},
         {"hints", s.hints}};
  if (!s.instance.empty())
    j["instance"] = s.instance;  // only for a cited instance: older reports stay as they were
  append(j, {{"witness", s.witness},
             {"no_admissible_point", s.no_admissible_point},
             {"discharged", s.discharged},
             {"cross_check", s.cross_check},
             {"seconds", number(s.seconds)}});
  return j;
}

Json block(const check::BlockResult& b) {
  Json steps = Json::array();
  for (const auto& s : b.steps) steps.push_back(step(s));
  return Json{{"name", b.name},
              {"title", b.title},
              {"kind", b.kind},
              {"line", b.line},
              {"expect", b.expect == syntax::Expectation::refuted ? "refuted" : "proved"},
              {"well_typed", b.well_typed},
              {"met", b.met},
              {"steps", std::move(steps)}};
}

Json file(const check::FileResult& f) {
  Json j;
  j["path"] = f.path;
  j["title"] = f.title;
  j["source"] = f.source;
  j["bad_input"] = f.bad_input;
  j["seconds"] = number(f.seconds);
  Json diags = Json::array();
  for (const auto& d : f.diagnostics) diags.push_back(diagnostic(d, f));
  j["diagnostics"] = std::move(diags);
  j["diagnostics_dropped"] = f.diagnostics_dropped;
  Json blocks = Json::array();
  for (const auto& b : f.blocks) blocks.push_back(block(b));
  j["blocks"] = std::move(blocks);
  if (f.displays)  // read from LaTeX (derivcheck tex)
    j["displays"] = {{"found", f.displays->found},
                     {"checked", f.displays->checked},
                     {"not_understood", f.displays->not_understood},
                     {"skipped", f.displays->skipped}};
  Json emits = Json::array();
  for (const auto& e : f.emits) {
    std::vector<std::string> comps;
    if (f.parsed) {
      const check::TextPrinter printer(f.parsed->program);
      comps = printer.components(e.value);
    }
    emits.push_back(
        Json{{"name", e.name},
             {"line", e.line},
             {"type", sema::type_name(e.value.type)},
             {"value", comps.empty() ? std::string() : check::join_value(e.value.type, comps)},
             {"components", comps},
             {"nonzero", e.nonzero},
             {"conditions", shown(e.shown_conditions)}});
  }
  j["emits"] = std::move(emits);
  j["internal_errors"] = f.internal_errors;
  return j;
}

}  // namespace

std::string json_report(const check::RunResult& run) {
  const Summary n = summarize(run);
  Json j;
  j["format"] = "derivcheck-report";
  j["format_version"] = json_format_version;
  j["version"] = run.version;
  j["seed"] = run.seed;
  j["seconds"] = number(run.seconds);
  j["summary"] = Json{{"files", n.files},
                      {"files_with_errors", n.files_with_errors},
                      {"blocks", n.blocks},
                      {"blocks_met", n.blocks_met},
                      {"blocks_not_met", n.blocks - n.blocks_met},
                      {"steps", Json{{"proved", n.proved},
                                     {"refuted", n.refuted},
                                     {"vacuous", n.vacuous},
                                     {"unknown", n.unknown},
                                     {"limit", n.limit},
                                     {"error", n.error}}},
                      {"internal_errors", n.internal_errors}};
  Json files = Json::array();
  for (const auto& f : run.files) files.push_back(file(f));
  j["files"] = std::move(files);
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace dc::report
