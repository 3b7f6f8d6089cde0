#pragma once
// The hand-off of an `expand` block (syntax::Expand) from the type checker to the expander.
// sema cannot call src/expand/ (which sits above it and uses its types), so it calls this
// interface, which expand implements and check_source passes in. What comes back is untrusted
// syntax: sema types the steps like any derivation's, and the core checks them.
#include <string>
#include <vector>

#include "core/term.h"
#include "sema/program.h"
#include "syntax/ast.h"

namespace dc::sema {

/// An expand block, its expression typed, and the program as it stands before the block: the
/// names, assumptions and claims the expansion may use.
struct ExpansionRequest {
  const syntax::Expand& block;
  const core::Term& term;
  const Program& program;
};

/// The steps of the derivation written for the block (steps[0] is its expression), each span
/// pointing into the block; or, when the rules do not cover the expression, why (error E310).
struct Expansion {
  std::vector<syntax::Step> steps;
  std::string error;
  std::vector<std::string> notes;
};

class Expander {
 public:
  virtual ~Expander() = default;
  virtual Expansion expand(const ExpansionRequest& request) const = 0;
};

/// The typed term of an expression among the program's names (declared values, `let`s, `def`s
/// and the components of declared vectors and quaternions), or null if it has no type there (an
/// unknown name, a shape error). Reports nothing: this is how the expander asks for types.
core::TermPtr type_in(const Program& program, const syntax::Expr& e);

}  // namespace dc::sema
