// Checks a report written by the derivcheck binary, for the CLI test:
//   report_probe json FILE SCHEMA   validates FILE against SCHEMA
//   report_probe junit FILE         parses FILE as JUnit XML and checks its counts
// and prints the counts the test compares ("files=2 blocks=6 met=3", "tests=6 failures=1
// errors=2"). Exit 0 if the report is valid, 1 with a reason otherwise.
#include <iostream>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include "support/json_schema.h"
#include "support/temp_dir.h"
#include "support/xml_chars.h"

namespace {

int probe_json(const std::string& file, const std::string& schema_file) {
  const auto doc = nlohmann::json::parse(dc::test::read_file(file));
  const dc::test::SchemaValidator schema(nlohmann::json::parse(dc::test::read_file(schema_file)));
  const auto errors = schema.errors(doc);
  for (const auto& e : errors) std::cerr << file << ": " << e << "\n";
  if (!errors.empty()) return 1;
  std::size_t blocks = 0, met = 0;
  for (const auto& f : doc["files"])
    for (const auto& b : f["blocks"]) ++blocks, met += b["met"].get<bool>();
  std::cout << "files=" << doc["files"].size() << " blocks=" << blocks << " met=" << met << "\n";
  return 0;
}

int probe_junit(const std::string& file) {
  const std::string text = dc::test::read_file(file);
  if (const auto problem = dc::test::xml_char_problem(text); !problem.empty()) {
    std::cerr << file << ": not XML 1.0: " << problem << "\n";
    return 1;
  }
  pugi::xml_document doc;
  if (const auto r = doc.load_string(text.c_str()); !r) {
    std::cerr << file << ": " << r.description() << " at offset " << r.offset << "\n";
    return 1;
  }
  const auto root = doc.child("testsuites");
  if (!root) {
    std::cerr << file << ": no <testsuites>\n";
    return 1;
  }
  unsigned tests = 0, failures = 0, errors = 0;
  for (auto suite : root.children("testsuite")) {
    unsigned t = 0, f = 0, e = 0;
    for (auto tc : suite.children("testcase"))
      ++t, f += !!tc.child("failure"), e += !!tc.child("error");
    if (suite.attribute("tests").as_uint() != t || suite.attribute("failures").as_uint() != f ||
        suite.attribute("errors").as_uint() != e) {
      std::cerr << file << ": the counts of testsuite " << suite.attribute("name").value()
                << " are wrong\n";
      return 1;
    }
    tests += t, failures += f, errors += e;
  }
  if (root.attribute("tests").as_uint() != tests ||
      root.attribute("failures").as_uint() != failures ||
      root.attribute("errors").as_uint() != errors) {
    std::cerr << file << ": the counts of testsuites are wrong\n";
    return 1;
  }
  std::cout << "tests=" << tests << " failures=" << failures << " errors=" << errors << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string kind = argc > 1 ? argv[1] : "";
    if (kind == "json" && argc == 4) return probe_json(argv[2], argv[3]);
    if (kind == "junit" && argc == 3) return probe_junit(argv[2]);
    std::cerr << "usage: report_probe json FILE SCHEMA | report_probe junit FILE\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "report_probe: " << e.what() << "\n";
    return 1;
  }
}
