// Golden files of the LaTeX report, compared byte for byte (scripts/update-golden accepts a
// reviewed change). The same files are compiled with pdflatex by tests/latex/compile.sh.
#include <catch2/catch.hpp>

#include "latex/support.h"
#include "report/latex/latex_document.h"
#include "support/golden.h"

namespace {

using dc::report::latex::LatexOptions;

const std::string kDir = "tests/golden/latex/";

dc::check::RunResult run_of(const std::string& file) {
  dc::check::RunResult run;
  run.version = "0.1.0";
  // the path as the CLI golden test passes it: relative, so the output does not depend on
  // where the tree is checked out
  run.files.push_back(
      dc::test::check_text(dc::test::read_text(dc::test::source_dir() / (kDir + file)), file));
  return run;
}

LatexOptions options() {
  LatexOptions o;
  o.version = "0.1.0";
  return o;
}

}  // namespace

TEST_CASE("golden: the rotation example as a standalone document", "[latex][golden]") {
  dc::test::check_golden(kDir + "rotation.tex",
                         dc::report::latex::render_document(run_of("rotation.deriv"), options()));
}

TEST_CASE("golden: the rotation example as fragments", "[latex][golden]") {
  const auto files = dc::report::latex::render_fragments(run_of("rotation.deriv"), options());
  std::vector<std::string> names;
  for (const auto& f : files) {
    names.push_back(f.name);
    dc::test::check_golden(kDir + "fragments/" + f.name, f.text);
  }
  CHECK(names == std::vector<std::string>{"rotation-rotation.tex", "rotation-RQ.tex",
                                          "rotation-pure_product.tex", "rotation-pure_square.tex",
                                          "rotation-pure_cube.tex", "rotation-conjugates.tex",
                                          "rotation-reverse.tex", "rotation-rules.tex"});
}

TEST_CASE("golden: every mark, in align* and in aligned with a custom mark", "[latex][golden]") {
  auto run = run_of("marks.deriv");
  // The step of unit_rotation holds given |q| = 1: the checker proves it (only a Theorem can
  // make it proved); the rest of what the golden file shows is fixed, so that it tests the
  // rendering only.
  auto& blocks = run.files[0].blocks;
  REQUIRE(blocks.size() == 4);
  REQUIRE(blocks[0].name == "unit_rotation");
  for (auto& s : blocks[0].steps) {
    REQUIRE(s.verdict() == dc::check::Verdict::proved);
    s.used = {"unit"};
    s.counterexample.reset();
    s.residual.clear();
    s.message.clear();
  }
  CHECK(blocks[1].steps.at(0).verdict() == dc::check::Verdict::refuted);
  CHECK(blocks[2].steps.at(0).verdict() == dc::check::Verdict::unknown);
  CHECK(blocks[3].steps.at(0).verdict() == dc::check::Verdict::proved);
  dc::test::check_golden(kDir + "marks.tex", dc::report::latex::render_document(run, options()));
  auto o = options();
  o.env = "aligned";
  o.mark = "\\overset{\\text{(a)}}{=}";
  dc::test::check_golden(kDir + "marks-aligned.tex", dc::report::latex::render_document(run, o));
}

TEST_CASE("golden: conditions factored and in the file's notation, a residual as a multiple of I3",
          "[latex][golden]") {
  const std::string doc = dc::report::latex::render_document(run_of("conditions.deriv"), options());
  dc::test::check_golden(kDir + "conditions.tex", doc);
  // |n|^2 != 0 follows from unit_n and is not printed; |n x m|^2 != 0 is printed once
  CHECK(doc.find("|\\boldsymbol{n}|^2 \\neq") == std::string::npos);
  CHECK(doc.find("\\frac{1 - |\\mathbf{q}|^2}{|\\mathbf{q}|^2}I_3") != std::string::npos);
}

TEST_CASE("a refuted step is never printed as if it held", "[latex]") {
  const auto doc = dc::report::latex::render_document(run_of("marks.deriv"), options());
  CHECK(doc.find("\\mathbf{x}\\mathbf{y} &\\overset{\\times}{\\neq} \\mathbf{y}\\mathbf{x}") !=
        std::string::npos);
  CHECK(doc.find("\\mathbf{x}\\mathbf{y} &= \\mathbf{y}\\mathbf{x}") == std::string::npos);
  CHECK(doc.find("$\\times$~This does not hold: at $\\boldsymbol{x} = [1, 0, -2]^{\\mathsf{T}}$") !=
        std::string::npos);
}

TEST_CASE("output is deterministic", "[latex]") {
  const auto a = dc::report::latex::render_document(run_of("rotation.deriv"), options());
  const auto b = dc::report::latex::render_document(run_of("rotation.deriv"), options());
  CHECK(a == b);
}

TEST_CASE("golden: issue 14's forms (indices, inverses, exp, acos, atan2, conjunctions)",
          "[latex][golden]") {
  dc::test::check_golden(kDir + "issue14.tex",
                         dc::report::latex::render_document(run_of("issue14.deriv"), options()));
}
