// The expression printer: source expressions in the author's notation, with the author's
// parentheses (or, with --parens minimal, only those precedence needs).
#include <catch2/catch.hpp>

#include "latex/support.h"

using dc::test::tex_of;

namespace {

// the slides' notation (Förstner 5a): q = (q, \boldsymbol{q}), pure quaternion \mathbf{p} = (0, \boldsymbol{p})
const std::string kSlides = R"(real q0
vector v, p
quaternion q = (q0, v)
notation q "\mathbf{q}"
notation v "\boldsymbol{q}"
notation q0 "q"
notation pure(p) "\mathbf{p}"
)";

}  // namespace

TEST_CASE("the issue's examples print in the slides' notation", "[latex][expr]") {
  CHECK(tex_of(kSlides, "q*pure(p)*conj(q)") == "\\mathbf{q}\\mathbf{p}\\overline{\\mathbf{q}}");
  CHECK(tex_of(kSlides, "(q0, v)*(0, p)") == "(q, \\boldsymbol{q})(0, \\boldsymbol{p})");
  CHECK(tex_of(kSlides, "S(v)^2") == "S_{\\boldsymbol{q}}^2");
  CHECK(tex_of(kSlides, "v*v^T") == "\\boldsymbol{q}\\boldsymbol{q}^{\\mathsf{T}}");
  CHECK(tex_of(kSlides, "dot(v, p)") == "\\boldsymbol{q} \\cdot \\boldsymbol{p}");
  CHECK(tex_of(kSlides, "cross(v, p)") == "\\boldsymbol{q} \\times \\boldsymbol{p}");
  CHECK(tex_of(kSlides, "|p|") == "|\\boldsymbol{p}|");
  CHECK(tex_of(kSlides, "norm2(q)") == "|\\mathbf{q}|^2");
  CHECK(tex_of(kSlides, "I3") == "I_3");
  CHECK(tex_of(kSlides, "N(p)") == "N(\\boldsymbol{p})");
  CHECK(tex_of(kSlides, "inv(q)") == "\\mathbf{q}^{-1}");
  CHECK(tex_of(kSlides, "conj(q)/norm2(q)") == "\\frac{\\overline{\\mathbf{q}}}{|\\mathbf{q}|^2}");
  CHECK(tex_of(kSlides, "(0, (q0^2*I3 + 2*q0*S(v) + v*v^T + S(v)^2)*p)") ==
        "(0, (q^2I_3 + 2qS_{\\boldsymbol{q}} + \\boldsymbol{q}\\boldsymbol{q}^{\\mathsf{T}} + "
        "S_{\\boldsymbol{q}}^2)\\boldsymbol{p})");
}

TEST_CASE("pure(x) without a notation prints as the pair it is", "[latex][expr]") {
  CHECK(tex_of(kSlides, "pure(v)") == "(0, \\boldsymbol{q})");
  CHECK(tex_of(kSlides, "pure(cross(v, p))") == "(0, \\boldsymbol{q} \\times \\boldsymbol{p})");
}

TEST_CASE("minimal parentheses (--parens minimal): only the parentheses precedence needs",
          "[latex][expr]") {
  const std::string d = "real a, b, c\nvector x, y, z\n";
  auto tex_of = [](const std::string& decls, const std::string& e) {
    return dc::test::tex_of(decls, e, dc::report::latex::ParenStyle::minimal);
  };
  CHECK(tex_of(d, "((a))") == "a");
  CHECK(tex_of(d, "(a + b)*c") == "(a + b)c");
  CHECK(tex_of(d, "a*(b + c)") == "a(b + c)");
  CHECK(tex_of(d, "(a*b)*c") == "abc");
  CHECK(tex_of(d, "a + (b + c)") == "a + b + c");
  CHECK(tex_of(d, "a + (b - c)") == "a + b - c");
  CHECK(tex_of(d, "a - (b + c)") == "a - (b + c)");
  CHECK(tex_of(d, "a - (b - c)") == "a - (b - c)");
  CHECK(tex_of(d, "(a - b) - c") == "a - b - c");
  CHECK(tex_of(d, "-(a + b)") == "-(a + b)");
  CHECK(tex_of(d, "-a*b") == "-ab");
  CHECK(tex_of(d, "a*(-b)") == "a(-b)");
  CHECK(tex_of(d, "a + (-b)") == "a + (-b)");
  CHECK(tex_of(d, "-(-a)") == "-(-a)");
  CHECK(tex_of(d, "(a^2)^3") == "(a^2)^3");
  CHECK(tex_of(d, "(-a)^2") == "(-a)^2");
  CHECK(tex_of(d, "-a^2") == "-a^2");
  CHECK(tex_of(d, "(a*b)^2") == "(ab)^2");
  CHECK(tex_of(d, "(a/b)^2") == "\\left(\\frac{a}{b}\\right)^2");
  CHECK(tex_of(d, "a^-1") == "a^{-1}");
  CHECK(tex_of(d, "a^10") == "a^{10}");
  CHECK(tex_of(d, "(a + b)/(c - a)") == "\\frac{a + b}{c - a}");
  CHECK(tex_of(d, "|a - b|") == "|a - b|");
}

TEST_CASE("the author's parentheses are kept: a regrouping step shows its grouping",
          "[latex][expr]") {
  const std::string d = "real a, b, c\nvector x, y, z\n";
  CHECK(tex_of(d, "((a))") == "((a))");
  CHECK(tex_of(d, "(a*b)*c") == "(ab)c");
  CHECK(tex_of(d, "a*(b*c)") == "a(bc)");
  CHECK(tex_of(d, "a + (b + c)") == "a + (b + c)");
  CHECK(tex_of(d, "(a - b) - c") == "(a - b) - c");
  CHECK(tex_of(d, "-(a + b)") == "-(a + b)");
  CHECK(tex_of(d, "(a + b)*c") == "(a + b)c");  // precedence needs them as well: one pair, not two
  // the two reflections of the slides: m(npn)m = (mn)p(nm)
  CHECK(tex_of(kSlides, "pure(p)*(q*pure(p)*q)*pure(p)") ==
        "\\mathbf{p}(\\mathbf{q}\\mathbf{p}\\mathbf{q})\\mathbf{p}");
  CHECK(tex_of(kSlides, "(pure(p)*q)*pure(p)*(q*pure(p))") ==
        "(\\mathbf{p}\\mathbf{q})\\mathbf{p}(\\mathbf{q}\\mathbf{p})");
  // where the layout shows the grouping, the pair would only add noise
  CHECK(tex_of(d, "(a + b)/(c - a)") == "\\frac{a + b}{c - a}");
  CHECK(tex_of(d, "a^(10)") == "a^{10}");
  CHECK(tex_of(d, "sqrt((a + b))") == "\\sqrt{a + b}");
  CHECK(tex_of(d, "|(a - b)|") == "|a - b|");
  CHECK(tex_of(d, "dot((x + y), z)") ==
        "(\\boldsymbol{x} + \\boldsymbol{y}) \\cdot \\boldsymbol{z}");
  CHECK(tex_of(d, "(a/b)*c") == "\\frac{a}{b}c");  // the fraction bar groups the quotient
  CHECK(tex_of(d, "((a/b))^2") ==
        "\\left(\\frac{a}{b}\\right)^2");  // precedence still needs one pair
}

TEST_CASE("dot and cross: operands that are products of their own kind get parentheses",
          "[latex][expr]") {
  const std::string d = "real a\nvector x, y, z\n";
  CHECK(tex_of(d, "dot(x, y)*z") == "(\\boldsymbol{x} \\cdot \\boldsymbol{y})\\boldsymbol{z}");
  CHECK(tex_of(d, "a*dot(x, y)") == "a(\\boldsymbol{x} \\cdot \\boldsymbol{y})");
  CHECK(tex_of(d, "cross(x, cross(y, z))") ==
        "\\boldsymbol{x} \\times (\\boldsymbol{y} \\times \\boldsymbol{z})");
  CHECK(tex_of(d, "cross(cross(x, y), z)") ==
        "(\\boldsymbol{x} \\times \\boldsymbol{y}) \\times \\boldsymbol{z}");
  CHECK(tex_of(d, "dot(a*x, y)") == "a\\boldsymbol{x} \\cdot \\boldsymbol{y}");
  CHECK(tex_of(d, "dot(x + y, z)") == "(\\boldsymbol{x} + \\boldsymbol{y}) \\cdot \\boldsymbol{z}");
  CHECK(tex_of(d, "(-dot(x, y), cross(x, y))") ==
        "(-\\boldsymbol{x} \\cdot \\boldsymbol{y}, \\boldsymbol{x} \\times \\boldsymbol{y})");
  CHECK(tex_of(d, "a - dot(x, y)") == "a - \\boldsymbol{x} \\cdot \\boldsymbol{y}");
  CHECK(tex_of(d, "x^T*y") == "\\boldsymbol{x}^{\\mathsf{T}}\\boldsymbol{y}");
}

TEST_CASE("juxtaposition never glues a number or a control word to its neighbour",
          "[latex][expr]") {
  const std::string d = "real a, lam\nnotation lam \"\\lambda\"\nvector x\n";
  CHECK(tex_of(d, "lam*a") == "\\lambda a");
  CHECK(tex_of(d, "lam*x") == "\\lambda\\boldsymbol{x}");
  CHECK(tex_of(d, "2*3") == "2 \\cdot 3");
  CHECK(tex_of(d, "a*2") == "a \\cdot 2");
  CHECK(tex_of(d, "2*(1/2)") == "2 \\cdot \\frac{1}{2}");
  CHECK(tex_of(d, "2*a") == "2a");
}

TEST_CASE("overlines side by side are kept apart", "[latex][expr]") {
  CHECK(tex_of(kSlides, "conj(q)*conj(q)") == "\\overline{\\mathbf{q}}\\,\\overline{\\mathbf{q}}");
  CHECK(tex_of(kSlides, "conj(q*q)") == "\\overline{\\mathbf{q}\\mathbf{q}}");
}

TEST_CASE("trigonometric functions as the slides write them", "[latex][expr]") {
  const std::string d = "real theta\nvector r\n";
  CHECK(tex_of(d, "sin(theta)") == "\\sin\\theta");
  CHECK(tex_of(d, "cos(theta/2)") == "\\cos\\frac{\\theta}{2}");
  CHECK(tex_of(d, "1 - 2*sin(theta/2)^2") == "1 - 2\\sin^2\\frac{\\theta}{2}");
  CHECK(tex_of(d, "I3 + sin(theta)*S(r) + (1 - cos(theta))*S(r)^2") ==
        "I_3 + \\sin\\theta\\,S_{\\boldsymbol{r}} + (1 - \\cos\\theta)S_{\\boldsymbol{r}}^2");
  CHECK(tex_of(d, "cos(theta + 1)") == "\\cos(\\theta + 1)");
}

TEST_CASE("vectors, matrices, pairs", "[latex][expr]") {
  const std::string d = "real a\n";
  CHECK(tex_of(d, "[a, 0, 1]") == "[a, 0, 1]^{\\mathsf{T}}");
  CHECK(tex_of(d, "[a, 0, 1]^T") == "[a, 0, 1]");
  CHECK(tex_of(d, "[[a, 0, 0], [0, 1, 0], [0, 0, 1]]") ==
        "\\begin{bmatrix} a & 0 & 0 \\\\ 0 & 1 & 0 \\\\ 0 & 0 & 1 \\end{bmatrix}");
  CHECK(tex_of(d, "(a, [1, 2, 3])") == "(a, [1, 2, 3]^{\\mathsf{T}})");
  // an entry of a literal: one pair of parentheses, not two
  CHECK(tex_of("real w, k1, k2, k3\n", "quat(w, k1, k2, k3)[2]") == "(w, k_1, k_2, k_3)_2");
  CHECK(tex_of(d, "det([[a, 0, 0], [0, 1, 0], [0, 0, 1]])")
            .rfind("\\det\\left(\\begin{bmatrix}", 0) == 0);
}

TEST_CASE("default names follow the slides' conventions", "[latex][expr][names]") {
  const std::string d = "real lam, theta, x1, alpha_max, t_x\nvector r, w2\nquaternion g\n";
  CHECK(tex_of(d, "lam") == "\\mathit{lam}");
  CHECK(tex_of(d, "theta") == "\\theta");
  CHECK(tex_of(d, "x1") == "x_1");
  CHECK(tex_of(d, "alpha_max") == "\\alpha_{\\mathrm{max}}");
  CHECK(tex_of(d, "t_x") == "t_x");
  CHECK(tex_of(d, "r") == "\\boldsymbol{r}");
  CHECK(tex_of(d, "w2") == "\\boldsymbol{w}_2");
  CHECK(tex_of(d, "g") == "\\mathbf{g}");
  CHECK(tex_of(d, "pi") == "\\pi");
}

TEST_CASE("definitions print as functions", "[latex][expr]") {
  const std::string d =
      "quaternion g\nvector x\ndef R(a, b) = a*pure(b)*conj(a)\ndef rot(a, b) = "
      "a*pure(b)*conj(a)\n";
  CHECK(tex_of(d, "R(g, x)") == "R(\\mathbf{g}, \\boldsymbol{x})");
  CHECK(tex_of(d, "rot(g, x)") == "\\operatorname{rot}(\\mathbf{g}, \\boldsymbol{x})");
  CHECK(tex_of(d + "notation R \"\\mathcal{R}\"\n", "R(g, x)") ==
        "\\mathcal{R}(\\mathbf{g}, \\boldsymbol{x})");
}

TEST_CASE("a notation is in force from its line on", "[latex][expr][names]") {
  const auto fr = dc::test::check_text(
      "real a\nemit e1 \"e\" = a\nnotation a \"\\alpha\"\nemit e2 \"e\" = a\n"
      "notation a \"a'\"\nemit e3 \"e\" = a\n");
  const auto& prog = fr.parsed->program;
  REQUIRE(prog.emits.size() == 3);
  std::vector<std::string> got;
  for (const auto& e : prog.emits)
    got.push_back(dc::report::latex::tex_expr(*e.ast->value, {prog, e.notation}));
  CHECK(got == std::vector<std::string>{"a", "\\alpha", "a'"});
}
