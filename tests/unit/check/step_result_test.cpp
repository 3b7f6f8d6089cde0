// Only the core makes a step proved: a StepResult is proved exactly when it holds a Theorem
// about its own step's terms (or, in the parent of an isolated check, when its checking child
// said so over the pipe, with the run's secret). Nothing else can set the verdict to proved.
#include <catch2/catch.hpp>

#include <type_traits>

#include "check/isolation.h"
#include "check/result.h"
#include "core/theorem.h"

using dc::check::StepOutcome, dc::check::StepResult, dc::check::Unproved, dc::check::Verdict,
    dc::core::Op, dc::core::Term, dc::core::TermPtr, dc::core::Type;

namespace {

TermPtr sym(const char* name) {
  return Term::make(Op::symbol, Type::scalar(), {}, GiNaC::symbol(name));
}
TermPtr sum(TermPtr a, TermPtr b) {
  return Term::make(Op::add, Type::scalar(), {std::move(a), std::move(b)});
}

// `verdict` is no data member one could assign, and the only setter takes no `proved`
template <class T>
concept assignable_verdict = requires(T r) {
  r.verdict = Verdict::proved;
};
template <class T>
concept settable_to_proved = requires(T r) {
  r.set_unproved(Verdict::proved);
};
static_assert(!assignable_verdict<StepResult>);
static_assert(!settable_to_proved<StepResult>);
static_assert(!std::is_convertible_v<Verdict, Unproved>);

}  // namespace

TEST_CASE("a step is proved only by a Theorem about its own lhs and rhs",
          "[check][step_result][soundness]") {
  const TermPtr x = sym("x"), y = sym("y");
  const TermPtr xy = sum(x, y), yx = sum(y, x);
  const auto t = dc::core::prove_equal(xy, yx);
  REQUIRE(t);

  StepResult r = StepResult::for_step(xy, yx);
  CHECK(r.verdict() == Verdict::unknown);
  CHECK(r.set_proved(*t));
  CHECK(r.verdict() == Verdict::proved);
  REQUIRE(r.theorem());
  CHECK(r.theorem()->lhs_term() == xy);

  SECTION("a theorem about other terms is refused, even equal-looking ones") {
    const auto other = dc::core::prove_equal(x, x);
    REQUIRE(other);
    StepResult s = StepResult::for_step(xy, yx);
    CHECK_FALSE(s.set_proved(*other));
    CHECK(s.verdict() == Verdict::unknown);
    StepResult swapped = StepResult::for_step(yx, xy);
    CHECK_FALSE(swapped.set_proved(*t));                           // sides swapped
    StepResult copy = StepResult::for_step(sum(x, y), sum(y, x));  // the same text, other terms
    CHECK_FALSE(copy.set_proved(*t));
    StepResult none;  // belongs to no step
    CHECK_FALSE(none.set_proved(*t));
    CHECK(none.verdict() == Verdict::unknown);
  }
  SECTION("every other verdict drops the theorem") {
    r.set_unproved(Unproved::vacuous);
    CHECK(r.verdict() == Verdict::vacuous);
    CHECK_FALSE(r.theorem());
  }
}

TEST_CASE("over the pipe, proved needs the run's secret: a hand-written message cannot claim it",
          "[check][step_result][isolation][soundness]") {
  const TermPtr x = sym("x");
  StepOutcome real;
  real.result = StepResult::for_step(x, x);
  REQUIRE(real.result.set_proved(*dc::core::prove_equal(x, x)));
  const std::string sent = dc::check::serialize(real);
  CHECK(dc::check::deserialize(sent).result.verdict() == Verdict::proved);

  // the same message with the secret removed or altered is refused
  const auto at = sent.find("\"proved_by\"");
  REQUIRE(at != std::string::npos);
  std::string forged = sent;
  forged.replace(at, 11, "\"proved_bx\"");
  CHECK_THROWS(dc::check::deserialize(forged));
  StepOutcome unproved;
  unproved.result.set_unproved(Unproved::refuted);
  std::string claim = dc::check::serialize(unproved);
  const auto v = claim.find("\"verdict\":");
  REQUIRE(v != std::string::npos);
  claim.replace(v, 11, "\"verdict\":0");  // Verdict::proved
  CHECK_THROWS(dc::check::deserialize(claim));
}
