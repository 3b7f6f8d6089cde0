// The emitted R_Q equals, entry by entry and exactly, the explicit matrix typed in from the
// slides (Förstner 5a, slide 20), row 2 and 3 with the slide's factor order (q_2q_1, ...).
#include <catch2/catch.hpp>

#include "latex/support.h"
#include "support/golden.h"

TEST_CASE("the emitted R_Q is the slides' explicit matrix", "[latex][rq]") {
  const auto path = dc::test::source_dir() / "tests/golden/latex/rotation.deriv";
  const auto fr = dc::test::check_text(dc::test::read_text(path), "rotation.deriv");
  const auto& prog = fr.parsed->program;
  const dc::check::EmitResult* rq = nullptr;
  for (const auto& e : fr.emits)
    if (e.name == "RQ") rq = &e;
  REQUIRE(rq);
  REQUIRE(rq->value.type == dc::core::Type::matrix(3, 3));

  auto sym = [&](const std::string& name) -> GiNaC::ex {
    for (const auto& s : prog.symbols)
      if (s.name == name) return s.symbol;
    FAIL("no symbol " << name);
    return 0;
  };
  // the slide's q_0 = q is the file's q0; its q_1, q_2, q_3 are the components of v
  const GiNaC::ex q0 = sym("q0"), q1 = sym("v1"), q2 = sym("v2"), q3 = sym("v3");
  const GiNaC::ex n2 = q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3;
  const GiNaC::ex slide[3][3] = {
      {q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2)},
      {2 * (q2 * q1 + q0 * q3), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, 2 * (q2 * q3 - q0 * q1)},
      {2 * (q3 * q1 - q0 * q2), 2 * (q3 * q2 + q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3},
  };
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) {
      INFO("entry " << i + 1 << "," << j + 1 << ": " << rq->value.at(i, j));
      CHECK(GiNaC::normal(rq->value.at(i, j) - slide[i][j] / n2).is_zero());
    }
  // and a wrong entry is told apart (the test can fail)
  CHECK_FALSE(GiNaC::normal(rq->value.at(0, 1) - 2 * (q1 * q2 + q0 * q3) / n2).is_zero());
}
