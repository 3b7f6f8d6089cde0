// Ball arithmetic (numeric/ball.h, ball_ex.h): the bound contains the true value, also where
// doubles cancel; a ball around 0 has no inverse; Digits is restored.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "numeric/ball.h"
#include "numeric/ball_ex.h"
#include "numeric/digits_guard.h"

using namespace dc::numeric;

TEST_CASE("the bound follows cancellation", "[ball]") {
  using B = Ball<double>;
  const B big = B::rounded(1e18), x = B::rounded(1.5);
  const B r = (big + x) - big;  // the doubles keep none of the 1.5
  CHECK(std::fabs(r.mid - 1.5) <= r.rad);
  CHECK(r.rad > 100);  // about 10^18 * 2^-52: no fixed tolerance would know
  const B small = (x * x) - B::rounded(2.25);
  CHECK(small.rad < 1e-14);
}

TEST_CASE("no inverse of a ball around 0, roots of negative balls are not numbers", "[ball]") {
  using B = Ball<double>;
  CHECK_FALSE(inverse(B{1e-20, 1e-19, true}).ok);
  CHECK(inverse(B{2, 1e-10, true}).ok);
  CHECK_FALSE(sqrt(B{-1, 0.5, true}).ok);
  const B s = sqrt(B{4, 1e-6, true});
  CHECK(std::fabs(s.mid - 2) < 1e-12);
  CHECK(s.rad >= 2.5e-7 - 1e-12);
}

TEST_CASE("balls of exact numbers at raised precision", "[ball]") {
  const DigitsGuard digits(50);
  using GiNaC::ex;
  // sqrt(10^30 + 1) - 10^15 = 5e-16 (approximately): far from 0 relative to its bound
  const BigBall b = ball_of(GiNaC::sqrt(ex(GiNaC::numeric("1000000000000000000000000000001"))) -
                            GiNaC::numeric("1000000000000000"));
  REQUIRE(b.ok);
  CHECK(bounded_away_from_zero(b));
  CHECK(b.mid.is_positive());
  // a true identity evaluated numerically: its ball contains 0 and never excludes it
  const ex zero = GiNaC::pow(10, 80) * GiNaC::pow(GiNaC::sin(ex(1)), 2) -
                  GiNaC::pow(10, 80) * (1 - GiNaC::cos(ex(2))) / 2;
  const BigBall z = ball_of(zero);
  REQUIRE(z.ok);
  CHECK_FALSE(bounded_away_from_zero(z));
  CHECK_FALSE(ball_of(GiNaC::symbol("x")).ok);
}

TEST_CASE("DigitsGuard restores Digits, also on an exception", "[ball]") {
  const long before = static_cast<long>(GiNaC::Digits);
  try {
    const DigitsGuard g(300);
    CHECK(static_cast<long>(GiNaC::Digits) == 300);
    throw std::runtime_error("x");
  } catch (const std::runtime_error&) {
  }
  CHECK(static_cast<long>(GiNaC::Digits) == before);
}
