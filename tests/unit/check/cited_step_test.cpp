// Steps that cite a claim as an instance (issue 15), end to end through check_source: the
// instance proves the step and is reported; a wrong one is refuted or error E410 at the `by`;
// a cited claim that is not proved proves nothing; the claim's assumptions, instantiated, must
// be the step's; `by NAME` alone matches or falls back to the ordinary check.
#include <catch2/catch.hpp>

#include "check/run_source.h"

#include <algorithm>

#include "check/check_file.h"

using namespace dc;
using check::Verdict;

namespace {

const std::string kCompose =
    "quaternion g, h, q1, q2, q3\nvector p\ndef R(a) = matrix_of(vec(a*pure(p)*inv(a)), p)\n"
    "claim compose:\n  R(g*h) = R(g)*R(h)\nend\n";

const check::StepResult& step(const check::FileResult& r, std::size_t block, std::size_t k) {
  REQUIRE(r.blocks.size() > block);
  REQUIRE(r.blocks[block].steps.size() > k);
  return r.blocks[block].steps[k];
}

bool has_code(const check::FileResult& r, diag::Code c) {
  return std::any_of(r.diagnostics.begin(), r.diagnostics.end(),
                     [&](const diag::Diagnostic& d) { return d.code == c; });
}

}  // namespace

TEST_CASE("a chain of instances of a claim is proved and names the instance", "[check][instance]") {
  const auto r = test::run(
      kCompose +
      "derivation three:\n    R(q1*q2*q3)\n  = R(q1)*R(q2*q3) by compose[g := q1, h := q2*q3]\n"
      "  = R(q1)*R(q2)*R(q3) by compose[g := q2, h := q3]\nend\n");
  CHECK(r.diagnostics.empty());
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& s = step(r, 1, k);
    CHECK(s.verdict() == Verdict::proved);
    CHECK(s.cross_check.agrees);
    CHECK(std::find(s.used.begin(), s.used.end(), "compose") != s.used.end());
  }
  CHECK(step(r, 1, 0).instance == "compose[g := q1, h := q2*q3]");
  CHECK(r.blocks[1].met);
}

TEST_CASE(
    "a true step that is not the cited instance is error E410 at the by, showing the instance",
    "[check][instance]") {
  // true (compose twice), but not one use of it
  const auto r = test::run(
      kCompose +
      "derivation d:\n    R(q1*q2)*R(q3)\n  = R(q1)*R(q2*q3) by compose[g := q1, h := q2]\nend\n");
  const auto& s = step(r, 1, 0);
  CHECK(s.verdict() == Verdict::unknown);
  CHECK(has_code(r, diag::Code::instance_mismatch));
  CHECK(s.instance_error.find("R(q1*q2) = R(q1)*R(q2)") != std::string::npos);
  CHECK(r.bad_input);
}

TEST_CASE("the instance a message shows has the parentheses it needs, and no others",
          "[check][instance]") {
  // h := q2*q3 inside g*h needs them; numbers and names do not
  const auto r =
      test::run(kCompose +
                "derivation d:\n    R(q1*q2*q3)\n  = R(q1*q2)*R(q3) by compose[g := q1, h := "
                "q2*q3]\nend\n"
                "real t, x, y\nclaim sq:\n  (x - y)^2 = x^2 - 2*x*y + y^2\nend\n"
                "derivation e:\n    (t - 1)^2\n  = t^2 - 2*t + 1 by sq[x := t, y := 1]\nend\n"
                "derivation f:\n    (t - (x + 1))^2\n  = t^2 by sq[x := t, y := x + 1]\nend\n");
  CHECK(step(r, 1, 0).instance_error.find("R(q1*(q2*q3)) = R(q1)*R(q2*q3)") != std::string::npos);
  CHECK(step(r, 3, 0).instance_error.find("(t - 1)^2 = t^2 - 2*t*1 + 1^2") != std::string::npos);
  const std::string f = step(r, 4, 0).hints.empty() ? "" : step(r, 4, 0).hints[0];
  CHECK(f.find("(t - (x + 1))^2 = t^2 - 2*t*(x + 1) + (x + 1)^2") != std::string::npos);
}

TEST_CASE("a false step citing an instance is refuted with a counterexample", "[check][instance]") {
  const auto r = test::run(kCompose +
                           "derivation d:\n  expect refuted\n    R(q1*q2)\n  = R(q2)*R(q1) by "
                           "compose[g := q1, h := q2]\nend\n");
  const auto& s = step(r, 1, 0);
  CHECK(s.verdict() == Verdict::refuted);
  REQUIRE(s.counterexample);
  CHECK(s.cross_check.agrees);
  CHECK(r.blocks[1].met);
}

TEST_CASE("a cited claim that is not proved proves nothing", "[check][instance]") {
  const auto r = test::run(
      "quaternion g, h, q1, q2\nclaim wrong:\n  expect refuted\n  g*h = h*g\nend\n"
      "derivation d:\n    q1*q2\n  = q2*q1 by wrong[g := q1, h := q2]\nend\n");
  const auto& s = step(r, 1, 0);
  CHECK(s.verdict() == Verdict::unknown);
  CHECK(s.message.find("not proved") != std::string::npos);
  CHECK_FALSE(r.blocks[1].met);
}

TEST_CASE("the claim's assumptions, instantiated, must be assumptions of the step",
          "[check][instance]") {
  const std::string claim =
      "quaternion g, q1, q2\nclaim inverse:\n  assume u: norm2(g) = 1\n  conj(g) = inv(g)\nend\n";
  const auto good = test::run(claim +
                              "derivation d:\n  assume w: norm2(q1) = 1\n    conj(q1)*q2\n  = "
                              "inv(q1)*q2 by inverse[g := q1]\nend\n");
  const auto& s = step(good, 1, 0);
  CHECK(s.verdict() == Verdict::proved);
  CHECK(s.used == std::vector<std::string>{"w", "inverse"});
  // another assumption, or none: the instance does not apply, and the step is false there
  for (const std::string assume : {"  assume w: norm2(q1) = 2\n", ""}) {
    const auto bad = test::run(claim + "derivation d:\n  expect refuted\n" + assume +
                               "    conj(q1)*q2\n  = inv(q1)*q2 by inverse[g := q1]\nend\n");
    CHECK(step(bad, 1, 0).verdict() == Verdict::refuted);
  }
}

TEST_CASE("by NAME alone matches the claim, or is checked as before", "[check][instance]") {
  const auto r =
      test::run(kCompose + "derivation d:\n    R(q1*q2*q3)\n  = R(q1)*R(q2*q3) by compose\nend\n");
  const auto& s = step(r, 1, 0);
  CHECK(s.verdict() == Verdict::proved);
  CHECK(s.instance == "compose[g := q1, h := q2*q3]");
  // no instance: the ordinary check proves it, and no instance is reported
  const auto o = test::run(
      "vector x, v\nclaim outer:\n  x*x^T = S(x)^2 + |x|^2*I3\nend\nclaim c:\n  2*v*v^T = 2*S(v)^2 "
      "+ 2*|v|^2*I3 by outer\nend\n");
  CHECK(step(o, 1, 0).verdict() == Verdict::proved);
  CHECK(step(o, 1, 0).instance.empty());
}

TEST_CASE("malformed instances are error E220", "[check][instance]") {
  const std::vector<std::string> bad = {
      "derivation e:\n    R(q1*q2)\n  = R(q1)*R(q2) by compose[g := q1, k := q2]\nend\n",  // not a symbol of the claim
      "derivation e:\n    R(q1*q2)\n  = R(q1)*R(q2) by compose[g := q1, g := q2]\nend\n",  // twice
      "derivation e:\n    R(q1*q2)\n  = R(q1)*R(q2) by compose[g := p, h := q2]\nend\n",  // a vector for a quaternion
      "derivation e:\n    R(q1*q2)\n  = R(q1)*R(q2) by d[g := q1, h := q2]\nend\n",  // not a claim
      "claim self:\n  R(q1*q2) = R(q1)*R(q2) by self[g := q1, h := q2]\nend\n",      // a cycle
  };
  for (const auto& b : bad) {
    const auto r = test::run(kCompose + "derivation d:\n    q1\n  = q1\nend\n" + b);
    CHECK(has_code(r, diag::Code::bad_instance));
    CHECK(r.bad_input);
  }
}

// The step's own divisors (here under the scale 1/|q1 q2|^2) and the claim's conditions, renamed,
// can print the same; each condition is listed once.
TEST_CASE("a condition that the step and the cited claim both state is listed once",
          "[check][instance]") {
  const auto r = test::run(kCompose +
                           "claim scaled:\n  1/norm2(q1*q2)*R(q1*q2) = "
                           "1/norm2(q1*q2)*(R(q1)*R(q2)) by compose[g := q1, h := q2]\nend\n");
  const auto& s = step(r, 1, 0);
  REQUIRE(s.verdict() == Verdict::proved);
  // (the scale's own divisor |q1 q2|^2 is listed whole in `nonzero`: an instance's own
  // conditions are not factored, to keep the rule free of polynomial work)
  CHECK(std::count(s.nonzero.begin(), s.nonzero.end(), "|q1|^2 != 0") == 1);
  CHECK(std::count(s.nonzero.begin(), s.nonzero.end(), "|q2|^2 != 0") == 1);
  std::vector<std::string> shown;
  for (const auto& c : s.shown_conditions) shown.push_back(c.text);
  CHECK(shown == std::vector<std::string>{"|q1|^2 != 0", "|q2|^2 != 0"});
}
