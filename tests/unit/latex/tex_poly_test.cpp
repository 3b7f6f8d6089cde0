// The printer of exact values: expanded polynomials in a stable order, content factored, a
// shared denominator in front.
#include <catch2/catch.hpp>

#include "latex/support.h"

using dc::test::value_of;

TEST_CASE("monomials: degree, powers before products, declared order", "[latex][poly]") {
  const std::string d = "real a, b, c\n";
  CHECK(value_of(d, "c + b + a") == "a + b + c");
  CHECK(value_of(d, "c*b + c*a + b*a") == "ab + ac + bc");
  CHECK(value_of(d, "(a + b)^2") == "a^2 + b^2 + 2ab");
  CHECK(value_of(d, "1 + a + a^2*b + a^3") == "a^3 + a^2b + a + 1");
  CHECK(value_of(d, "b^2 - a^2") == "-a^2 + b^2");
}

TEST_CASE("integer and rational content is factored", "[latex][poly]") {
  const std::string d = "real a, b\n";
  CHECK(value_of(d, "2*a*b - 2*b^2") == "-2(b^2 - ab)");
  CHECK(value_of(d, "6*a + 4*b") == "2(3a + 2b)");
  CHECK(value_of(d, "-2*a - 2*b") == "-2(a + b)");
  CHECK(value_of(d, "-a - b") == "-a - b");
  CHECK(value_of(d, "2*a") == "2a");
  CHECK(value_of(d, "a/2 + b/2") == "\\frac{a + b}{2}");
  CHECK(value_of(d, "-3/4") == "-\\frac{3}{4}");
  CHECK(value_of(d, "a/b") == "\\frac{a}{b}");
  CHECK(value_of(d, "-a/b") == "-\\frac{a}{b}");
}

TEST_CASE("components of vectors and quaternions print as their owner's letter",
          "[latex][poly][names]") {
  CHECK(value_of("vector p\n", "dot(p, p)") == "p_1^2 + p_2^2 + p_3^2");
  CHECK(value_of("vector v\nnotation v \"\\boldsymbol{q}\"\n", "dot(v, v)") ==
        "q_1^2 + q_2^2 + q_3^2");
  CHECK(value_of("quaternion g\n", "re(g*g)") == "g_0^2 - g_1^2 - g_2^2 - g_3^2");
  CHECK(value_of("vector v\nnotation v2 \"y\"\n", "dot(v, [1, 1, 0])") == "v_1 + y");
}

TEST_CASE("a shared denominator goes in front and is recognised as |q|^2", "[latex][poly]") {
  const std::string d = "quaternion g\n";
  CHECK(value_of(d, "inv(g)") ==
        "\\frac{1}{|\\mathbf{g}|^2}\\left(g_0,\\ \\begin{bmatrix} -g_1 \\\\ -g_2 \\\\ -g_3 "
        "\\end{bmatrix}\\right)");
  CHECK(value_of(d, "1/norm2(g)") == "\\frac{1}{|\\mathbf{g}|^2}");
  CHECK(value_of("vector x\n", "N(x)") ==
        "\\frac{1}{|\\boldsymbol{x}|}\\begin{bmatrix} x_1 \\\\ x_2 \\\\ x_3 \\end{bmatrix}");
  CHECK(value_of(d, "2/norm2(g)^2") == "\\frac{2}{|\\mathbf{g}|^4}");
  CHECK(value_of("real a, b\n", "[a/2, b/2, 0]") ==
        "\\frac{1}{2}\\begin{bmatrix} a \\\\ b \\\\ 0 \\end{bmatrix}");
  CHECK(value_of("real a, b\n", "[a/2, b/3, 1]") ==
        "\\begin{bmatrix} \\frac{a}{2} \\\\ \\frac{b}{3} \\\\ 1 \\end{bmatrix}");
}

TEST_CASE("functions in exact values", "[latex][poly]") {
  const std::string d = "real t\n";
  CHECK(value_of(d, "sin(t)^2 + cos(t)") == "\\sin^2 t + \\cos t");
  CHECK(value_of(d, "2*sin(t/2)*cos(t/2)") == "2\\cos\\frac{t}{2}\\,\\sin\\frac{t}{2}");
  CHECK(value_of(d, "sqrt(2)*t") == "\\sqrt{2}t");
  CHECK(value_of(d, "2*pi*t + t^2") == "t^2 + 2\\pi t");
}

TEST_CASE("the slides' explicit R_Q entries", "[latex][poly][rq]") {
  // slide 20, with q_0 = q and \boldsymbol{q} = [q_1, q_2, q_3]^T
  const std::string d =
      "real q0\nvector v, p\nquaternion q = (q0, v)\nnotation v \"\\boldsymbol{q}\"\n";
  const std::string m = value_of(d, "matrix_of(vec(q*pure(p)*inv(q)), p)");
  CHECK(m.rfind("\\frac{1}{|\\mathbf{q}|^2}\\begin{bmatrix} ", 0) == 0);
  CHECK(m.find("q_0^2 + q_1^2 - q_2^2 - q_3^2 & 2(q_1q_2 - q_0q_3) & 2(q_1q_3 + q_0q_2) \\\\ ") !=
        std::string::npos);
  CHECK(m.find("& q_0^2 - q_1^2 + q_2^2 - q_3^2 & 2(q_2q_3 - q_0q_1) \\\\ ") != std::string::npos);
  CHECK(m.find("& q_0^2 - q_1^2 - q_2^2 + q_3^2 \\end{bmatrix}") != std::string::npos);
}
