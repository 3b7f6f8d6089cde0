// The twin's guard: exit 70 (an internal error in the result) exactly when the twin really
// disagrees with the exact verdict. On true claims it must stay silent, also where doubles
// cancel catastrophically or overflow; built with a sabotaged twin (DERIVCHECK_SABOTAGE_TWIN:
// a sign flipped in Eigen's cross product) or without the twin's error bound
// (DERIVCHECK_SABOTAGE_NO_TWIN_BOUND), these same tests must fail: tests/unit/twin/CMakeLists.txt
// builds both and a CTest requires that they do.
#include <catch2/catch.hpp>

#include "support/corpus_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "check/check_file.h"

using dc::check::Verdict;

namespace {

dc::check::FileResult run(const std::string& text, std::uint64_t seed = 1) {
  dc::check::CheckOptions o;
  o.seed = seed;
  return dc::check::check_source("t.deriv", text, o);
}

const dc::check::StepResult& only_step(const dc::check::FileResult& r) {
  REQUIRE(r.blocks.size() == 1);
  REQUIRE(r.blocks[0].steps.size() == 1);
  return r.blocks[0].steps[0];
}

}  // namespace

TEST_CASE("the twin agrees with every verdict of the corpus", "[twin-guard]") {
  const std::vector<std::string> files = dc::test::corpus_files();
  REQUIRE(files.size() >= 3);
  for (const auto& path : files) {
    INFO(path);
    const auto r = dc::check::check_file(path, dc::check::CheckOptions{});
    for (const auto& e : r.internal_errors) UNSCOPED_INFO(e);
    CHECK(r.internal_errors.empty());
  }
}

TEST_CASE("catastrophic cancellation in doubles is no disagreement", "[twin-guard]") {
  // issue 10, section 3: proved exactly, and the doubles lose every digit of q0^2 + |v|^2
  const auto r =
      run("real q0\nvector v\nclaim c:\n  norm2((10^9 + q0, v)) - 10^18 - 2*10^9*q0 = q0^2 + "
          "dot(v, v)\nend\n");
  const auto& s = only_step(r);
  CHECK(s.verdict() == Verdict::proved);
  for (const auto& e : r.internal_errors) UNSCOPED_INFO(e);
  CHECK(r.internal_errors.empty());
  CHECK(s.cross_check.points > 0);
}

TEST_CASE("a refutation with cos of a large argument is confirmed, not an alarm", "[twin-guard]") {
  const auto r = run("real t\nclaim c:\n  expect refuted\n  cos(10^12 + t) = cos(t)\nend\n");
  const auto& s = only_step(r);
  CHECK(s.verdict() == Verdict::refuted);
  for (const auto& e : r.internal_errors) UNSCOPED_INFO(e);
  CHECK(r.internal_errors.empty());
}
