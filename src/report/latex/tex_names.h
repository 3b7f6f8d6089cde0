#pragma once
// How names and symbols print in TeX: the author's `notation` where one is in force, otherwise
// the slides' conventions (docs/latex.md):
//   - a name prints as itself with trailing digits or the part after '_' as a subscript
//     (q1 -> q_1, x_max -> x_{\mathrm{max}}); Greek names as Greek letters (theta -> \theta);
//     other names of several letters in \mathit (lam -> \mathit{lam});
//   - a vector name in \boldsymbol, a quaternion name in \mathbf (bold upright quaternion, bold
//     italic vector, plain scalar, as on the slides);
//   - a component of a vector or quaternion prints as its owner's letter with the index as a
//     subscript: v2 -> v_2, and with `notation v "\boldsymbol{q}"` in force, v2 -> q_2;
//   - a one-argument call such as pure(p) uses `notation pure(p) "..."` when there is one.
#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <string_view>

#include "core/type.h"
#include "sema/program.h"

namespace dc::report::latex {

class TexNames {
 public:
  TexNames(const sema::Program& program, const sema::NotationTable& notation)
      : program_(program), notation_(notation) {}

  /// A name bound in the file (declaration or let), or a builtin constant (I3, pi).
  std::string name(std::string_view name) const;
  /// The shape of a bound name (scalar for unknown names).
  core::Type type_of(std::string_view name) const;
  /// A symbol of the algebra (a real, or a component of a vector or quaternion).
  std::string symbol(const GiNaC::symbol& s) const;
  /// The author's notation for f(arg), if one is in force.
  std::optional<std::string> call(std::string_view f, std::string_view arg) const;
  /// A function the file defined with `def`: its notation, or its name (upright when longer
  /// than a letter).
  std::string function(std::string_view name) const;

  const sema::Program& program() const { return program_; }

 private:
  const sema::Program& program_;
  const sema::NotationTable& notation_;
};

/// The default TeX for a name of the given shape (no notation): see the rules above.
std::string default_name_tex(std::string_view name, const core::Type& type);

/// "\alpha" for "alpha" and the other Greek letter names; empty otherwise.
std::string greek(std::string_view name);

/// x_{sub} with braces only when the subscript is longer than one character.
std::string subscript(std::string_view base, std::string_view sub);
/// x^{sup} likewise.
std::string superscript(std::string_view base, std::string_view sup);

}  // namespace dc::report::latex
