#pragma once
// What the type checker makes of a file: declared symbols, the notation table, and for every
// block its steps as pairs of typed terms ready for the checker.
#include <map>
#include <optional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/term.h"
#include "syntax/ast.h"

namespace dc::sema {

/// A real symbol the file declared, directly (real a) or as a component (vector p -> p1, p2, p3).
struct SymbolInfo {
  std::string name;
  GiNaC::symbol symbol;
  std::string group;  // "p" for p1, p2, p3; "g" for g0..g3; "" for a real
  enum class Group { none, vector, quaternion } group_kind = Group::none;
};

/// An assumption, elaborated: lhs REL rhs with both sides typed terms.
struct Assumption {
  std::string name;
  syntax::Relation::Kind relation;
  core::TermPtr lhs, rhs;
  const syntax::Assume* ast = nullptr;
};

/// A claim cited in `by`: as an instance `NAME[x := EXPR, ...]` (its generic symbols replaced),
/// or by its name alone, which the checker first tries to match (issue 15).
struct CheckedInstance {
  struct Replacement {
    std::string name;             // "g"
    core::TermPtr generic, term;  // g's term (its fresh symbols) and what replaces it
  };
  std::size_t block = 0;  // the claim, an index into Program::blocks (an earlier block)
  std::vector<Replacement> replacements;  // empty: cited by its name alone
  // for reports: the citation as written ("compose[g := q1, h := q2*q3]"), and each equation of
  // the claim with the replacements written in ("R(q1*(q2*q3)) = R(q1)*R(q2*q3)")
  std::string text;
  std::vector<std::string> expected;
  const syntax::Name* citation = nullptr;
  const syntax::Instance* ast = nullptr;  // null: cited by its name alone
};

struct CheckedStep {
  core::TermPtr lhs, rhs;
  const syntax::Step* from = nullptr;  // the expression before the '='
  const syntax::Step* to = nullptr;    // the expression after it; its citations are the step's
  unsigned index = 0;                  // 1-based step number in the block
  syntax::Relation::Kind relation =
      syntax::Relation::Kind::eq;          // =, or an inequality's <=, <, >=, >
  std::optional<Assumption> cases{};       // `by cases e >= 0`: the first case (check/cases_step.h)
  std::vector<CheckedInstance> instances;  // the claims among its citations
};

/// Notations are in force from their line on, until the name is given another one (a lecture
/// switches notation too: "explicitly, using q_0 = q"); every rendered item keeps the table that
/// was in force where it stands. Keys are names ("q") or one-argument calls ("pure(p)").
using NotationTable = std::map<std::string, std::string>;

struct CheckedBlock {
  const syntax::Block* ast = nullptr;
  // an `expand` block: the block it was written from, and the derivation the expander wrote for
  // it (ast points at it; its steps' spans point into the expand block)
  const syntax::Expand* expansion = nullptr;
  std::shared_ptr<const syntax::Block> generated;
  bool well_typed = true;
  std::vector<Assumption> assumptions;  // in force for every step
  std::vector<CheckedStep> steps;
  NotationTable notation;  // in force at the block
  // a claim's generic names (declared without a value) that its steps use, with their terms:
  // what a citation of it may replace
  std::vector<std::pair<std::string, core::TermPtr>> generics;
};

/// A name the file bound to a value (declared or `let`), with its term: printers need its shape.
struct NamedValue {
  std::string name;
  core::TermPtr term;
  bool declared =
      false;  // `real`/`vector`/`quaternion` (fresh symbols or an initial value), not `let`
};

/// emit NAME "tex" = expr
struct CheckedEmit {
  const syntax::Emit* ast = nullptr;
  core::TermPtr term;  // null when the expression had an error
  NotationTable notation;
};

/// table NAME "title": rows
struct CheckedTable {
  const syntax::Table* ast = nullptr;
  std::vector<std::size_t> rows;  // indices into Program::blocks
  NotationTable notation;
};

struct Program {
  const syntax::File* ast = nullptr;
  std::string title, source;
  std::vector<SymbolInfo> symbols;      // in declaration order
  NotationTable notation;               // name -> raw TeX, as at the end of the file
  std::vector<Assumption> assumptions;  // file level, cited with `by`
  std::vector<CheckedBlock> blocks;
  std::vector<NamedValue> names;  // in binding order
  std::vector<CheckedEmit> emits;
  std::vector<CheckedTable> tables;

  /// What a later layer derives from the program once and reuses for every step (the checker's
  /// vocabulary, check/recognise.h): kept here so that it lives and dies with the program.
  mutable std::shared_ptr<const void> derived;
  mutable const Program* derived_for =
      nullptr;  // the program `derived` was made for (not a copy of it)

  const SymbolInfo* symbol_info(const GiNaC::symbol& s) const;
  const NamedValue* named_value(std::string_view name) const;
  /// A file-level or block-level assumption by name (block may be null).
  const Assumption* assumption(std::string_view name, const CheckedBlock* block) const;
};

}  // namespace dc::sema
