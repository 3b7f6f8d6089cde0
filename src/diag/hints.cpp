#include "diag/hints.h"

#include <utility>

namespace dc::diag {

namespace {

using Entry = std::pair<std::string_view, std::string_view>;

// Greek letters, lower and upper case: names are ASCII (docs/language.md), and the LaTeX
// output shows any name as the letter with `notation theta "\theta"`.
constexpr Entry kGreek[] = {
    {"\u03B1", "alpha"},   {"\u03B2", "beta"},    {"\u03B3", "gamma"}, {"\u03B4", "delta"},
    {"\u03B5", "epsilon"}, {"\u03F5", "epsilon"}, {"\u03B6", "zeta"},  {"\u03B7", "eta"},
    {"\u03B8", "theta"},   {"\u03D1", "theta"},   {"\u03B9", "iota"},  {"\u03BA", "kappa"},
    {"\u03BB", "lambda"},  {"\u03BC", "mu"},      {"\u03BD", "nu"},    {"\u03BE", "xi"},
    {"\u03C0", "pi"},      {"\u03C1", "rho"},     {"\u03C3", "sigma"}, {"\u03C4", "tau"},
    {"\u03C5", "upsilon"}, {"\u03C6", "phi"},     {"\u03D5", "phi"},   {"\u03C7", "chi"},
    {"\u03C8", "psi"},     {"\u03C9", "omega"},   {"\u0393", "Gamma"}, {"\u0394", "Delta"},
    {"\u0398", "Theta"},   {"\u039B", "Lambda"},  {"\u039E", "Xi"},    {"\u03A0", "Pi"},
    {"\u03A3", "Sigma"},   {"\u03A6", "Phi"},     {"\u03A8", "Psi"},   {"\u03A9", "Omega"},
};

constexpr Entry kSigns[] = {
    {"\u2260", "write != for 'not equal'"},
    {"\u2264", "write <= for 'less or equal'"},
    {"\u2265", "write >= for 'greater or equal'"},
    {"\u221A", "write sqrt(x) for a square root"},
    {"\u2225", "write |x| for a norm"},
    {"\u2016", "write |x| for a norm"},
    {"\u22C5", "write dot(x, y) for the scalar product"},
    {"\u00B7", "write dot(x, y) for the scalar product"},
    {"\u2218", "write * for a product"},
    {"\u2217", "write * for a product"},
    {"\u00D7", "write cross(x, y) for the cross product"},
    {"\u2297", "write x*y^T for the outer product"},
    {"\u1D40", "write x^T for the transpose"},
    {"\u00B2", "write x^2 for a square"},
    {"\u00B3", "write x^3 for a cube"},
    {"\u207B\u00B9", "write inv(q) or q^-1 for an inverse"},
    {"\u0304", "write conj(q) for the conjugate (q with a bar)"},
    {"\u2032", "names are letters, digits and _: write q_prime or q2 for q'"},
    {"'", "names are letters, digits and _: write q_prime or q2 for q'"},
    {"\u2019", "names are letters, digits and _: write q_prime or q2 for q'"},
    {"\u2211", "sums are written out with +"},
    {"\u2202", "derivatives are not part of the language: write the derivative you mean"},
    {"\u221E", "infinity is not a number in the language"},
    {"\u2208", "there are no sets: declare the name with real, vector or quaternion"},
    {"\u2192", "a step is written with '=' on the next line"},
    {"\u21D2", "a step is written with '=' on the next line"},
    {"\u2261", "write = (each step is an equation)"},
    {"\u2248", "write = (derivcheck decides equality exactly)"},
};

constexpr Entry kNames[] = {
    {"I", "the 3x3 identity matrix is I3"},
    {"Id", "the 3x3 identity matrix is I3"},
    {"E", "the 3x3 identity matrix is I3"},
    {"I_3", "the 3x3 identity matrix is I3"},
    {"eye", "the 3x3 identity matrix is I3"},
    {"identity", "the 3x3 identity matrix is I3"},
    {"transpose", "the transpose is written x^T"},
    {"T", "the transpose is written x^T"},
    {"tr", "the trace is trace(M)"},
    {"Tr", "the trace is trace(M)"},
    {"skew", "the skew matrix of x is S(x), with S(x)*y = cross(x, y)"},
    {"hat", "the skew matrix of x is S(x), with S(x)*y = cross(x, y)"},
    {"conjugate", "the conjugate is conj(q)"},
    {"bar", "the conjugate is conj(q)"},
    {"inverse",
     "the inverse is inv(q) for a quaternion, inv(M) or M^-1 for a matrix (or 1/q for a scalar)"},
    {"Re", "the scalar part of a quaternion is re(q)"},
    {"Im", "the vector part of a quaternion is vec(q)"},
    {"im", "the vector part of a quaternion is vec(q)"},
    {"Vec", "the vector part of a quaternion is vec(q)"},
    {"normalize", "the unit vector x/|x| is N(x)"},
    {"unit", "the unit vector x/|x| is N(x)"},
    {"length", "the norm is |x| (or norm(x)); its square norm2(x)"},
    {"arccos", "the inverse cosine is acos(x), in [0, pi]"},
    {"atan", "the angle of a point (x, y) is atan2(y, x)"},
    {"ln", "the natural logarithm is log(x)"},
    {"cdot", "the scalar product is dot(x, y)"},
    {"times", "the cross product is cross(x, y)"},
    {"dotp", "the scalar product is dot(x, y)"},
    {"mat", "the matrix of a linear map is matrix_of(e, p)"},
};

bool starts_expression(std::string_view kind) {
  return kind == "name" || kind == "number" || kind == "(";
}
bool ends_expression(std::string_view kind) {
  return kind == "name" || kind == "number" || kind == ")" || kind == "]";
}

}  // namespace

std::string character_hint(std::string_view c) {
  for (const auto& [letter, name] : kGreek)
    if (c.substr(0, letter.size()) == letter)
      return "write " + std::string(name) + " for " + std::string(letter) +
             ": names are ASCII; `notation " + std::string(name) + " \"\\" + std::string(name) +
             "\"` shows it as the letter in LaTeX";
  for (const auto& [sign, hint] : kSigns)
    if (c.substr(0, sign.size()) == sign) return std::string(hint);
  return "";
}

std::string unknown_name_hint(std::string_view name) {
  for (const auto& [n, hint] : kNames)
    if (name == n) return std::string(hint);
  return "";
}

std::vector<std::string> syntax_hints(std::string_view expected, TokenView before2,
                                      TokenView before, TokenView found) {
  // x**2
  if (found.text == "*" && before.text == "*")
    return {"write x^2 for a power ('**' is not an operator)"};
  // a == b, a := b
  if (found.text == "=" && before.text == "=") return {"a step is written with a single '='"};
  if (found.text == "=" && before.text == ":") return {"a step is written with '=' (not ':=')"};
  // S(n)x, 2x, x^T y, cos t: two expressions side by side where a step must end
  if (expected == "end of line" && ends_expression(before.kind) && starts_expression(found.kind)) {
    if (before.text == "T" && before2.text == "^")
      return {"for the scalar product write dot(x, y) (or x^T*y): a product needs '*'"};
    std::string hint = "a product needs '*' before '" + std::string(found.text) + "' (S(n)*x, 2*x)";
    if (before.kind == "name" && found.kind == "name")
      hint += "; a function call needs parentheses: " + std::string(before.text) + "(" +
              std::string(found.text) + ")";
    return {hint};
  }
  return {};
}

}  // namespace dc::diag
