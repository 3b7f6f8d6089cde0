// derivcheck tex end to end in-process: verdicts at the .tex file's lines, the false twin of
// every accepted display refuted, errors and unread displays at their own lines.
#include <catch2/catch.hpp>

#include "tex/check_tex.h"

namespace {

using dc::check::Verdict;

dc::check::CheckOptions in_process() {
  dc::check::CheckOptions o;
  o.budget.isolate = false;
  return o;
}

const std::string kHeader =
    "% derivcheck: vector x, y;  notation x \"\\boldsymbol{x}\";  notation y \"\\boldsymbol{y}\"\n"
    "% derivcheck: notation pure(x) \"\\mathbf{x}\";  notation pure(y) \"\\mathbf{y}\"\n";

dc::check::FileResult check(const std::string& body) {
  return dc::tex::check_tex_source("slides.tex", kHeader + body, in_process());
}

}  // namespace

TEST_CASE("tex check: a true display is proved at its '=', its one-edit twin refuted", "[tex]") {
  const auto ok = check(
      "\\[\n  \\mathbf{x}\\mathbf{y} = (-\\boldsymbol{x}\\cdot\\boldsymbol{y}, "
      "\\boldsymbol{x}\\times\\boldsymbol{y})\n\\]\n");
  REQUIRE(ok.blocks.size() == 1);
  REQUIRE(ok.blocks[0].steps.size() == 1);
  CHECK(ok.blocks[0].steps[0].verdict() == Verdict::proved);
  CHECK(ok.blocks[0].line == 3);
  CHECK(ok.blocks[0].steps[0].line == 4);
  CHECK(ok.blocks[0].steps[0].column == 24);
  CHECK(ok.blocks[0].steps[0].lhs_text == "pure(x)*pure(y)");
  CHECK(ok.displays->checked == 1);
  const auto twin = check(
      "\\[\n  \\mathbf{x}\\mathbf{y} = (\\boldsymbol{x}\\cdot\\boldsymbol{y}, "
      "\\boldsymbol{x}\\times\\boldsymbol{y})\n\\]\n");
  REQUIRE(twin.blocks.size() == 1);
  CHECK(twin.blocks[0].steps[0].verdict() == Verdict::refuted);
  CHECK_FALSE(twin.blocks[0].met);
}

TEST_CASE("tex check: a chain's steps, a skipped display, an expected refutation", "[tex]") {
  const auto r = check(
      "\\begin{align*}\n"
      "  \\mathbf{x}^2 &= \\mathbf{x}\\mathbf{x} \\\\\n"
      "  &= -|\\boldsymbol{x}|^2\n"
      "\\end{align*}\n"
      "% derivcheck: skip\n"
      "\\[ \\mathbf{x} = \\mathbf{y} \\]\n"
      "% derivcheck: expect refuted\n"
      "\\[ \\mathbf{x}\\mathbf{y} = \\mathbf{y}\\mathbf{x} \\]\n");
  REQUIRE(r.blocks.size() == 2);
  REQUIRE(r.blocks[0].steps.size() == 2);
  CHECK(r.blocks[0].steps[0].line == 4);
  CHECK(r.blocks[0].steps[1].line == 5);
  CHECK(r.blocks[0].met);
  CHECK(r.blocks[1].expect == dc::syntax::Expectation::refuted);
  CHECK(r.blocks[1].met);
  CHECK(r.displays->found == 3);
  CHECK(r.displays->skipped == 1);
  CHECK(r.displays->checked == 2);
  CHECK_FALSE(r.bad_input);
}

TEST_CASE("tex check: a display not understood is a W601 warning at its line, never a verdict",
          "[tex]") {
  const auto r = check("\\[ \\mathbf{x} = \\mathbf{z} \\]\n");
  CHECK(r.blocks.empty());
  CHECK(r.displays->not_understood == 1);
  REQUIRE(r.rendered_diagnostics.size() == 1);
  CHECK_THAT(r.rendered_diagnostics[0],
             Catch::StartsWith("slides.tex:3:17: warning: display not understood"));
  CHECK_THAT(r.rendered_diagnostics[0], Catch::Contains("[W601]"));
  REQUIRE(r.diagnostics.size() == 1);
  CHECK(r.location(r.diagnostics[0].span.begin).line == 3);
}

TEST_CASE("tex check: header errors are at the comment's line and column", "[tex]") {
  const auto r = dc::tex::check_tex_source(
      "slides.tex", "% derivcheck: vector x;  real x\n\\[ x = x \\]\n", in_process());
  CHECK(r.bad_input);
  REQUIRE_FALSE(r.rendered_diagnostics.empty());
  CHECK_THAT(r.rendered_diagnostics[0], Catch::StartsWith("slides.tex:1:31: error:"));
}

TEST_CASE("tex check: a reading that does not type-check shows what was read", "[tex]") {
  const auto r = check("\\[ \\boldsymbol{x}\\boldsymbol{y} = \\boldsymbol{y} \\]\n");
  CHECK(r.bad_input);
  REQUIRE_FALSE(r.rendered_diagnostics.empty());
  CHECK_THAT(r.rendered_diagnostics[0], Catch::StartsWith("slides.tex:3:"));
  CHECK_THAT(r.rendered_diagnostics[0], Catch::Contains("derivcheck read this line as: x*y = y"));
}

TEST_CASE("tex check: a stray directive is a W602 warning at its line", "[tex]") {
  const auto r = check("\\[ \\mathbf{x} = \\mathbf{x} \\]\n\n% derivcheck: by nothing\n");
  REQUIRE(r.rendered_diagnostics.size() == 1);
  CHECK_THAT(r.rendered_diagnostics[0], Catch::StartsWith("slides.tex:5:14: warning:"));
  CHECK_THAT(r.rendered_diagnostics[0], Catch::Contains("[W602]"));
  REQUIRE(r.blocks.size() == 1);
  CHECK(r.blocks[0].met);
}

TEST_CASE(
    "tex check: a sidecar .deriv is the header of a .tex without one, errors at its own lines",
    "[tex]") {
  const std::string tex =
      "\\[ \\mathbf{x}\\mathbf{y} = (-\\boldsymbol{x}\\cdot\\boldsymbol{y}, "
      "\\boldsymbol{x}\\times\\boldsymbol{y}) \\]\n";
  const dc::tex::Sidecar good{
      "slides.deriv",
      "# the symbols\nvector x, y\nnotation x \"\\boldsymbol{x}\"\nnotation y \"\\boldsymbol{y}\"\n"
      "notation pure(x) \"\\mathbf{x}\"\nnotation pure(y) \"\\mathbf{y}\"\n"};
  const auto ok = dc::tex::check_tex_source("slides.tex", tex, in_process(), &good);
  REQUIRE(ok.blocks.size() == 1);
  CHECK(ok.blocks[0].steps[0].verdict() == Verdict::proved);
  CHECK(ok.blocks[0].steps[0].line == 1);
  dc::tex::Sidecar bad = good;
  bad.text += "real x\n";
  const auto r = dc::tex::check_tex_source("slides.tex", tex, in_process(), &bad);
  CHECK(r.bad_input);
  REQUIRE_FALSE(r.rendered_diagnostics.empty());
  CHECK_THAT(r.rendered_diagnostics[0], Catch::StartsWith("slides.deriv:7:6: error:"));
  CHECK_THAT(r.rendered_diagnostics[0], Catch::Contains("first declared at slides.deriv:2:8"));
  // the .tex file's own header wins: the sidecar is not read then
  const auto own = dc::tex::check_tex_source("slides.tex", kHeader + tex, in_process(), &bad);
  CHECK_FALSE(own.bad_input);
}
