#pragma once
// The TeX commands a notation string, an emit title or --mark may use (raw_tex.h), and how
// each takes its arguments. Every command here is a math symbol, font, accent or construction
// of LaTeX, amsmath or amssymb: none reads or writes a file, defines anything, or changes how
// TeX reads its input, and each expands in a bounded number of steps. docs/latex.md lists them;
// tests/latex/allowlist_test.sh compiles every one of them with pdflatex.
#include <string>
#include <string_view>
#include <vector>

namespace dc::sema {

enum class TexArgs {
  math_char,  // a math character: \alpha, \cdot, \prime (TeX's \mathchardef or \delimiter): it may
              // follow ^ or _ without braces
  none,       // any other command without arguments, a macro: \sin, \quad, \dots, \, (after ^ or
              // _ it must be in braces: TeX would stop with "Missing { inserted")
  math,       // one math argument: \mathbf{q}, \bar x
  math2,      // two: \frac{a}{b}, \overset{*}{=}
  root,       // \sqrt[n]{x}: an optional index in brackets, then one math argument
  text,       // \text{...}: plain text only (letters, digits, spaces, punctuation), in braces
  left,       // \left DELIM ... \right DELIM, balanced within its group
  right,      // the \right that closes a \left
  delimiter,  // \bigl DELIM: one delimiter
};

struct TexCommand {
  std::string_view name;  // without the backslash: "mathbf", or a symbol such as ","
  TexArgs args;
};

/// The allowed commands, in the order docs/latex.md lists them.
const std::vector<TexCommand>& tex_allowlist();

/// The allowed command named `name` (without the backslash), or null.
const TexCommand* find_tex_command(std::string_view name);

/// Strings that use `command` in each way the validator accepts it (as a base with scripts,
/// as an argument, with and without braces): the test suite typesets every one of them.
std::vector<std::string> usage_examples(const TexCommand& command);

/// A delimiter after \left, \right and \bigl...: ( ) [ ] | / . or one of these commands
/// (without the backslash): { } | langle rangle lvert rvert lVert rVert lfloor rfloor lceil
/// rceil vert Vert.
bool is_delimiter_char(char c);
bool is_delimiter_command(std::string_view name);

}  // namespace dc::sema
