#include "check/step_checker.h"

#include <algorithm>
#include <chrono>

#include "check/cross_check.h"
#include "check/exact_zero.h"
#include "check/format.h"
#include "check/sampler.h"
#include "core/evaluate.h"
#include "core/theorem.h"

namespace dc::check {

namespace {

using core::Verdict;

std::vector<GiNaC::symbol> all_symbols(const core::Term& a, const core::Term& b) {
  auto s = core::symbols_of(a);
  for (const auto& x : core::symbols_of(b)) {
    bool dup = false;
    for (const auto& y : s) dup = dup || y.is_equal(x);
    if (!dup) s.push_back(x);
  }
  return s;
}

void record_theorem(StepResult& r, const core::Theorem& t, const TextPrinter& pr) {
  r.verdict = Verdict::proved;
  // sorted as printed: GiNaC's own order of expressions depends on hash seeds that vary
  // between runs, and reports must be the same bytes every time
  for (const auto& e : t.nonzero()) r.nonzero.push_back(pr.print(e) + " != 0");
  for (const auto& e : t.nonnegative()) r.nonnegative.push_back(pr.print(e) + " >= 0");
  std::sort(r.nonzero.begin(), r.nonzero.end());
  std::sort(r.nonnegative.begin(), r.nonnegative.end());
  r.used = t.hypotheses();
}

// The value of an exact expression at a point, if it is a real number there. Irrational values
// (sqrt(2), sin(pi/5)) stay symbolic in GiNaC and are decided numerically at high precision.
struct PointValue {
  bool defined = true;  // false: outside the domain (a divisor is zero, a root's argument negative)
  bool exact = true;    // the value is a rational number
  bool zero = true;
};

bool is_zero_at(const GiNaC::ex& e, const ExactPoint& at, bool& exact) {
  const GiNaC::ex v = GiNaC::normal(GiNaC::expand(e.subs(at)));
  if (is_a<GiNaC::numeric>(v)) {
    exact = exact && GiNaC::ex_to<GiNaC::numeric>(v).is_rational();
    return v.is_zero();
  }
  if (const auto z = exact_is_zero(v)) return *z;  // sums of rational multiples of square roots
  exact = false;
  GiNaC::Digits = 60;
  const GiNaC::ex f = GiNaC::evalf(v);
  GiNaC::Digits = 17;
  if (!is_a<GiNaC::numeric>(f)) return true;  // cannot tell: do not use as a counterexample
  return GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(f)) < GiNaC::numeric(1, 1000000) * GiNaC::numeric(1, 1000000000);
}

bool defined_at(const core::Domain& d, const ExactPoint& at) {
  for (const auto& e : d.nonzero) {
    bool exact = true;
    if (is_zero_at(e, at, exact)) return false;
  }
  for (const auto& e : d.nonnegative) {
    GiNaC::Digits = 30;
    const GiNaC::ex f = GiNaC::evalf(e.subs(at));
    GiNaC::Digits = 17;
    if (!is_a<GiNaC::numeric>(f) || !GiNaC::ex_to<GiNaC::numeric>(f).is_real() ||
        GiNaC::ex_to<GiNaC::numeric>(f).is_negative())
      return false;
  }
  return true;
}

core::Value at_point(const core::Value& v, const ExactPoint& p) {
  return core::map_components(v, [&](const GiNaC::ex& e) { return GiNaC::normal(GiNaC::expand(e.subs(p))); });
}

}  // namespace

StepResult check_step(const core::TermPtr& lhs_t, const core::TermPtr& rhs_t, const sema::Program& program,
                      const std::vector<sema::Assumption>& assumptions, const CheckOptions& options) {
  (void)assumptions;
  const auto start = std::chrono::steady_clock::now();
  StepResult r;
  core::Domain domain;
  core::Value lhs, rhs;
  try {
    lhs = core::evaluate(*lhs_t, domain, options.limits);
    rhs = core::evaluate(*rhs_t, domain, options.limits);
  } catch (const core::LimitError& e) {
    r.verdict = Verdict::limit;
    r.message = e.what();
    return r;
  } catch (const core::EvalError& e) {
    const std::string what = e.what();
    throw StepInputError(what.rfind("matrix_of", 0) == 0 ? diag::Code::not_linear : diag::Code::division_by_zero, what);
  }
  const auto symbols = all_symbols(*lhs_t, *rhs_t);
  const TextPrinter printer(program);
  r.type = lhs.type.name();

  // 1. exact: the difference is zero as a rational function
  if (auto t = core::prove_equal(lhs, rhs, domain)) {
    record_theorem(r, *t, printer);
    r.cross_check = twin_agrees(*lhs_t, *rhs_t, symbols, domain, options.seed, options.twin_points);
  } else {
    for (const auto& d : core::normal_difference(lhs, rhs)) r.residual.push_back(printer.print(d));
    r.residual_value = join_value(lhs.type, r.residual);
    // 2. refutation: an exact point inside the domain where the sides differ
    std::vector<GiNaC::ex> all = lhs.c;
    all.insert(all.end(), rhs.c.begin(), rhs.c.end());
    const auto angles = angle_symbols(all);
    Sampler sampler(program, options.seed);
    std::optional<ExactPoint> numeric_witness;
    for (unsigned n = 0; n < options.samples; ++n) {
      const ExactPoint p = sampler.point(n, symbols, angles);
      if (!defined_at(domain, p)) continue;
      bool exact = true, differs = false;
      for (std::size_t i = 0; i < lhs.c.size(); ++i)
        if (!is_zero_at(lhs.c[i] - rhs.c[i], p, exact)) differs = true;
      if (!differs) continue;
      if (!exact) {
        if (!numeric_witness) numeric_witness = p;
        continue;
      }
      numeric_witness = p;
      break;
    }
    if (numeric_witness) {
      const ExactPoint& p = *numeric_witness;
      Counterexample ce;
      ce.point = describe_point(p, program);
      const core::Value lp = at_point(lhs, p), rp = at_point(rhs, p);
      ce.lhs = printer.components(lp);
      ce.rhs = printer.components(rp);
      ce.lhs_value = join_value(lp.type, ce.lhs);
      ce.rhs_value = join_value(rp.type, ce.rhs);
      bool exact = true;
      for (std::size_t i = 0; i < lhs.c.size(); ++i) is_zero_at(lhs.c[i] - rhs.c[i], p, exact);
      ce.exact = exact;
      r.counterexample = ce;
      r.verdict = Verdict::refuted;
      r.cross_check = twin_confirms_difference(*lhs_t, *rhs_t, p, lp, rp);
    } else {
      r.verdict = Verdict::unknown;
      r.message = "not proved, and no counterexample found at " + std::to_string(options.samples) + " points";
      r.cross_check = twin_agrees(*lhs_t, *rhs_t, symbols, domain, options.seed, options.twin_points);
      r.cross_check.agrees = true;  // unknown makes no claim for the twin to contradict
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace dc::check
