#pragma once
// The shapes of expressions, as the type checker gives them (sema::type_in): the expander has
// no typing rules of its own, so it cannot disagree with sema about what an expression is.
#include <optional>

#include "core/type.h"
#include "sema/expansion.h"
#include "sema/program.h"
#include "syntax/ast.h"

namespace dc::expand {

class Types {
 public:
  explicit Types(const sema::Program& program) : program_(program) {}

  /// The shape of e among the program's names; none if it has no type there.
  std::optional<core::Type> of(const syntax::Expr& e) const {
    const core::TermPtr t = sema::type_in(program_, e);
    if (!t) return std::nullopt;
    return t->type;
  }
  bool scalar(const syntax::Expr& e) const { return is(e, &core::Type::is_scalar); }
  bool vector(const syntax::Expr& e) const { return is(e, &core::Type::is_vector); }
  bool quaternion(const syntax::Expr& e) const { return is(e, &core::Type::is_quaternion); }

  const sema::Program& program() const { return program_; }

 private:
  bool is(const syntax::Expr& e, bool (core::Type::*shape)() const) const {
    const auto t = of(e);
    return t && ((*t).*shape)();
  }

  const sema::Program& program_;
};

}  // namespace dc::expand
