// The JUnit report: parsed with pugixml, its structure and counts are what CI consumers
// (Jenkins, GitLab, GitHub annotations) read; its text is well-formed XML 1.0 even for input
// of arbitrary bytes.
#include <catch2/catch.hpp>

#include <pugixml.hpp>

#include "report/fixtures.h"
#include "report/junit_report.h"
#include "support/xml_chars.h"

namespace {

struct Parsed {
  std::string text;
  pugi::xml_document doc;
};

std::unique_ptr<Parsed> parse(const dc::check::RunResult& run) {
  auto p = std::make_unique<Parsed>();
  p->text = dc::report::junit_report(run);
  const auto r = p->doc.load_string(p->text.c_str());
  INFO(p->text);
  INFO(r.description());
  REQUIRE(r);
  return p;
}

pugi::xml_node suite_named(pugi::xml_node root, const std::string& name) {
  return root.find_child_by_attribute("testsuite", "name", name.c_str());
}

pugi::xml_node case_named(pugi::xml_node suite, const std::string& name) {
  return suite.find_child_by_attribute("testcase", "name", name.c_str());
}

std::size_t count(pugi::xml_node parent, const char* name) {
  std::size_t n = 0;
  for (auto c = parent.child(name); c; c = c.next_sibling(name)) ++n;
  return n;
}

unsigned attr(pugi::xml_node n, const char* name) { return n.attribute(name).as_uint(~0u); }

}  // namespace

TEST_CASE("the JUnit report has a testsuite per file and consistent counts", "[junit]") {
  const auto p = parse(dc::test::sample_run());
  const auto root = p->doc.child("testsuites");
  REQUIRE(root);
  CHECK(std::string(root.attribute("name").value()) == "derivcheck");
  REQUIRE(count(root, "testsuite") == 3);

  // Every count attribute agrees with the elements, suite by suite and in total.
  std::size_t tests = 0, failures = 0, errors = 0;
  for (auto suite : root.children("testsuite")) {
    std::size_t t = 0, f = 0, e = 0;
    for (auto tc : suite.children("testcase")) {
      ++t;
      f += count(tc, "failure");
      e += count(tc, "error");
      CHECK(count(tc, "failure") + count(tc, "error") <= 1);
      CHECK(tc.attribute("classname"));
      CHECK(tc.attribute("time"));
    }
    CHECK(attr(suite, "tests") == t);
    CHECK(attr(suite, "failures") == f);
    CHECK(attr(suite, "errors") == e);
    CHECK(attr(suite, "skipped") == 0);
    tests += t, failures += f, errors += e;
  }
  CHECK(attr(root, "tests") == tests);
  CHECK(attr(root, "failures") == failures);
  CHECK(attr(root, "errors") == errors);
  CHECK(tests == 5 + 3 + 1);  // the mixed file's 5 blocks; (input), oops, fine; (input)
  CHECK(failures == 2);       // broken, not_wrong
  CHECK(errors == 3);  // (input) and oops of the syntax error; (input) of the unreadable file
}

TEST_CASE("the JUnit report has a testcase per block, failing where the block did", "[junit]") {
  const auto p = parse(dc::test::sample_run());
  const auto suite = suite_named(p->doc.child("testsuites"), "slides/mixed.deriv");
  REQUIRE(suite);
  std::vector<std::string> names;
  for (auto tc : suite.children("testcase")) {
    names.push_back(tc.attribute("name").value());
    CHECK(std::string(tc.attribute("classname").value()) == "slides.mixed");
    CHECK(std::string(tc.attribute("file").value()) == "slides/mixed.deriv");
    CHECK(tc.attribute("line").as_uint() > 0);
    // The console's text of the block.
    CHECK(std::string(tc.child_value("system-out")).find(names.back()) != std::string::npos);
  }
  CHECK(names == std::vector<std::string>{"square", "wrong_sign", "broken", "cancel", "not_wrong"});
  CHECK_FALSE(case_named(suite, "square").child("failure"));
  CHECK_FALSE(case_named(suite, "wrong_sign").child("failure"));  // refuted, as expected
  CHECK_FALSE(case_named(suite, "cancel").child("failure"));
  CHECK(attr(case_named(suite, "square"), "line") == 7);

  const auto failure = case_named(suite, "broken").child("failure");
  REQUIRE(failure);
  // file:line:col of the failing step's '=', and the testcase at that step's line (not 16)
  CHECK(std::string(failure.attribute("message").value()) ==
        "step 2, slides/mixed.deriv:19:3: refuted");
  CHECK(attr(case_named(suite, "broken"), "line") == 19);
  CHECK(attr(case_named(suite, "not_wrong"), "line") == 26);  // no failing step: the header
  CHECK(std::string(failure.attribute("type").value()) == "refuted");
  const std::string text = failure.child_value();
  INFO(text);
  CHECK(text.find("claimed: a^2 - b^2 = a^2 + b^2") != std::string::npos);
  CHECK(text.find("counterexample: at a = ") != std::string::npos);
  CHECK(text.find("left side:  a^2 - b^2 = ") != std::string::npos);
  CHECK(text.find("residual (left - right): ") != std::string::npos);
  CHECK(text.find("step 1") == std::string::npos);  // only the wrong step

  const auto not_refuted = case_named(suite, "not_wrong").child("failure");
  REQUIRE(not_refuted);
  CHECK(std::string(not_refuted.attribute("type").value()) == "not_refuted");
  CHECK(std::string(not_refuted.attribute("message").value()) ==
        "expected a refutation, but no step was refuted");
  CHECK(std::string(not_refuted.child_value()).find("proved") != std::string::npos);

  const auto props = suite.child("properties");
  CHECK(std::string(props.find_child_by_attribute("property", "name", "derivcheck.seed")
                        .attribute("value")
                        .value()) == "42");
  CHECK(std::string(props.find_child_by_attribute("property", "name", "derivcheck.version")
                        .attribute("value")
                        .value()) == "0.1.0-test");
  CHECK(
      std::string(
          props.find_child_by_attribute("property", "name", "title").attribute("value").value()) ==
      "Report fixtures");
}

TEST_CASE("the JUnit report turns bad input into errors carrying the diagnostics", "[junit]") {
  const auto p = parse(dc::test::sample_run());
  const auto root = p->doc.child("testsuites");

  const auto bad = suite_named(root, "slides/syntax_error.deriv");
  REQUIRE(bad);
  const auto input = case_named(bad, "(input)").child("error");
  REQUIRE(input);
  CHECK(std::string(input.attribute("type").value()) == "E101");
  CHECK(std::string(input.attribute("message").value()).find("line 3: expected an expression") !=
        std::string::npos);
  CHECK(std::string(input.child_value()).find("slides/syntax_error.deriv:3:7: error:") !=
        std::string::npos);
  CHECK(attr(case_named(bad, "(input)"), "line") == 3);

  const auto oops = case_named(bad, "oops").child("error");
  REQUIRE(oops);
  CHECK(std::string(oops.attribute("type").value()) == "not_checked");
  CHECK(std::string(oops.child_value()).find(":3:7: error:") != std::string::npos);
  CHECK_FALSE(case_named(bad, "fine").child("error"));
  CHECK_FALSE(case_named(bad, "fine").child("failure"));
  CHECK(std::string(bad.child_value("system-err")).find("[E101]") != std::string::npos);

  const auto unreadable = suite_named(root, "/nonexistent-derivcheck-dir/missing.deriv");
  REQUIRE(unreadable);
  CHECK(attr(unreadable, "tests") == 1);
  const auto tc = case_named(unreadable, "(input)");
  CHECK(std::string(tc.child("error").attribute("type").value()) == "E501");
  CHECK_FALSE(tc.attribute("line"));  // nothing to point at
  CHECK(std::string(tc.attribute("classname").value()) == "nonexistent-derivcheck-dir.missing");
}

TEST_CASE("the JUnit failure carries hints, inexactness and internal errors", "[junit]") {
  const auto p = parse(dc::test::run_of({dc::test::every_field_file()}));
  const auto suite = p->doc.child("testsuites").child("testsuite");
  CHECK(std::string(suite.attribute("time").value()) == "0.500");

  const auto tc = case_named(suite, "orthogonal");
  CHECK(std::string(tc.attribute("classname").value()) == "every.field");
  CHECK(std::string(tc.attribute("time").value()) == "0.250");
  const auto failure = tc.child("failure");
  REQUIRE(failure);
  CHECK(std::string(failure.attribute("message").value()) ==
        "step 2, ./every/field.deriv:9:5: refuted");
  const std::string text = failure.child_value();
  INFO(text);
  CHECK(text.find("refuted (numerically)") != std::string::npos);
  CHECK(text.find("cited: unit, ortho") != std::string::npos);
  CHECK(text.find("at q0 = sqrt(2), x = [1, 0, 2]") != std::string::npos);
  CHECK(text.find("hint: holds if |q| = 1") != std::string::npos);
  CHECK(text.find("the sides differ at an irrational point") != std::string::npos);
  CHECK(text.find("3000 more characters; the JSON report has all of it") != std::string::npos);
  CHECK(text.size() < 3000);

  const auto internal = case_named(suite, "(internal)").child("error");
  REQUIRE(internal);
  CHECK(std::string(internal.attribute("type").value()) == "internal_error");
  CHECK(std::string(internal.child_value()).find("cross-check disagree") != std::string::npos);
  CHECK(attr(suite, "errors") == 1);
  CHECK(attr(suite, "failures") == 1);
}

TEST_CASE("the JUnit report is XML 1.0 even for a file of arbitrary bytes", "[junit]") {
  const auto p = parse(dc::test::run_of({dc::test::bytes_file(), dc::test::sample_run().files[0]}));
  CHECK(dc::test::xml_char_problem(p->text).empty());
  CHECK(p->text.find("\xEF\xBF\xBD") != std::string::npos);  // U+FFFD in place of the bytes
  CHECK(p->text.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>", 0) == 0);
  // The checker's own output (check marks, quotes, angle brackets) survives unchanged.
  const auto suite =
      p->doc.child("testsuites").find_child_by_attribute("testsuite", "name", "slides/mixed.deriv");
  CHECK(std::string(case_named(suite, "square").child_value("system-out"))
            .find("\u2713 claim square") != std::string::npos);
}

TEST_CASE("the JUnit report of a run without files is an empty testsuites", "[junit]") {
  const auto p = parse(dc::test::run_of({}));
  const auto root = p->doc.child("testsuites");
  CHECK(attr(root, "tests") == 0);
  CHECK(attr(root, "failures") == 0);
  CHECK(attr(root, "errors") == 0);
  CHECK(std::string(root.attribute("time").value()) == "1.250");
  CHECK_FALSE(root.child("testsuite"));
}

TEST_CASE("JUnit classnames are paths without .deriv, with dots for slashes", "[junit]") {
  using dc::report::junit_classname;
  CHECK(junit_classname("slides/rotation.deriv") == "slides.rotation");
  CHECK(junit_classname("./a/b/c.deriv") == "a.b.c");
  CHECK(junit_classname("/abs//path.deriv") == "abs.path");
  CHECK(junit_classname("notes.txt") == "notes.txt");
  CHECK(junit_classname("x.y.deriv") == "x.y");
}

TEST_CASE("a block whose only step the parser dropped is an error, not a failure", "[junit]") {
  // "a claim needs at least one '='": the block elaborates, but has nothing to check.
  const auto f =
      dc::check::check_source("nostep.deriv", "real a\nclaim c:\n  a\nend\n", dc::test::options());
  REQUIRE(f.blocks.size() == 1);
  REQUIRE(f.blocks[0].steps.empty());
  const auto p = parse(dc::test::run_of({f}));
  const auto suite = p->doc.child("testsuites").child("testsuite");
  const auto tc = case_named(suite, "c");
  CHECK_FALSE(tc.child("failure"));
  REQUIRE(tc.child("error"));
  CHECK(std::string(tc.child("error").attribute("type").value()) == "not_checked");
  CHECK(std::string(tc.child("error").child_value()).find("needs at least one '='") !=
        std::string::npos);
  CHECK(attr(suite, "errors") == 2);  // (input) and c
  CHECK(attr(suite, "failures") == 0);
}
