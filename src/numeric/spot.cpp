#include "numeric/spot.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/symbol_order.h"
#include "numeric/evaluate.h"
#include "numeric/tape.h"

namespace dc::numeric {

namespace {

// Drawing stops after this many candidates per requested point: assumptions that (almost)
// never hold end the step with fewer points, not with a hang.
constexpr std::uint64_t kDrawsPerPoint = 20;

std::vector<GiNaC::symbol> symbols_of_step(const core::Term& lhs, const core::Term& rhs) {
  std::vector<GiNaC::symbol> out = core::symbols_of(lhs);
  for (const auto& s : core::symbols_of(rhs)) core::add_symbol(s, out);
  return out;
}

// Both sides at one admissible point, compared (component c of each side by a(c), b(c)):
// folds the point into the result. No allocation: this runs a million times.
template <class A, class B>
void record(SpotResult& r, std::size_t components, const A& a, const B& b,
            const std::vector<double>& point) {
  double abs_diff = 0;
  bool worse = r.points == 0;
  for (std::size_t c = 0; c < components; ++c) {
    const double x = a(c), y = b(c), d = std::fabs(x - y);
    if (!(d <= std::numeric_limits<double>::max())) {  // x or y is not finite (inf - inf is NaN)
      ++r.not_finite;
      return;
    }
    abs_diff = std::max(abs_diff, d);
    // d / scale > max_rel, without a division per component
    worse = worse || d > r.max_rel * std::max({1.0, std::fabs(x), std::fabs(y)});
  }
  if (worse) {
    double rel = 0;
    for (std::size_t c = 0; c < components; ++c) {
      const double x = a(c), y = b(c);
      rel = std::max(rel, std::fabs(x - y) / std::max({1.0, std::fabs(x), std::fabs(y)}));
    }
    if (r.points == 0 || rel > r.max_rel) r.worst = point, r.max_rel = rel;
  }
  r.max_abs = std::max(r.max_abs, abs_diff);
  ++r.points;
}

// The lanes' values by the tree walk, for steps the tape does not compile.
void tree_walk(SpotResult& r, const core::Term& lhs, const core::Term& rhs,
               const std::vector<std::vector<double>>& lanes) {
  for (const auto& x : lanes) {
    Point p;
    for (std::size_t i = 0; i < r.symbols.size(); ++i) p[r.symbols[i]] = x[i];
    const std::vector<double> a = evaluate(lhs, p).components(), b = evaluate(rhs, p).components();
    if (a.size() != b.size()) throw std::logic_error("spot: the sides of a step differ in shape");
    record(
        r, a.size(), [&](std::size_t c) { return a[c]; }, [&](std::size_t c) { return b[c]; }, x);
  }
}

// Draws up to `want` admissible points into `lanes` (and the tape runner's inputs, through
// `column`: tape input -> sampled symbol); how many it drew, fewer when max_draws ran out.
unsigned draw_batch(SpotResult& r, SpotSampler& sampler, unsigned want, std::uint64_t max_draws,
                    std::vector<std::vector<double>>& lanes, TapeRunner* runner,
                    const std::vector<std::size_t>& column) {
  unsigned n = 0;
  std::vector<double> x;
  while (n < want && r.drawn < max_draws) {
    ++r.drawn;
    if (!sampler.next(x)) {
      ++r.not_admissible;
      continue;
    }
    lanes[n] = x;
    if (runner)
      for (std::size_t k = 0; k < column.size(); ++k) runner->input(k)[n] = x[column[k]];
    ++n;
  }
  return n;
}

// The tape's two sides at the batch's n points, compared point by point.
void compare_batch(SpotResult& r, TapeRunner& runner, unsigned n, std::size_t components,
                   const std::vector<std::vector<double>>& lanes) {
  runner.run(n);
  for (unsigned i = 0; i < n; ++i) {
    if (runner.outside(i)) {
      ++r.outside;
      continue;
    }
    // the largest differences do not depend on the order of the components: storage order
    const double *a = runner.raw(0, i), *b = runner.raw(1, i);
    record(
        r, components, [&](std::size_t c) { return a[c]; }, [&](std::size_t c) { return b[c]; },
        lanes[i]);
  }
}

}  // namespace

SpotResult spot_step(const core::Term& lhs, const core::Term& rhs,
                     const std::vector<SpotCondition>& conditions, const SpotOptions& options) {
  SpotResult r;
  // the tape's inputs are the symbols to draw even for the tree walk: the same points either way
  const auto compiled = Tape::compile({&lhs, &rhs});
  const Tape* tape = compiled && !options.force_tree_walk ? &*compiled : nullptr;
  r.tape = tape != nullptr;
  std::optional<SpotSampler> sampler;
  try {
    sampler.emplace(compiled ? compiled->inputs() : symbols_of_step(lhs, rhs), conditions,
                    options.seed);
  } catch (const std::invalid_argument& e) {
    r.error = e.what();
    return r;
  }
  r.symbols = sampler->symbols();
  std::optional<TapeRunner> runner;
  std::vector<std::size_t> column;  // tape input -> sampled symbol
  if (tape) {
    runner.emplace(*tape, options.batch);
    for (const auto& s : tape->inputs())
      for (std::size_t i = 0; i < r.symbols.size(); ++i)
        if (r.symbols[i].is_equal(s)) column.push_back(i);
  }
  const unsigned batch = runner ? runner->batch() : std::max(1u, options.batch);
  const std::size_t components = tape ? Tape::components(tape->outputs()[0].shape) : 0;
  if (tape && components != Tape::components(tape->outputs()[1].shape)) {
    r.error = "the two sides have different shapes";
    return r;
  }
  const std::uint64_t max_draws = kDrawsPerPoint * std::uint64_t(options.points) + 1000;
  std::vector<std::vector<double>> lanes(batch, std::vector<double>(r.symbols.size()));
  const auto start = std::chrono::steady_clock::now();
  const auto past_budget = [&] {
    return options.seconds > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
               options.seconds;
  };
  while (r.points < options.points && r.drawn < max_draws) {
    if (past_budget()) {
      r.out_of_time = true;
      break;
    }
    const unsigned want = std::min(batch, options.points - r.points);
    const unsigned n =
        draw_batch(r, *sampler, want, max_draws, lanes, runner ? &*runner : nullptr, column);
    if (runner)
      compare_batch(r, *runner, n, components, lanes);
    else
      tree_walk(r, lhs, rhs, {lanes.begin(), lanes.begin() + n});
  }
  return r;
}

}  // namespace dc::numeric
