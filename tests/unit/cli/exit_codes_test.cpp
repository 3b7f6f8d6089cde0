// The exit code of a run: each cause alone, and the precedence 70 > 65 > 1 > 3 > 0.
#include <catch2/catch.hpp>

#include "cli/exit_codes.h"
#include "support/proved_step.h"

namespace {

using namespace dc;
using check::Verdict;

check::BlockResult block(std::vector<Verdict> verdicts,
                         syntax::Expectation expect = syntax::Expectation::proved) {
  check::BlockResult b;
  b.expect = expect;
  bool met = !verdicts.empty();
  bool refuted = false;
  for (const Verdict v : verdicts) {
    check::StepResult s;
    if (v == Verdict::proved)
      s = test::proved_step();
    else
      s.set_unproved(*check::unproved_of(v));
    b.steps.push_back(s);
    met = met && v == Verdict::proved;
    refuted = refuted || v == Verdict::refuted || v == Verdict::vacuous;
  }
  b.met = expect == syntax::Expectation::refuted ? refuted : met;  // as check_file's block_met
  return b;
}

check::RunResult run_of(std::vector<check::BlockResult> blocks) {
  check::RunResult run;
  run.files.emplace_back();
  run.files.back().blocks = std::move(blocks);
  return run;
}

int code(const check::RunResult& run, bool strict = false) {
  return cli::exit_code_of(run, strict);
}

}  // namespace

TEST_CASE("exit 0 when every block meets its expectation, 65 when there is no file", "[exit]") {
  CHECK(code(run_of({block({Verdict::proved, Verdict::proved})})) == 0);
  CHECK(code(run_of({block({Verdict::proved, Verdict::refuted}, syntax::Expectation::refuted)})) ==
        0);
  CHECK(code(check::RunResult{}) == 65);
}

TEST_CASE("exit 3 when the only unmet blocks are unmet because steps hit a limit", "[exit]") {
  CHECK(code(run_of({block({Verdict::proved, Verdict::limit})})) == 3);
  CHECK(code(run_of({block({Verdict::limit}), block({Verdict::proved})})) == 3);
  // an expected refutation that a limit may have kept from being found
  CHECK(code(run_of({block({Verdict::proved, Verdict::limit}, syntax::Expectation::refuted)})) ==
        3);
}

TEST_CASE(
    "exit 1 for a refutation, an unknown step or a missing refutation, whatever else hit a limit",
    "[exit]") {
  CHECK(code(run_of({block({Verdict::refuted})})) == 1);
  CHECK(code(run_of({block({Verdict::vacuous})})) == 1);
  CHECK(code(run_of({block({Verdict::unknown})})) == 1);
  CHECK(code(run_of({block({Verdict::proved}, syntax::Expectation::refuted)})) == 1);
  // 1 > 3: in the same block, or in another block
  CHECK(code(run_of({block({Verdict::limit, Verdict::refuted})})) == 1);
  CHECK(code(run_of({block({Verdict::limit, Verdict::unknown})})) == 1);
  CHECK(code(run_of({block({Verdict::limit}), block({Verdict::refuted})})) == 1);
}

TEST_CASE("with --strict, an uncited assumption makes an unmet block a 1, not a 3", "[exit]") {
  auto b = block({Verdict::proved, Verdict::limit});
  b.steps[0].uncited = {"unit"};
  CHECK(code(run_of({b}), false) == 3);
  CHECK(code(run_of({b}), true) == 1);
}

TEST_CASE("exit 65 for bad input, above 1 and 3", "[exit]") {
  auto run = run_of({block({Verdict::refuted}), block({Verdict::limit})});
  run.files.emplace_back();
  run.files.back().bad_input = true;
  CHECK(code(run) == 65);
  auto ill_typed = run_of({block({})});
  ill_typed.files[0].blocks[0].well_typed = false;
  ill_typed.files[0].bad_input = true;
  CHECK(code(ill_typed) == 65);
}

TEST_CASE("exit 70 for a step with verdict error or a twin disagreement, above everything",
          "[exit]") {
  CHECK(code(run_of({block({Verdict::proved, Verdict::error})})) == 70);
  auto run = run_of({block({Verdict::error}), block({Verdict::refuted}), block({Verdict::limit})});
  run.files.emplace_back();
  run.files.back().bad_input = true;
  CHECK(code(run) == 70);
  auto disagree = run_of({block({Verdict::proved})});
  disagree.files[0].internal_errors = {
      "t.deriv:3:3: the exact verdict 'proved' and the Eigen cross-check disagree"};
  CHECK(code(disagree) == 70);
}
