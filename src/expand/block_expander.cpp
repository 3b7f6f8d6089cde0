#include "expand/block_expander.h"

#include "expand/expand.h"
#include "syntax/print.h"
#include "sema/type_name.h"

namespace dc::expand {

namespace {

syntax::ExprPtr at_span(const syntax::Expr& e, syntax::Span at) {
  std::vector<syntax::ExprPtr> args;
  for (const auto& a : e.args) args.push_back(at_span(*a, at));
  return syntax::Expr::make(e.kind, at, std::move(args), e.text);
}

// The step as the file language has it: printed and read back (so it is the tree the text of
// `derivcheck expand` parses to), reported at the block's expression.
syntax::Step written(const Step& s, syntax::Span at) {
  syntax::Step out;
  out.expr = at_span(*parse_expression(print_expr(*s.expr)), at);
  out.span = at;
  for (const auto& b : s.by) out.by.push_back({b, at});
  return out;
}

class BlockExpander final : public sema::Expander {
 public:
  sema::Expansion expand(const sema::ExpansionRequest& request) const override {
    sema::Expansion out;
    const syntax::Expand& block = request.block;
    try {
      if (!request.term.type.is_quaternion())
        throw ExpandError("'" + print_expr(*block.expr) + "' is a " +
                          sema::type_name(request.term.type) + ", not a quaternion");
      for (const Step& s : expand_steps(request.program, *block.expr, {block.target.text}))
        out.steps.push_back(written(s, block.expr->span));
    } catch (const ExpandError& e) {
      out.steps.clear();
      out.error = std::string("cannot expand: ") + e.what();
      out.notes = {
          "expand takes a product of quaternions: named quaternions declared as pairs, pure(x), "
          "conj(...)"};
    }
    return out;
  }
};

}  // namespace

const sema::Expander& block_expander() {
  static const BlockExpander instance;
  return instance;
}

}  // namespace dc::expand
