// `expand` blocks in the grammar: what the parser reads (and where it reports a malformed
// block), the hand-off through sema (the generated steps are checked once, at the block), and
// E310 for an expression the rules do not cover.
#include <catch2/catch.hpp>

#include "check/check_file.h"
#include "diag/render.h"
#include "expand/block_expander.h"
#include "sema/elaborate.h"
#include "syntax/parser.h"

namespace {

using dc::check::CheckOptions;

const std::string kHead =
    "real q0\n"
    "vector v, p\n"
    "quaternion q = (q0, v)\n"
    "quaternion g\n";

struct Parsed {
  dc::diag::SourceFile src;
  dc::diag::Sink sink;
  dc::syntax::File file;
};

std::unique_ptr<Parsed> parse(const std::string& text) {
  auto p = std::make_unique<Parsed>(Parsed{dc::diag::SourceFile("b.deriv", text), {}, {}});
  p->file = dc::syntax::parse(p->src, p->sink);
  return p;
}

// The first line of every diagnostic, rendered: "b.deriv:6:3: error: ... [E101]".
std::vector<std::string> errors(const Parsed& p) {
  std::vector<std::string> out;
  for (const auto& d : p.sink.all()) {
    const std::string r = dc::diag::render(d, p.src);
    out.push_back(r.substr(0, r.find('\n')));
  }
  return out;
}

const dc::syntax::Expand* the_expand(const Parsed& p) {
  for (const auto& item : p.file.items)
    if (const auto* x = std::get_if<dc::syntax::Expand>(&item)) return x;
  return nullptr;
}

bool has_block(const Parsed& p, const std::string& name) {
  for (const auto& item : p.file.items)
    if (const auto* b = std::get_if<dc::syntax::Block>(&item); b && b->name.text == name)
      return true;
  return false;
}

}  // namespace

TEST_CASE("the parser reads an expand block: name, title, expression and target",
          "[expand][syntax]") {
  const auto p = parse(
      kHead +
      "expand qpq \"slide $R(q)$\":\n  q*pure(p)*conj(q) towards matrix_of p  # a comment\nend\n");
  CHECK(p->sink.all().empty());
  const auto* x = the_expand(*p);
  REQUIRE(x);
  CHECK(x->name.text == "qpq");
  CHECK(x->title == "slide $R(q)$");
  CHECK(x->title_parts.size() == 2);  // the text and the math
  CHECK(p->src.slice(x->expr->span) == "q*pure(p)*conj(q)");
  CHECK(x->target.text == "p");
  CHECK_FALSE(x->has_errors);
  CHECK(p->src.location(x->span.begin).line == 5);
  CHECK(p->src.location(x->span.end).line == 7);  // through its 'end'
  // without a target
  const auto q = parse(kHead + "expand e:\n  q*q\nend\n");
  REQUIRE(the_expand(*q));
  CHECK(the_expand(*q)->target.text.empty());
  CHECK(q->sink.all().empty());
}

TEST_CASE("a malformed expand block is reported at file:line:col, and what follows is still read",
          "[expand][syntax]") {
  auto first_error = [](const std::string& body) {
    const auto p = parse(kHead + body + "claim after:\n  q0 = q0\nend\n");
    INFO(body);
    CHECK(has_block(*p, "after"));  // recovery: the next statement is read
    const auto* x = the_expand(*p);
    CHECK((x && x->has_errors));  // the block stays, not expanded
    const auto e = errors(*p);
    REQUIRE_FALSE(e.empty());
    return e.front();
  };
  CHECK(first_error("expand e:\n  q*pure(p) towards p\nend\n") ==
        "b.deriv:6:21: error: expected 'matrix_of' after 'towards', found 'p' [E101]");
  CHECK(first_error("expand e: pure(v)*pure(p)\nend\n") ==
        "b.deriv:5:11: error: the expression of an expand block goes on a line of its own [E101]");
  CHECK(first_error("expand e\n  q*q\nend\n") ==
        "b.deriv:5:9: error: expected ':' after the expand block's name and title, found end of "
        "line [E101]");
  CHECK(first_error("expand e:\n  q*q\n  q*q\nend\n") ==
        "b.deriv:7:3: error: expected 'end' (an expand block holds one expression), found 'q' "
        "[E101]");
  CHECK(first_error("expand e:\nend\n") ==
        "b.deriv:6:1: error: expected the expression to expand, found 'end' [E101]");
  CHECK(first_error("expand e:\n  q*q\n") ==
        "b.deriv:5:8: error: expand block 'e' is not closed [E102]");
  CHECK(first_error("expand e:\n  q*(q\nend\n")
            .find("b.deriv:7:1: error: expected ')' to close the bracket") == 0);
}

TEST_CASE("expand is a keyword: it cannot name anything", "[expand][syntax]") {
  const auto p = parse("real expand\n");
  REQUIRE_FALSE(errors(*p).empty());
  CHECK(errors(*p).front().find("[E210]") != std::string::npos);
}

TEST_CASE("an expand block is one derivation, checked once, reported at the block",
          "[expand][blocks]") {
  const std::string text =
      kHead + "assume unit: norm2(q) = 1\n\nexpand e \"q conj(q)\":\n  q*conj(q)\nend\n";
  const auto r = dc::check::check_source("b.deriv", text, CheckOptions{});
  for (const auto& d : r.rendered_diagnostics) INFO(d);
  REQUIRE_FALSE(r.bad_input);
  REQUIRE(r.blocks.size() == 1);
  const auto& b = r.blocks[0];
  CHECK(b.name == "e");
  CHECK(b.title == "q conj(q)");
  CHECK(b.line == 7);
  CHECK(b.met);
  REQUIRE(b.steps.size() >= 2);
  for (const auto& s : b.steps) {
    CHECK(s.line == 8);  // every step at the block's expression
    CHECK(s.column == 3);
  }
  CHECK(b.steps.front().lhs_text ==
        "q*conj(q)");  // the generated steps as printed, not the block's source
  CHECK(b.steps.front().rhs_text == "(q0, v)*(q0, -v)");
  CHECK(b.steps.back().rhs_text == "(1, 0)");
  CHECK(b.steps.back().cited == std::vector<std::string>{"unit"});
  // the program holds the written derivation, owned by its checked block
  const auto& cb = r.parsed->program.blocks.at(0);
  REQUIRE(cb.generated);
  CHECK(cb.ast == cb.generated.get());
  CHECK(cb.steps.size() == b.steps.size());
}

TEST_CASE(
    "an expression the rules do not cover is E310 at the expression; the block stays, not checked",
    "[expand][errors]") {
  const std::string text = kHead + "\nexpand e:\n  g*pure(p)\nend\nclaim after:\n  q0 = q0\nend\n";
  const auto r = dc::check::check_source("b.deriv", text, CheckOptions{});
  CHECK(r.bad_input);
  REQUIRE(r.diagnostics.size() == 1);
  CHECK(r.diagnostics[0].code == dc::diag::Code::cannot_expand);
  CHECK(r.rendered_diagnostics[0].find(
            "b.deriv:7:3: error: cannot expand: cannot unfold the quaternion 'g'") == 0);
  CHECK(r.rendered_diagnostics[0].find("[E310]") != std::string::npos);
  REQUIRE(r.blocks.size() == 2);
  CHECK_FALSE(r.blocks[0].well_typed);
  CHECK(r.blocks[1].met);  // the rest of the file is checked
  // a type error in the expression is sema's, reported once, and not E310
  const auto t =
      dc::check::check_source("b.deriv", kHead + "expand e:\n  q*pure(q0)\nend\n", CheckOptions{});
  REQUIRE(t.diagnostics.size() == 1);
  CHECK(t.diagnostics[0].code == dc::diag::Code::shape_mismatch);
  // the name is taken like a derivation's
  const auto d = dc::check::check_source(
      "b.deriv", kHead + "expand e:\n  q*q\nend\nclaim e:\n  q0 = q0\nend\n", CheckOptions{});
  CHECK(d.bad_input);
  CHECK(d.rendered_diagnostics.at(0).find("[E202]") != std::string::npos);
}

TEST_CASE("without an expander, sema refuses an expand block (E310) rather than skipping it",
          "[expand][errors]") {
  const auto p = parse(kHead + "expand e:\n  q*q\nend\n");
  dc::diag::Sink sink;
  const auto prog = dc::sema::elaborate(p->file, p->src, sink);
  REQUIRE(sink.all().size() == 1);
  CHECK(sink.all()[0].code == dc::diag::Code::cannot_expand);
  REQUIRE(prog.blocks.size() == 1);
  CHECK_FALSE(prog.blocks[0].well_typed);
  // with it, the same program has the derivation
  dc::diag::Sink sink2;
  const auto prog2 = dc::sema::elaborate(p->file, p->src, sink2, dc::sema::TexTrust::untrusted,
                                         &dc::expand::block_expander());
  CHECK_FALSE(sink2.has_errors());
  REQUIRE(prog2.blocks.size() == 1);
  CHECK(prog2.blocks[0].well_typed);
  CHECK(prog2.blocks[0].expansion == the_expand(*p));
}
