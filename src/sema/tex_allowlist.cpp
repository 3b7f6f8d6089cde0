#include "sema/tex_allowlist.h"

#include <algorithm>

namespace dc::sema {

namespace {

using A = TexArgs;

using List = std::vector<TexCommand>;

void add(List& list, A args, std::initializer_list<std::string_view> names) {
  for (auto n : names) list.push_back({n, args});
}

// the characters of math mode: letters, operators, relations, symbols, delimiters
void add_math_characters(List& list) {
  // Math characters (\mathchardef or \delimiter in LaTeX, amsmath and amssymb)
  // Greek letters; LaTeX has no \omicron: write o
  add(list, A::math_char,
      {"alpha",  "beta",     "gamma", "delta",  "epsilon", "varepsilon", "zeta",  "eta",
       "theta",  "vartheta", "iota",  "kappa",  "lambda",  "mu",         "nu",    "xi",
       "pi",     "varpi",    "rho",   "varrho", "sigma",   "varsigma",   "tau",   "upsilon",
       "phi",    "varphi",   "chi",   "psi",    "omega",   "Gamma",      "Delta", "Theta",
       "Lambda", "Xi",       "Pi",    "Sigma",  "Upsilon", "Phi",        "Psi",   "Omega"});
  // binary operators and relations
  add(list, A::math_char, {"cdot",       "times",     "div",
                           "pm",         "mp",        "ast",
                           "star",       "circ",      "bullet",
                           "oplus",      "ominus",    "otimes",
                           "odot",       "wedge",     "vee",
                           "cap",        "cup",       "setminus",
                           "le",         "leq",       "ge",
                           "geq",        "ll",        "gg",
                           "approx",     "equiv",     "sim",
                           "simeq",      "propto",    "in",
                           "ni",         "subset",    "subseteq",
                           "supset",     "supseteq",  "perp",
                           "parallel",   "mid",       "to",
                           "rightarrow", "leftarrow", "leftrightarrow",
                           "Rightarrow", "Leftarrow", "Leftrightarrow"});
  // other symbols and delimiters
  add(list, A::math_char,
      {"top",    "bot",       "prime",    "intercal",   "infty",  "partial", "nabla", "ell",
       "imath",  "jmath",     "emptyset", "varnothing", "forall", "exists",  "neg",   "lnot",
       "dagger", "checkmark", "langle",   "rangle",     "lvert",  "rvert",   "lVert", "rVert",
       "lfloor", "rfloor",    "lceil",    "rceil",      "vert",   "Vert",    "|"});
}

// the commands: macros without arguments, function names, spacing, fonts and accents, and the
// commands with arguments
void add_commands(List& list) {
  // Commands without arguments that are macros
  add(list, A::none,
      {"ne", "neq", "notin", "cong", "mapsto", "colon", "implies", "iff", "hbar", "angle", "cdots",
       "ldots", "dots", "vdots", "ddots", "{", "}"});
  // large operators (amsmath makes them macros)
  add(list, A::none,
      {"sum", "prod", "coprod", "bigcup", "bigcap", "bigoplus", "bigotimes", "int", "iint",
       "oint"});
  // function names
  add(list, A::none, {"sin",    "cos",  "tan",  "cot",  "sec", "csc", "arcsin", "arccos",
                      "arctan", "sinh", "cosh", "tanh", "exp", "log", "ln",     "lg",
                      "det",    "dim",  "ker",  "deg",  "arg", "gcd", "lim",    "liminf",
                      "limsup", "max",  "min",  "sup",  "inf", "Pr",  "hom"});
  // spacing
  add(list, A::none, {"quad", "qquad", ",", ";", ":", "!", " "});
  // fonts and accents
  add(list, A::math, {"mathbf",        "boldsymbol",
                      "mathsf",        "mathrm",
                      "mathit",        "mathtt",
                      "mathcal",       "mathbb",
                      "mathfrak",      "operatorname",
                      "bar",           "overline",
                      "underline",     "hat",
                      "widehat",       "tilde",
                      "widetilde",     "vec",
                      "dot",           "ddot",
                      "check",         "breve",
                      "acute",         "grave",
                      "mathring",      "overrightarrow",
                      "overleftarrow", "overbrace",
                      "underbrace"});
  add(list, A::math2, {"frac", "dfrac", "tfrac", "binom", "overset", "underset", "stackrel"});
  add(list, A::root, {"sqrt"});
  add(list, A::text, {"text"});
  add(list, A::left, {"left"});
  add(list, A::right, {"right"});
  add(list, A::delimiter,
      {"big", "Big", "bigg", "Bigg", "bigl", "bigr", "Bigl", "Bigr", "biggl", "biggr", "Biggl",
       "Biggr", "bigm", "Bigm"});
}

List build_allowlist() {
  List list;
  add_math_characters(list);
  add_commands(list);
  return list;
}

}  // namespace

const std::vector<TexCommand>& tex_allowlist() {
  static const std::vector<TexCommand> list = build_allowlist();
  return list;
}

const TexCommand* find_tex_command(std::string_view name) {
  const auto& list = tex_allowlist();
  const auto it =
      std::find_if(list.begin(), list.end(), [&](const TexCommand& c) { return c.name == name; });
  return it == list.end() ? nullptr : &*it;
}

std::vector<std::string> usage_examples(const TexCommand& command) {
  const std::string c = "\\" + std::string(command.name);
  switch (command.args) {
    case A::math_char:
      return {c,           "x" + c + " y^2",  "x^" + c + "_" + c,
              c + "'^2",   "\\mathbf" + c,    "\\sqrt" + c,
              "\\bar" + c, "\\frac" + c + "2"};
    case A::none:
      return {c,       "x" + c + " y^2",      "x^{" + c + "}_{" + c + "}",
              c + "'", "\\mathbf{" + c + "}", "\\frac" + c + "2"};
    case A::math:
      return {c + "{q}",          c + " q^2",    c + "{\\alpha}_1'",
              "x^{" + c + "{y}}", c + "\\alpha", c + "{}"};
    case A::math2:
      return {c + "{a}{b}", c + " ab^2", c + "\\alpha\\beta_{" + c + "{c}{d}}", c + "{}{}"};
    case A::root:
      return {c + "{x}", c + " x^2", c + "[3]{x}_1", c + " [n] {x}", c + "[]{}", c + "[{]}]{x}"};
    case A::text:
      return {c + "{a b}", "x_{" + c + "{max}}^2", c + "{if }x > 0",
              c + "{(1, 2), [a; b]: -+=*/.!?'}"};
    case A::left:
      return {c + "( x \\right)^2", c + ". x \\right|", c + "\\{ \\frac{a}{b} \\right\\}",
              c + "\\langle x, " + c + "[ y \\right] \\right\\rangle",
              c + "\\lVert x \\right\\rVert_2"};
    case A::right: return {};  // with \left
    case A::delimiter: return {c + "(", c + "]^2", c + "\\|", c + "\\langle", c + "/"};
  }
  return {};
}

bool is_delimiter_char(char c) {
  return std::string_view("()[]|/.").find(c) != std::string_view::npos;
}

bool is_delimiter_command(std::string_view name) {
  static const std::vector<std::string_view> names = {
      "{",     "}",      "|",      "langle", "rangle", "lvert", "rvert", "lVert",
      "rVert", "lfloor", "rfloor", "lceil",  "rceil",  "vert",  "Vert"};
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace dc::sema
