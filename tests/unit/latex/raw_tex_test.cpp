// Raw TeX (notation strings, emit titles, --mark) is validated against an allowlist of math:
// what passes cannot read or write files, define macros, change catcodes or loop, and
// compiles; anything else is E213 at its exact bytes. tests/latex/ typesets what passes.
#include <catch2/catch.hpp>

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <random>
#include <set>

#include "check/check_file.h"
#include "sema/raw_tex.h"
#include "sema/tex_allowlist.h"

namespace {

using dc::sema::check_raw_tex;
using dc::sema::TexTrust;

struct Refused {
  const char* tex;
  std::size_t offset, length;
  const char* message;  // a part of the message
};

// Each row is refused, at its offset and length, with a message that says why.
void check_refused(std::initializer_list<Refused> table) {
  for (const Refused& r : table) {
    INFO("TeX: " << r.tex);
    const auto p = check_raw_tex(r.tex);
    REQUIRE(p);
    INFO("message: " << p->message);
    CHECK(p->offset == r.offset);
    CHECK(p->length == r.length);
    CHECK(p->message.find(r.message) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("raw TeX: the bundled notations and what lecturers write are accepted", "[latex][raw]") {
  for (const char* ok :
       {// derivations/ and the tests
        "q", "q_0", "\\mathbf{q}", "\\boldsymbol{q}", "\\mathbf{p}", "\\alpha", "\\theta",
        "\\lambda", "\\beta", "R_Q(\\mathbf{q})", "|\\mathbf{q}|^2", "\\mathbf{g}^{-1}", "p'", "M",
        "\\mathcal{R}", "\\overset{*}{=}",
        // common on slides
        "\\stackrel{*}{=}", "\\mathbb{R}^3", "\\operatorname{tr}", "\\left( x \\right)", "a\\,b",
        "x_{\\text{max}}", "\\frac{1}{2}", "\\frac12", "\\sqrt[3]{x}", "\\hat{\\mathbf{n}}",
        "\\bar{q}'", "x'^2", "x''", "x'_1", "\\{x\\}", "\\|x\\|", "\\lVert x \\rVert",
        "\\bigl( x \\bigr)", "\\vec{v}_\\perp", "\\mathbf{q}^\\top", "\\mathbf{x}^{\\mathsf{T}}",
        "\\tilde{x}_{\\mathrm{max}}", "\\mathrm{d}t", "\\sum_{i=1}^n x_i", "\\dot x",
        "\\sin^2\\theta", "f \\circ g", "\\nabla \\times \\mathbf{v}", "\\text{if } x > 0",
        "\\left. x \\right|_0", "\\sqrt[{]}]{x}", "{}^2x", "\\operatorname{rot}^{-1}",
        "\\mathbf{x}\\cdot\\mathbf{y}", "S_{\\boldsymbol{q}}", "\\overline{\\mathbf{q}}",
        "\\mathfrak{g}", "x \\neq y", "x \\in \\mathbb{R}", "\\langle x, y \\rangle"}) {
    INFO(ok);
    const auto p = check_raw_tex(ok);
    CHECK_FALSE(p);
    if (p) INFO(p->message);
  }
}

TEST_CASE("raw TeX: every allowlisted command is accepted in each of its documented uses",
          "[latex][raw]") {
  std::size_t examples = 0;
  for (const auto& cmd : dc::sema::tex_allowlist())
    for (const auto& ex : dc::sema::usage_examples(cmd)) {
      INFO(ex);
      const auto p = check_raw_tex(ex);
      CHECK_FALSE(p);
      if (p) FAIL_CHECK(p->message);
      ++examples;
    }
  CHECK(examples > 500);
}

TEST_CASE("raw TeX: ways to read files, run code or loop are refused at the command",
          "[latex][raw][injection]") {
  check_refused({
      {"\\newread\\r\\UseName{openin}\\r=FILE \\UseName{read}\\r to\\z", 0, 8,
       "'\\newread' is not one of"},
      {"\\UseName{input}{/etc/passwd}", 0, 8, "'\\UseName' is not one of"},
      {"\\text{\\UseName{input}{FILE}}", 6, 8, "may hold only plain text"},
      {"\\text{\\input{FILE}}", 6, 6, "may hold only plain text"},
      {"\\csname input\\endcsname{FILE}", 0, 7, "'\\csname'"},
      {"\\input{FILE}", 0, 6, "'\\input'"},
      {"\\include{FILE}", 0, 8, "'\\include'"},
      {"x\\openin1=FILE", 1, 7, "'\\openin'"},
      {"\\immediate\\write18{id}", 0, 10, "'\\immediate'"},
      {"\\write18{id}", 0, 6, "'\\write'"},
      {"\\directlua{os.execute('id')}", 0, 10, "'\\directlua'"},
      {"\\def\\x{\\x}\\x", 0, 4, "'\\def'"},
      {"\\let\\x\\input", 0, 4, "'\\let'"},
      {"\\newcommand\\x{y}", 0, 11, "'\\newcommand'"},
      {"\\expandafter\\x", 0, 12, "'\\expandafter'"},
      {"\\loop\\iftrue\\repeat", 0, 5, "'\\loop'"},
      {"\\catcode`\\@=11", 0, 8, "'\\catcode'"},
      {"\\scantokens{x}", 0, 11, "'\\scantokens'"},
      {"\\everyeof{x}", 0, 9, "'\\everyeof'"},
      {"\\pdffiledump length 10{FILE}", 0, 12, "'\\pdffiledump'"},
      {"\\usepackage{x}", 0, 11, "'\\usepackage'"},
      {"\\makeatletter", 0, 13, "'\\makeatletter'"},
      {"\\ExplSyntaxOn", 0, 13, "'\\ExplSyntaxOn'"},
      {"\\verb|x|", 0, 5, "'\\verb'"},
      {"\\special{x}", 0, 8, "'\\special'"},
      {"\\includegraphics{x}", 0, 16, "'\\includegraphics'"},
      {"\\mathbf{q}\\input", 10, 6, "'\\input'"},
      {"\\frac{\\input{x}}{2}", 6, 6, "'\\input'"},
      {"\\alphax", 0, 7, "'\\alphax'"},  // a control word runs to the last letter
  });
}

TEST_CASE(
    "raw TeX: catcode tricks, characters that break the document and math TeX stops on are refused",
    "[latex][raw][injection]") {
  check_refused({
      {"^^5cinput{FILE}", 0, 2, "'^^' spells a character"},
      {"x^^41", 1, 2, "'^^'"},
      {"\\mathbf{^^7b}", 8, 2, "'^^'"},
      {"x%", 1, 1, "'%' would comment out"},
      {"#1", 0, 1, "'#'"},
      {"$x$", 0, 1, "'$' is not allowed"},
      {"a&b", 1, 1, "'&' would break the alignment"},
      {"a~b", 1, 1, "'~'"},
      {"a\"b", 1, 1, "'\"' is not allowed"},
      {"a@b", 1, 1, "'@' is not allowed"},
      {"a\\\\b", 1, 2, "'\\\\' (a line break)"},
      {"\\mathbf{q", 7, 1, "unbalanced '{'"},
      {"q}", 1, 1, "unbalanced '}'"},
      {"x\\", 1, 1, "lone backslash"},
      {"", 0, 0, "empty TeX string"},
      {"  ", 0, 2, "empty TeX string"},
      {"\xCE\xB1", 0, 2, "non-ASCII"},
      {"a\x01", 1, 1, "control character"},
      {"a\tb", 1, 1, "control character"},
      {"\\%", 0, 2, "'\\%' is not one of"},
      // math that TeX would stop on
      {"x^2^3", 3, 1, "a second superscript"},
      {"^2", 0, 1, "a superscript at the start has no base"},
      {" 'x", 1, 1,
       "a prime at the start has no base"},  // ' ' after a' would be a double superscript
      {"_1", 0, 1, "a subscript at the start"},
      {"x'  ", 2, 2, "a space after the final prime"},
      {"x_1 _2", 4, 1, "a second subscript"},
      {"x^2'", 3, 1, "a prime after a superscript"},
      {"x' '", 3, 1, "a prime after a superscript"},
      {"x'^2^3", 4, 1, "a second superscript"},
      {"x^", 1, 1, "'^' needs an argument"},
      {"x^}", 2, 1, "needs an argument before this '}'"},
      {"\\frac{a}", 0, 5, "'\\frac' needs an argument"},
      {"\\mathbf", 0, 7, "needs an argument"},
      {"\\mathbf^2", 7, 1, "needs an argument before this '^'"},
      {"x^\\sin", 2, 4, "'\\sin' after '^' must be in braces"},
      {"x_\\text{max}", 2, 5, "'\\text' after '_' must be in braces"},
      {"\\frac\\sqrt{x}{2}", 5, 5, "must be in braces"},
      {"\\sqrt\\sum", 5, 4, "the argument '\\sum' of '\\sqrt' must be in braces"},
      {"\\bar\\,", 4, 2, "must be in braces"},
      {"\\left( x", 0, 5, "'\\left' without a matching '\\right'"},
      {"x \\right)", 2, 6, "'\\right' without a '\\left'"},
      {"{\\left( x } \\right)", 10, 1, "closes the group before the '\\right'"},
      {"\\left< x \\right>", 5, 1, "not a delimiter"},
      {"\\left\\alpha", 5, 6, "not a delimiter"},
      {"\\sqrt[3", 5, 1, "never closed with ']'"},
      {"\\sqrt[\\sqrt[3]{x}]{y}", 11, 1, "inside another \\sqrt's index"},
      {"\\sqrt[\\left( x \\right]]{y}", 21, 1, "would end the optional argument"},
      {"\\text x", 0, 5, "\\text needs its text in braces"},
      {"\\text{a}b{", 9, 1, "unbalanced '{'"},
      {"\\text{x < y}", 8, 1, "may hold only plain text"},
      {"\\text{a_b}", 7, 1, "may hold only plain text"},
  });
}

TEST_CASE("raw TeX: --unsafe-tex trusts the TeX but keeps the document intact", "[latex][raw]") {
  for (const char* ok :
       {"\\input{x}", "\\includegraphics{x}", "\\text{$x$}", "a & b", "^^5c", "\\%", "\\{"})
    CHECK_FALSE(check_raw_tex(ok, TexTrust::trusted));
  for (const char* bad : {"x%", "\\mathbf{q", "q}", "x\\", "", "\xCE\xB1", "a\x01"}) {
    INFO(bad);
    CHECK(check_raw_tex(bad, TexTrust::trusted));
  }
}

TEST_CASE("raw TeX: random strings over TeX's special characters end in bounded time",
          "[latex][raw][fuzz]") {
  // Anything accepted must keep the allowlist's promises: no command outside it, braces
  // balanced, no ^^; and validation is linear-ish (no input takes long).
  const std::vector<std::string> atoms = {
      "\\",     "{",      "}",       "^",        "_",      "'",        "$",
      "&",      "#",      "%",       "~",        "[",      "]",        "(",
      ")",      "x",      "1",       " ",        "\\left", "\\right",  "\\frac",
      "\\text", "\\sqrt", "\\input", "\\csname", "\\def",  "\\mathbf", "\\alpha",
      "^^",     "\\,",    "|",       "\\{",      "\\}"};
  std::mt19937 rng(12);
  std::size_t accepted = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int n = 0; n < 20000; ++n) {
    std::string s;
    const int len = 1 + static_cast<int>(rng() % 12);
    for (int k = 0; k < len; ++k) s += atoms[rng() % atoms.size()];
    INFO(s);
    if (check_raw_tex(s)) continue;
    ++accepted;
    CHECK(s.find("\\input") == std::string::npos);
    CHECK(s.find("\\csname") == std::string::npos);
    CHECK(s.find("\\def") == std::string::npos);
    CHECK(s.find("^^") == std::string::npos);
    CHECK(s.find_first_of("$&#%~") == std::string::npos);
    int depth = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i] == '\\')
        ++i;
      else if (s[i] == '{')
        ++depth;
      else if (s[i] == '}')
        --depth;
      CHECK(depth >= 0);
    }
    CHECK(depth == 0);
  }
  CHECK(accepted > 100);  // the generator does reach the accepting paths
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(10));
  // deep nesting is an error, not a stack overflow; long flat input is fine
  // the strings are appended, not built with operator+: under the precompiled header GCC 12
  // warns falsely (-Warray-bounds) about the temporaries
  std::string hundred(100, '{');
  hundred.append("x").append(100, '}');
  CHECK_FALSE(check_raw_tex(hundred));
  std::string braces(1000000, '{');
  braces.append("x").append(1000000, '}');
  const auto deep = check_raw_tex(braces);
  REQUIRE(deep);
  CHECK(deep->offset == 100);
  CHECK(deep->message == "nested more than 100 levels deep");
  std::string flat;
  for (int k = 0; k < 100000; ++k) flat += "{x}^2_\\alpha\\,";
  const auto flat_problem = check_raw_tex(flat);
  CHECK_FALSE(flat_problem);
  if (flat_problem) FAIL_CHECK(flat_problem->message << " at " << flat_problem->offset);
}

TEST_CASE("an injection attempt in a notation or emit title is an E213 error at the culprit",
          "[latex][raw]") {
  dc::check::CheckOptions opt;
  const auto fr = dc::check::check_source("t.deriv",
                                          "real a\nnotation a \"\\\\alpha\\input{/etc/passwd}\"\n"
                                          "emit e \"\\immediate\\write18{id}\" = a\n"
                                          "notation a \"\\mathbf{a\"\n",
                                          opt);
  REQUIRE(fr.bad_input);
  REQUIRE(fr.diagnostics.size() == 3);
  for (const auto& d : fr.diagnostics) CHECK(d.code == dc::diag::Code::invalid_notation);
  // the caret is on \input, after the escaped backslash of \\alpha (\\ in the source is one byte)
  const auto& src = fr.parsed->source;
  CHECK(src.slice(fr.diagnostics[0].span) == "\\input");
  CHECK(src.location(fr.diagnostics[0].span.begin).column == 20);
  CHECK(src.slice(fr.diagnostics[1].span) == "\\immediate");
  CHECK(fr.diagnostics[1].message.rfind("invalid emit title string: ", 0) == 0);
  CHECK(src.slice(fr.diagnostics[2].span) == "{");
}

TEST_CASE("a problem at the end of a raw TeX string points at the closing quote", "[latex][raw]") {
  dc::check::CheckOptions opt;
  const auto fr =
      dc::check::check_source("t.deriv", "real a\nnotation a \"x^\"\nnotation a \"\"\n", opt);
  REQUIRE(fr.diagnostics.size() == 2);
  const auto& src = fr.parsed->source;
  CHECK(src.slice(fr.diagnostics[0].span) == "^");
  CHECK(src.slice(fr.diagnostics[1].span) == "\"");
  CHECK(src.location(fr.diagnostics[1].span.begin).column == 13);
}

TEST_CASE("CheckOptions::unsafe_tex reaches the type checker: a trusted notation is not E213",
          "[latex][raw]") {
  dc::check::CheckOptions opt;
  const std::string text = "real a\nnotation a \"\\input{x}\"\nclaim c:\n  a = a\nend\n";
  CHECK(dc::check::check_source("t.deriv", text, opt).bad_input);
  opt.unsafe_tex = true;
  CHECK_FALSE(dc::check::check_source("t.deriv", text, opt).bad_input);
}

TEST_CASE("validate_raw_tex reports into a sink at an offset inside the string", "[latex][raw]") {
  // the API item 5's math titles use: a $...$ segment of a title string
  const dc::diag::SourceFile src("t.deriv", "title \"see $\\input{x}$\"\n");
  const dc::diag::Span token{6, 23};
  dc::diag::Sink sink;
  CHECK_FALSE(dc::sema::validate_raw_tex("\\input{x}", {src, token, 5}, "title",
                                         TexTrust::untrusted, sink));
  REQUIRE(sink.all().size() == 1);
  CHECK(src.slice(sink.all()[0].span) == "\\input");
  CHECK(sink.all()[0].message.rfind("invalid title: ", 0) == 0);
  CHECK(dc::sema::validate_raw_tex("x^2", {src, token, 5}, "title", TexTrust::untrusted, sink));
  CHECK(sink.all().size() == 1);
}

TEST_CASE("docs/latex.md lists exactly the allowlisted commands", "[latex][raw][docs]") {
  const char* root = std::getenv("DERIVCHECK_SOURCE_DIR");
  REQUIRE(root);
  std::ifstream in(std::string(root) + "/docs/latex.md");
  REQUIRE(in);
  // the table of the "Raw TeX" section: from its header row to the first line that is not a row
  std::string line, table;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line == "| kind | commands |")
      inside = true;
    else if (inside && line.rfind("|", 0) != 0)
      break;
    if (inside) table += line + "\n";
  }
  REQUIRE_FALSE(table.empty());
  std::set<std::string> documented;
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i] != '\\') continue;
    std::size_t j = i + 1;
    while (j < table.size() && std::isalpha(static_cast<unsigned char>(table[j]))) ++j;
    if (j == i + 1) ++j;  // a control symbol: \, \{ \|
    documented.insert(table.substr(i + 1, j - i - 1));
    i = j - 1;
  }
  std::set<std::string> allowed;
  for (const auto& c : dc::sema::tex_allowlist()) allowed.insert(std::string(c.name));
  for (const auto& d : documented) {
    INFO("documented, not allowed: \\" << d);
    CHECK((allowed.count(d) || d == "omicron"));
  }
  for (const auto& a : allowed) {
    INFO("allowed, not documented: \\" << a);
    CHECK(documented.count(a));
  }
}
