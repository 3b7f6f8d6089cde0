// User text is escaped (raw TeX, validated against the allowlist, is tested in raw_tex_test.cpp).
#include <catch2/catch.hpp>

#include "check/check_file.h"
#include "report/latex/escape.h"

using dc::report::latex::escape_text;

TEST_CASE("text: every special character prints as itself", "[latex][escape]") {
  CHECK(escape_text("a_b & c") == "a\\_b \\& c");
  CHECK(escape_text("50% #1 $x$") == "50\\% \\#1 \\$x\\$");
  CHECK(escape_text("{}") == "\\{\\}");
  CHECK(escape_text("\\input{/etc/passwd}") == "\\textbackslash{}input\\{/etc/passwd\\}");
  CHECK(escape_text("x^^5c") == "x\\textasciicircum{}\\textasciicircum{}5c");
  CHECK(escape_text("~<>|") == "\\textasciitilde{}\\textless{}\\textgreater{}\\textbar{}");
  CHECK(escape_text("a\nb\tc") == "a b c");
}

TEST_CASE("text: UTF-8", "[latex][escape]") {
  CHECK(escape_text("Förstner") == "Förstner");  // Latin-1 letters: pdflatex reads UTF-8
  CHECK(escape_text("angle α") == "angle \\ensuremath{\\alpha}");
  CHECK(escape_text("a – b") == "a -- b");
  CHECK(escape_text("\xE2\x98\x83") == "?");  // a snowman has no pdflatex glyph
  CHECK(escape_text("\xFF") == "?");          // invalid UTF-8
}

TEST_CASE("a notation for a function applied to a name needs a one-argument builtin",
          "[latex][escape]") {
  dc::check::CheckOptions opt;
  const auto fr = dc::check::check_source(
      "t.deriv", "vector p\nnotation dot(p) \"x\"\nnotation pure(nope) \"x\"\n", opt);
  REQUIRE(fr.diagnostics.size() == 2);
  CHECK(fr.diagnostics[0].code == dc::diag::Code::invalid_notation);
  CHECK(fr.diagnostics[1].code == dc::diag::Code::unknown_name);
}

TEST_CASE("tables list earlier blocks, unknown rows are E212", "[latex][table]") {
  dc::check::CheckOptions opt;
  const auto fr =
      dc::check::check_source("t.deriv",
                              "real a\nassume h: a = 1\nclaim c \"C\":\n  a = a\nend\n"
                              "table t \"T\": c, cc, h, later\nclaim later:\n  a = a\nend\n",
                              opt);
  REQUIRE(fr.diagnostics.size() == 3);
  for (const auto& d : fr.diagnostics) CHECK(d.code == dc::diag::Code::unknown_citation);
  CHECK(fr.diagnostics[0].notes == std::vector<std::string>{"did you mean 'c'?"});
  REQUIRE(fr.parsed->program.tables.size() == 1);
  CHECK(fr.parsed->program.tables[0].rows == std::vector<std::size_t>{0});
}
