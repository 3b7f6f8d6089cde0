// The checker end to end on small sources: verdicts, the conditions proofs record,
// counterexamples inside the domain, limits, unknown, and the Eigen cross-check.
#include <catch2/catch.hpp>

#include "check/check_file.h"
#include "check/exact_zero.h"
#include "diag/render.h"

using namespace dc;
using core::Verdict;

namespace {

check::FileResult run(const std::string& text, std::uint64_t seed = 1) {
  check::CheckOptions o;
  o.seed = seed;
  return check::check_source("t.deriv", text, o);
}

const check::StepResult& first_step(const check::FileResult& r) {
  REQUIRE_FALSE(r.blocks.empty());
  REQUIRE_FALSE(r.blocks[0].steps.empty());
  return r.blocks[0].steps[0];
}

}  // namespace

TEST_CASE("a true identity is proved and cross-checked", "[check]") {
  const auto r = run("vector x, y\nclaim c:\n  cross(x, y) = -cross(y, x)\nend\n");
  const auto& s = first_step(r);
  CHECK(s.verdict == Verdict::proved);
  CHECK(s.cross_check.agrees);
  CHECK(s.cross_check.points >= 1);
  CHECK(r.blocks[0].met);
}

TEST_CASE("a false identity is refuted with an exact counterexample", "[check]") {
  const auto r = run("vector x, y\nclaim c:\n  cross(x, y) = cross(y, x)\nend\n");
  const auto& s = first_step(r);
  REQUIRE(s.verdict == Verdict::refuted);
  REQUIRE(s.counterexample);
  CHECK(s.counterexample->exact);
  CHECK(s.counterexample->lhs != s.counterexample->rhs);
  CHECK(s.cross_check.agrees);  // the twin confirms the difference at that point
  CHECK_FALSE(r.blocks[0].met);
  CHECK_FALSE(s.residual.empty());
}

TEST_CASE("divisions are recorded as non-zero conditions", "[check]") {
  const auto r = run("real a, b\nclaim c:\n  (a^2 - b^2)/(a - b) = a + b\nend\n");
  const auto& s = first_step(r);
  REQUIRE(s.verdict == Verdict::proved);
  REQUIRE(s.nonzero.size() == 1);
  CHECK(s.nonzero[0] == "a - b != 0");
}

TEST_CASE("counterexamples avoid the points where a side is undefined", "[check]") {
  // 1/a = 1/a + a is false everywhere a is defined; a = 0 must never be the witness
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto r = run("real a\nclaim c:\n  1/a = 1/a + a\nend\n", seed);
    const auto& s = first_step(r);
    REQUIRE(s.verdict == Verdict::refuted);
    REQUIRE(s.counterexample->point.size() == 1);
    CHECK(s.counterexample->point[0].value != "0");
  }
}

TEST_CASE("norms at Pythagorean points refute exactly", "[check]") {
  const auto r = run("vector x\nclaim c:\n  |x| = dot(x, [1, 1, 0])\nend\n");
  const auto& s = first_step(r);
  REQUIRE(s.verdict == Verdict::refuted);
  CHECK(s.counterexample->exact);
}

TEST_CASE("what is neither proved nor refuted is unknown, and unknown is not a pass", "[check]") {
  const auto r = run("real x, y\nclaim c:\n  assume s: x^2 + y^2 = 0\n  x = 0 by s\nend\n");
  CHECK(first_step(r).verdict == Verdict::unknown);
  CHECK_FALSE(r.blocks[0].met);
}

TEST_CASE("a huge power hits the size limit, not the memory", "[check][limits]") {
  const auto r = run("real x, y\nclaim c:\n  (x + y)^100000 = x\nend\n");
  CHECK(first_step(r).verdict == Verdict::limit);
  CHECK_FALSE(r.bad_input);
  CHECK(r.internal_errors.empty());
}

TEST_CASE("expect refuted passes exactly when a step is refuted", "[check]") {
  CHECK(run("real a\nclaim c:\n  expect refuted\n  a = a + 1\nend\n").blocks[0].met);
  CHECK_FALSE(run("real a\nclaim c:\n  expect refuted\n  a = a + 0\nend\n").blocks[0].met);
}

TEST_CASE("every step is checked, so one run reports every wrong line", "[check]") {
  const auto r = run("real a\nderivation d:\n    a\n  = a + 1\n  = a + 1\n  = a\nend\n");
  REQUIRE(r.blocks[0].steps.size() == 3);
  CHECK(r.blocks[0].steps[0].verdict == Verdict::refuted);
  CHECK(r.blocks[0].steps[1].verdict == Verdict::proved);
  CHECK(r.blocks[0].steps[2].verdict == Verdict::refuted);
}

TEST_CASE("a scalar meets a quaternion as (s, 0); 0 is the zero of any shape", "[check][sema]") {
  const auto r = run("vector x, z\nclaim a:\n  pure(x)^2 = -|x|^2\nend\nclaim b:\n  cross(x, x) = 0\nend\n");
  REQUIRE(r.blocks.size() == 2);
  CHECK(r.blocks[0].met);
  CHECK(r.blocks[1].met);
}

TEST_CASE("trigonometric values at exact angles decide refutations exactly", "[check]") {
  const auto r = run("real t\nclaim c:\n  sin(2*t) = 2*sin(t)\nend\n");
  const auto& s = first_step(r);
  REQUIRE(s.verdict == Verdict::refuted);
  CHECK(s.counterexample->exact);
}

TEST_CASE("exact zero test for sums of square roots", "[check][exact]") {
  using GiNaC::ex;
  using GiNaC::sqrt;
  CHECK(check::exact_is_zero(sqrt(ex(8)) - 2 * sqrt(ex(2))) == true);
  CHECK(check::exact_is_zero(sqrt(ex(GiNaC::numeric(25, 2))) - sqrt(ex(GiNaC::numeric(11, 2)))) == false);
  CHECK(check::exact_is_zero(sqrt(ex(2)) + sqrt(ex(3)) - sqrt(ex(5))) == false);
  CHECK(check::exact_is_zero(sqrt(ex(6)) - sqrt(ex(2)) * sqrt(ex(3))) == true);
  CHECK_FALSE(check::exact_is_zero(GiNaC::sin(GiNaC::Pi / 5)).has_value());
}

TEST_CASE("the whole pipeline survives random input", "[check][fuzz]") {
  std::uint64_t state = 88172645463325252ULL;
  const char* pieces[] = {"real a, b\n", "vector x, y\n", "quaternion q\n", "claim c:\n", "end\n", "  ", "a", "b", "x",
                          "y", "q", "=", "+", "-", "*", "/", "^", "2", "-1", "^T", "(", ")", "[", "]", ",", "|",
                          "dot(", "cross(", "S(", "pure(", "conj(", "inv(", "N(", "sqrt(", "0", "1/2", "\n"};
  for (int round = 0; round < 150; ++round) {
    std::string text = "real a, b\nvector x, y\nquaternion q\nclaim c:\n  ";
    for (int i = 0; i < 12; ++i) {
      state ^= state << 13, state ^= state >> 7, state ^= state << 17;
      text += pieces[state % (sizeof pieces / sizeof *pieces)];
    }
    text += "\nend\n";
    const auto r = run(text);
    INFO(text);
    CHECK(r.internal_errors.empty());
    for (const auto& b : r.blocks)
      if (!b.well_typed) CHECK(r.bad_input);
  }
}
