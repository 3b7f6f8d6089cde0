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

// The file's one block; the file must have parsed without an error.
const syntax::Block& only_block(const Parsed& p) {
  REQUIRE_FALSE(p.sink.has_errors());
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
  const auto& lhs = *only_block(*p).steps[0].expr;
  REQUIRE(lhs.kind == K::add);
  CHECK(lhs.args[0]->kind == K::neg);
  CHECK(lhs.args[0]->args[0]->kind == K::power);
  CHECK(lhs.args[1]->kind == K::mul);
  CHECK(lhs.args[1]->args[1]->kind == K::transpose);
}

TEST_CASE("a derivation is a chain of lines starting with '=', brackets continue lines",
          "[parser]") {
  auto p = parse(R"(real a
derivation d "t":
    (a,
     [a, a, a])
  = (a, [a,
        a, a]) by x
  = a
end
)");
  const auto& b = only_block(*p);
  CHECK(b.title == "t");
  REQUIRE(b.steps.size() == 3);
  CHECK(b.steps[0].expr->kind == K::pair);
  REQUIRE(b.steps[1].by.size() == 1);
  CHECK(b.steps[1].by[0].text == "x");
}

TEST_CASE("[[...]] is a matrix, [..] a vector, (s, v) a pair, ( e ) a group, |e| bars",
          "[parser]") {
  auto p = parse(
      "real a\nclaim c:\n  [[a,a,a],[a,a,a],[a,a,a]] = [a, a, a] + (a, [a,a,a]) + (a) + "
      "|a|\nend\n");
  const auto& b = only_block(*p);
  CHECK(b.steps[0].expr->kind == K::matrix);
  const auto& r = *b.steps[1].expr;  // ((( v + pair) + group) + bars)
  CHECK(r.args[1]->kind == K::bars);
  CHECK(r.args[0]->args[1]->kind == K::group);
  CHECK(r.args[0]->args[0]->args[1]->kind == K::pair);
  CHECK(r.args[0]->args[0]->args[0]->kind == K::vector);
}

TEST_CASE("expect and assume lines inside a block", "[parser]") {
  auto p = parse(
      "quaternion q\nclaim c:\n  expect refuted\n  assume unit: norm2(q) = 1\n  q = q\nend\n");
  const auto& b = only_block(*p);
  REQUIRE(b.expect);
  CHECK(*b.expect == syntax::Expectation::refuted);
  REQUIRE(b.assumes.size() == 1);
  CHECK(b.assumes[0].name.text == "unit");
  CHECK(b.assumes[0].relation.kind == syntax::Relation::Kind::eq);
}

TEST_CASE("recovery: one run reports an error in every broken block", "[parser][recovery]") {
  auto p = parse(
      "real a\nclaim one:\n  a + = a\nend\nclaim two:\n  (a = a\nend\nclaim three:\n  a = "
      "a\nend\n");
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

namespace {

/// `open` repeated n times around "a", then `close` n times: (((a))) for n = 3.
std::string nested(unsigned n, const std::string& open, const std::string& close) {
  std::string s;
  for (unsigned i = 0; i < n; ++i) s += open;
  s += "a";
  for (unsigned i = 0; i < n; ++i) s += close;
  return s;
}

std::unique_ptr<Parsed> parse_claim(const std::string& lhs) {
  return parse("real a\nclaim c:\n  " + lhs + " = a\nend\n");
}

}  // namespace

TEST_CASE("the nesting limit counts one level per parenthesis, bracket, bar and call",
          "[parser][limits]") {
  // 66 was the old effective limit: each parenthesis counted three times
  for (unsigned n : {66u, 199u, 200u}) {
    INFO(n << " nested parentheses");
    CHECK_FALSE(parse_claim(nested(n, "(", ")"))->sink.has_errors());
    CHECK_FALSE(parse_claim(nested(n, "sqrt(", ")"))->sink.has_errors());
    CHECK_FALSE(parse_claim(nested(n, "|", "|"))->sink.has_errors());
    CHECK_FALSE(parse_claim(nested(n, "-(", ")"))->sink.has_errors());  // a sign is not a level
  }
  auto p = parse_claim(nested(201, "(", ")"));
  REQUIRE(p->sink.error_count() == 1);
  const auto& d = p->sink.all()[0];
  CHECK(d.code == diag::Code::nesting_too_deep);
  CHECK(d.message ==
        "expression nested too deeply: more than 200 levels of parentheses, brackets and calls");
  CHECK(p->src.location(d.span.begin).column ==
        3 + 200);  // at the 201st '(' (the line starts "  ")
  // the kinds add up: 66 * 3 = 198 levels inside the brackets
  const std::string levels198 = nested(66, "(sqrt(|", "|))");
  CHECK(parse_claim("[" + levels198 + ", a, a]")->sink.error_count() == 0);      // 199
  CHECK(parse_claim("[(" + levels198 + "), a, a]")->sink.error_count() == 0);    // 200
  CHECK(parse_claim("[((" + levels198 + ")), a, a]")->sink.error_count() == 1);  // 201
}

TEST_CASE("chains of postfix operators and signs count toward the height limit",
          "[parser][limits]") {
  // Each builds a tree as deep as the chain is long, which later passes recurse over: 10,000 of
  // them would overflow the stack there. They are refused here, with a location.
  const auto chain = [](const std::string& op, unsigned n) {
    std::string s = "a";
    for (unsigned i = 0; i < n; ++i) s += op;
    return s;
  };
  std::string signs(10000, '-');
  // a power of a power is refused (a^b^c), so powers chain between transposes: a^T^1^T^1...
  for (const std::string& lhs :
       {chain("^T", 10000), chain("^T^1", 5000), signs + "a", chain("^T^-1", 5000)}) {
    INFO(lhs.substr(0, 12) << "...");
    auto p = parse_claim(lhs);
    REQUIRE(p->sink.error_count() == 1);
    const auto& d = p->sink.all()[0];
    CHECK(d.code == diag::Code::nesting_too_deep);
    CHECK(d.message == "expression too long: more than 3000 operations in a row");
    CHECK(p->src.location(d.span.begin).line == 3);
  }
  // up to the limit they parse
  CHECK_FALSE(parse_claim(chain("^T", 2999))->sink.has_errors());
  CHECK_FALSE(parse_claim(chain("^T^1", 1499) + "^T")->sink.has_errors());
  CHECK_FALSE(parse_claim(std::string(2999, '-') + "a")->sink.has_errors());
}

TEST_CASE("a power of a power is refused at its second '^': 2^3^2 is 64 or 512", "[parser]") {
  for (const std::string lhs : {"2^3^2", "a^2^3", "a^-1^2", "a^(2)^3", "|a|^2^2"}) {
    INFO(lhs);
    auto p = parse_claim(lhs);
    REQUIRE(p->sink.error_count() == 1);
    const auto& d = p->sink.all()[0];
    CHECK(d.message == "a power of a power: a^b^c could be (a^b)^c or a^(b^c), which differ");
    CHECK(p->src.text().substr(d.span.begin, 1) == "^");
    CHECK(p->src.location(d.span.begin).column == 3 + lhs.rfind('^'));
  }
  // bracketed, or with a transpose or an index between, there is one reading
  for (const std::string lhs : {"(2^3)^2", "2^(3^2)", "a^T^2", "a^2^T", "(a^2)^T^3", "x[1]^2"}) {
    INFO(lhs);
    CHECK_FALSE(parse_claim(lhs)->sink.has_errors());
  }
}

TEST_CASE("arbitrary bytes never crash the front end", "[parser][fuzz]") {
  std::uint64_t state = 0x2545F4914F6CDD1DULL;  // xorshift, fixed seed: repeatable
  for (int round = 0; round < 200; ++round) {
    std::string text;
    const int n = 1 + int(state % 400);
    for (int i = 0; i < n; ++i) {
      state ^= state << 13, state ^= state >> 7, state ^= state << 17;
      static const char alphabet[] =
          "claim derivation end real vector x y ( ) [ ] , : = + - * / ^ T | # \" \n 0 1 .5";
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

TEST_CASE("each step records the '=' before it, where its verdict is reported", "[parser]") {
  const auto p = parse(
      "real a\nderivation d:\n    a + a\n  = 2*a\n  =  a*2\nend\nclaim c:\n  a*a = a^2\nend\n");
  const auto& d = only_block(*p);
  REQUIRE(d.steps.size() == 3);
  CHECK(d.steps[0].equals.end == d.steps[0].equals.begin);  // the chain's start has none
  CHECK(p->src.location(d.steps[1].equals.begin).line == 4);
  CHECK(p->src.location(d.steps[1].equals.begin).column == 3);
  CHECK(p->src.location(d.steps[2].equals.begin).column == 3);
  CHECK(p->src.location(d.steps[2].expr->span.begin).column == 6);  // not the expression's column
  const auto* c = std::get_if<syntax::Block>(&p->file.items.back());
  REQUIRE(c);
  CHECK(p->src.location(c->steps[1].equals.begin).column == 7);
}

TEST_CASE("a block header without ':' is an error there, and the block is kept, not checked",
          "[parser]") {
  const auto p =
      parse("real a\nderivation d \"title\"\n    a\n  = a\nend\nclaim after:\n  a = a\nend\n");
  REQUIRE(p->sink.error_count() == 1);
  const auto& e = p->sink.all().front();
  CHECK(e.message == "expected ':' after the block's name and title, found end of line");
  CHECK(p->src.location(e.span.begin).line == 2);
  std::vector<const syntax::Block*> blocks;
  for (const auto& item : p->file.items)
    if (const auto* b = std::get_if<syntax::Block>(&item)) blocks.push_back(b);
  REQUIRE(blocks.size() == 2);  // before: the block vanished, and with it its 'end'
  CHECK(blocks[0]->name.text == "d");
  CHECK(blocks[0]->has_errors);
  CHECK(blocks[0]->steps.size() == 2);
  CHECK_FALSE(blocks[1]->has_errors);
}

TEST_CASE("syntax errors carry the hint for the usual slip", "[parser][hints]") {
  auto note_of = [](const std::string& line) {
    const auto p = parse("real x, t\nvector p, n\nclaim c:\n  " + line + "\nend\n");
    REQUIRE(p->sink.has_errors());
    const auto& d = p->sink.all().front();
    return d.notes.empty() ? std::string() : d.notes.front();
  };
  CHECK(note_of("S(n)p = cross(n, p)").find("a product needs '*' before 'p'") != std::string::npos);
  CHECK(note_of("p^T n = dot(p, n)").find("dot(x, y)") != std::string::npos);
  CHECK(note_of("cos t = cos(t)").find("cos(t)") != std::string::npos);
  CHECK(note_of("x**2 = x*x").find("x^2") != std::string::npos);
  CHECK(note_of("x == x").find("single '='") != std::string::npos);
  CHECK(note_of("\xCE\xB8 = t").find("write theta") != std::string::npos);  // θ
}

TEST_CASE("an index follows what it indexes: x[1], M[2, 3], (M*x)[2], binding tighter than ^",
          "[parser][issue14]") {
  auto p = parse("vector x\nclaim c:\n  x[1]^2 + cross(x, x)[2] = (x*x^T)[2, 3]\nend\n");
  const auto& b = only_block(*p);
  const auto& lhs = *b.steps[0].expr;
  REQUIRE(lhs.kind == K::add);
  REQUIRE(lhs.args[0]->kind == K::power);
  CHECK(lhs.args[0]->args[0]->kind == K::index);
  CHECK(lhs.args[1]->kind == K::index);
  CHECK(lhs.args[1]->args[0]->kind == K::call);
  const auto& rhs = *b.steps[1].expr;
  REQUIRE(rhs.kind == K::index);
  CHECK(rhs.args.size() == 3);  // the base and two indices
  CHECK(rhs.args[0]->kind == K::group);
}

TEST_CASE("a '[' after a space is not an index", "[parser][issue14]") {
  auto p = parse("vector x\nclaim c:\n  x [1] = x[1]\nend\n");
  CHECK(p->sink.has_errors());  // `x [1]` is two expressions side by side
}

TEST_CASE("three indices are refused", "[parser][issue14]") {
  auto p = parse("vector x\nclaim c:\n  x[1, 2, 3] = 0\nend\n");
  CHECK(p->sink.has_errors());
}

TEST_CASE("a conjunction: each 'and' starts an equation of its own", "[parser][issue14]") {
  auto p = parse("real a, b\nclaim c:\n  a = a and b = b = b by h\n  and a*b = b*a\nend\n");
  const auto& b = only_block(*p);
  REQUIRE(b.steps.size() == 7);
  CHECK_FALSE(b.steps[1].starts_chain);
  CHECK(b.steps[2].starts_chain);
  CHECK(b.steps[4].by.size() == 1);
  CHECK(b.steps[5].starts_chain);
  CHECK(syntax::step_number(b, 1) == 1);
  CHECK(syntax::step_number(b, 3) == 2);
  CHECK(syntax::step_number(b, 4) == 3);
  CHECK(syntax::step_number(b, 6) == 4);
}

TEST_CASE("'and' is for claims, needs an equation before it and '=' after it",
          "[parser][issue14]") {
  CHECK(parse("real a\nderivation d:\n    a\n  = a and a = a\nend\n")->sink.has_errors());
  CHECK(parse("real a\nclaim c:\n  and a = a\nend\n")->sink.has_errors());
  CHECK(parse("real a\nclaim c:\n  a = a and a\nend\n")->sink.has_errors());
  CHECK(parse("real and\n")->sink.has_errors());  // a keyword
}
