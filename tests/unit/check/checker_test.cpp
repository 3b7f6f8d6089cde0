// The checker end to end on small sources: verdicts, the conditions proofs record,
// counterexamples inside the domain, limits, unknown, and the Eigen cross-check.
#include <catch2/catch.hpp>

#include "check/run_source.h"

#include <map>
#include <sstream>

#include "check/check_file.h"
#include "check/exact_zero.h"
#include "diag/render.h"

using namespace dc;
using check::Verdict;

using test::first_step;
using test::run;

TEST_CASE("a true identity is proved and cross-checked", "[check]") {
  const auto r = run("vector x, y\nclaim c:\n  cross(x, y) = -cross(y, x)\nend\n");
  const auto& s = first_step(r);
  CHECK(s.verdict() == Verdict::proved);
  CHECK(s.cross_check.agrees);
  CHECK(s.cross_check.points >= 1);
  CHECK(r.blocks[0].met);
}

TEST_CASE("a false identity is refuted with an exact counterexample", "[check]") {
  const auto r = run("vector x, y\nclaim c:\n  cross(x, y) = cross(y, x)\nend\n");
  const auto& s = first_step(r);
  REQUIRE(s.verdict() == Verdict::refuted);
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
  REQUIRE(s.verdict() == Verdict::proved);
  REQUIRE(s.nonzero.size() == 1);
  CHECK(s.nonzero[0] == "a - b != 0");
}

TEST_CASE("counterexamples avoid the points where a side is undefined", "[check]") {
  // 1/a = 1/a + a is false everywhere a is defined; a = 0 must never be the witness
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto r = run("real a\nclaim c:\n  1/a = 1/a + a\nend\n", seed);
    const auto& s = first_step(r);
    REQUIRE(s.verdict() == Verdict::refuted);
    REQUIRE(s.counterexample->point.size() == 1);
    CHECK(s.counterexample->point[0].value != "0");
  }
}

TEST_CASE("norms at Pythagorean points refute exactly", "[check]") {
  const auto r = run("vector x\nclaim c:\n  |x| = dot(x, [1, 1, 0])\nend\n");
  const auto& s = first_step(r);
  REQUIRE(s.verdict() == Verdict::refuted);
  CHECK(s.counterexample->exact);
}

TEST_CASE("what is neither proved nor refuted is unknown, and unknown is not a pass", "[check]") {
  // true for t in [0, pi], but there is no rule for acos of cos; the triangle inequality,
  // x^2 + y^2 = 0 => x = 0 and sqrt(x y) <= (x + y)/2, the examples before, are proved now
  const auto r =
      run("real t\nclaim c:\n  assume lo: 0 <= t\n  assume hi: t <= pi\n  acos(cos(t)) = t by lo, "
          "hi\nend\n");
  CHECK(first_step(r).verdict() == Verdict::unknown);
  CHECK_FALSE(r.blocks[0].met);
}

TEST_CASE("a huge power hits the size limit, not the memory", "[check][limits]") {
  const auto r = run("real x, y\nclaim c:\n  (x + y)^100000 = x\nend\n");
  CHECK(first_step(r).verdict() == Verdict::limit);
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
  CHECK(r.blocks[0].steps[0].verdict() == Verdict::refuted);
  CHECK(r.blocks[0].steps[1].verdict() == Verdict::proved);
  CHECK(r.blocks[0].steps[2].verdict() == Verdict::refuted);
}

TEST_CASE("a scalar meets a quaternion as (s, 0), 0 is the zero of any shape", "[check][sema]") {
  const auto r =
      run("vector x, z\nclaim a:\n  pure(x)^2 = -|x|^2\nend\nclaim b:\n  cross(x, x) = 0\nend\n");
  REQUIRE(r.blocks.size() == 2);
  CHECK(r.blocks[0].met);
  CHECK(r.blocks[1].met);
}

TEST_CASE("trigonometric values at exact angles decide refutations exactly", "[check]") {
  const auto r = run("real t\nclaim c:\n  sin(2*t) = 2*sin(t)\nend\n");
  const auto& s = first_step(r);
  REQUIRE(s.verdict() == Verdict::refuted);
  CHECK(s.counterexample->exact);
}

TEST_CASE("exact zero test for sums of square roots", "[check][exact]") {
  using GiNaC::ex;
  using GiNaC::sqrt;
  CHECK(check::exact_is_zero(sqrt(ex(8)) - 2 * sqrt(ex(2))) == true);
  CHECK(check::exact_is_zero(sqrt(ex(GiNaC::numeric(25, 2))) - sqrt(ex(GiNaC::numeric(11, 2)))) ==
        false);
  CHECK(check::exact_is_zero(sqrt(ex(2)) + sqrt(ex(3)) - sqrt(ex(5))) == false);
  CHECK(check::exact_is_zero(sqrt(ex(6)) - sqrt(ex(2)) * sqrt(ex(3))) == true);
  CHECK_FALSE(check::exact_is_zero(GiNaC::sin(GiNaC::Pi / 5)).has_value());
}

TEST_CASE("exact zero test for polynomials in pi and sums of exponentials of rationals",
          "[check][exact]") {
  using GiNaC::ex;
  using GiNaC::Pi;
  using GiNaC::sqrt;
  const ex third(GiNaC::numeric(1, 3));
  CHECK(check::exact_is_zero(2 * Pi / 3 - 4 * Pi / 3) == false);
  CHECK(check::exact_is_zero(Pi * third - Pi / 3) == true);
  CHECK(check::exact_is_zero(Pi * Pi - Pi) == false);  // pi is not a root of x^2 - x
  CHECK(check::exact_is_zero(Pi * sqrt(ex(8)) - 2 * sqrt(ex(2)) * Pi) == true);
  CHECK(check::exact_is_zero(Pi - 3) == false);  // pi is not rational
  CHECK_FALSE(check::exact_is_zero(1 / Pi - 1).has_value());
  CHECK(check::exact_is_zero(GiNaC::exp(ex(1)) - 1) == false);
  CHECK(check::exact_is_zero(2 * GiNaC::exp(ex(1)) - GiNaC::exp(ex(1)) * sqrt(ex(4))) == true);
  CHECK(check::exact_is_zero(GiNaC::exp(ex(2)) - GiNaC::exp(ex(1)) * GiNaC::exp(ex(1))) == true);
  CHECK_FALSE(
      check::exact_is_zero(GiNaC::exp(ex(1)) - Pi).has_value());  // e and pi together: not known
}

TEST_CASE("the whole pipeline survives random input", "[check][fuzz]") {
  std::uint64_t state = 88172645463325252ULL;
  const char* pieces[] = {"real a, b\n",
                          "vector x, y\n",
                          "quaternion q\n",
                          "claim c:\n",
                          "end\n",
                          "  ",
                          "a",
                          "b",
                          "x",
                          "y",
                          "q",
                          "=",
                          "+",
                          "-",
                          "*",
                          "/",
                          "^",
                          "2",
                          "-1",
                          "^T",
                          "(",
                          ")",
                          "[",
                          "]",
                          ",",
                          "|",
                          "dot(",
                          "cross(",
                          "S(",
                          "pure(",
                          "conj(",
                          "inv(",
                          "N(",
                          "sqrt(",
                          "0",
                          "1/2",
                          "\n"};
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

TEST_CASE("only the last line of the slide-20 derivation needs |q| = 1", "[check][premises]") {
  const auto r = run(R"(real q0, q1, q2, q3
vector v = [q1, q2, q3]
vector p, x
quaternion q = (q0, v)
assume unit: norm2(q) = 1
claim outer:
  x*x^T = S(x)^2 + |x|^2*I3
end
derivation qpq:
    q*pure(p)*conj(q)
  = (q0, v)*(0, p)*(q0, -v)
  = (0, (q0^2*I3 + 2*q0*S(v) + v*v^T + S(v)^2)*p)
  = (0, (I3 + 2*q0*S(v) + 2*S(v)^2)*p) by unit, outer
end
)");
  REQUIRE(r.blocks.size() == 2);
  const auto& steps = r.blocks[1].steps;
  REQUIRE(steps.size() == 3);
  for (const auto& s : steps) CHECK(s.verdict() == Verdict::proved);
  CHECK(steps[0].used.empty());
  CHECK(steps[1].used.empty());
  CHECK(steps[2].used == std::vector<std::string>{"unit"});
  CHECK_FALSE(steps[2].certificate.empty());
}

TEST_CASE("a step that needs an uncited assumption warns, and fails with --strict",
          "[check][premises]") {
  const std::string src =
      "vector n\nclaim c:\n  assume unit: norm2(n) = 1\n  pure(n)*pure(n) = -1\nend\n";
  const auto r = run(src);
  REQUIRE(r.blocks.size() == 1);
  CHECK(r.blocks[0].met);
  CHECK(r.blocks[0].steps[0].uncited == std::vector<std::string>{"unit"});
  bool warned = false;
  for (const auto& d : r.diagnostics) warned = warned || d.code == diag::Code::uncited_assumption;
  CHECK(warned);
  check::CheckOptions strict;
  strict.strict = true;
  CHECK_FALSE(check::check_source("t.deriv", src, strict).blocks[0].met);
}

TEST_CASE("a twin under assumptions is refuted at a point that satisfies them",
          "[check][premises]") {
  // unit x, unit z, x orthogonal to z: the counterexample must be an orthonormal pair
  const auto r = run(R"(vector x, z
claim c:
  assume ux: norm2(x) = 1
  assume uz: norm2(z) = 1
  assume perpendicular: dot(x, z) = 0
  pure(x)*pure(z) = pure(z)*pure(x) by ux, uz, perpendicular
end
)");
  const auto& s = first_step(r);
  REQUIRE(s.verdict() == Verdict::refuted);
  REQUIRE(s.counterexample);
  CHECK(s.counterexample->exact);
  // re-check the point independently: parse [a, b, c] values and test the assumptions exactly
  std::map<std::string, std::vector<GiNaC::ex>> vecs;
  for (const auto& a : s.counterexample->point) {
    std::string v = a.value.substr(1, a.value.size() - 2);
    std::vector<GiNaC::ex> comps;
    std::stringstream ss(v);
    std::string part;
    GiNaC::parser reader;
    while (std::getline(ss, part, ',')) comps.push_back(reader(part));
    vecs[a.name] = comps;
  }
  REQUIRE(vecs.count("x"));
  REQUIRE(vecs.count("z"));
  const auto& x = vecs["x"];
  const auto& z = vecs["z"];
  CHECK(GiNaC::expand(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] - 1).is_zero());
  CHECK(GiNaC::expand(z[0] * z[0] + z[1] * z[1] + z[2] * z[2] - 1).is_zero());
  CHECK(GiNaC::expand(x[0] * z[0] + x[1] * z[1] + x[2] * z[2]).is_zero());
}

TEST_CASE("a failing step says which condition would make it hold", "[check][premises]") {
  const auto r =
      run("quaternion q\nvector p\nclaim c:\n  q*pure(p)*conj(q) = q*pure(p)*inv(q)\nend\n");
  const auto& s = first_step(r);
  REQUIRE(s.verdict() == Verdict::refuted);
  REQUIRE(s.hints.size() == 1);
  CHECK(s.hints[0] == "refuted in general; holds if |q| = 1");
}

TEST_CASE("trigonometric identities are decided through base angles", "[check][trig]") {
  CHECK(first_step(run("real t\nclaim c:\n  cos(t) = 1 - 2*sin(t/2)^2\nend\n")).verdict() ==
        Verdict::proved);
  CHECK(first_step(run("real t\nclaim c:\n  cos(t) = 1 - 2*cos(t/2)^2\nend\n")).verdict() ==
        Verdict::refuted);
  CHECK(first_step(run("real t\nclaim c:\n  sin(t)^2 + cos(t)^2 = 1\nend\n")).verdict() ==
        Verdict::proved);
  CHECK(first_step(run("real a, b\nclaim c:\n  sin(a + b) = sin(a)*cos(b) + cos(a)*sin(b)\nend\n"))
            .verdict() == Verdict::proved);
}

TEST_CASE("roots: sqrt(lam^2) = lam is refuted, and proved under lam >= 0", "[check][roots]") {
  CHECK(first_step(run("real lam\nclaim c:\n  sqrt(lam^2) = lam\nend\n")).verdict() ==
        Verdict::refuted);
  CHECK(first_step(
            run("real lam\nclaim c:\n  assume pos: lam >= 0\n  sqrt(lam^2) = lam by pos\nend\n"))
            .verdict() == Verdict::proved);
  CHECK(first_step(run("vector x\nclaim c:\n  |N(x)| = 1\nend\n")).verdict() == Verdict::proved);
}

TEST_CASE("regression: an assumption written with |q| (a root) is usable and samplable",
          "[check][premises][regression]") {
  // used to stop with exit 70: GiNaC's degree() threw on the root while sampling points
  const auto r = run(
      "real q0, q1, q2, q3\nvector v = [q1, q2, q3]\nquaternion q = (q0, v)\nassume unit: |q| = 1\n"
      "claim c:\n  q0^2 + dot(v, v) = 1 by unit\nend\n"
      "claim d:\n  expect refuted\n  q0^2 - dot(v, v) = 1 by unit\nend\n");
  REQUIRE(r.blocks.size() == 2);
  CHECK(r.internal_errors.empty());
  CHECK(r.blocks[0].met);
  CHECK(r.blocks[1].met);
}

TEST_CASE("the code of an evaluation error follows its kind, never the wording of its message",
          "[checker][diagnostics]") {
  auto error_code = [](const std::string& source) {
    const auto r = run(source);
    for (const auto& d : r.diagnostics)
      if (d.severity == diag::Severity::error) return d.code;
    return diag::Code::none;
  };
  // a root of a negative number is E304 (it was once E301, "division by zero")
  CHECK(error_code("real a\nclaim c:\n  sqrt(a - a - 1) = a\nend\n") == diag::Code::negative_root);
  CHECK(error_code("real a\nclaim c:\n  a/(a - a) = a\nend\n") == diag::Code::division_by_zero);
  CHECK(error_code("vector p, x\nclaim c:\n  matrix_of(p + x, p) = I3\nend\n") ==
        diag::Code::not_linear);
}
