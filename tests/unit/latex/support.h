#pragma once
// Helpers for the LaTeX tests: check a small source text and print one of its emits.
#include <catch2/catch.hpp>

#include <string>

#include "check/check_file.h"
#include "report/latex/tex_expr.h"
#include "report/latex/tex_poly.h"

namespace dc::test {

inline check::FileResult check_text(const std::string& text,
                                    const std::string& path = "test.deriv") {
  check::CheckOptions opt;
  auto fr = check::check_source(path, text, opt);
  std::string diags;
  for (const auto& d : fr.rendered_diagnostics) diags += d;
  INFO(diags);
  REQUIRE_FALSE(fr.bad_input);
  return fr;
}

/// The TeX of expr as written, after the declarations.
inline std::string tex_of(const std::string& decls, const std::string& expr,
                          report::latex::ParenStyle style = report::latex::ParenStyle::author) {
  const auto fr = check_text(decls + "\nemit e \"e\" = " + expr + "\n");
  const auto& prog = fr.parsed->program;
  const report::latex::TexNames names(prog, prog.emits.back().notation);
  return report::latex::tex_expr(*prog.emits.back().ast->value, names, style);
}

/// The TeX of expr's exact value, after the declarations.
inline std::string value_of(const std::string& decls, const std::string& expr) {
  const auto fr = check_text(decls + "\nemit e \"e\" = " + expr + "\n");
  const auto& prog = fr.parsed->program;
  const report::latex::TexNames names(prog, prog.emits.back().notation);
  const report::latex::TexPoly poly(names, report::latex::known_squares(prog, names));
  REQUIRE(fr.emits.size() == 1);
  return poly.value(fr.emits.back().value);
}

}  // namespace dc::test
