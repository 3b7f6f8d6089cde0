// derivcheck's figures for the table of docs/performance.md (issue 15): each workload of
// bench/workloads/ checked in-process (no child process, no budget), and the numeric spot check
// of the axis-angle identity at a million points. Prints one line per row,
//   id <TAB> median wall seconds <TAB> median CPU seconds <TAB> runs <TAB> note
// for scripts/bench to lay out. Options: --runs N (default 5), --only ID, --points N (spot,
// default 1000000), --tree-walk (also the spot row by the tree walk: the path before the tape),
// --batch N (points per run of the tape, default spot's); --only twin prints the cross-check's
// Eigen cost per corpus step, by the tree walk and by the tape.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "check/check_file.h"
#include "diag/diagnostic.h"
#include "numeric/evaluate.h"
#include "numeric/spot.h"
#include "numeric/tape.h"
#include "sema/elaborate.h"
#include "syntax/parser.h"

namespace {

struct Timing {
  double wall = 0, cpu = 0;
};

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// Runs f `runs` times; f returns a note ("" when all is as expected).
void row(const std::string& id, unsigned runs, const std::function<std::string()>& f) {
  std::vector<double> wall, cpu;
  std::string note;
  for (unsigned i = 0; i < runs; ++i) {
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    note = f();
    cpu.push_back(cpu_seconds() - c0);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
  }
  std::printf("%s\t%.4f\t%.4f\t%u\t%s\n", id.c_str(), median(wall), median(cpu), runs,
              note.c_str());
  std::fflush(stdout);
}

std::string workload(const std::string& name) {
  return std::string(DERIVCHECK_SOURCE_DIR) + "/bench/workloads/" + name;
}

std::string check(const std::string& file) {
  dc::check::CheckOptions options;
  options.budget.isolate = false;  // in-process seconds: the checking, not fork and IPC
  const auto r = dc::check::check_file(workload(file), options);
  for (const auto& b : r.blocks)
    if (!b.met) return "NOT MET: " + b.name;
  return r.bad_input ? "bad input" : "";
}

// The axis-angle claim, elaborated once; its step spot-checked at `points` points.
struct Spot {
  std::string text;
  std::unique_ptr<dc::diag::SourceFile> src;
  dc::syntax::File ast;
  dc::sema::Program prog;
  std::vector<dc::numeric::SpotCondition> conditions;

  Spot() {
    std::ifstream in(workload("axis_angle.deriv"));
    std::stringstream ss;
    ss << in.rdbuf();
    src = std::make_unique<dc::diag::SourceFile>("axis_angle.deriv", ss.str());
    dc::diag::Sink sink;
    ast = dc::syntax::parse(*src, sink);
    prog = dc::sema::elaborate(ast, *src, sink);
    for (const auto& a : prog.blocks.at(0).assumptions)
      conditions.push_back({dc::numeric::SpotCondition::Rel::eq, a.lhs, a.rhs, a.name});
  }

  unsigned batch = dc::numeric::SpotOptions{}.batch;

  std::string run(unsigned points, bool tree_walk) const {
    const auto& st = prog.blocks.at(0).steps.at(0);
    dc::numeric::SpotOptions o;
    o.points = points;
    o.force_tree_walk = tree_walk;
    o.batch = batch;
    const auto r = dc::numeric::spot_step(*st.lhs, *st.rhs, conditions, o);
    char note[160];
    std::snprintf(note, sizeof note, "%u points, %llu drawn, max rel %.2g%s", r.points,
                  static_cast<unsigned long long>(r.drawn), r.max_rel,
                  r.within(1e-9) ? "" : " NOT WITHIN 1e-9");
    return note;
  }
};

// The Eigen part of the cross-check, per step of the corpus: both sides at the 6 points the
// cross-check compares (CheckOptions::twin_points), by the tree walk (before the tape) or by a
// tape compiled for the step (after). Returns the mean seconds per step.
double twin_per_step(bool tape) {
  std::vector<std::pair<dc::core::TermPtr, dc::core::TermPtr>> steps;
  std::vector<std::unique_ptr<dc::diag::SourceFile>> sources;
  std::vector<dc::syntax::File> asts;
  std::vector<dc::sema::Program> progs;
  sources.reserve(16), asts.reserve(16), progs.reserve(16);
  for (const char* f :
       {"pure_quaternions.deriv", "pure_quaternions_conditional.deriv", "quaternion_basics.deriv",
        "reflections.deriv", "rotation_matrix.deriv", "rotation_unit.deriv"}) {
    std::ifstream in(std::string(DERIVCHECK_SOURCE_DIR) + "/derivations/" + f);
    std::stringstream ss;
    ss << in.rdbuf();
    sources.push_back(std::make_unique<dc::diag::SourceFile>(f, ss.str()));
    dc::diag::Sink sink;
    asts.push_back(dc::syntax::parse(*sources.back(), sink));
    progs.push_back(dc::sema::elaborate(asts.back(), *sources.back(), sink));
    for (const auto& b : progs.back().blocks)
      for (const auto& st : b.steps) steps.emplace_back(st.lhs, st.rhs);
  }
  const double c0 = cpu_seconds();
  double sink_value = 0;
  for (const auto& [l, r] : steps) {
    dc::numeric::Point p;
    for (const auto* t : {l.get(), r.get()})
      for (const auto& s : dc::core::symbols_of(*t)) p[s] = 0.5;
    std::optional<dc::numeric::Tape> compiled;
    std::optional<dc::numeric::TapeRunner> runner;
    if (tape)
      compiled = dc::numeric::Tape::compile({l.get(), r.get()}), runner.emplace(*compiled, 1);
    for (int k = 0; k < 6; ++k) {
      for (auto& [s, v] : p) v += 0.125;
      if (tape) {
        for (std::size_t i = 0; i < compiled->inputs().size(); ++i)
          runner->input(i)[0] = p.at(compiled->inputs()[i]);
        runner->run(1);
        sink_value += runner->components(0, 0)[0] + runner->components(1, 0)[0];
      } else {
        sink_value += dc::numeric::evaluate(*l, p).components()[0] +
                      dc::numeric::evaluate(*r, p).components()[0];
      }
    }
  }
  if (sink_value == 12345.678) std::puts("");  // keeps the evaluations
  return (cpu_seconds() - c0) / double(steps.size());
}

}  // namespace

int main(int argc, char** argv) {
  unsigned runs = 5, points = 1000000, batch = 0;
  std::string only;
  bool tree_walk = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc)
      runs = unsigned(std::stoul(argv[++i]));
    else if (a == "--points" && i + 1 < argc)
      points = unsigned(std::stoul(argv[++i]));
    else if (a == "--only" && i + 1 < argc)
      only = argv[++i];
    else if (a == "--tree-walk")
      tree_walk = true;
    else if (a == "--batch" && i + 1 < argc)
      batch = unsigned(std::stoul(argv[++i]));
    else {
      std::fprintf(
          stderr,
          "usage: bench_table [--runs N] [--points N] [--only ID] [--tree-walk] [--batch N]\n");
      return 2;
    }
  }
  auto wanted = [&](const std::string& id) { return only.empty() || only == id; };
  const std::vector<std::pair<std::string, std::string>> files = {
      {"slide20", "slide20.deriv"},
      {"compose2_explicit", "compose2_explicit.deriv"},
      {"compose6_polynomial", "compose6_polynomial.deriv"},
      {"compose6_rational", "compose6_rational.deriv"},
      {"compose6_chain", "compose6_chain.deriv"},
      {"compose12_chain", "compose12_chain.deriv"}};
  for (const auto& [id, file] : files)
    if (wanted(id)) row(id, runs, [&] { return check(file); });
  if (only ==
      "twin") {  // not a row of the table: the cross-check's Eigen cost per step (docs/performance.md)
    std::vector<double> walk, tape;
    for (unsigned i = 0; i < runs; ++i)
      walk.push_back(twin_per_step(false)), tape.push_back(twin_per_step(true));
    std::printf("twin per step: tree walk %.1f us, tape %.1f us (CPU, medians of %u)\n",
                median(walk) * 1e6, median(tape) * 1e6, runs);
  }
  if (wanted("spot") || wanted("spot_tree_walk")) {
    Spot spot;
    if (batch > 0) spot.batch = batch;
    if (wanted("spot")) row("spot", runs, [&] { return spot.run(points, false); });
    if (tree_walk || only == "spot_tree_walk")
      row("spot_tree_walk", 1, [&] { return spot.run(points, true); });
  }
  return 0;
}
