// One step never kills a run: jobs that crash, throw, run past their budget or allocate past
// it get a verdict, and the jobs after them still run (check/isolation.h).
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <csignal>
#include <thread>
#include <new>
#include <stdexcept>
#include <vector>

#include "check/isolation.h"
#include "check/step_checker.h"
#include "core/evaluate.h"
#include "support/proved_step.h"

using dc::check::StepBudget;
using dc::check::StepJob;
using dc::check::StepResult;
using dc::check::Verdict;

namespace {

StepJob proved() {
  return [] {
    StepResult r = dc::test::proved_step();
    r.used = {"unit"};
    r.witness = {{"x", "1/2"}};
    return r;
  };
}

StepBudget small_budget() {
  StepBudget b;
  b.seconds = 1;
  b.memory_bytes = std::size_t(64) << 20;
  return b;
}

}  // namespace

TEST_CASE("a crashing step is an error, and the steps after it still run", "[isolation]") {
  const std::vector<StepJob> jobs{proved(),
                                  [] {
                                    std::raise(SIGSEGV);
                                    return StepResult{};
                                  },
                                  proved()};
  const auto out = dc::check::run_isolated(jobs, small_budget());
  REQUIRE(out.size() == 3);
  CHECK(out[0].result.verdict() == Verdict::proved);
  CHECK(out[0].result.used == std::vector<std::string>{"unit"});
  CHECK(out[0].result.witness.size() == 1);
  CHECK(out[1].result.verdict() == Verdict::error);
  CHECK_THAT(out[1].result.message, Catch::Contains("signal"));
  CHECK(out[2].result.verdict() == Verdict::proved);
}

TEST_CASE("a step past its time budget is a limit, and the steps after it still run",
          "[isolation]") {
  const std::vector<StepJob> jobs{[] {
                                    for (;;)
                                      std::this_thread::sleep_for(std::chrono::milliseconds(5));
                                    return StepResult{};
                                  },
                                  proved()};
  const auto out = dc::check::run_isolated(jobs, small_budget());
  CHECK(out[0].result.verdict() == Verdict::limit);
  CHECK_THAT(out[0].result.message, Catch::Contains("time budget"));
  CHECK(out[1].result.verdict() == Verdict::proved);
}

TEST_CASE("a step past its memory budget is a limit", "[isolation]") {
  StepBudget b = small_budget();
  b.seconds = 20;
  const std::vector<StepJob> jobs{[] {
                                    std::vector<std::vector<char>> hog;
                                    for (;;)
                                      hog.emplace_back(std::size_t(1) << 20,
                                                       'x');  // touched: resident
                                    return StepResult{};
                                  },
                                  proved()};
  const auto out = dc::check::run_isolated(jobs, b);
  CHECK(out[0].result.verdict() == Verdict::limit);
  CHECK_THAT(out[0].result.message, Catch::Contains("memory budget"));
  CHECK(out[1].result.verdict() == Verdict::proved);
}

TEST_CASE("exceptions become verdicts or input errors", "[isolation]") {
  const std::vector<StepJob> jobs{
      []() -> StepResult { throw std::logic_error("a bug"); },
      []() -> StepResult { throw dc::core::LimitError("too big"); },
      []() -> StepResult {
        throw dc::check::StepInputError(dc::diag::Code::division_by_zero, "division by zero");
      },
  };
  for (const bool isolate : {true, false}) {
    StepBudget b = small_budget();
    b.isolate = isolate;
    const auto out = dc::check::run_isolated(jobs, b);
    CHECK(out[0].result.verdict() == Verdict::error);
    CHECK_THAT(out[0].result.message, Catch::Contains("a bug"));
    CHECK(out[1].result.verdict() == Verdict::limit);
    CHECK(out[2].input_error);
    CHECK(out[2].code == dc::diag::Code::division_by_zero);
  }
}

// The child's result crosses the pipe as JSON and is read back in the parent: what the twin
// measured must survive, including a difference that is not finite (written as null), which
// reading as a double would once have turned into an exception for the whole step.
TEST_CASE("a step's result survives the pipe, a non-finite difference included", "[isolation]") {
  dc::check::StepOutcome sent;
  sent.result.set_unproved(dc::check::Unproved::refuted);
  sent.result.counterexample =
      dc::check::Counterexample{{{"x", "1/2"}, {"y", "-3"}}, {"1"}, {"2"}, "1", "2", true};
  sent.result.witness = {{"t", "7"}};
  sent.result.cross_check = {3, std::numeric_limits<double>::infinity(), false};
  sent.result.cross_check.note = "the twin overflowed";
  const StepResult got = dc::check::deserialize(dc::check::serialize(sent)).result;
  CHECK(got.verdict() == Verdict::refuted);
  REQUIRE(got.counterexample);
  CHECK(got.counterexample->point.size() == 2);
  CHECK(got.counterexample->point[1].name == "y");
  CHECK(got.counterexample->point[1].value == "-3");
  CHECK(got.counterexample->rhs_value == "2");
  CHECK(got.witness.size() == 1);
  CHECK(got.cross_check.points == 3);
  CHECK_FALSE(got.cross_check.agrees);
  CHECK_FALSE(std::isfinite(got.cross_check.max_difference));
  CHECK(got.cross_check.note == "the twin overflowed");
}
