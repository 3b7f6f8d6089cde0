#include "check/certified_sign.h"

#include <array>
#include <optional>

#include "check/exact_zero.h"
#include "numeric/ball_ex.h"
#include "numeric/digits_guard.h"

namespace dc::check {

namespace {

using GiNaC::ex;
using numeric::BigBall;

constexpr std::array<long, 4> kDigits = {50, 100, 200, 400};

Sign sign_of_ball(const BigBall& b) {
  return b.mid.is_negative() ? Sign::negative : Sign::positive;
}

// Two balls at successive precisions that both exclude 0 and overlap: the value is theirs.
Sign ball_sign(const ex& v) {
  std::optional<BigBall> previous;
  for (const long d : kDigits) {
    const numeric::DigitsGuard digits(d);
    const BigBall b = numeric::ball_of(v);
    if (!b.ok) return Sign::undecided;  // not a form the balls cover
    if (!numeric::bounded_away_from_zero(b)) {
      previous.reset();
      continue;
    }
    if (previous && GiNaC::abs(previous->mid - b.mid) <= previous->rad + b.rad &&
        sign_of_ball(*previous) == sign_of_ball(b))
      return sign_of_ball(b);
    previous = b;
  }
  return Sign::undecided;
}

}  // namespace

SignAnswer certified_sign(const ex& value) {
  const ex v = GiNaC::normal(GiNaC::expand(value));
  if (is_a<GiNaC::numeric>(v)) {
    const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(v);
    if (n.is_rational())
      return {n.is_zero() ? Sign::zero : n.is_negative() ? Sign::negative : Sign::positive, true};
    if (!n.is_real()) return {Sign::undecided, false};
  }
  if (const auto z = exact_is_zero(v)) {
    if (*z) return {Sign::zero, true};
    const Sign s = ball_sign(v);
    return {s == Sign::undecided ? Sign::nonzero : s, true};
  }
  return {ball_sign(v), false};
}

SignAnswer sign_at(const ex& e, const ExactPoint& at) {
  // a point where e is undefined (1/x at x = 0: GiNaC throws on the substitution) decides nothing
  try {
    return certified_sign(substitute(e, at));
  } catch (const std::exception&) {
    return {Sign::undecided, false};
  }
}

bool certainly_nonnegative_at(const ex& e, const ExactPoint& at) {
  const Sign s = sign_at(e, at).sign;
  return s == Sign::zero || s == Sign::positive;
}

bool certainly_positive_at(const ex& e, const ExactPoint& at) {
  return sign_at(e, at).sign == Sign::positive;
}

bool defined_at(const core::Domain& d, const ExactPoint& at) {
  for (const auto& e : d.nonzero) {
    const Sign s = sign_at(e, at).sign;
    if (s == Sign::zero || s == Sign::undecided) return false;
  }
  for (const auto& e : d.nonnegative)
    if (!certainly_nonnegative_at(e, at)) return false;
  return true;
}

}  // namespace dc::check
