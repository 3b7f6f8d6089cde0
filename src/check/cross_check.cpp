#include "check/cross_check.h"

#include <array>
#include <cmath>
#include <random>

#include "check/certified_sign.h"
#include "numeric/ball_ex.h"
#include "numeric/bounded_evaluate.h"
#include "numeric/compare.h"
#include "numeric/digits_guard.h"
#include "numeric/evaluate.h"
#include "numeric/tape.h"

namespace dc::check {

namespace {

using Num = GiNaC::numeric;

// Eigen may round in another order than the ball evaluation of the same formulas: its error
// is within a few times the ball's bound (each bound is proportional to the magnitudes, not to
// the order of operations).
constexpr double kOrder = 4;
// Agreement is evidence only where the bounds are below 1e-6 of max(1, |values|) (an integer:
// a double converted into a CLN float would bring its 53 bits into the comparison).
constexpr int kTightInverse = 1000000;
// Precisions (decimal digits) for a point the doubles cannot decide.
constexpr std::array<long, 3> kRaised = {30, 60, 120};

double to_double(const GiNaC::ex& e) {
  // parsed once: constructing it from the string was a tenth of a proved step's time
  static const Num kHuge("1e300");
  const GiNaC::ex f = GiNaC::evalf(e);
  if (!is_a<Num>(f)) return NAN;
  const auto n = GiNaC::ex_to<Num>(f);
  if (!n.is_real()) return NAN;
  if (GiNaC::abs(n) > kHuge) return n.is_negative() ? -INFINITY : INFINITY;  // CLN would signal
  return n.to_double();
}

// gap / scale as a double, +inf past 1e300 as to_double has it. A double is that already:
// to_double(Num(x)) is x (CLN keeps the double's format through evalf), so it is not made a
// GiNaC number at every component of every point.
double relative_of(double x) { return std::fabs(x) > 1e300 ? INFINITY : x; }
double relative_of(const Num& x) { return to_double(GiNaC::ex(x)); }

// One side of a comparison: values with error bounds.
template <class T>
struct Bounded {
  std::vector<T> v, err;
  bool finite = false;
};

enum class Outcome { agree, differ, inconclusive };

struct Compared {
  Outcome outcome = Outcome::inconclusive;
  double relative = 0;  // largest |a - b| / max(1, |a|, |b|)
};

// differ: some component's gap exceeds the sum of its bounds, which no rounding explains;
// agree: no gap does and every bound is tight; otherwise the comparison says nothing.
template <class T>
Compared compare(const Bounded<T>& a, const Bounded<T>& b) {
  Compared c;
  if (!a.finite || !b.finite || a.v.size() != b.v.size()) return c;
  bool tight = true, differ = false;
  for (std::size_t i = 0; i < a.v.size(); ++i) {
    const T gap = numeric::Arith<T>::abs(a.v[i] - b.v[i]);
    const T scale = numeric::max_of(
        T(1), numeric::max_of(numeric::Arith<T>::abs(a.v[i]), numeric::Arith<T>::abs(b.v[i])));
    const double rel = relative_of(gap / scale);
    c.relative = std::max(c.relative, std::isfinite(rel) ? rel : INFINITY);
    if (gap > a.err[i] + b.err[i]) differ = true;
    if (a.err[i] + b.err[i] > scale / T(kTightInverse)) tight = false;
  }
  c.outcome = differ ? Outcome::differ : tight ? Outcome::agree : Outcome::inconclusive;
  return c;
}

[[maybe_unused]] Bounded<Num> widen(const Bounded<double>& d) {
  Bounded<Num> out;
  out.finite = d.finite;
  if (!d.finite) return out;
  using A = numeric::Arith<Num>;
  for (std::size_t i = 0; i < d.v.size(); ++i)
    out.v.push_back(A::from(Num(d.v[i]))), out.err.push_back(A::from(Num(d.err[i])));
  return out;
}

template <class T>
Bounded<T> from_balls(const numeric::BallValue<T>& b, int factor) {
  Bounded<T> out;
  out.finite = b.finite();
  for (const auto& x : b.c) out.v.push_back(x.mid), out.err.push_back(T(factor) * x.rad);
  return out;
}

numeric::Point to_point(const GiNaC::exmap& at) {
  numeric::Point p;
  for (const auto& [s, v] : at)
    if (is_a<GiNaC::symbol>(s))
      p[s] = to_double(v);  // cos(a)/sin(a) entries are for exact evaluation only
  return p;
}

// The point as balls, at the current Digits for T = GiNaC::numeric.
template <class T>
numeric::BallPoint<T> to_balls(const GiNaC::exmap& at) {
  numeric::BallPoint<T> p;
  for (const auto& [s, v] : at) {
    if (!is_a<GiNaC::symbol>(s)) continue;
    if constexpr (std::is_same_v<T, double>) {
      p[s] = numeric::Ball<double>::rounded(to_double(v));
    } else {
      const numeric::BigBall b = numeric::ball_of(v);
      const GiNaC::ex f = GiNaC::evalf(v);  // anything ball_of does not cover: one rounding
      p[s] = b.ok           ? b
             : is_a<Num>(f) ? numeric::BigBall::rounded(GiNaC::ex_to<Num>(f))
                            : numeric::BigBall::bad();
    }
  }
  return p;
}

// Eigen's values of both sides at a point: from one tape of the two, compiled once per step
// (numeric/tape.h), or by the tree walk where the tape cannot compile them. Both give the same
// doubles; the tape saves the walk over the terms at every point.
class EigenSides {
 public:
  EigenSides(const core::Term& lhs, const core::Term& rhs)
      : terms_{&lhs, &rhs}, tape_(numeric::Tape::compile({&lhs, &rhs})) {
    if (tape_) runner_.emplace(*tape_, 1);
  }
  EigenSides(const EigenSides&) = delete;  // the runner refers to the tape
  EigenSides& operator=(const EigenSides&) = delete;

  std::array<std::vector<double>, 2> at(const numeric::Point& p) {
    if (!runner_)
      return {numeric::evaluate(*terms_[0], p).components(),
              numeric::evaluate(*terms_[1], p).components()};
    for (std::size_t i = 0; i < tape_->inputs().size(); ++i)
      runner_->input(i)[0] = p.at(tape_->inputs()[i]);
    runner_->run(1);
    return {runner_->components(0, 0), runner_->components(1, 0)};
  }

 private:
  std::array<const core::Term*, 2> terms_;
  std::optional<numeric::Tape> tape_;
  std::optional<numeric::TapeRunner> runner_;
};

// The twin in doubles: Eigen's values, with the bound of the ball evaluation of the same point.
// `consistent` is cleared when Eigen's value lies outside that bound: the twin's two
// evaluations of one formula disagree, which only a bug explains.
struct DoubleTwin {
  Bounded<double> side;
  bool consistent = true;
};

DoubleTwin double_twin(const core::Term& t, const std::vector<double>& eigen,
                       const numeric::BallPoint<double>& bp) {
  DoubleTwin out;
  const numeric::BallValue<double> ball = numeric::evaluate_ball(t, bp);
  out.side.v = eigen;
  out.side.finite = ball.finite() && eigen.size() == ball.c.size();
  for (std::size_t i = 0; i < ball.c.size(); ++i) {
    out.side.err.push_back(kOrder * ball.c[i].rad);
    out.side.finite = out.side.finite && std::isfinite(eigen[i]);
  }
  if (!out.side.finite) return out;
  for (std::size_t i = 0; i < eigen.size(); ++i)
    if (std::fabs(eigen[i] - ball.c[i].mid) > (kOrder + 1) * ball.c[i].rad) out.consistent = false;
  return out;
}

[[maybe_unused]] Bounded<Num> raised_twin(const core::Term& t, const GiNaC::exmap& at) {
  return from_balls(numeric::evaluate_ball(t, to_balls<Num>(at)), 2);
}

[[maybe_unused]] Bounded<Num> exact_balls(const core::Value& v) {
  Bounded<Num> out;
  out.finite = true;
  for (const auto& c : v.c) {
    const numeric::BigBall b = numeric::ball_of(c);
    out.finite = out.finite && b.finite();
    out.v.push_back(b.mid), out.err.push_back(2 * b.rad);
  }
  return out;
}

[[maybe_unused]] bool contradicts(const Bounded<Num>& a, const Bounded<Num>& b) {
  return compare(a, b).outcome == Outcome::differ;
}

struct PointResult {
  Outcome outcome = Outcome::inconclusive;
  double relative = 0;
  bool raised = false;
};

#ifdef DERIVCHECK_SABOTAGE_NO_TWIN_BOUND
// Sabotage (tests only): the fixed tolerance the bound replaced, and non-finite points skipped.
PointResult compare_sides(const core::Term&, const core::Term&, EigenSides& eigen,
                          const GiNaC::exmap& at) {
  const auto values = eigen.at(to_point(at));
  const double diff = numeric::max_relative_difference(values[0], values[1]);
  if (!std::isfinite(diff)) return {};
  return {diff <= 1e-8 ? Outcome::agree : Outcome::differ, diff, false};
}
#else
// (maybe_unused: the sabotage build without bounds does not call the raised-precision path.)
// Both sides of a proved step at one point: in doubles where the bounds decide, else again at
// raised precision (the same formulas in CLN floats), which also must not contradict Eigen.
PointResult compare_sides(const core::Term& lhs, const core::Term& rhs, EigenSides& eigen,
                          const GiNaC::exmap& at) {
  const auto values = eigen.at(to_point(at));
  const auto bp = to_balls<double>(at);
  const DoubleTwin l = double_twin(lhs, values[0], bp), r = double_twin(rhs, values[1], bp);
  const Compared d = compare(l.side, r.side);
  if (!l.consistent || !r.consistent) return {Outcome::differ, d.relative, false};
  if (d.outcome != Outcome::inconclusive) return {d.outcome, d.relative, false};
  for (const long digits : kRaised) {
    const numeric::DigitsGuard guard(digits);
    const Bounded<Num> hl = raised_twin(lhs, at), hr = raised_twin(rhs, at);
    if (!hl.finite || !hr.finite) return {};  // outside the real domain (a root of a negative)
    if (contradicts(widen(l.side), hl) || contradicts(widen(r.side), hr))
      return {Outcome::differ, d.relative, true};
    const Compared h = compare(hl, hr);
    if (h.outcome != Outcome::inconclusive) return {h.outcome, h.relative, true};
  }
  return {};
}
#endif

bool inside(const core::Domain& d, const GiNaC::exmap& at) {
  for (const auto& e : d.nonzero) {
    const double v = to_double(substitute(e, at));
    if (std::isfinite(v) ? std::fabs(v) < 1e-3 : !certainly_positive_at(e * e, at)) return false;
  }
  for (const auto& e : d.nonnegative) {
    const double v = to_double(substitute(e, at));
    if (std::isfinite(v) ? v < 1e-9 : !certainly_positive_at(e, at)) return false;
  }
  return true;
}

}  // namespace

CrossCheck twin_agrees(const core::Term& lhs, const core::Term& rhs,
                       const std::vector<GiNaC::symbol>& symbols, const core::Domain& domain,
                       std::uint64_t seed, unsigned points,
                       const std::function<std::optional<GiNaC::exmap>(std::uint64_t)>& draw) {
  CrossCheck cc;
  EigenSides eigen(lhs, rhs);
  bool differs = false;
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  for (unsigned attempt = 0; cc.points < points && attempt < points * 20; ++attempt) {
    GiNaC::exmap at;
    if (draw) {
      auto p = draw(rng());
      if (!p) continue;
      at = *p;
    } else {
      for (const auto& s : symbols) at[s] = GiNaC::numeric(double(rng() >> 11) * 0x1.0p-53 * 4 - 2);
    }
    if (!inside(domain, at)) continue;
    const PointResult pr = compare_sides(lhs, rhs, eigen, at);
    if (pr.outcome == Outcome::inconclusive) {
      ++cc.undecided;  // not finite, or not decidable even at raised precision: not agreement
      continue;
    }
    cc.max_difference = std::max(cc.max_difference, pr.relative);
    cc.raised += pr.raised;
    differs = differs || pr.outcome == Outcome::differ;
    ++cc.points;
  }
  cc.agrees = !differs;
  if (cc.points == 0)
    cc.note = "the twin compared no point: " + std::to_string(cc.undecided) +
              " were not finite or not decidable even at raised precision";
  return cc;
}

CrossCheck twin_confirms_difference(const core::Term& lhs, const core::Term& rhs,
                                    const ExactPoint& at, const core::Value& exact_lhs,
                                    const core::Value& exact_rhs) {
  CrossCheck cc;
  const auto values = EigenSides(lhs, rhs).at(to_point(at));
  const auto bp = to_balls<double>(at);
  const DoubleTwin l = double_twin(lhs, values[0], bp), r = double_twin(rhs, values[1], bp);
  const Compared d = compare(l.side, r.side);
  cc.max_difference = d.relative;
  if (!l.consistent || !r.consistent) {
    cc.agrees = false;
    cc.points = 1;
    return cc;
  }
#ifdef DERIVCHECK_SABOTAGE_NO_TWIN_BOUND
  // sabotage (tests only): the fixed tolerance of old, against the exact values in doubles
  std::vector<double> el, er;
  for (const auto& c : exact_lhs.c) el.push_back(to_double(c));
  for (const auto& c : exact_rhs.c) er.push_back(to_double(c));
  cc.points = 1;
  cc.agrees = numeric::max_relative_difference(l.side.v, el) <= 1e-8 &&
              numeric::max_relative_difference(r.side.v, er) <= 1e-8 &&
              (d.relative > 1e-8 || numeric::max_relative_difference(el, er) <= 1e-6);
  return cc;
#else
  // the twin must match the exact values (within both bounds) and, where its bounds allow,
  // see the difference; a difference it cannot resolve is no contradiction
  for (const long digits : kRaised) {
    const numeric::DigitsGuard guard(digits);
    const Bounded<Num> el = exact_balls(exact_lhs), er = exact_balls(exact_rhs);
    const Bounded<Num> hl = raised_twin(lhs, at), hr = raised_twin(rhs, at);
    if (contradicts(widen(l.side), el) || contradicts(widen(r.side), er) || contradicts(hl, el) ||
        contradicts(hr, er)) {
      cc.agrees = false;
      cc.points = 1;
      return cc;
    }
    if (compare(l.side, r.side).outcome == Outcome::differ) {
      cc.points = 1;
      return cc;
    }
    const Compared h = compare(hl, hr);
    if (h.outcome == Outcome::differ) {
      cc.points = 1;
      cc.raised = 1;
      cc.max_difference = h.relative;
      return cc;
    }
  }
  cc.undecided = 1;
  cc.note = "the twin could not resolve the difference at the counterexample";
  return cc;
#endif
}

}  // namespace dc::check
