// The console and LaTeX print the terms of a polynomial in the one order of
// check/monomial_order.h: with the console's '*' and LaTeX's '_' taken away, a polynomial whose
// content is 1 prints as the same text in both. If one printer sorted its terms its own way,
// these would differ.
#include <catch2/catch.hpp>

#include <algorithm>

#include "check/format.h"
#include "latex/support.h"

namespace {

std::string without(std::string s, char c) {
  s.erase(std::remove(s.begin(), s.end(), c), s.end());
  return s;
}

// the emitted value of expr, printed by the console and by LaTeX
std::pair<std::string, std::string> both(const std::string& decls, const std::string& expr) {
  const auto fr = dc::test::check_text(decls + "\nemit e \"e\" = " + expr + "\n");
  REQUIRE(fr.emits.size() == 1);
  const auto& prog = fr.parsed->program;
  const std::string console = dc::check::TextPrinter(prog).print(fr.emits.back().value);
  return {without(console, '*'), without(dc::test::value_of(decls, expr), '_')};
}

}  // namespace

TEST_CASE("one term order: console and LaTeX list the same terms in the same order",
          "[latex][poly][order]") {
  const std::string reals = "real a, b, c\n";
  const std::string quat = "real q0, q1, q2, q3\nquaternion q = (q0, [q1, q2, q3])\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {reals, "c + b + a"},
      {reals, "(a + b + c)^2 - a*b"},
      {reals, "1 + a + a^2*b + a^3"},
      {reals, "b^2 - a^2 + 3*c"},
      {quat, "q0^2 + q1^2 - q2^2 - q3^2"},
      {quat, "2*q1*q2 - 2*q0*q3 + q1"},
      {quat, "q0*q1 + q2*q3 + q1*q1 - q0"},
  };
  for (const auto& [decls, expr] : cases) {
    const auto [console, tex] = both(decls, expr);
    INFO(expr);
    CHECK(console == tex);
  }
  // and the order is the slides': powers before products, the scalar part's products last
  CHECK(both(quat, "2*q1*q2 - 2*q0*q3 + q1").first == "2q1q2 - 2q0q3 + q1");
  CHECK(both(reals, "(a + b)^2 + c").first == "a^2 + b^2 + 2ab + c");
}
