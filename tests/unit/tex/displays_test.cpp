// Finding the displays of a LaTeX source and cutting them into chains: what is read, what is
// left alone (comments, inline math, text), and where each piece stands in the file.
#include <catch2/catch.hpp>

#include "tex/displays.h"

namespace {

using dc::tex::scan_tex;

std::string text_of(const dc::tex::Expression& e) {
  std::string out;
  for (const auto& t : e.tokens)
    if (t.kind != dc::tex::MathToken::Kind::end) out += t.text;
  return out;
}

// The displays of `src`, which must be `count` of them.
std::vector<dc::tex::Display> displays_of(const std::string& src, std::size_t count) {
  INFO(src);
  auto doc = scan_tex(src);
  REQUIRE(doc.displays.size() == count);
  return std::move(doc.displays);
}

}  // namespace

TEST_CASE("tex displays: the environments and delimiters that are displays", "[tex]") {
  const auto ds = displays_of(R"(\[ a = b \]
$$ c = d $$
\begin{align*} e &= f \end{align*}
\begin{equation} g = h \end{equation}
\begin{gather} i = j \end{gather}
inline $k = l$ is not a display
)",
                              5);
  CHECK(ds[0].environment == "\\[");
  CHECK(ds[1].environment == "$$");
  CHECK(ds[2].environment == "align*");
  CHECK(text_of(ds[2].expressions[0]) == "e");
  CHECK(text_of(ds[4].expressions[1]) == "j");
}

TEST_CASE("tex displays: comments are never read, \\% is not a comment", "[tex]") {
  const auto ds = displays_of("% \\[ a = b \\]\n\\[ c = d \\] % = e\n\\[ 50\\% = f \\]\n", 2);
  CHECK(text_of(ds[0].expressions[1]) == "d");
  CHECK(text_of(ds[1].expressions[0]) == "50\\%");
}

TEST_CASE("tex displays: rows, continuations, gaps and marks", "[tex]") {
  const auto ds = displays_of(
      "\\begin{align*}\n"
      "  a &= b + c \\\\\n"
      "    &\\quad + d \\\\[2pt]\n"
      "  &\\;\\vdots \\\\\n"
      "  &\\stackrel{*}{=} e, \\label{eq:x} \\\\\n"
      "  &\\overset{(1)}{=} f . \\nonumber\n"
      "\\end{align*}\n",
      1);
  const auto& d = ds[0];
  CHECK(d.not_understood.empty());
  REQUIRE(d.expressions.size() == 4);
  CHECK(text_of(d.expressions[1]) == "b+c\\quad+d");  // the continuation joins its line
  CHECK(text_of(d.expressions[2]) == "e");
  CHECK(text_of(d.expressions[3]) == "f");
  REQUIRE(d.relations.size() == 3);
  CHECK_FALSE(d.relations[0].starred);
  CHECK(d.relations[1].starred);
  CHECK_FALSE(d.relations[2].starred);
}

TEST_CASE("tex displays: a comma before a continuation row is the expression's", "[tex]") {
  const auto ds =
      displays_of("\\begin{align*} a &= (b, \\\\ &\\qquad c), \\\\ &= d. \\end{align*}", 1);
  REQUIRE(ds[0].expressions.size() == 3);
  CHECK(text_of(ds[0].expressions[1]) == "(b,\\qquadc)");
  CHECK(text_of(ds[0].expressions[2]) == "d");
}

TEST_CASE("tex displays: a matrix's rows and columns are not the display's", "[tex]") {
  const auto ds = displays_of("\\[ M = \\begin{bmatrix} a & b \\\\ c & d \\end{bmatrix} \\]", 1);
  REQUIRE(ds[0].expressions.size() == 2);
  CHECK(text_of(ds[0].expressions[1]).find("\\\\") != std::string::npos);
}

TEST_CASE("tex displays: what cannot be a chain says why", "[tex]") {
  const auto ds = displays_of("\\[ a \\le b \\]\n\\[ a + b \\]\n\\[ = b \\]\n", 3);
  CHECK_THAT(ds[0].not_understood, Catch::Contains("\\le"));
  CHECK_THAT(ds[1].not_understood, Catch::Contains("no '='"));
  CHECK_THAT(ds[2].not_understood, Catch::Contains("missing"));
  // dots at the end are not punctuation: the claim `a = b` is not what the slide says
  const auto dots = scan_tex("\\[ a = b + c \\cdots \\]");
  CHECK(text_of(dots.displays[0].expressions[1]) == "b+c\\cdots");
}

TEST_CASE("tex displays: directives, frames and the header", "[tex]") {
  const std::string src =
      "% derivcheck: real a, b;  notation a \"\\alpha; \\beta\"\n"
      "\\begin{frame}[t]{First frame}\n"
      "% derivcheck: skip\n"
      "\\[ a = b \\]\n"
      "\\end{frame}\n"
      "\\begin{frame}\\frametitle{Second}\n"
      "% derivcheck: expect refuted\n"
      "% derivcheck: name wrong\n"
      "\\begin{align*} a &= b % derivcheck: by unit, other\n"
      "\\\\ &= a \\end{align*}\n"
      "\\end{frame}\n"
      "\\[ b = b \\]\n";
  const auto doc = scan_tex(src);
  REQUIRE(doc.header.size() == 2);
  CHECK(doc.header[0].text == "real a, b");
  CHECK(doc.header[1].text == "notation a \"\\alpha; \\beta\"");  // the ; inside the string stays
  CHECK(src.substr(doc.header[1].offset, 8) == "notation");
  REQUIRE(doc.displays.size() == 3);
  CHECK(doc.displays[0].skipped);
  CHECK(doc.displays[0].frame_title == "First frame");
  CHECK(doc.displays[1].expect_refuted);
  CHECK(doc.displays[1].name == "wrong");
  CHECK(doc.displays[1].frame_title == "Second");
  REQUIRE(doc.displays[1].relations.size() == 2);
  CHECK(doc.displays[1].relations[0].cited == std::vector<std::string>{"unit", "other"});
  CHECK(doc.displays[1].relations[1].cited.empty());
  CHECK(doc.displays[2].frame_title.empty());
  CHECK_FALSE(doc.displays[2].skipped);
}

TEST_CASE("tex displays: an unclosed display or group ends at the end of the file", "[tex]") {
  for (const std::string src :
       {"\\[ a = b", "$$ a = ", "\\begin{align} a &= {b", "\\begin{frame}{x", "\\frametitle{"}) {
    INFO(src);
    CHECK_NOTHROW(scan_tex(src));
  }
}

// The fuzzer's find (CI, stop 21): \label, \tag, \intertext, an alignat's column count or an
// aligned's [t] with nothing after it took the body's last token, and the rows were cut from an
// empty list (undefined behaviour; a crash in the release build). Each display now ends where
// its body ends, whatever the filters drop.
TEST_CASE("tex displays: a display whose numbering or alignment takes its whole body", "[tex]") {
  for (const std::string src :
       {"\\begin{alignat}\\end{alignat}", "\\begin{alignat*}{\\end{alignat*}", "\\[\\label\\]",
        "\\[\\tag*\\]", "\\[ \\tag{ \\]", "\\[\\intertext\\]", "\\[\\intertext{a = b\\]",
        "\\begin{equation}\\begin{aligned}[t\\end{equation}", "\\[\\begin{aligned}\\]",
        "\\[\\\\[\\]", "\\begin{align}\\nonumber\\pause\\end{align}"}) {
    INFO(src);
    const auto doc = scan_tex(src);
    REQUIRE(doc.displays.size() == 1);
    CHECK_THAT(doc.displays[0].not_understood, Catch::Contains("no '='"));
    CHECK(doc.displays[0].end <= src.size());
  }
  // and where something is left, the display's one equation ends at the body's end
  const std::string tagged = "\\[ a = b \\tag{1 \\]";
  const auto doc = scan_tex(tagged);
  REQUIRE(doc.displays.size() == 1);
  CHECK(doc.displays[0].not_understood.empty());
}

TEST_CASE("tex displays: a 'by' on a continuation line cites its step, one far from any is stray",
          "[tex]") {
  const auto doc = scan_tex(
      "\\begin{multline*} a = b \\\\\n"
      "  + c % derivcheck: by first\n"
      "\\end{multline*}\n"
      "\\[ d % derivcheck: by second\n"
      "  = e \\] % derivcheck: by third\n"
      "% derivcheck: by nowhere\n"
      "% derivcheck: skip\n");
  REQUIRE(doc.displays.size() == 2);
  CHECK(doc.displays[0].relations[0].cited == std::vector<std::string>{"first"});
  CHECK(doc.displays[1].relations[0].cited == std::vector<std::string>{"second", "third"});
  REQUIRE(doc.stray.size() == 2);
  CHECK_THAT(doc.stray[0].message, Catch::Contains("by nowhere"));
  CHECK_THAT(doc.stray[1].message, Catch::Contains("not followed by a display"));
}

TEST_CASE("tex displays: split, aligned, eqnarray and alignat rows are the display's rows",
          "[tex]") {
  const auto ds = displays_of(
      "\\begin{equation}\\begin{split} a &= b \\\\ &= c \\end{split}\\end{equation}\n"
      "\\[ \\begin{aligned}[t] a &= b \\\\ &= c \\end{aligned} \\]\n"
      "\\begin{eqnarray} a &=& b \\\\ &=& c \\end{eqnarray}\n"
      "\\begin{alignat}{2} a &= b &\\quad& \\\\ &= c \\end{alignat}\n"
      "\\begin{align} a &= b \\pause \\\\ &= c \\end{align}\n"
      "\\begin{align*} a &= b \\intertext{and so} &= c \\end{align*}\n",
      6);
  for (const auto& d : ds) {
    INFO(d.environment);
    CHECK(d.not_understood.empty());
    REQUIRE(d.expressions.size() == 3);
    CHECK(text_of(d.expressions[2]) == "c");
  }
}

TEST_CASE("tex displays: a row with a left side of its own is a new equation, not a continuation",
          "[tex]") {
  const auto ds = displays_of(R"(% derivcheck: name pair
\begin{align*}
  a &= b \\
    &= c \\
  d &= e \\
    &+ f \\
  + g &= h
\end{align*}
)",
                              2);
  CHECK(ds[0].name == "pair");
  CHECK(ds[1].name == "pair_2");
  CHECK(ds[0].relations.size() == 2);
  REQUIRE(ds[1].expressions.size() == 3);
  CHECK(text_of(ds[1].expressions[0]) == "d");
  CHECK(text_of(ds[1].expressions[1]) == "e+f+g");  // rows that start with + continue
  CHECK(ds[1].part == 1);
  CHECK(ds[0].begin == ds[1].begin);
}
