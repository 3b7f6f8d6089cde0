// Laying out long steps: the author's breaks, breaking at top-level + and - for a width, the
// width estimate it relies on, and the fallbacks for what cannot be broken.
#include <catch2/catch.hpp>

#include "latex/support.h"
#include "report/latex/latex_document.h"
#include "report/latex/step_lines.h"
#include "report/latex/tex_width.h"

using namespace dc::report::latex;

TEST_CASE("top-level terms: only + and - outside every group split", "[latex][lines]") {
  CHECK(top_level_terms("a + b - c") == std::vector<std::string>{"a", "+ b", "- c"});
  CHECK(top_level_terms("(a + b)c") == std::vector<std::string>{"(a + b)c"});
  CHECK(top_level_terms("\\frac{a + b}{c} + d") ==
        std::vector<std::string>{"\\frac{a + b}{c}", "+ d"});
  CHECK(top_level_terms("\\begin{bmatrix} a + b & c \\\\ d & e \\end{bmatrix} - x") ==
        std::vector<std::string>{"\\begin{bmatrix} a + b & c \\\\ d & e \\end{bmatrix}", "- x"});
  CHECK(top_level_terms("-a + b") ==
        std::vector<std::string>{"-a", "+ b"});  // a unary minus is no break
  CHECK(top_level_terms("[a + b]^{\\mathsf{T}}") ==
        std::vector<std::string>{"[a + b]^{\\mathsf{T}}"});
}

TEST_CASE("the author's break starts an aligned continuation line", "[latex][lines]") {
  const std::string brk(1, kAuthorBreak);
  CHECK(step_lines({"x", "=", "a + b" + brk + " + c"}, 0) ==
        std::vector<std::string>{"x &= a + b", "&\\qquad + c"});
  CHECK(step_lines({"", "=", "a"}, 0) == std::vector<std::string>{"&= a"});
  // a break in the start: its lines come first, the relation on the last
  CHECK(step_lines({"x" + brk + " + y", "=", "a"}, 0) ==
        std::vector<std::string>{"x", "\\quad + y &= a"});
}

TEST_CASE("a width breaks at top-level + and -, as many terms a line as fit", "[latex][lines]") {
  std::string sum = "a_1";
  for (int i = 2; i <= 30; ++i) sum += " + a_{" + std::to_string(i) + "}";
  const auto rows = step_lines({"s", "=", sum}, 20);
  REQUIRE(rows.size() > 2);
  CHECK(rows[0].rfind("s &= a_1 + ", 0) == 0);
  for (std::size_t i = 1; i < rows.size(); ++i) CHECK(rows[i].rfind("&\\qquad + a_", 0) == 0);
  for (const auto& r : rows) CHECK(tex_width_em(r) <= 20);
  // nothing is lost or reordered
  std::string joined;
  for (const auto& r : rows)
    joined +=
        (joined.empty() ? "" : " ") + r.substr(r.find(r.rfind("s &= ", 0) == 0 ? "= " : "+ ") +
                                               (r.rfind("s &= ", 0) == 0 ? 2 : 0));
  CHECK(joined == sum);
  CHECK(step_lines({"s", "=", sum}, 0).size() == 1);  // no width: no automatic break
}

TEST_CASE("width estimates grow with what is printed", "[latex][lines]") {
  CHECK(tex_width_em("a") < tex_width_em("ab"));
  CHECK(tex_width_em("\\frac{a + b + c}{d}") == Approx(tex_width_em("a + b + c") + 0.3));
  CHECK(tex_width_em("\\mathbf{q}") > tex_width_em("q"));
  CHECK(tex_width_em("x^{abc}") < tex_width_em("xabc"));
  CHECK(tex_width_em("\\begin{bmatrix} aaaa & b \\\\ c & dddd \\end{bmatrix}") >
        tex_width_em("aaaa") + tex_width_em("dddd"));
}

TEST_CASE("what cannot be broken is set smaller, or its start goes on a line of its own",
          "[latex][lines]") {
  const std::string wide = "\\begin{bmatrix} " + std::string(80, 'x') + " \\end{bmatrix}";
  CHECK(fitting_size({"a &= b"}, 20).empty());
  CHECK(fitting_size({"a &= " + wide}, 0).empty());
  CHECK(fitting_size({"a &= " + wide}, 30) == "\\scriptsize");
  const std::string start(30, 'y');
  const ChainLayout layout = lay_out_chain(
      {{start, "=", "\\begin{bmatrix} " + std::string(50, 'x') + " \\end{bmatrix}"}}, 30);
  REQUIRE(layout.rows.size() == 2);
  CHECK(layout.rows[0] == "&" + start);
  CHECK(layout.rows[1].rfind("&\\qquad = ", 0) == 0);
}

TEST_CASE("lengths for --width", "[latex][lines]") {
  CHECK(parse_tex_length("300pt") == Approx(300));
  CHECK(parse_tex_length("1in") == Approx(72.27));
  CHECK(parse_tex_length("10em") == Approx(110));
  CHECK(parse_tex_length("2.54cm") == Approx(72.27));
  CHECK_FALSE(parse_tex_length("300"));
  CHECK_FALSE(parse_tex_length("-3pt"));
  CHECK_FALSE(parse_tex_length("pt"));
  CHECK_FALSE(parse_tex_length("3 pt"));
  CHECK_FALSE(parse_tex_length("1e9pt"));
}

TEST_CASE("the author's \\\\ in a step reaches the printer, the checker ignores it",
          "[latex][lines]") {
  const auto fr =
      dc::test::check_text("real a, b\nclaim c:\n  (a + b)^2 = a^2 + 2*a*b \\\\ + b^2\nend\n");
  REQUIRE(fr.blocks.size() == 1);
  CHECK(fr.blocks[0].steps[0].verdict() == dc::check::Verdict::proved);
  const auto& step = std::get<dc::syntax::Block>(fr.parsed->ast.items.back()).steps[1];
  REQUIRE(step.breaks.size() == 1);
  const auto& prog = fr.parsed->program;
  const TexNames names(prog, prog.blocks[0].notation);
  CHECK(tex_expr(*step.expr, names, ParenStyle::author, step.breaks) ==
        "a^2 + 2ab" + std::string(1, kAuthorBreak) + " + b^2");
}
