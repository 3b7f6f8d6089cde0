// The TeX reader against a table of expressions and their reviewed readings
// (tests/golden/tex/readings.txt -> readings.golden), and the properties a reader must keep:
// refused input is an error at an offset inside the text, never a crash or a guess.
#include <catch2/catch.hpp>

#include <sstream>

#include "support/golden.h"
#include "tex/math_reader.h"
#include "tex/vocabulary.h"

namespace {

using namespace dc;

const char* const kHeader = R"(real q0, q1, q2, q3, theta, lam, a, b, c, t, ab, u, w
vector v = [q1, q2, q3]
vector p, x, y
quaternion q = (q0, v)
def RQ(g) = matrix_of(vec(g*pure(p)*inv(g)), p)
notation RQ "R_Q"
notation q0 "q"
notation v "\boldsymbol{q}"
notation q "\mathbf{q}"
notation p "\boldsymbol{p}"
notation pure(p) "\mathbf{p}"
notation x "\boldsymbol{x}"
notation y "\boldsymbol{y}"
notation theta "\theta"
notation lam "\lambda"
notation u "\gamma"
notation w "\gamma"
)";

tex::Vocabulary vocabulary() {
  tex::Vocabulary v = tex::header_vocabulary(kHeader);
  v.macros["\\RQ"] = {1, "RQ(#1)"};
  v.macros["\\half"] = {0, "1/2"};
  return v;
}

std::string reading_or_error(const std::string& tex, const tex::Vocabulary& v) {
  try {
    return "= " + tex::read_math(tex, v);
  } catch (const tex::ReadError& e) {
    return "error at " + std::to_string(e.offset) + ": " + e.what();
  }
}

}  // namespace

TEST_CASE("tex reader: every expression of the table reads as reviewed", "[tex][golden]") {
  const auto v = vocabulary();
  std::istringstream in(test::read_text(test::source_dir() / "tests/golden/tex/readings.txt"));
  std::string line, out;
  unsigned cases = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    out += line + "\n  " + reading_or_error(line, v) + "\n";
    ++cases;
  }
  CHECK(cases >= 80);
  test::check_golden("tests/golden/tex/readings.golden", out);
}

TEST_CASE("tex reader: a refused expression's offset is inside it", "[tex]") {
  const auto v = vocabulary();
  for (const std::string tex :
       {"\\sin\\theta a", "z", "(a", "a^2^3", "\\foo{a}", "x^23", "{}", "a)"}) {
    INFO(tex);
    try {
      tex::read_math(tex, v);
      FAIL("read without an error");
    } catch (const tex::ReadError& e) {
      CHECK(e.offset <= tex.size());
    }
  }
}

TEST_CASE("tex reader: nesting is bounded, not a stack overflow", "[tex]") {
  const auto v = vocabulary();
  std::string deep;
  for (int i = 0; i < 5000; ++i) deep += "{";
  deep += "a";
  for (int i = 0; i < 5000; ++i) deep += "}";
  CHECK_THROWS_AS(tex::read_math(deep, v), tex::ReadError);
  std::string fracs;
  for (int i = 0; i < 3000; ++i) fracs += "\\frac{1}{";
  fracs += "a";
  for (int i = 0; i < 3000; ++i) fracs += "}";
  CHECK_THROWS_AS(tex::read_math(fracs, v), tex::ReadError);
}

TEST_CASE("tex reader: a notation shared by two names is refused, not guessed", "[tex]") {
  const auto v = vocabulary();
  CHECK_THROWS_WITH(tex::read_math("\\gamma", v), Catch::Contains("notation of u or w"));
}
