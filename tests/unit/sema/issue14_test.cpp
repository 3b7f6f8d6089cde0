// The forms issue 14 added to the language, end to end through check_source: components and
// entries, quaternion literals, inverse matrices, conjunctions, exp/log and the inverse
// trigonometric functions. Each true claim has a false one beside it.
#include <catch2/catch.hpp>

#include "check/run_source.h"

#include <string>

using namespace dc;
using check::Verdict;
using test::first_step;
using test::run;

namespace {

bool has_code(const check::FileResult& r, const std::string& code) {
  for (const auto& d : r.rendered_diagnostics)
    if (d.find("[" + code + "]") != std::string::npos) return true;
  return false;
}

Verdict verdict(const std::string& text) { return first_step(run(text)).verdict(); }

}  // namespace

TEST_CASE("components and entries are the values' components", "[issue14]") {
  CHECK(verdict("vector x, y\nclaim c:\n  cross(x, y)[3] = x[1]*y[2] - x[2]*y[1]\nend\n") ==
        Verdict::proved);
  CHECK(verdict("vector x, y\nclaim c:\n  cross(x, y)[3] = x[2]*y[1] - x[1]*y[2]\nend\n") ==
        Verdict::refuted);
  CHECK(verdict("vector x\nclaim c:\n  S(x)[1, 3] = x[2]\nend\n") == Verdict::proved);
  CHECK(verdict("vector x\nclaim c:\n  S(x)[3, 1] = x[2]\nend\n") == Verdict::refuted);
  CHECK(verdict("vector x\nclaim c:\n  (x^T)[2] = x[2]\nend\n") == Verdict::proved);
}

TEST_CASE("q[0] is the scalar part and quat(w, x, y, z) a quaternion literal", "[issue14]") {
  CHECK(verdict("real a, b, c, d\nclaim l:\n  quat(a, b, c, d)[0] = a\nend\n") == Verdict::proved);
  CHECK(verdict("real a, b, c, d\nclaim l:\n  quat(a, b, c, d)[1] = a\nend\n") == Verdict::refuted);
  CHECK(verdict("real a, b, c, d\nclaim l:\n  vec(quat(a, b, c, d)) = [b, c, d]\nend\n") ==
        Verdict::proved);
  CHECK(verdict("quaternion g\nclaim l:\n  g[3] = g3\nend\n") == Verdict::proved);
  CHECK(verdict("quaternion g\nclaim l:\n  g[3] = g2\nend\n") == Verdict::refuted);
}

TEST_CASE("indices out of range and non-constant indices are errors at the index", "[issue14]") {
  const auto r = run("vector x\nclaim c:\n  x[0] = 0\nend\n");
  CHECK(has_code(r, "E214"));
  CHECK(r.rendered_diagnostics.at(0).find("t.deriv:3:5:") != std::string::npos);
  CHECK(has_code(run("quaternion g\nclaim c:\n  g[4] = 0\nend\n"), "E214"));
  CHECK(has_code(run("vector x\nclaim c:\n  (x*x^T)[1, 4] = 0\nend\n"), "E214"));
  CHECK(has_code(run("real i\nvector x\nclaim c:\n  x[i] = 0\nend\n"), "E215"));
  CHECK_FALSE(has_code(run("vector x\nclaim c:\n  x[3] = x[3]\nend\n"), "E214"));
}

TEST_CASE("inv(M) and M^-1: proved where det M != 0", "[issue14]") {
  const auto r = run("vector a\nclaim c:\n  inv(I3 - S(a))*(I3 - S(a)) = I3\nend\n");
  const auto& s = first_step(r);
  CHECK(s.verdict() == Verdict::proved);
  // the condition det(I3 - S(a)) != 0, in the user's terms, is 1 + |a|^2 != 0: it never fails
  REQUIRE(s.discharged.size() == 1);
  CHECK(s.discharged[0] == "det(I3 - S(a)) != 0 (never fails: |a|^2 + 1)");
  CHECK(verdict("vector a\nclaim c:\n  (I3 - S(a))^-1 = inv(I3 - S(a))\nend\n") == Verdict::proved);
  CHECK(verdict("vector a\nclaim c:\n  (I3 - S(a))^-2 = inv(I3 - S(a))*inv(I3 - S(a))\nend\n") ==
        Verdict::proved);
  CHECK(verdict("vector a\nclaim c:\n  (I3 - S(a))^-1 = I3 + S(a)\nend\n") == Verdict::refuted);
  CHECK(has_code(run("vector a\nclaim c:\n  inv(a*a^T) = I3\nend\n"),
                 "E301"));  // det is identically 0
  CHECK(has_code(run("vector a\nclaim c:\n  inv(a^T) = a\nend\n"), "E204"));
}

TEST_CASE("an inverse's condition is shown as det(M) != 0, with M as written", "[issue14]") {
  const auto r = run("real s\nclaim c:\n  inv(s*I3)*(s*I3) = I3\nend\n");
  const auto& s = first_step(r);
  CHECK(s.verdict() == Verdict::proved);
  REQUIRE(s.shown_conditions.size() == 1);
  CHECK(s.shown_conditions[0].text == "det(s*I3) != 0");
  CHECK(s.nonzero == std::vector<std::string>{"s != 0"});  // the exact list: the core's
  // two inverses, each its own label; the factors of both determinants are covered by them
  const auto two =
      run("real s, t\nvector a\nclaim c:\n  inv(s*I3)*inv(t*I3 + S(a)) = "
          "inv((t*I3 + S(a))*(s*I3))\nend\n");
  const auto& st = first_step(two);
  CHECK(st.verdict() == Verdict::proved);
  REQUIRE(st.shown_conditions.size() == 2);
  CHECK(st.shown_conditions[0].text == "det(s*I3) != 0");
  CHECK(st.shown_conditions[1].text == "det(t*I3 + S(a)) != 0");
}

TEST_CASE("a step's result carries its relation, as written", "[issue14]") {
  CHECK(first_step(run("real x\nclaim c:\n  x^2 >= 0\nend\n")).relation == ">=");
  CHECK(first_step(run("real x\nclaim c:\n  x^2 + 1 > 0\nend\n")).relation == ">");
  CHECK(first_step(run("real x\nclaim c:\n  x = x\nend\n")).relation == "=");
}

TEST_CASE("a conjunction's equations are steps with their own verdicts", "[issue14]") {
  const auto r =
      run("vector x, y\nclaim c:\n  cross(x, y) = -cross(y, x) and dot(x, y) = -dot(y, x)\nend\n");
  REQUIRE(r.blocks.size() == 1);
  REQUIRE(r.blocks[0].steps.size() == 2);
  CHECK(r.blocks[0].steps[0].verdict() == Verdict::proved);
  CHECK(r.blocks[0].steps[1].verdict() == Verdict::refuted);
  CHECK(r.blocks[0].steps[1].index == 2);
  CHECK_FALSE(r.blocks[0].met);
  const auto ok = run(
      "vector x, y\nclaim c:\n  cross(x, y) = -cross(y, x)\n  and dot(x, y) = dot(y, x)\nend\n");
  CHECK(ok.blocks[0].met);
}

TEST_CASE("exp of a quaternion: the closed form, with v != 0 recorded", "[issue14]") {
  const auto r = run("vector u\nclaim e:\n  exp(pure(u)) = (cos(|u|), sin(|u|)*N(u))\nend\n");
  const auto& s = first_step(r);
  CHECK(s.verdict() == Verdict::proved);
  CHECK_FALSE(s.nonzero.empty());
  CHECK(verdict("vector u\nclaim e:\n  exp(pure(u)) = (cos(|u|), sin(|u|)*u)\nend\n") ==
        Verdict::refuted);
  // v identically 0: the limit, no condition
  CHECK(verdict("real w\nclaim e:\n  exp(quat(w, 0, 0, 0)) = exp(w)\nend\n") == Verdict::proved);
  CHECK(verdict("real w\nclaim e:\n  exp(quat(w, 0, 0, 0)) = w\nend\n") == Verdict::refuted);
}

TEST_CASE("acos: cos(acos(c)) = c on [-1, 1], acos(cos(t)) = t is refuted outside [0, pi]",
          "[issue14]") {
  CHECK(verdict("real c\nclaim a:\n  assume lo: -1 <= c\n  assume hi: c <= 1\n  cos(acos(c)) = "
                "c\nend\n") == Verdict::proved);
  const auto r = run("real t\nclaim a:\n  acos(cos(t)) = t\nend\n");
  const auto& s = first_step(r);
  REQUIRE(s.verdict() == Verdict::refuted);
  REQUIRE(s.counterexample);
  CHECK(s.counterexample->exact);
  REQUIRE(s.counterexample->point.size() == 1);
  // a product and quotient of numbers and pi: "4*pi/3", "-pi/3", "7/2", "-3"
  std::string text = s.counterexample->point[0].value;
  double t = 1;
  if (text[0] == '-') t = -1, text.erase(0, 1);
  char op = '*';
  for (std::size_t i = 0;;) {
    const std::size_t j = text.find_first_of("*/", i);
    const std::string factor = text.substr(i, j == std::string::npos ? j : j - i);
    const double x = factor == "pi" ? 3.141592653589793 : std::stod(factor);
    t = op == '*' ? t * x : t / x;
    if (j == std::string::npos) break;
    op = text[j], i = j + 1;
  }
  INFO(s.counterexample->point[0].value);
  CHECK((t < 0 || t > 3.1416));
}

TEST_CASE("atan2 as the angle of (x, y)", "[issue14]") {
  CHECK(verdict("real x, y\nclaim a:\n  tan(atan2(y, x)/2) = y/(x + sqrt(x^2 + y^2))\nend\n") ==
        Verdict::proved);
  CHECK(verdict("real x, y\nclaim a:\n  tan(atan2(x, y)/2) = y/(x + sqrt(x^2 + y^2))\nend\n") ==
        Verdict::refuted);
  CHECK(has_code(run("claim a:\n  atan2(0, -1) = pi\nend\n"), "E305"));  // outside the branch used
}
