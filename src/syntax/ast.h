#pragma once
// The abstract syntax of a derivation file. It follows the source closely (grouping
// parentheses are kept) so that LaTeX can be printed the way the author wrote it; every node
// has a span.
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "diag/source.h"

namespace dc::syntax {

using diag::SourceFile;
using diag::Span;

struct Expr;
using ExprPtr = std::shared_ptr<Expr>;

struct Expr {
  enum class Kind {
    number,  // text: the literal ("1", "0.5")
    name,    // text: the name
    call,    // text: the function; args: the arguments
    neg,     // args[0]
    add,
    sub,
    mul,
    div,        // args[0] op args[1]
    power,      // args[0] ^ args[1]
    transpose,  // args[0]^T
    vector,     // [a, b, c]
    matrix,     // [[...], [...]]: args are the rows (each a vector node)
    pair,       // (s, v)
    group,      // ( e )
    bars,       // | e |
    index,  // args[0][args[1]] or args[0][args[1], args[2]]: a component or entry (x[1], M[2, 3], q[0])
  };
  Kind kind;
  Span span;
  std::string text;
  std::vector<ExprPtr> args;
  unsigned height =
      1;  // of the tree below; the parser bounds it so no later pass recurses too deep

  static ExprPtr make(Kind k, Span s, std::vector<ExprPtr> args = {}, std::string text = {}) {
    unsigned h = 0;
    for (const auto& a : args) h = a->height > h ? a->height : h;
    return std::make_shared<Expr>(Expr{k, s, std::move(text), std::move(args), h + 1});
  }
};

struct Name {
  std::string text;
  Span span;
};

/// title "..." / source "..."
struct Meta {
  std::string key, value;
  Span span;
};

/// real a, b / vector p, x / vector v = [..] / quaternion q = (q0, v)
struct Declaration {
  enum class Kind { real, vector, quaternion };
  Kind kind;
  std::vector<Name> names;
  ExprPtr init;  // only with a single name
  Span span;
};

struct Let {
  Name name;
  ExprPtr value;
  Span span;
};

struct Def {
  Name name;
  std::vector<Name> params;
  ExprPtr body;
  Span span;
};

/// notation NAME "tex" / notation F(NAME) "tex" (F a one-argument builtin, as in pure(p)).
/// The string is raw TeX: the one place a file may write TeX (validated by sema/raw_tex.h).
struct Notation {
  Name name;
  Name function;  // empty text: a notation for the name itself
  std::string tex;
  Span tex_span, span;
};

/// lhs = rhs, lhs != 0, lhs > 0, lhs >= 0 (assumptions)
struct Relation {
  enum class Kind { eq, ne, gt, ge, lt, le };
  Kind kind;
  ExprPtr lhs, rhs;
  Span span;
};

/// A piece of a block's or table's title: text, or math written between $ signs in the
/// language's expression syntax (`$R_Q(q) = 1/|q|^2 (...)$`): expressions joined by relations.
struct TitlePart {
  std::string text;                       // plain text (when math is empty)
  std::vector<ExprPtr> math;              // e0 op0 e1 op1 e2 ...
  std::vector<Relation::Kind> relations;  // op0, op1, ...
};
using Title = std::vector<TitlePart>;

struct Assume {
  Name name;
  Relation relation;
  Span span;
};

/// `x := EXPR` inside `by NAME[...]`: the claim's generic symbol x replaced by EXPR.
struct Replacement {
  Name symbol;
  ExprPtr expr;
};

/// `by NAME[x := EXPR, ...]`: the cited claim used as an instance (docs/language.md).
struct Instance {
  std::size_t citation = 0;  // index into Step::by: the claim's name
  std::vector<Replacement> replacements;
  Span span;  // from '[' to ']'
};

/// One expression of a chain, with the facts cited for the step that ends in it.
struct Step {
  ExprPtr expr;
  std::vector<Name> by;
  std::vector<Instance> instances;  // the citations of `by` written with [...]
  Span span;
  // where the author wrote \\ inside expr: the offset of the token after each (LaTeX starts
  // an aligned continuation line there); ascending
  std::vector<std::uint32_t> breaks;
  Span equals;  // the '=' before it, where its verdict is reported (empty for a chain's start)
  // that relation: =, or <=, <, >=, > for an inequality (issue 14; ne never)
  Relation::Kind relation = Relation::Kind::eq;
  // `by cases e >= 0` (or >, <=, <): the step is checked under the case and under its
  // complement, and holds when both do (issue 14)
  std::optional<Relation> cases;
  // the first expression of a further equation of a conjunction (`a = b and c = d`: c): no step
  // ends in it, and the step after it starts from it
  bool starts_chain = false;
  Span conjunction;  // the 'and' before it
};

enum class Expectation { proved, refuted };

struct Block {
  enum class Kind { claim, derivation };
  Kind kind;
  Name name;
  std::string title;
  Title title_parts;  // the title with its $...$ math parsed
  std::optional<Expectation> expect;
  Span expect_span;
  bool latex_hide = false;  // `latex: hide`: checked as usual, left out of `derivcheck latex`
  std::vector<Assume> assumes;
  std::vector<Step>
      steps;  // steps[0] is the start; each later one is checked against the one before
  Span span;
  bool has_errors = false;  // the parser reported an error inside the block: it is not checked
};

/// The number of the step that ends in steps[i] (i >= 1, not a chain's start): 1, 2, ...
/// counting the equations of a conjunction on (`a = b and c = d`: steps 1 and 2).
inline unsigned step_number(const Block& b, std::size_t i) {
  unsigned starts = 0;
  for (std::size_t k = 1; k <= i && k < b.steps.size(); ++k)
    starts += b.steps[k].starts_chain ? 1 : 0;
  return unsigned(i) - starts;
}

/// emit NAME "tex" = expr: compute the value of expr and print it as `tex = value` (LaTeX).
struct Emit {
  Name name;
  std::string title;  // raw TeX, validated like a notation string
  Span title_span;
  ExprPtr value;
  Span span;
};

/// table NAME "title": block, block, ...: a table of earlier claims/derivations (LaTeX).
struct Table {
  Name name;
  std::string title;  // plain text, escaped when printed, and $...$ math
  Title title_parts;
  std::vector<Name> rows;
  Span span;
};

/// expand NAME "title": EXPR [towards matrix_of P] end: a derivation that derivcheck writes
/// (docs/expand.md). sema hands the typed expression to the expander (sema/expansion.h) and
/// checks the steps it returns as a derivation named NAME, every span pointing into this block.
struct Expand {
  Name name;
  std::string title;
  Title title_parts;
  ExprPtr expr;  // null when the block is malformed
  Name target;   // the P of `towards matrix_of P`; empty text without a target
  Span span;
  bool has_errors = false;  // the parser reported an error inside the block: it is not expanded
};

using Item =
    std::variant<Meta, Declaration, Let, Def, Notation, Assume, Block, Emit, Table, Expand>;

struct File {
  std::vector<Item> items;
};

}  // namespace dc::syntax
