// User text is escaped; raw TeX (notations, emit titles, --mark) is validated: injection
// attempts are rejected with E213 and a caret inside the string.
#include <catch2/catch.hpp>

#include "check/check_file.h"
#include "report/latex/escape.h"
#include "sema/raw_tex.h"

using dc::report::latex::escape_text;
using dc::sema::check_raw_tex;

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

TEST_CASE("raw TeX: ordinary notations are accepted", "[latex][escape][raw]") {
  for (const char* ok : {"\\mathbf{q}", "\\boldsymbol{q}", "q", "R_Q(\\mathbf{q})", "\\overline{\\mathbf{x}}", "p'",
                         "\\mathcal{R}", "\\{x\\}", "50\\%", "\\tilde{x}_{\\mathrm{max}}", "\\includegraphics"})
    CHECK_FALSE(check_raw_tex(ok));
}

TEST_CASE("raw TeX: every forbidden control sequence is rejected", "[latex][escape][raw]") {
  for (const char* bad : {"\\input{x}", "\\include{x}", "\\write18{rm -rf}", "\\openout1=x", "\\read16 to \\x",
                          "\\catcode`\\@=11", "\\immediate\\write", "^^5cinput", "\\csname input\\endcsname",
                          "\\scantokens{x}", "\\openin1=x", "\\readline1 to\\x", "\\pdfobj file{x}", "\\pdffiledump",
                          "\\usepackage{x}", "\\makeatletter", "\\ExplSyntaxOn", "\\special{x}", "\\endinput"}) {
    INFO(bad);
    const auto p = check_raw_tex(bad);
    REQUIRE(p);
    CHECK(p->offset == 0);
  }
}

TEST_CASE("raw TeX: characters that would break the document are rejected", "[latex][escape][raw]") {
  for (const char* bad : {"x%", "x#", "$x$", "a&b", "a\\\\b", "\\mathbf{q", "q}", "x\\", "", "α", "a\x01"}) {
    INFO(bad);
    CHECK(check_raw_tex(bad));
  }
  CHECK(check_raw_tex("\\mathbf{q}\\input")->offset == 10);
}

TEST_CASE("an injection attempt in a notation or emit title is an E213 error at the culprit", "[latex][escape][raw]") {
  dc::check::CheckOptions opt;
  const auto fr = dc::check::check_source("t.deriv",
                                          "real a\nnotation a \"x\\\\\\\"\\input{/etc/passwd}\"\n"
                                          "emit e \"\\immediate\\write18{id}\" = a\n",
                                          opt);
  REQUIRE(fr.bad_input);
  REQUIRE(fr.diagnostics.size() == 2);
  for (const auto& d : fr.diagnostics) CHECK(d.code == dc::diag::Code::invalid_notation);
  // the caret is on \input, after the escaped backslash and quote: x\\\"  (5 source bytes)
  const auto& src = fr.parsed->source;
  CHECK(src.slice(fr.diagnostics[0].span) == "\\input");
  CHECK(src.slice(fr.diagnostics[1].span) == "\\immediate");
}

TEST_CASE("a notation for a function applied to a name needs a one-argument builtin", "[latex][escape]") {
  dc::check::CheckOptions opt;
  const auto fr = dc::check::check_source("t.deriv", "vector p\nnotation dot(p) \"x\"\nnotation pure(nope) \"x\"\n", opt);
  REQUIRE(fr.diagnostics.size() == 2);
  CHECK(fr.diagnostics[0].code == dc::diag::Code::invalid_notation);
  CHECK(fr.diagnostics[1].code == dc::diag::Code::unknown_name);
}

TEST_CASE("tables list earlier blocks; unknown rows are E212", "[latex][table]") {
  dc::check::CheckOptions opt;
  const auto fr = dc::check::check_source("t.deriv",
                                          "real a\nassume h: a = 1\nclaim c \"C\":\n  a = a\nend\n"
                                          "table t \"T\": c, cc, h, later\nclaim later:\n  a = a\nend\n",
                                          opt);
  REQUIRE(fr.diagnostics.size() == 3);
  for (const auto& d : fr.diagnostics) CHECK(d.code == dc::diag::Code::unknown_citation);
  CHECK(fr.diagnostics[0].notes == std::vector<std::string>{"did you mean 'c'?"});
  REQUIRE(fr.parsed->program.tables.size() == 1);
  CHECK(fr.parsed->program.tables[0].rows == std::vector<std::size_t>{0});
}
