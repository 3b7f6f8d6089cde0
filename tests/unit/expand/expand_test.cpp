// derivcheck expand: the printer, each rewriting rule (checked by the checker, which compares
// the two sides exactly and with the Eigen twin at random points), the three products of the
// slides with golden files, and a wrong rule that the checker must catch.
#include <catch2/catch.hpp>

#include <random>

#include "core/evaluate.h"

#include "check/check_file.h"
#include "expand/command.h"
#include "syntax/print.h"
#include "support/golden.h"

namespace {

using dc::check::CheckOptions;
using dc::check::Verdict;

const std::string kHeader =
    "real q0, a, b\n"
    "vector x, y, z, p, w\n"
    "quaternion q = (q0, w)\n"
    "claim outer \"Outer product and skew matrix\":\n"
    "  x*x^T = S(x)^2 + |x|^2*I3\n"
    "end\n";

struct Checked {
  dc::check::FileResult result;
  const dc::sema::Program& program() const { return result.parsed->program; }
  const dc::syntax::File& ast() const { return result.parsed->ast; }
};

Checked header_file(const std::string& extra = {}) {
  Checked c{dc::check::check_source("header.deriv", kHeader + extra, CheckOptions{})};
  REQUIRE_FALSE(c.result.bad_input);
  return c;
}

std::string normal(const std::string& expr, const std::string& target = {}) {
  const auto f = header_file();
  dc::expand::ExpandOptions o;
  o.target = target;
  return dc::expand::normal_form(f.program(), *dc::expand::parse_expression(expr), o);
}

// The claim `lhs = rhs` in the header's declarations, as the checker sees it.
Verdict verdict_of(const std::string& lhs, const std::string& rhs, const std::string& cite = {}) {
  const auto r = dc::check::check_source(
      "rule.deriv", kHeader + "claim rule:\n  " + lhs + " = " + rhs + cite + "\nend\n",
      CheckOptions{});
  REQUIRE_FALSE(r.bad_input);
  REQUIRE(r.blocks.size() == 2);
  REQUIRE(r.blocks[1].steps.size() == 1);
  return r.blocks[1].steps[0].verdict();
}

// Every step of the block of a checked file, evaluated in components at random integer points
// (independently of the checker's proof): both sides agree exactly.
void agree_at_random_points(const dc::check::FileResult& r, const std::string& block,
                            unsigned points = 5) {
  REQUIRE(r.parsed);
  const auto& prog = r.parsed->program;
  std::mt19937 rng(20);
  std::uniform_int_distribution<int> coord(-9, 9);
  for (unsigned k = 0; k < points; ++k) {
    GiNaC::exmap at;
    for (const auto& s : prog.symbols) at[s.symbol] = coord(rng);
    for (const auto& b : prog.blocks) {
      if (b.ast->name.text != block) continue;
      for (const auto& st : b.steps) {
        dc::core::Domain d1, d2;
        const auto l = dc::core::evaluate(*st.lhs, d1), rr = dc::core::evaluate(*st.rhs, d2);
        REQUIRE(l.c.size() == rr.c.size());
        // where an assumption is used the sides agree on its surface only: skip those steps
        if (!st.to->by.empty()) continue;
        for (std::size_t i = 0; i < l.c.size(); ++i) {
          INFO("block " << b.ast->name.text << ", step " << st.index << ", component " << i);
          CHECK((l.c[i] - rr.c[i]).subs(at).expand().is_zero());
        }
      }
    }
  }
}

// A rule instance: the normal form is the expected text, the checker proves input = output,
// and the two agree in components at random points.
void rule(const std::string& input, const std::string& expected, const std::string& target = {}) {
  INFO(input);
  const std::string got = normal(input, target);
  CHECK(got == expected);
  CHECK(verdict_of(input, got) == Verdict::proved);
  agree_at_random_points(
      dc::check::check_source("rule.deriv",
                              kHeader + "claim rule:\n  " + input + " = " + got + "\nend\n",
                              CheckOptions{}),
      "rule");
}

std::string reprint(const std::string& text) {
  return dc::syntax::print_expr(*dc::expand::parse_expression(text));
}

dc::expand::Outcome expand(const std::string& file, const std::string& expr,
                           const std::string& target) {
  // the path relative to the source tree, so the output does not depend on the checkout
  const std::string text = dc::test::read_text(dc::test::source_dir() / file);
  return dc::expand::expand_in_file(file, text, {expr, target, "", "", "0.1.0"}, CheckOptions{});
}

}  // namespace

TEST_CASE("printer: print, parse, print is a fixed point with minimal parentheses",
          "[expand][print]") {
  for (const std::string s : {"a + b*c",
                              "a - (b + c)",
                              "(a + b)*c",
                              "-a*b",
                              "-(a*b)",
                              "a*(-b)",
                              "a^2",
                              "(-a)^2",
                              "(a^2)^3",
                              "-a^2",
                              "x^T",
                              "(x*y^T)^T",
                              "S(x)^2",
                              "a/b*c",
                              "a/(b*c)",
                              "1/2*a",
                              "|x|^2",
                              "(q0, w)*(0, p)*(q0, -w)",
                              "(0, (q0^2*I3 + 2*q0*S(w))*p)",
                              "dot(x, cross(y, z))",
                              "a^-1",
                              "[a, b, 0]",
                              "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]",
                              "a - b - c",
                              "a - (b - c)",
                              "q*pure(p)*conj(q)",
                              "(q0*(q0*p - cross(p, w)) + dot(p, w)*w)"}) {
    INFO(s);
    const std::string once = reprint(s);
    CHECK(reprint(once) == once);
    CHECK(once == s);
  }
  CHECK(reprint("((a)) + ((b*c))") ==
        "((a)) + ((b*c))");  // grouping parentheses are kept as written
}

TEST_CASE("rules: linearity of dot and cross", "[expand][rules]") {
  rule("cross(x + y, 2*z)", "2*cross(x, z) + 2*cross(y, z)");
  rule("dot(a*x - y, z + x)", "a*dot(x, z) + a*|x|^2 - dot(y, z) - dot(y, x)");
  rule("cross(x, a*y - b*z)", "a*cross(x, y) - b*cross(x, z)");
  rule("(a + b)*(x - y)", "a*x - a*y + b*x - b*y");
}

TEST_CASE("rules: a x a = 0 and a.(a x b) = 0", "[expand][rules]") {
  rule("cross(x, x) + y", "y");
  rule("cross(a*x, 2*x)", "0");
  rule("dot(x, cross(x, y)) + dot(y, cross(x, y)) + a", "a");
}

TEST_CASE("rules: a x b = -b x a combines like terms, dot is symmetric", "[expand][rules]") {
  rule("cross(x, y) + cross(y, x)", "0");
  rule("cross(x, y) - cross(y, x)", "2*cross(x, y)");
  rule("dot(x, y) - dot(y, x) + dot(x, y)", "dot(x, y)");
  // triple products in one orientation: y.(z x x) = x.(y x z)
  rule("dot(y, cross(z, x)) - dot(x, cross(y, z))", "0");
  rule("dot(y, cross(x, z))", "-dot(x, cross(y, z))");
}

TEST_CASE("rules: a x (b x c) = b(a.c) - c(a.b)", "[expand][rules]") {
  rule("cross(x, cross(y, z))", "dot(x, z)*y - dot(x, y)*z");
  rule("cross(cross(x, y), z)", "dot(x, z)*y - dot(y, z)*x");
  rule("dot(cross(x, y), cross(x, y))", "|x|^2*|y|^2 - dot(y, x)^2");
  // towards p, a x (b x p) is kept for S_a S_b p
  rule("cross(x, cross(y, p))", "cross(x, cross(y, p))", "p");
  rule("cross(x, cross(p, y))", "-cross(x, cross(y, p))", "p");
}

TEST_CASE("rules: the matrix form, collect, x x^T and |q| = 1, each step checked",
          "[expand][rules]") {
  // small products exercising each rule; the checker must prove every generated step
  const std::string file = kHeader + "assume unit: norm2(q) = 1\nassume unit_x: norm2(x) = 1\n";
  for (const auto& [expr, target] :
       std::vector<std::pair<std::string, std::string>>{{"pure(x)*pure(p)", "p"},
                                                        {"pure(p)*pure(x)", "p"},
                                                        {"q*pure(p)", "p"},
                                                        {"pure(x)*pure(p)*pure(x)", "p"},
                                                        {"pure(x)*pure(p)*pure(x)", ""},
                                                        {"q*pure(p)*conj(q)", "p"},
                                                        {"q*conj(q)", ""},
                                                        {"(a, x)*(b, y)", ""},
                                                        {"pure(x)*pure(y)*pure(z)", ""}}) {
    INFO(expr << " towards '" << target << "'");
    const auto out =
        dc::expand::expand_in_file("rules.deriv", file, {expr, target, "", "", ""}, CheckOptions{});
    INFO(out.block);
    CHECK(out.proved);
    CHECK(out.result().steps.size() >= 2);
    agree_at_random_points(out.checked, out.name, 2);
  }
}

TEST_CASE("rules: x x^T = S_x^2 + |x|^2 I3 and |q| = 1 are cited where used", "[expand][rules]") {
  const auto out = expand("derivations/rotation_unit.deriv", "q*pure(p)*conj(q)", "p");
  REQUIRE(out.proved);
  const std::string last = out.block.substr(out.block.rfind("  = "));
  CHECK(last.find("(0, (I3 + 2*q0*S(v) + 2*S(v)^2)*p) by unit, outer") != std::string::npos);
}

TEST_CASE("rules: |q| = 1 as s^2 + |w|^2 = 1 on the scalar part", "[expand][rules]") {
  const std::string file = kHeader + "assume unit: norm2(q) = 1\n";
  const auto out =
      dc::expand::expand_in_file("unit.deriv", file, {"q*conj(q)", "", "", "", ""}, CheckOptions{});
  INFO(out.block);
  CHECK(out.proved);
  CHECK(out.block.find("= (1, 0) by unit") != std::string::npos);
}

TEST_CASE("golden: expand q p conj(q) reproduces slide 20 and is checked", "[expand][golden]") {
  const auto out = expand("derivations/rotation_unit.deriv", "q*pure(p)*conj(q)", "p");
  INFO(out.block);
  CHECK(out.proved);
  CHECK(out.result().met);
  agree_at_random_points(out.checked, out.name);
  dc::test::check_golden("tests/golden/expand/qpq.deriv", out.block);
  dc::test::check_golden("tests/golden/expand/qpq.tex", out.latex);
}

TEST_CASE("golden: expand the reflection n p n", "[expand][golden]") {
  const auto out = expand("derivations/reflections.deriv", "pure(n)*pure(p)*pure(n)", "");
  INFO(out.block);
  CHECK(out.proved);
  CHECK(out.block.find("= (0, p - 2*dot(p, n)*n) by unit_n") != std::string::npos);
  agree_at_random_points(out.checked, out.name);
  dc::test::check_golden("tests/golden/expand/reflection.deriv", out.block);
  dc::test::check_golden("tests/golden/expand/reflection.tex", out.latex);
}

TEST_CASE("golden: expand two reflections m n p n m towards matrix_of p", "[expand][golden]") {
  const auto out =
      expand("derivations/reflections.deriv", "pure(m)*pure(n)*pure(p)*pure(n)*pure(m)", "p");
  INFO(out.block);
  CHECK(out.proved);
  agree_at_random_points(out.checked, out.name, 2);
  dc::test::check_golden("tests/golden/expand/two_reflections.deriv", out.block);
  dc::test::check_golden("tests/golden/expand/two_reflections.tex", out.latex);
}

TEST_CASE("a wrong rule a x b -> b x a injected into a generated derivation is refuted",
          "[expand][soundness]") {
  const std::string file = "derivations/rotation_unit.deriv";
  const std::string text = dc::test::read_text(dc::test::source_dir() / file);
  const auto out = expand(file, "q*pure(p)*conj(q)", "p");
  REQUIRE(out.proved);
  // the product-rule step on the right pair, with p x v written v x p
  std::string block = out.block;
  const std::string good = "= (q0, v)*(dot(p, v), q0*p - cross(p, v))";
  const auto at = block.find(good);
  REQUIRE(at != std::string::npos);
  block.replace(at, good.size(), "= (q0, v)*(dot(p, v), q0*p - cross(v, p))");
  const auto r = dc::check::check_source(file, text + "\n" + block, CheckOptions{});
  REQUIRE_FALSE(r.bad_input);
  const auto& b = r.blocks.back();
  REQUIRE(b.name == "expansion");
  REQUIRE(b.steps.size() >= 2);
  CHECK(b.steps[1].verdict() == Verdict::refuted);
  CHECK_FALSE(b.met);
  // and the same wrong rule in the matrix form: q0 S(v) for -q0 p x v with the sign flipped
  std::string block2 = out.block;
  const std::string m = "(0, (q0^2*I3 + q0*S(v) + v*v^T + q0*S(v) + S(v)^2)*p)";
  const auto at2 = block2.find(m);
  REQUIRE(at2 != std::string::npos);
  block2.replace(at2, m.size(), "(0, (q0^2*I3 - q0*S(v) + v*v^T + q0*S(v) + S(v)^2)*p)");
  const auto r2 = dc::check::check_source(file, text + "\n" + block2, CheckOptions{});
  CHECK(
      std::any_of(r2.blocks.back().steps.begin(), r2.blocks.back().steps.end(),
                  [](const dc::check::StepResult& s) { return s.verdict() == Verdict::refuted; }));
}

TEST_CASE("expand refuses what its rules do not cover", "[expand][errors]") {
  const std::string file = kHeader + "quaternion g\n";
  auto refuses = [&](const std::string& expr, const std::string& target = {}) {
    INFO(expr);
    CHECK_THROWS_AS(
        dc::expand::expand_in_file("e.deriv", file, {expr, target, "", "", ""}, CheckOptions{}),
        dc::expand::ExpandError);
  };
  refuses("q");               // not a product
  refuses("g*pure(p)");       // a generic quaternion has no pair to unfold
  refuses("q*pure(p)", "a");  // the target is not a vector
  refuses("q*pure(p");        // does not parse
  refuses("q*pure(p)*conj(q)",
          "x");  // not linear in x... x does not occur: the p terms have no matrix form
  CHECK_THROWS_AS(dc::expand::expand_in_file("e.deriv", "vector x\nvector x\n",
                                             {"pure(x)*pure(x)", "", "", "", ""}, CheckOptions{}),
                  dc::expand::ExpandError);  // the file has errors
}

TEST_CASE("expand blocks in files are read by the parser, expanded in type checking and checked",
          "[expand][blocks]") {
  const std::string file = "tests/golden/expand/block.deriv";
  const std::string text = dc::test::read_text(dc::test::source_dir() / file);
  const auto r = dc::check::check_source(file, text, CheckOptions{});
  REQUIRE(r.parsed);
  const auto& items =
      r.parsed->ast.items;  // the parser read the block, and sema checked what expand wrote for it
  REQUIRE(std::count_if(items.begin(), items.end(), [](const auto& i) {
            return std::holds_alternative<dc::syntax::Expand>(i);
          }) == 1);
  CHECK(r.parsed->program.blocks.at(1).expansion != nullptr);
  for (const auto& d : r.rendered_diagnostics) INFO(d);
  REQUIRE_FALSE(r.bad_input);
  REQUIRE(r.blocks.size() == 3);
  CHECK(r.blocks[1].name == "qpq");
  CHECK(r.blocks[1].kind == "derivation");
  CHECK(r.blocks[1].steps.size() == 6);
  for (const auto& b : r.blocks) CHECK(b.met);
  // line numbers after the block are those of the file as written
  CHECK(r.blocks[2].line == 19);
  CHECK(r.blocks[1].line == 15);
}

TEST_CASE("a malformed or unexpandable expand block is bad input", "[expand][blocks]") {
  const std::string head = "vector p, x\nquaternion g\nreal a\n";
  auto bad = [&](const std::string& body, const std::string& code) {
    INFO(body);
    const auto r = dc::check::check_source("b.deriv", head + body, CheckOptions{});
    CHECK(r.bad_input);
    bool found = false;
    for (const auto& d : r.rendered_diagnostics)
      found = found || d.find("[" + code + "]") != std::string::npos;
    CHECK(found);
  };
  bad("expand e:\n  g*pure(p)\nend\n", "E310");     // a generic quaternion has no pair to unfold
  bad("expand e:\n  pure(x)*pure(p)\n", "E102");    // not closed
  bad("expand e: pure(x)*pure(p)\nend\n", "E101");  // the expression goes on its own line
  bad("expand e:\n  pure(x)*pure(p) towards matrix_of a\nend\n",
      "E310");  // the target is not a vector
  // a wrong generated step would be refuted like any other: the checker is the judge
  const auto ok = dc::check::check_source("b.deriv", head + "expand e:\n  pure(x)*pure(p)\nend\n",
                                          CheckOptions{});
  CHECK_FALSE(ok.bad_input);
  CHECK(ok.blocks.at(0).met);
}
