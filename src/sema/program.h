#pragma once
// What the type checker makes of a file: declared symbols, the notation table, and for every
// block its steps as pairs of typed terms ready for the checker.
#include <map>
#include <string>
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

struct CheckedStep {
  core::TermPtr lhs, rhs;
  const syntax::Step* from = nullptr;  // the expression before the '='
  const syntax::Step* to = nullptr;    // the expression after it; its citations are the step's
  unsigned index = 0;                  // 1-based step number in the block
};

struct CheckedBlock {
  const syntax::Block* ast = nullptr;
  bool well_typed = true;
  std::vector<Assumption> assumptions;  // in force for every step
  std::vector<CheckedStep> steps;
};

/// A declared vector or quaternion, by name (for conditions such as |q| = 1 that the checker
/// tries when a step fails in general).
struct NamedValue {
  std::string name;
  core::TermPtr term;
};

struct Program {
  const syntax::File* ast = nullptr;
  std::vector<NamedValue> named_values;       // vectors and quaternions, in declaration order
  std::string title, source;
  std::vector<SymbolInfo> symbols;            // in declaration order
  std::map<std::string, std::string> notation;  // name -> raw TeX
  std::vector<Assumption> assumptions;        // file level, cited with `by`
  std::vector<CheckedBlock> blocks;

  const SymbolInfo* symbol_info(const GiNaC::symbol& s) const;
};

}  // namespace dc::sema
