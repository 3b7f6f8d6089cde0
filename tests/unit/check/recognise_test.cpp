// The recogniser (check/recognise.h) and the printed conditions (check/shown_conditions.h):
// true forms are read back in the file's vocabulary; a one-term change is not; and whatever
// is returned evaluates back to exactly the value it stands for.
#include <catch2/catch.hpp>

#include "check/format.h"
#include "check/recognise.h"
#include "check/shown_conditions.h"
#include "run_source.h"

namespace {

using dc::check::FileResult;
using dc::check::FormPtr;
using dc::check::Recogniser;
using dc::check::TextPrinter;

struct Read {
  std::string text;  // the form printed; "" when the recogniser found nothing better
  bool vocabulary = false;
};

// the file `decls` + `emit e "e" = expr`, checked: it must be good input with one emit
FileResult emitted(const std::string& decls, const std::string& expr) {
  FileResult fr = dc::test::run(decls + "\nemit e \"e\" = " + expr + "\n");
  std::string diagnostics;
  for (const auto& d : fr.rendered_diagnostics) diagnostics += d;
  INFO(diagnostics);
  REQUIRE_FALSE(fr.bad_input);
  REQUIRE(fr.emits.size() == 1);
  return fr;
}

// the value of `emit e "e" = expr` after the declarations, read back
Read read(const std::string& decls, const std::string& expr) {
  const FileResult fr = emitted(decls, expr);
  const auto& prog = fr.parsed->program;
  const dc::core::Value& v = fr.emits[0].value;
  const Recogniser r(prog);
  const FormPtr f = v.type.is_scalar() ? r.scalar(v.s()) : r.value(v);
  if (!f) return {};
  // the printed form must be the value: expanded back, compared exactly
  REQUIRE(dc::check::form_equals(*f, v, prog));
  return {TextPrinter(prog).print(*f), Recogniser::uses_vocabulary(*f)};
}

// One row of a table of readings: after `declarations`, `expression` reads back as `text`.
struct Reading {
  const char* declarations;
  const char* expression;
  const char* text;
};

void check_readings(std::initializer_list<Reading> table) {
  for (const Reading& row : table) {
    INFO(row.declarations << " | " << row.expression);
    CHECK(read(row.declarations, row.expression).text == row.text);
  }
}

std::vector<std::string> shown(const std::string& decls, const std::string& expr) {
  const FileResult fr = emitted(decls, expr);
  std::vector<std::string> out;
  for (const auto& c : fr.emits[0].shown_conditions) out.push_back(c.text);
  return out;
}

}  // namespace

TEST_CASE("scalars: invariants of the declared vectors and quaternions", "[check][recognise]") {
  check_readings({
      {"quaternion q", "norm2(q) - 1", "|q|^2 - 1"},
      {"quaternion q", "1 - norm2(q)", "1 - |q|^2"},
      {"vector m, n", "dot(m, n) + 1", "dot(m, n) + 1"},
      {"vector n, m", "norm2(cross(n, m))", "|cross(n, m)|^2"},
      {"vector x, y", "-2*dot(x, y)", "-2*dot(x, y)"},
      // |x|^2 |y|^2 shares six of its nine terms with |x × y|^2: only the whole match counts
      {"vector x, y", "norm2(x)*norm2(y) - 1", "|x|^2*|y|^2 - 1"},
      {"real q0\nvector v\nquaternion q = (q0, v)", "q0^2 - norm2(v)", "q0^2 - |v|^2"},
      {"quaternion q", "(norm2(q) - 1)/norm2(q)", "(|q|^2 - 1)/|q|^2"},
  });
}

// a quaternion whose components can be written in the file
const std::string kQ = "real q0, q1, q2, q3\nquaternion q = (q0, [q1, q2, q3])";

TEST_CASE("scalars: a one-term change is not read as the invariant", "[check][recognise]") {
  const Read coefficient = read(kQ, "q0^2 + q1^2 + q2^2 + 2*q3^2 - 1");
  CHECK_FALSE(coefficient.vocabulary);
  CHECK(coefficient.text.find('|') == std::string::npos);
  const Read missing = read(kQ, "q0^2 + q1^2 + q2^2 - 1");
  CHECK_FALSE(missing.vocabulary);
  const Read dot_miss =
      read("real m1, m2, m3, n1, n2, n3\nvector m = [m1, m2, m3]\nvector n = [n1, n2, n3]",
           "m1*n1 + m2*n2 + 2*m3*n3 + 1");
  CHECK(dot_miss.text.find("dot") == std::string::npos);
  // an extra term stays written out beside the invariant
  CHECK(read(kQ, "norm2(q) - 1 + q1*q2").text == "|q|^2 + q1*q2 - 1");
}

TEST_CASE("values: a scalar times I3, S(x), x x^T, a vector, a cross product, pure(x)",
          "[check][recognise]") {
  check_readings({
      {"quaternion q", "((norm2(q) - 1)/norm2(q))*I3", "((|q|^2 - 1)/|q|^2)*I3"},
      {"vector x", "2*norm2(x)*I3", "2*|x|^2*I3"},
      {"real lam\nvector x", "lam*S(x)", "lam*S(x)"},
      {"real lam\nvector x", "lam*x*x^T", "lam*x*x^T"},
      {"vector x, y", "2*cross(x, y)", "2*cross(x, y)"},
      {"quaternion q\nvector p", "(norm2(q) - 1)*pure(p)", "(|q|^2 - 1)*pure(p)"},
      {"vector x, y", "(-2*dot(x, y), [0, 0, 0])", "(-2*dot(x, y), [0, 0, 0])"},
  });
}

TEST_CASE("values: a one-entry change falls back to the components", "[check][recognise]") {
  CHECK(read(kQ, "((norm2(q) - 1)/norm2(q))*I3 + [[q1, 0, 0], [0, 0, 0], [0, 0, 0]]").text.empty());
  CHECK(read("vector x", "S(x) + [[0, 0, 0], [0, 0, 1], [0, 0, 0]]").text.empty());
  CHECK(
      read("real x1, x2, x3\nvector x = [x1, x2, x3]", "x*x^T + [[0, x1, 0], [0, 0, 0], [0, 0, 0]]")
          .text.empty());
  CHECK(read("real x1, x2, x3\nvector x = [x1, x2, x3]\nvector y", "2*cross(x, y) + [0, 0, x1]")
            .text.empty());
  CHECK(read("real x1, x2, x3\nvector x = [x1, x2, x3]", "[x1, x2, x3 + 1]").text.empty());
}

TEST_CASE("conditions: factored, each factor once, never-zero factors left out",
          "[check][conditions]") {
  // 1/(|q|^2 |q|^2) and 1/|q|^2: one condition
  CHECK(shown("quaternion q", "1/(norm2(q)*norm2(q)) + 1/norm2(q)") ==
        std::vector<std::string>{"|q|^2 != 0"});
  // the square root of |n x m|^2 and |n x m|^2 itself: one condition
  CHECK(shown("vector n, m", "1/norm(cross(n, m)) + 1/norm2(cross(n, m))") ==
        std::vector<std::string>{"|cross(n, m)|^2 != 0"});
  // x^2 + 1 never vanishes
  CHECK(shown("real x, y", "1/((x^2 + 1)*y)") == std::vector<std::string>{"y != 0"});
  // the constant moves to the right
  CHECK(shown("vector m, n", "1/(dot(m, n) + 1)") == std::vector<std::string>{"dot(m, n) != -1"});
}

TEST_CASE("conditions: a factor the assumptions imply is not printed, with the proof's assumptions",
          "[check][conditions]") {
  const FileResult fr = dc::test::run(
      "vector n, m\nassume unit_n: norm2(n) = 1\n"
      "claim c:\n  cross(n, m)/(norm2(n)*norm2(cross(n, m))) = cross(n, m)/norm2(cross(n, m)) by "
      "unit_n\nend\n");
  REQUIRE_FALSE(fr.bad_input);
  const auto& s = dc::test::first_step(fr);
  REQUIRE(s.verdict() == dc::check::Verdict::proved);
  std::vector<std::string> texts;
  for (const auto& c : s.shown_conditions) texts.push_back(c.text);
  CHECK(texts == std::vector<std::string>{"|cross(n, m)|^2 != 0"});
  CHECK_FALSE(s.nonzero.empty());  // the exact list keeps what the core states
}

TEST_CASE("a residual is read back, and survives the step's child process", "[check][recognise]") {
  const FileResult fr =
      dc::test::run("quaternion q\nclaim c:\n  expect refuted\n  I3/norm2(q) = I3\nend\n");
  REQUIRE_FALSE(fr.bad_input);
  const auto& s = dc::test::first_step(fr);
  REQUIRE(s.verdict() == dc::check::Verdict::refuted);
  CHECK(s.residual_shown == "((1 - |q|^2)/|q|^2)*I3");
  REQUIRE(s.residual_form);
  // sent as text from the child, the form's leaves are parsed back in the program
  const auto& prog = fr.parsed->program;
  const FormPtr back = dc::check::resolve_leaves(*s.residual_form, prog);
  CHECK(TextPrinter(prog).print(*back) == s.residual_shown);
  const dc::core::Value value = dc::check::evaluate_form(*back, prog);
  CHECK(TextPrinter(prog).print(value) == s.residual_value);
}
