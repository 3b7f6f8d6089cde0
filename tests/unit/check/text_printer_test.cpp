// The console's text of a value (check/format.h) is the file language: read back, it is the
// same value. A printer that drops a needed parenthesis (`x/y*t` for x/(y t), which reads as
// (x/y) t) prints a residual or a counterexample's value that says something else.
#include <catch2/catch.hpp>

#include "check/format.h"
#include "run_source.h"

namespace {

// whether the checker proves `a = b` after the declarations (GiNaC's normal() alone does not
// see that x/(y*sqrt(x/y)) is sqrt(x/y))
bool same_value(const std::string& decls, const std::string& a, const std::string& b) {
  const auto fr = dc::test::run(decls + "\nclaim c:\n  " + a + " = " + b + "\nend\n");
  REQUIRE_FALSE(fr.bad_input);
  return dc::test::first_step(fr).verdict() == dc::check::Verdict::proved;
}

std::string printed(const std::string& decls, const std::string& expr) {
  const auto fr = dc::test::run(decls + "\nemit e \"e\" = " + expr + "\n");
  REQUIRE(fr.emits.size() == 1);
  return dc::check::TextPrinter(fr.parsed->program).print(fr.emits[0].value);
}

}  // namespace

TEST_CASE("console text: a value printed and read back is the same value", "[check][format]") {
  const std::string decls = "real x, y, t";
  for (const std::string expr :
       {"x/(y*t)", "(x + 1)/(2*y)", "-x/(y*t)", "x/(y^2*t)", "1/(x*y) + 1", "sqrt(x)/(y*t)",
        "x*y/(t*(x + 1))", "(x - y)/(x*y*t)", "x/(2*y)", "2/(3*x)", "-(x + y)/(t*x)",
        "sqrt(x*y)/(t + 1)", "x^2/y^3", "(x + sqrt(y))/(x*sqrt(t))", "pi/2 + x", "3*pi/(11*x)",
        "cos(x/(2*y))", "sqrt(x/(y*t))"}) {
    const std::string text = printed(decls, expr);
    INFO(expr << " printed as " << text);
    CHECK(same_value(decls, expr, text));
  }
}

TEST_CASE("console text: a product in a denominator is bracketed", "[check][format]") {
  CHECK(printed("real x, y, t", "x/(y*t)") == "x/(y*t)");
  CHECK(printed("real x, y", "x/(2*y)") == "x/(2*y)");
  CHECK(printed("real x, y", "x/y^2") == "x/y^2");
  CHECK(printed("real x", "3*pi/11 + 0*x") == "3*pi/11");  // the file language's pi
}
