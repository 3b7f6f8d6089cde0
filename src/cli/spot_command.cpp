#include "cli/spot_command.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/number_checks.h"
#include "check/check_file.h"
#include "check/read_input.h"
#include "cli/exit_codes.h"
#include "diag/codes.h"
#include "diag/render.h"
#include "expand/block_expander.h"
#include "core/evaluate.h"
#include "numeric/spot.h"
#include "report/atomic_file.h"
#include "report/output_file.h"
#include "search/sum_of_squares.h"
#include "sema/elaborate.h"
#include "syntax/parser.h"
#include "syntax/print.h"

namespace dc::cli {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kEvidence = "numeric evidence, not a proof";

struct StepSpot {
  unsigned index = 0, line = 0, column = 0;
  std::string lhs, rhs;
  std::string relation = "=";  // an inequality is compared as one (compared_terms)
  std::string singular;        // an assumption the sampler cannot meet (singular_assumption)
  std::vector<std::string> assumptions;  // in force: the block's and the cited file-level ones
  std::vector<std::string> names;        // of result.symbols
  numeric::SpotResult result;
};

struct BlockSpot {
  std::string name, kind;
  bool expect_refuted = false;
  std::size_t steps_in_block = 0;
  std::vector<StepSpot> steps;
};

// The step's seed: the run's seed and the step's place in the file, so that a step gets the
// same points with or without --block.
std::uint64_t step_seed(std::uint64_t seed, std::size_t block, unsigned step) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (1 + (std::uint64_t(block) << 20) + step);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

numeric::SpotCondition condition_of(const sema::Assumption& a) {
  using K = syntax::Relation::Kind;
  using R = numeric::SpotCondition::Rel;
  switch (a.relation) {
    case K::eq: return {R::eq, a.lhs, a.rhs, a.name};
    case K::ne: return {R::ne, a.lhs, a.rhs, a.name};
    case K::gt: return {R::gt, a.lhs, a.rhs, a.name};
    case K::ge: return {R::ge, a.lhs, a.rhs, a.name};
    case K::lt: return {R::gt, a.rhs, a.lhs, a.name};
    case K::le: return {R::ge, a.rhs, a.lhs, a.name};
  }
  return {R::eq, a.lhs, a.rhs, a.name};
}

// What is compared: an equation's two sides; for an inequality, by how much it fails,
// max(0, lhs - rhs) = (d + |d|)/2 with d = lhs - rhs for <= and < (rhs - lhs for >= and >),
// against 0. A strict relation is compared as its non-strict one: at a tolerance, points where
// the sides are equal cannot be told from points where they nearly are.
std::pair<core::TermPtr, core::TermPtr> compared_terms(const sema::CheckedStep& st) {
  using K = syntax::Relation::Kind;
  if (st.relation == K::eq || st.relation == K::ne) return {st.lhs, st.rhs};
  const bool up = st.relation == K::le || st.relation == K::lt;
  const core::Type scalar = st.lhs->type;
  const auto d =
      core::Term::make(core::Op::sub, scalar, {up ? st.lhs : st.rhs, up ? st.rhs : st.lhs});
  const auto both =
      core::Term::make(core::Op::add, scalar, {d, core::Term::make(core::Op::abs, scalar, {d})});
  const auto half = core::Term::make(core::Op::number, scalar, {}, GiNaC::numeric(1, 2));
  return {core::Term::make(core::Op::scale, scalar, {half, both}),
          core::Term::make(core::Op::number, scalar, {}, 0)};
}

// An equation that sets a sum of squares to zero (norm2(p) = 0, x^2 + y^2 = 2*x*y) has only
// singular solutions: the sampler's Gauss-Newton steps meet it only to about the square root of
// its tolerance (|p| ~ 1e-7), and a conclusion such as p = 0 then differs by as much. A step
// under one is not compared: the assumption's name, or "".
std::string singular_assumption(const std::vector<sema::Assumption>& premises) {
  for (const auto& a : premises) {
    if (a.relation != syntax::Relation::Kind::eq) continue;
    try {
      core::Domain domain;
      const core::Value l = core::evaluate(*a.lhs, domain), r = core::evaluate(*a.rhs, domain);
      if (l.c.size() != 1 || r.c.size() != 1) continue;
      const GiNaC::ex d = GiNaC::expand(l.c[0] - r.c[0]);
      if (is_a<GiNaC::numeric>(d)) continue;
      if (search::sum_of_squares(d) || search::sum_of_squares(GiNaC::expand(-d))) return a.name;
    } catch (const std::exception&) {
      // not evaluated exactly (a size limit): sampled as before
    }
  }
  return "";
}

StepSpot spot(const sema::Program& prog, const diag::SourceFile& src, const sema::CheckedBlock& cb,
              std::size_t block, const sema::CheckedStep& st, const SpotArgs& args) {
  StepSpot s;
  s.index = st.index;
  const auto loc =
      src.location((st.to->equals.end > st.to->equals.begin ? st.to->equals : st.to->span).begin);
  s.line = loc.line;
  s.column = loc.column;
  s.lhs = check::step_text(src, cb, *st.from);
  s.rhs = check::step_text(src, cb, *st.to);
  std::vector<numeric::SpotCondition> conditions;
  for (const sema::Assumption& a : check::premises_in_force(prog, cb, st)) {
    conditions.push_back(condition_of(a));
    s.assumptions.push_back(a.name);
  }
  numeric::SpotOptions o;
  o.points = args.points;
  o.seed = step_seed(args.seed, block, st.index);
  o.seconds = args.step_seconds;
  s.relation = syntax::relation_text(st.relation);
  s.singular = singular_assumption(check::premises_in_force(prog, cb, st));
  const auto [lhs, rhs] = compared_terms(st);
  if (s.singular.empty()) s.result = numeric::spot_step(*lhs, *rhs, conditions, o);
  // the worst point in declaration order, as check prints its counterexamples
  auto declared = [&](const GiNaC::symbol& sym) {
    for (std::size_t i = 0; i < prog.symbols.size(); ++i)
      if (prog.symbols[i].symbol.is_equal(sym)) return i;
    return prog.symbols.size();
  };
  std::vector<std::size_t> order(s.result.symbols.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return declared(s.result.symbols[a]) < declared(s.result.symbols[b]);
  });
  std::vector<double> worst;
  for (const std::size_t i : order) {
    const sema::SymbolInfo* info = prog.symbol_info(s.result.symbols[i]);
    s.names.push_back(info ? info->name : s.result.symbols[i].get_name());
    if (i < s.result.worst.size()) worst.push_back(s.result.worst[i]);
  }
  s.result.worst = worst;
  return s;
}

std::string number(double d, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, d);
  return buf;
}

std::string worst_point(const StepSpot& s) {
  std::string out;
  for (std::size_t i = 0; i < s.names.size() && i < s.result.worst.size(); ++i) {
    if (i > 0) out += ", ";
    out += s.names[i];
    out += " = ";
    out += number(s.result.worst[i], 17);
  }
  return out;
}

// "1000 points (1310 drawn: 310 not admissible)"
std::string counts(const numeric::SpotResult& r) {
  std::string out = std::to_string(r.points) + (r.points == 1 ? " point" : " points");
  std::vector<std::string> lost;
  if (r.not_admissible) lost.push_back(std::to_string(r.not_admissible) + " not admissible");
  if (r.outside) lost.push_back(std::to_string(r.outside) + " outside the domain");
  if (r.not_finite) lost.push_back(std::to_string(r.not_finite) + " not finite");
  if (!lost.empty()) {
    out += " (" + std::to_string(r.drawn) + " drawn: ";
    for (std::size_t i = 0; i < lost.size(); ++i) out += (i ? ", " : "") + lost[i];
    out += ")";
  }
  return out;
}

bool no_point(const numeric::SpotResult& r) { return r.error.empty() && r.points == 0; }

// what an inequality's comparison measures: by how much it fails at a point
std::string compared(const std::string& relation) {
  const bool up = relation == "<=" || relation == "<";
  return up ? "max(0, lhs - rhs) = 0" : "max(0, rhs - lhs) = 0";
}

// A line like check's verdict lines (report/console.cpp): "step N, " for derivations and chains.
void print_step(std::ostream& out, const std::string& path, const BlockSpot& b, const StepSpot& s,
                double tolerance) {
  const auto& r = s.result;
  const bool ok = r.within(tolerance);
  // a step without an admissible point was not compared: neither a pass nor a difference
  out << "      " << (ok ? "✓" : no_point(r) ? "-" : "✗") << " ";
  if (b.kind == "derivation" || b.steps_in_block > 1) out << "step " << s.index << ", ";
  out << path << ":" << s.line << ":" << s.column << ": numeric: ";
  if (!r.error.empty()) {
    out << "not checked: " << r.error << "\n";
    return;
  }
  if (s.relation != "=") out << "lhs " << s.relation << " rhs as " << compared(s.relation) << ", ";
  if (!s.singular.empty()) {
    out << "no admissible point: assumption " << s.singular
        << " sets a sum of squares to zero, whose points the sampler meets only approximately "
           "(not compared)\n";
  } else if (r.points == 0) {
    out << "no admissible point in " << r.drawn
        << " draws (the assumptions in force are not met by the sampler: not compared)\n";
  } else {
    out << (ok ? "within tolerance" : "DIFFERS") << ", max abs " << number(r.max_abs, 3)
        << ", max rel " << number(r.max_rel, 3) << " at " << counts(r) << "\n";
    out << "          worst at " << worst_point(s) << "\n";
  }
  if (r.out_of_time) out << "          the step's time budget ended the sampling\n";
  if (!r.tape)
    out << "          evaluated by the tree walk: a term the compiled twin does not know\n";
  if (!s.assumptions.empty()) {
    out << "          assuming";
    for (std::size_t i = 0; i < s.assumptions.size(); ++i)
      out << (i ? ", " : " ") << s.assumptions[i];
    out << "\n";
  }
}

Json step_json(const StepSpot& s, double tolerance) {
  const auto& r = s.result;
  Json point = Json::array();
  for (std::size_t i = 0; i < s.names.size() && i < r.worst.size(); ++i)
    point.push_back(Json{{"name", s.names[i]}, {"value", r.worst[i]}});
  auto finite = [](double d) { return std::isfinite(d) ? Json(d) : Json(nullptr); };
  return Json{{"index", s.index},
              {"line", s.line},
              {"column", s.column},
              {"lhs", s.lhs},
              {"rhs", s.rhs},
              {"relation", s.relation},
              {"compared", s.relation == "=" ? "lhs = rhs" : compared(s.relation)},
              {"within_tolerance", r.within(tolerance)},
              {"no_admissible_point", no_point(r)},
              {"singular_assumption", s.singular.empty() ? Json(nullptr) : Json(s.singular)},
              {"error", r.error.empty() ? Json(nullptr) : Json(r.error)},
              {"points", r.points},
              {"drawn", r.drawn},
              {"not_admissible", r.not_admissible},
              {"outside_domain", r.outside},
              {"not_finite", r.not_finite},
              {"out_of_time", r.out_of_time},
              {"max_abs_difference", finite(r.max_abs)},
              {"max_rel_difference", finite(r.max_rel)},
              {"worst_point", point},
              {"assumptions", s.assumptions},
              {"evaluator", r.tape ? "tape" : "tree walk"}};
}

std::string report_json(const std::string& path, const std::vector<BlockSpot>& blocks,
                        const SpotArgs& args, const std::string& version, unsigned within,
                        unsigned total, unsigned unmet) {
  Json j;
  j["format"] = "derivcheck-spot";
  j["version"] = version;
  j["kind"] = "numeric";
  j["note"] = std::string(kEvidence) +
              ": agreement at random points is never a proof, and spot says nothing about `proved`";
  j["file"] = path;
  j["seed"] = args.seed;
  j["points"] = args.points;
  j["tolerance"] = args.tolerance;
  Json bs = Json::array();
  for (const auto& b : blocks) {
    Json steps = Json::array();
    for (const auto& s : b.steps) steps.push_back(step_json(s, args.tolerance));
    bs.push_back(Json{{"name", b.name},
                      {"kind", b.kind},
                      {"expect", b.expect_refuted ? "refuted" : "proved"},
                      {"steps", steps}});
  }
  j["blocks"] = bs;
  j["summary"] = Json{{"steps", total},
                      {"within_tolerance", within},
                      {"not", total - within - unmet},
                      {"no_admissible_point", unmet}};
  return j.dump(2) + "\n";
}

// Bad input: the rendered diagnostics, as `check` prints them.
int bad_input_exit(const std::vector<std::string>& rendered) {
  for (const auto& d : rendered) std::cerr << d;
  return bad_input;
}

}  // namespace

CLI::App* add_spot_command(CLI::App& app, SpotArgs& args) {
  CLI::App* spot = app.add_subcommand("spot",
                                      "numeric evidence, not a proof: every step evaluated by the "
                                      "Eigen twin at N random points where its assumptions hold");
  spot->add_option("file", args.file, "the .deriv file")->required();
  spot->add_option("--points", args.points, "admissible points per step (default 1000)")
      ->check(dc::cli::kPositive);
  spot->add_option("--seed", args.seed, "seed of the points (the same seed gives the same output)");
  spot->add_option("--block", args.blocks, "only this block (repeatable)");
  spot->add_option("--tolerance", args.tolerance,
                   "largest relative difference |a - b| / max(1, |a|, |b|) accepted (default 1e-9)")
      ->check(dc::cli::kNonNegative);
  spot->add_option("--step-timeout", args.step_seconds,
                   "time budget of one step's points, in seconds (default 10)")
      ->check(dc::cli::kPositive);
  spot->add_option("--report", args.reports,
                   "also write a report: json=FILE, FILE - for standard output")
      ->type_name("json=FILE")
      ->allow_extra_args(false)
      ->check(CLI::Validator(
          [](std::string& spec) {
            return spec.rfind("json=", 0) == 0 && spec.size() > 5 ? std::string()
                                                                  : "expected json=FILE";
          },
          ""));
  spot->add_option("--max-input-bytes", args.max_input_bytes,
                   "refuse input files larger than this (E501; default 4 MiB)")
      ->check(dc::cli::kPositive);
  spot->footer(
      "Prints per step the largest absolute and relative difference of the two sides and the "
      "worst\n"
      "point, at file:line:col of the step's '='. Points satisfy the assumptions in force (the "
      "block's,\n"
      "and the file-level ones the step cites), as check's samplers do. Evidence, never a proof.\n"
      "Exit codes:\n  0   every step within the tolerance\n"
      "  1   some step is not, or had no admissible point, or could not be evaluated\n  2   usage "
      "error\n"
      "  65  bad input (parse or type errors, an unreadable file), or a report that could not be "
      "written\n"
      "  70  internal error\n");
  return spot;
}

namespace {

// A block name of --block that the file does not have, or "".
std::string unknown_block(const sema::Program& prog, const SpotArgs& args) {
  for (const auto& name : args.blocks) {
    bool found = false;
    for (const auto& cb : prog.blocks) found = found || cb.ast->name.text == name;
    if (!found) return name;
  }
  return "";
}

// Every selected block, its steps printed as they are checked.
std::vector<BlockSpot> spot_blocks(const sema::Program& prog, const diag::SourceFile& src,
                                   const SpotArgs& args, std::ostream& out) {
  std::vector<BlockSpot> blocks;
  for (std::size_t b = 0; b < prog.blocks.size(); ++b) {
    const auto& cb = prog.blocks[b];
    if (!args.blocks.empty() &&
        std::find(args.blocks.begin(), args.blocks.end(), cb.ast->name.text) == args.blocks.end())
      continue;
    BlockSpot bs{cb.ast->name.text,
                 cb.ast->kind == syntax::Block::Kind::claim ? "claim" : "derivation",
                 cb.ast->expect == syntax::Expectation::refuted,
                 cb.steps.size(),
                 {}};
    out << "  " << bs.kind << " " << bs.name
        << (bs.expect_refuted ? " (expect refuted: a difference is what the block claims)" : "")
        << "\n";
    for (const auto& st : cb.steps) {
      bs.steps.push_back(spot(prog, src, cb, b, st, args));
      print_step(out, args.file, bs, bs.steps.back(), args.tolerance);
    }
    blocks.push_back(std::move(bs));
  }
  return blocks;
}

// Writes every --report; false if one could not be written (each failure is printed).
bool write_reports(const SpotArgs& args, const std::string& json) {
  bool written = true;
  for (const auto& r : args.reports) {
    try {
      report::write_output(r.substr(5), json);
    } catch (const report::WriteError& e) {
      std::cerr << "derivcheck: error: " << e.what() << " ["
                << diag::code_name(diag::Code::cannot_write) << "]\n";
      written = false;
    }
  }
  return written;
}

}  // namespace

int run_spot(const SpotArgs& args, const std::string& version) {
  const check::InputText in = check::read_input(args.file, args.max_input_bytes);
  if (!in.ok())
    return bad_input_exit({args.file + ": error: cannot read file: " + in.error + " [" +
                           std::string(diag::code_name(diag::Code::cannot_read)) + "]\n"});
  const diag::SourceFile src(args.file, in.text);
  diag::Sink sink;
  const syntax::File ast = syntax::parse(src, sink);
  const sema::Program prog =
      sema::elaborate(ast, src, sink, sema::TexTrust::untrusted, &expand::block_expander());
  if (sink.has_errors()) {
    std::vector<std::string> rendered;
    for (const auto& d : sink.all())
      if (d.severity == diag::Severity::error) rendered.push_back(diag::render(d, src));
    return bad_input_exit(rendered);
  }
  if (const std::string name = unknown_block(prog, args); !name.empty()) {
    std::cerr << "derivcheck: error: --block: no block named " << name << " in " << args.file
              << "\n";
    return usage;
  }
  bool to_stdout = false;
  for (const auto& r : args.reports)
    to_stdout = to_stdout || report::goes_to_standard_output(r.substr(5));
  std::ostream& out = to_stdout ? std::cerr : std::cout;
  out << args.file << ": numeric spot check (" << kEvidence << "): " << args.points
      << " points per step, seed " << args.seed << ", tolerance " << number(args.tolerance, 3)
      << "\n";
  const std::vector<BlockSpot> blocks = spot_blocks(prog, src, args, out);
  unsigned within = 0, total = 0, unmet = 0;
  for (const auto& b : blocks)
    for (const auto& st : b.steps)
      ++total, within += st.result.within(args.tolerance), unmet += no_point(st.result);
  out << "summary: " << total << (total == 1 ? " step: " : " steps: ") << within
      << " within tolerance, " << total - within - unmet << " not";
  if (unmet > 0) out << ", " << unmet << " without an admissible point (not compared)";
  out << " (" << kEvidence << "; seed " << args.seed << ")\n";
  if (!write_reports(args, report_json(args.file, blocks, args, version, within, total, unmet)))
    return bad_input;
  return within + unmet == total && within > 0 ? ok : not_met;
}

}  // namespace dc::cli
