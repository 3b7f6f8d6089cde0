#pragma once
// The built-in functions and constants of the language, in one table: the type checker, the
// LaTeX printer and the docs all read it.
#include <optional>
#include <string_view>

#include "core/term.h"

namespace dc::sema {

struct Builtin {
  std::string_view name;
  int arity;  // -1: a constant (I3, pi), used without parentheses
  core::Op op;
  std::string_view signature;  // for diagnostics and docs
};

const Builtin* find_builtin(std::string_view name);

/// Every builtin, for docs and "did you mean" suggestions.
const std::vector<Builtin>& builtins();

}  // namespace dc::sema
