// Issue 10, section 0 (numeric parts) and section 4: a numeric difference is a refutation only
// when certified; a counterexample satisfies its premises exactly or certified; a twin point
// that is not finite is not agreement; |x| = c, norm(x) = c, sqrt(dot(x, x)) = c and
// norm2(x) = c^2 give the samplers the same points.
#include <catch2/catch.hpp>

#include "check/run_source.h"

#include "check/certified_sign.h"
#include "check/check_file.h"
#include "check/premise_shape.h"

using namespace dc;
using check::Verdict;
using GiNaC::ex;

using test::first_step;
using test::run;

TEST_CASE("certified signs: exact, by balls, or undecided", "[numeric-soundness]") {
  using check::Sign;
  CHECK(check::certified_sign(GiNaC::numeric(1, 3)).sign == Sign::positive);
  CHECK(check::certified_sign(GiNaC::numeric(1, 3)).exact);
  CHECK(check::certified_sign(GiNaC::sqrt(ex(2)) + GiNaC::sqrt(ex(8)) - 3 * GiNaC::sqrt(ex(2)))
            .sign == Sign::zero);
  const auto near =
      check::certified_sign(GiNaC::numeric("1000000000000000") -
                            GiNaC::sqrt(ex(GiNaC::numeric("1000000000000000000000000000001"))));
  CHECK(near.sign == Sign::negative);  // -5e-16: not zero, whatever an absolute threshold says
  CHECK(check::certified_sign(GiNaC::sin(ex(1)) - GiNaC::numeric(841, 1000)).sign ==
        Sign::positive);
  const ex identity = GiNaC::pow(10, 80) * GiNaC::pow(GiNaC::sin(ex(1)), 2) -
                      GiNaC::pow(10, 80) * (1 - GiNaC::cos(ex(2))) / 2;
  CHECK(check::certified_sign(identity).sign == Sign::undecided);
}

TEST_CASE("a true identity is never refuted numerically", "[numeric-soundness]") {
  // issue 10: refuted (numerically) by an absolute threshold of 1e-15 at 60 digits
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto r = run("claim c:\n  10^80*sin(1)^2 = 10^80*(1 - cos(2))/2\nend\n", seed);
    CHECK(first_step(r).verdict() != Verdict::refuted);
    CHECK(r.internal_errors.empty());
  }
  // and its expect-refuted twin does not pass
  const auto twin =
      run("claim c:\n  expect refuted\n  10^80*sin(1)^2 = 10^80*(1 - cos(2))/2\nend\n");
  CHECK_FALSE(twin.blocks[0].met);
}

TEST_CASE("a certified numeric difference still refutes", "[numeric-soundness]") {
  const auto r =
      run("claim c:\n  expect refuted\n  10^80*sin(1)^2 = 10^80*(1 - cos(2))/2 + 1\nend\n");
  CHECK(first_step(r).verdict() == Verdict::refuted);
  CHECK(r.blocks[0].met);
}

TEST_CASE("a counterexample satisfies its premises beyond rounding", "[numeric-soundness]") {
  // x = 2 violates x >= 2 + sqrt(10^30 + 1) - 10^15 by 5e-16
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto r =
        run("real x\nclaim c:\n  assume h: x >= 2 + sqrt(10^30 + 1) - 10^15\n  x = 5 by h\nend\n",
            seed);
    const auto& s = first_step(r);
    if (!s.counterexample) continue;
    REQUIRE(s.counterexample->point.size() == 1);
    CHECK(s.counterexample->point[0].value != "2");
  }
}

TEST_CASE("overflowing doubles are not agreement: raised precision decides",
          "[numeric-soundness]") {
  const auto r = run("real t\nclaim c:\n  10^400*sin(t)^2 = 10^400*(1 - cos(t)^2)\nend\n");
  const auto& s = first_step(r);
  REQUIRE(s.verdict() == Verdict::proved);
  CHECK(s.cross_check.agrees);
  CHECK(s.cross_check.points > 0);
  CHECK(s.cross_check.raised == s.cross_check.points);  // every double overflowed
  CHECK(r.internal_errors.empty());
}

TEST_CASE("solving forms: a root or an absolute value equal to a constant", "[numeric-soundness]") {
  const GiNaC::symbol x("x"), y("y"), z("z");
  const ex s = x * x + y * y + z * z;
  CHECK((check::solving_form(GiNaC::sqrt(s) - 1) - (s - 1)).expand().is_zero());
  CHECK((check::solving_form(2 - GiNaC::sqrt(s)) - (s - 4)).expand().is_zero());
  CHECK((check::solving_form(3 * GiNaC::sqrt(s) - 6) - (s - 4)).expand().is_zero());
  CHECK((check::solving_form(GiNaC::abs(x) - 3) - (x * x - 9)).expand().is_zero());
  CHECK(check::solving_form(GiNaC::sqrt(s) + 1)
            .is_equal(GiNaC::sqrt(s) + 1));  // no real point: as it is
  CHECK(check::solving_form(GiNaC::sqrt(s) - x).is_equal(GiNaC::sqrt(s) - x));  // not a constant
}

TEST_CASE("every spelling of a unit vector refutes at every seed", "[numeric-soundness]") {
  for (const std::string premise :
       {"|y| = 1", "norm(y) = 1", "sqrt(dot(y, y)) = 1", "norm2(y) = 1"}) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      INFO(premise << ", seed " << seed);
      const auto r =
          run("real b\nvector y\nassume uy: " + premise + "\nclaim c:\n  b = 0 by uy\nend\n", seed);
      CHECK(first_step(r).verdict() == Verdict::refuted);
    }
  }
}

TEST_CASE("citing |q| = 1 is no internal error", "[numeric-soundness]") {
  // docs/expand.md used to note: exit 70 with power::degree(): undefined degree
  const auto r =
      run("real q0, q1, q2, q3\nvector v = [q1, q2, q3]\nvector p\nquaternion q = (q0, v)\nassume "
          "unit: |q| = 1\n"
          "claim c:\n  vec(q*pure(p)*conj(q)) = (I3 + 2*q0*S(v) + 2*S(v)^2)*p by unit\nend\n");
  CHECK(first_step(r).verdict() == Verdict::proved);
  CHECK(r.internal_errors.empty());
}
