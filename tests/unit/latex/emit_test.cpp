// emit blocks: computed by the checker, printed by the LaTeX report; and the atomic writer.
#include <catch2/catch.hpp>

#include <filesystem>

#include "check/check_file.h"
#include "report/atomic_file.h"
#include "support/golden.h"

namespace {
dc::check::FileResult check(const std::string& text) {
  return dc::check::check_source("t.deriv", text, dc::check::CheckOptions{});
}
}  // namespace

TEST_CASE("an emit is evaluated exactly, with the conditions of its value", "[latex][emit]") {
  const auto fr = check("quaternion g\nemit gi \"\\mathbf{g}^{-1}\" = inv(g)\n");
  REQUIRE_FALSE(fr.bad_input);
  REQUIRE(fr.emits.size() == 1);
  CHECK(fr.emits[0].name == "gi");
  CHECK(fr.emits[0].line == 2);
  CHECK(fr.emits[0].value.type == dc::core::Type::quaternion());
  CHECK(fr.emits[0].nonzero.size() == 1);
}

TEST_CASE("matrix_of of an expression that is not linear is E302 at the emit", "[latex][emit]") {
  const auto fr = check("vector x, p\nemit m \"M\" = matrix_of(cross(x, p) + x, p)\n");
  REQUIRE(fr.bad_input);
  REQUIRE(fr.diagnostics.size() == 1);
  CHECK(fr.diagnostics[0].code == dc::diag::Code::not_linear);
  CHECK(fr.parsed->source.slice(fr.diagnostics[0].span) == "matrix_of(cross(x, p) + x, p)");
  CHECK(fr.emits.empty());
}

TEST_CASE("emit, table and block names share one namespace", "[latex][emit]") {
  const auto fr =
      check("real a\nclaim c:\n  a = a\nend\nemit c \"c\" = a\ntable t: c\nemit t \"t\" = a\n");
  REQUIRE(fr.diagnostics.size() == 2);
  for (const auto& d : fr.diagnostics) CHECK(d.code == dc::diag::Code::duplicate_name);
}

TEST_CASE("an emit with a type error is reported, not evaluated", "[latex][emit]") {
  const auto fr = check("vector x\nemit e \"e\" = x*x\n");
  REQUIRE(fr.bad_input);
  CHECK(fr.diagnostics.at(0).code == dc::diag::Code::shape_mismatch);
  CHECK(fr.emits.empty());
}

TEST_CASE("write_atomically replaces the file whole, or leaves it alone", "[latex][atomic]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "derivcheck-atomic-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path target = dir / "out.tex";
  dc::report::write_atomically(target, "first");
  dc::report::write_atomically(target, "second");
  CHECK(dc::test::read_text(target) == "second");
  CHECK_THROWS_AS(dc::report::write_atomically(dir / "missing" / "out.tex", "x"),
                  dc::report::WriteError);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  CHECK(files == 1);  // no temporary file left behind
  fs::remove_all(dir);
}
