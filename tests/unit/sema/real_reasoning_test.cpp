// Issue 14's real reasoning and inequalities, end to end through check_source: premises e != 0
// divide (cancellation), sums of squares that vanish give their bases, and claims that are
// inequalities. Each true claim has a false one beside it.
#include <catch2/catch.hpp>

#include "check/run_source.h"

#include <algorithm>
#include <string>

using namespace dc;
using check::Verdict;
using test::first_step;
using test::run;

namespace {

Verdict verdict(const std::string& text) { return first_step(run(text)).verdict(); }

bool has_code(const check::FileResult& r, const std::string& code) {
  for (const auto& d : r.rendered_diagnostics)
    if (d.find("[" + code + "]") != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("a premise x != 0 cancels a factor, without it the cancellation is refuted",
          "[issue14][real]") {
  CHECK(verdict(
            "real x, y, z\nclaim c:\n  assume nz: x != 0\n  assume h: x*y = x*z\n  y = z\nend\n") ==
        Verdict::proved);
  CHECK(verdict("real x, y, z\nclaim c:\n  assume h: x*y = x*z\n  y = z\nend\n") ==
        Verdict::refuted);
  // the result is kept: first_step returns a reference into it (a temporary would dangle)
  const auto cancelled = run(
      "quaternion p, g, h\nclaim c:\n  assume nz: p != 0\n  assume e: p*g = p*h\n  g = h\nend\n");
  const auto& s = first_step(cancelled);
  CHECK(s.verdict() == Verdict::proved);
  std::vector<std::string> used = s.used;
  std::sort(used.begin(), used.end());
  CHECK(used == std::vector<std::string>{"e", "nz"});
  // the cross-check compares at points of its own where p g = p h and p != 0 hold (h = g), not
  // only at the settle phase's witness after every draw failed
  CHECK(s.cross_check.points > 1);
  CHECK(s.cross_check.agrees);
}

TEST_CASE("a sum of squares that vanishes gives each base, a difference of squares does not",
          "[issue14][real]") {
  CHECK(verdict("real x, y\nclaim c:\n  assume z: x^2 + y^2 = 0\n  x = 0\nend\n") ==
        Verdict::proved);
  CHECK(verdict("real x, y\nclaim c:\n  assume z: x^2 - y^2 = 0\n  x = 0\nend\n") ==
        Verdict::refuted);
  CHECK(verdict("quaternion q\nclaim c:\n  assume z: norm2(q) = 0\n  q = 0\nend\n") ==
        Verdict::proved);
  CHECK(verdict("real x, y\nclaim c:\n  assume z: x^2 + y^2 = 2*x*y\n  x = y\nend\n") ==
        Verdict::proved);
  CHECK(verdict("real x, y\nclaim c:\n  assume z: x^2 + y^2 = 2*x*y\n  x = 0\nend\n") ==
        Verdict::refuted);
}

TEST_CASE(
    "inequalities: proved by squares, refuted where they fail, strict only with a positive term",
    "[issue14][order]") {
  CHECK(verdict("real x, y\nclaim c:\n  2*x*y <= x^2 + y^2\nend\n") == Verdict::proved);
  CHECK(verdict("real x, y\nclaim c:\n  2*x*y >= x^2 + y^2\nend\n") == Verdict::refuted);
  CHECK(verdict("real x\nclaim c:\n  x^2 + 1 > 0\nend\n") == Verdict::proved);
  CHECK(verdict("real x\nclaim c:\n  x^2 > 0\nend\n") != Verdict::proved);
  CHECK(verdict("real x\nclaim c:\n  x^2 >= x\nend\n") == Verdict::refuted);
  CHECK(verdict("real t\nclaim c:\n  assume p: t >= 0\n  t^3 + t >= 0\nend\n") == Verdict::proved);
  CHECK(verdict("real t\nclaim c:\n  assume p: t <= 0\n  t^3 + t >= 0\nend\n") == Verdict::refuted);
  CHECK(verdict("vector a, b\nclaim c:\n  dot(a, b)^2 <= norm2(a)*norm2(b)\nend\n") ==
        Verdict::proved);
}

TEST_CASE("an inequality between vectors is an error at its relation", "[issue14][order]") {
  const auto r = run("vector a, b\nclaim c:\n  a <= b\nend\n");
  CHECK(has_code(r, "E204"));
  CHECK(r.rendered_diagnostics.at(0).find("t.deriv:3:5:") != std::string::npos);
}
