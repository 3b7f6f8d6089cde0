// The JSON report: valid against docs/report.schema.json for every shape of run, and a faithful
// rendering of the result tree (every field, arrays in result order).
#include <catch2/catch.hpp>

#include "report/fixtures.h"
#include "report/json_report.h"
#include "support/json_schema.h"
#include "support/temp_dir.h"

namespace {

using nlohmann::json;

const dc::test::SchemaValidator& schema() {
  static const dc::test::SchemaValidator v(
      json::parse(dc::test::read_file(dc::test::source_dir() / "docs" / "report.schema.json")));
  return v;
}

/// Parses strictly: nlohmann rejects invalid UTF-8, so this also checks the writer's encoding.
json report_of(const dc::check::RunResult& run) {
  return json::parse(dc::report::json_report(run));
}

void require_valid(const json& doc) {
  const auto errors = schema().errors(doc);
  INFO(doc.dump(2));
  for (const auto& e : errors) UNSCOPED_INFO(e);
  REQUIRE(errors.empty());
}

const json& block_named(const json& file, const std::string& name) {
  for (const auto& b : file["blocks"])
    if (b["name"] == name) return b;
  FAIL("no block " << name);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("the schema validator rejects what the schema forbids", "[json]") {
  json good = report_of(dc::test::run_of({}));
  REQUIRE(schema().errors(good).empty());

  json missing = good;
  missing.erase("seed");
  CHECK_FALSE(schema().errors(missing).empty());

  json extra = good;
  extra["undocumented"] = 1;
  CHECK_FALSE(schema().errors(extra).empty());

  json wrong_type = good;
  wrong_type["seed"] = "1";
  CHECK_FALSE(schema().errors(wrong_type).empty());

  json wrong_const = good;
  wrong_const["format_version"] = 2;
  CHECK_FALSE(schema().errors(wrong_const).empty());

  json nested = report_of(dc::test::run_of({dc::test::mixed_file()}));
  REQUIRE(schema().errors(nested).empty());
  nested["files"][0]["blocks"][0]["steps"][0]["verdict"] = "maybe";
  CHECK_FALSE(schema().errors(nested).empty());
  nested = report_of(dc::test::run_of({dc::test::mixed_file()}));
  nested["files"][0]["blocks"][1]["steps"][0]["counterexample"]["point"][0].erase("value");
  CHECK_FALSE(schema().errors(nested).empty());

  const dc::test::SchemaValidator beyond(json{{"type", "integer"}, {"minimum", 0}});
  CHECK_THROWS_AS(beyond.errors(json(1)), std::invalid_argument);
}

TEST_CASE("every run's JSON report is valid against docs/report.schema.json", "[json]") {
  using namespace dc::test;
  SECTION("no files") { require_valid(report_of(run_of({}))); }
  SECTION("proved, refuted, failing, syntax error, unreadable") {
    require_valid(report_of(sample_run()));
  }
  SECTION("every field set") { require_valid(report_of(run_of({every_field_file()}))); }
  SECTION("bytes that are not UTF-8") { require_valid(report_of(run_of({bytes_file()}))); }
}

TEST_CASE("the JSON report carries the run's header and summary", "[json]") {
  const json j = report_of(dc::test::sample_run());
  CHECK(j["format"] == "derivcheck-report");
  CHECK(j["format_version"] == dc::report::json_format_version);
  CHECK(j["version"] == "0.1.0-test");
  CHECK(j["seed"] == 42);
  CHECK(j["seconds"] == 1.25);
  const json& s = j["summary"];
  CHECK(s["files"] == 3);
  CHECK(s["files_with_errors"] == 2);
  CHECK(s["blocks"] == 7);  // 5 in the mixed file, 2 in the one with a syntax error
  CHECK(s["blocks_met"] == 4);
  CHECK(s["blocks_not_met"] == 3);  // broken, not_wrong, oops
  CHECK(s["steps"]["proved"] == 5);
  CHECK(s["steps"]["refuted"] == 2);
  CHECK(s["steps"]["unknown"] == 0);
  CHECK(s["steps"]["limit"] == 0);
  CHECK(s["internal_errors"] == 0);
}

TEST_CASE("the JSON report keeps files, blocks and steps in result order", "[json]") {
  const json j = report_of(dc::test::sample_run());
  REQUIRE(j["files"].size() == 3);
  CHECK(j["files"][0]["path"] == "slides/mixed.deriv");
  CHECK(j["files"][1]["path"] == "slides/syntax_error.deriv");
  CHECK(j["files"][2]["path"] == "/nonexistent-derivcheck-dir/missing.deriv");

  std::vector<std::string> names;
  for (const auto& b : j["files"][0]["blocks"]) names.push_back(b["name"]);
  CHECK(names == std::vector<std::string>{"square", "wrong_sign", "broken", "cancel", "not_wrong"});

  const json& broken = block_named(j["files"][0], "broken");
  REQUIRE(broken["steps"].size() == 2);
  CHECK(broken["steps"][0]["index"] == 1);
  CHECK(broken["steps"][1]["index"] == 2);
}

TEST_CASE("the JSON report carries the facts of each block and step", "[json]") {
  const json j = report_of(dc::test::sample_run());
  const json& mixed = j["files"][0];
  CHECK(mixed["title"] == "Report fixtures");
  CHECK(mixed["source"] == "tests/unit/report");
  CHECK(mixed["bad_input"] == false);
  CHECK(mixed["diagnostics"].empty());

  const json& square = block_named(mixed, "square");
  CHECK(square["kind"] == "claim");
  CHECK(square["title"] == "Binomial square");
  CHECK(square["line"] == 7);
  CHECK(square["expect"] == "proved");
  CHECK(square["met"] == true);
  const json& proved = square["steps"][0];
  CHECK(proved["verdict"] == "proved");
  CHECK(proved["line"] == 8);
  CHECK(proved["column"] == 11);  // the step's '='
  CHECK(proved["lhs_text"] == "(a+b)^2");
  CHECK(proved["rhs_text"] == "a^2 + 2*a*b + b^2");
  CHECK(proved["relation"] == "=");  // an inequality's would be "<=" etc. (issue 14)
  CHECK(proved["counterexample"].is_null());
  CHECK(proved["cross_check"]["agrees"] == true);
  CHECK(proved["cross_check"]["points"].get<unsigned>() > 0);

  const json& wrong = block_named(mixed, "wrong_sign");
  CHECK(wrong["expect"] == "refuted");
  CHECK(wrong["met"] == true);
  const json& refuted = wrong["steps"][0];
  CHECK(refuted["verdict"] == "refuted");
  const json& ce = refuted["counterexample"];
  REQUIRE(ce.is_object());
  CHECK(ce["exact"] == true);
  REQUIRE(ce["point"].size() == 2);
  CHECK(ce["point"][0]["name"] == "x");
  CHECK(ce["point"][1]["name"] == "y");
  CHECK(ce["lhs"].size() == 4);  // a quaternion's components
  CHECK(ce["rhs"].size() == 4);
  CHECK(ce["lhs"] != ce["rhs"]);
  CHECK(refuted["residual"].size() == 4);

  const json& broken = block_named(mixed, "broken");
  CHECK(broken["kind"] == "derivation");
  CHECK(broken["met"] == false);
  CHECK(broken["steps"][0]["verdict"] == "proved");
  CHECK(broken["steps"][1]["verdict"] == "refuted");
  CHECK(broken["steps"][1]["lhs_text"] == "a^2 - b^2");
  CHECK(broken["steps"][1]["rhs_text"] == "a^2 + b^2");

  const json& cancel = block_named(mixed, "cancel")["steps"][0];
  CHECK(cancel["verdict"] == "proved");
  CHECK(cancel["cited"] == json{"c_nz"});
  // the cited c != 0 discharges the proof's condition c != 0: used, and no longer open
  CHECK(cancel["nonzero"].empty());
  CHECK(cancel["used"] == json{"c_nz"});

  CHECK(block_named(mixed, "not_wrong")["met"] == false);
}

TEST_CASE("the JSON report carries diagnostics with their positions", "[json]") {
  const json j = report_of(dc::test::sample_run());
  const json& bad = j["files"][1];
  CHECK(bad["bad_input"] == true);
  REQUIRE(bad["diagnostics"].size() == 1);
  const json& d = bad["diagnostics"][0];
  CHECK(d["code"] == "E101");
  CHECK(d["severity"] == "error");
  CHECK(d["line"] == 3);
  CHECK(d["column"] == 7);
  CHECK(d["message"].get<std::string>().find("expected an expression") != std::string::npos);
  CHECK(block_named(bad, "oops")["well_typed"] == false);
  CHECK(block_named(bad, "oops")["steps"].empty());
  CHECK(block_named(bad, "fine")["met"] == true);

  const json& unreadable = j["files"][2];
  CHECK(unreadable["bad_input"] == true);
  CHECK(unreadable["blocks"].empty());
  REQUIRE(unreadable["diagnostics"].size() == 1);
  CHECK(unreadable["diagnostics"][0]["code"] == "E501");
  CHECK(unreadable["diagnostics"][0]["line"].is_null());
  CHECK(unreadable["diagnostics"][0]["column"].is_null());
}

TEST_CASE("the JSON report counts the diagnostics beyond the ones it keeps", "[json]") {
  // one error per line: 60 unknown names, of which the sink keeps 50
  std::string src = "real a\nclaim c:\n";
  for (int i = 0; i < 60; ++i) src += "  a = b" + std::to_string(i) + "\n";
  src += "end\n";
  dc::check::RunResult run = dc::test::run_of({});
  run.files.push_back(dc::check::check_source("many.deriv", src, dc::test::options()));
  const json j = report_of(run);
  require_valid(j);
  const json& f = j["files"][0];
  CHECK(f["diagnostics"].size() == dc::diag::Sink::max_kept);
  CHECK(f["diagnostics_dropped"] == 60 - dc::diag::Sink::max_kept);
  CHECK(report_of(dc::test::sample_run())["files"][1]["diagnostics_dropped"] == 0);
}

TEST_CASE("the JSON report carries every field of a step", "[json]") {
  const json j = report_of(dc::test::run_of({dc::test::every_field_file()}));
  const json& f = j["files"][0];
  CHECK(f["internal_errors"].size() == 1);
  CHECK(j["summary"]["internal_errors"] == 1);
  const json& s = f["blocks"][0]["steps"][0];
  CHECK(s["index"] == 2);
  CHECK(s["column"] == 5);
  CHECK(s["nonzero"] == json{"q0^2+q1^2+q2^2+q3^2 != 0"});
  CHECK(s["nonnegative"] == json{"lam"});
  CHECK(s["used"] == json{"unit"});
  CHECK(s["cited"] == json{"unit", "ortho"});
  CHECK(s["certificate"] == json{json{"1", "q0"}, json{"-q1"}});
  CHECK(s["counterexample"]["exact"] == false);
  CHECK(s["counterexample"]["point"][0] == json{{"name", "q0"}, {"value", "sqrt(2)"}});
  CHECK(s["residual"][0].get<std::string>().size() == 5000);  // whole, unlike the console
  CHECK(s["message"] == "the sides differ at an irrational point");
  CHECK(s["hints"] == json{"holds if |q| = 1"});
  CHECK(s["cross_check"]["points"] == 3);
  CHECK(s["cross_check"]["max_difference"].is_null());  // infinity
  CHECK(s["seconds"] == 0.25);
}

TEST_CASE("the JSON report replaces bytes that are not UTF-8 instead of failing", "[json]") {
  const std::string text = dc::report::json_report(dc::test::run_of({dc::test::bytes_file()}));
  const json j = json::parse(text);
  CHECK(j["files"][0]["bad_input"] == true);
  CHECK(text.find("\xEF\xBF\xBD") != std::string::npos);  // U+FFFD
  CHECK(text.find('\x01') == std::string::npos);          // escaped as \u0001
}

TEST_CASE("the JSON report is an indented document ending in a newline", "[json]") {
  const std::string text = dc::report::json_report(dc::test::run_of({}));
  REQUIRE_FALSE(text.empty());
  CHECK(text.back() == '\n');
  CHECK(text.rfind("{\n  \"format\": \"derivcheck-report\",", 0) == 0);  // "format" comes first
}

TEST_CASE("the example in docs/report-format.md is valid against the schema", "[json]") {
  const std::string doc = dc::test::read_file(dc::test::source_dir() / "docs" / "report-format.md");
  const auto begin = doc.find("```json\n");
  REQUIRE(begin != std::string::npos);
  const auto end = doc.find("```", begin + 8);
  REQUIRE(end != std::string::npos);
  require_valid(json::parse(doc.substr(begin + 8, end - begin - 8)));
}
