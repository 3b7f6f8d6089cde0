// The parser: the shapes it builds, newlines inside brackets, chains, and recovery.
#include <catch2/catch.hpp>

#include "syntax/lexer.h"
#include "syntax/parser.h"

using namespace dc;
using syntax::Expr;
using K = syntax::Expr::Kind;

namespace {

struct Parsed {
  diag::SourceFile src;
  diag::Sink sink;
  syntax::File file;
};

std::unique_ptr<Parsed> parse(const std::string& text) {
  auto p = std::make_unique<Parsed>(Parsed{diag::SourceFile("t.deriv", text), {}, {}});
  p->file = syntax::parse(p->src, p->sink);
  return p;
}

const syntax::Block& only_block(const Parsed& p) {
  for (const auto& item : p.file.items)
    if (const auto* b = std::get_if<syntax::Block>(&item)) return *b;
  FAIL("no block");
  throw;
}

}  // namespace

TEST_CASE("numbers are exact decimals", "[lexer]") {
  diag::Sink sink;
  const diag::SourceFile f("t", "0.5 12 .25 2x");
  const auto toks = syntax::lex(f, sink);
  CHECK(toks[0].kind == syntax::Tok::number);
  CHECK(toks[2].text == ".25");
  CHECK(toks[3].kind == syntax::Tok::invalid);  // 2x
  CHECK(sink.error_count() == 1);
}

TEST_CASE("precedence: unary minus binds looser than ^, products before sums", "[parser]") {
  auto p = parse("real a, b\nclaim c:\n  -a^2 + a*b^T = 0\nend\n");
  REQUIRE_FALSE(p->sink.has_errors());
  const auto& lhs = *only_block(*p).steps[0].expr;
  REQUIRE(lhs.kind == K::add);
  CHECK(lhs.args[0]->kind == K::neg);
  CHECK(lhs.args[0]->args[0]->kind == K::power);
  CHECK(lhs.args[1]->kind == K::mul);
  CHECK(lhs.args[1]->args[1]->kind == K::transpose);
}

TEST_CASE("a derivation is a chain of lines starting with '='; brackets continue lines", "[parser]") {
  auto p = parse("real a\nderivation d \"t\":\n    (a,\n     [a, a, a])\n  = (a, [a,\n        a, a]) by x\n  = a\nend\n");
  REQUIRE_FALSE(p->sink.has_errors());
  const auto& b = only_block(*p);
  CHECK(b.title == "t");
  REQUIRE(b.steps.size() == 3);
  CHECK(b.steps[0].expr->kind == K::pair);
  REQUIRE(b.steps[1].by.size() == 1);
  CHECK(b.steps[1].by[0].text == "x");
}

TEST_CASE("[[...]] is a matrix, [..] a vector, (s, v) a pair, ( e ) a group, |e| bars", "[parser]") {
  auto p = parse("real a\nclaim c:\n  [[a,a,a],[a,a,a],[a,a,a]] = [a, a, a] + (a, [a,a,a]) + (a) + |a|\nend\n");
  REQUIRE_FALSE(p->sink.has_errors());
  const auto& b = only_block(*p);
  CHECK(b.steps[0].expr->kind == K::matrix);
  const auto& r = *b.steps[1].expr;  // ((( v + pair) + group) + bars)
  CHECK(r.args[1]->kind == K::bars);
  CHECK(r.args[0]->args[1]->kind == K::group);
  CHECK(r.args[0]->args[0]->args[1]->kind == K::pair);
  CHECK(r.args[0]->args[0]->args[0]->kind == K::vector);
}

TEST_CASE("expect and assume lines inside a block", "[parser]") {
  auto p = parse("quaternion q\nclaim c:\n  expect refuted\n  assume unit: norm2(q) = 1\n  q = q\nend\n");
  REQUIRE_FALSE(p->sink.has_errors());
  const auto& b = only_block(*p);
  REQUIRE(b.expect);
  CHECK(*b.expect == syntax::Expectation::refuted);
  REQUIRE(b.assumes.size() == 1);
  CHECK(b.assumes[0].name.text == "unit");
  CHECK(b.assumes[0].relation.kind == syntax::Relation::Kind::eq);
}

TEST_CASE("recovery: one run reports an error in every broken block", "[parser][recovery]") {
  auto p = parse("real a\nclaim one:\n  a + = a\nend\nclaim two:\n  (a = a\nend\nclaim three:\n  a = a\nend\n");
  CHECK(p->sink.error_count() == 2);
  int blocks = 0, broken = 0;
  for (const auto& item : p->file.items)
    if (const auto* b = std::get_if<syntax::Block>(&item)) ++blocks, broken += b->has_errors;
  CHECK(blocks == 3);
  CHECK(broken == 2);
}

TEST_CASE("a block left open ends at the next block, with a diagnostic", "[parser][recovery]") {
  auto p = parse("real a\nclaim one:\n  a = a\nclaim two:\n  a = a\nend\n");
  REQUIRE(p->sink.error_count() == 1);
  CHECK(p->sink.all()[0].code == diag::Code::unclosed_block);
}

TEST_CASE("nesting and length limits give diagnostics, not crashes", "[parser][limits]") {
  std::string deep(5000, '(');
  deep += "a" + std::string(5000, ')');
  auto p = parse("real a\nclaim c:\n  " + deep + " = a\nend\n");
  REQUIRE(p->sink.has_errors());
  CHECK(p->sink.all()[0].code == diag::Code::nesting_too_deep);
  std::string longsum = "a";
  for (int i = 0; i < 100000; ++i) longsum += "+a";
  auto q = parse("real a\nclaim c:\n  " + longsum + " = a\nend\n");
  REQUIRE(q->sink.has_errors());
  CHECK(q->sink.all()[0].code == diag::Code::nesting_too_deep);
}

TEST_CASE("arbitrary bytes never crash the front end", "[parser][fuzz]") {
  std::uint64_t state = 0x2545F4914F6CDD1DULL;  // xorshift, fixed seed: repeatable
  for (int round = 0; round < 200; ++round) {
    std::string text;
    const int n = 1 + int(state % 400);
    for (int i = 0; i < n; ++i) {
      state ^= state << 13, state ^= state >> 7, state ^= state << 17;
      static const char alphabet[] = "claim derivation end real vector x y ( ) [ ] , : = + - * / ^ T | # \" \n 0 1 .5";
      text += (state % 3 == 0) ? char(state >> 8) : alphabet[(state >> 16) % (sizeof alphabet - 1)];
    }
    auto p = parse(text);
    for (const auto& d : p->sink.all()) {
      CHECK(d.span.begin <= text.size());
      CHECK(d.span.end <= text.size());
      CHECK_FALSE(d.message.empty());
    }
  }
}
