#include "report/latex/tex_source_condition.h"

#include <variant>

#include "report/latex/tex_expr.h"
#include "syntax/parser.h"

namespace dc::report::latex {

std::optional<std::string> tex_source_condition(const check::ShownCondition& c,
                                                const TexNames& names) {
  const std::string suffix = " != 0";
  const std::string& t = c.text;
  if (!c.nonzero || t.rfind("det(", 0) != 0 || t.size() <= suffix.size() ||
      t.compare(t.size() - suffix.size(), suffix.size(), suffix) != 0)
    return std::nullopt;
  // the condition's left side as the one step of a claim: the parser's own expression grammar
  std::string text = "claim c:\n  ";
  text += t.substr(0, t.size() - suffix.size());
  text += " = 0\nend\n";
  const diag::SourceFile file("<condition>", text);
  diag::Sink sink;
  const syntax::File parsed = syntax::parse(file, sink);
  if (sink.has_errors() || parsed.items.size() != 1) return std::nullopt;
  const auto* block = std::get_if<syntax::Block>(&parsed.items[0]);
  if (!block || block->steps.size() != 2 || !block->steps[0].expr) return std::nullopt;
  std::string out = tex_expr(*block->steps[0].expr, names);
  out += " \\neq 0";
  return out;
}

}  // namespace dc::report::latex
