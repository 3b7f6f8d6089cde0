#include "check/check_file.h"

#include <algorithm>
#include <chrono>
#include <optional>

#include "check/cited_step.h"
#include "check/format.h"
#include "check/shown_conditions.h"
#include "check/isolation.h"
#include "check/read_input.h"
#include "check/cases_step.h"
#include "check/step_checker.h"
#include "core/evaluate.h"
#include "diag/codes.h"
#include "diag/render.h"
#include "expand/block_expander.h"
#include "syntax/print.h"
#include "sema/elaborate.h"
#include "syntax/parser.h"

namespace dc::check {

namespace {

bool block_met(const BlockResult& b, bool strict) {
  if (!b.well_typed || b.steps.empty()) return false;
  if (strict)
    for (const auto& s : b.steps)
      if (!s.uncited.empty() || s.no_admissible_point) return false;
  for (const auto& s : b.steps)
    if (!s.contradiction.empty()) return false;  // E404: not even an expected refutation is met
  if (b.expect == syntax::Expectation::refuted) {
    for (const auto& s : b.steps)
      if (s.verdict() == Verdict::refuted || s.verdict() == Verdict::vacuous) return true;
    return false;
  }
  for (const auto& s : b.steps)
    if (s.verdict() != Verdict::proved) return false;
  return true;
}

bool mentions_all(const core::Term& step, const core::Term& value) {
  const auto have = core::symbols_of(step);
  for (const auto& s : core::symbols_of(value))
    if (std::none_of(have.begin(), have.end(),
                     [&](const GiNaC::symbol& h) { return h.is_equal(s); }))
      return false;
  return true;
}

// Conditions worth trying when a step fails: file-level assumptions it did not cite, and unit
// length of each vector and quaternion the step is about.
std::vector<Candidate> candidates_for(const sema::Program& prog, const sema::CheckedStep& st,
                                      const std::vector<sema::Assumption>& in_force) {
  std::vector<Candidate> out;
  for (const auto& a : prog.assumptions)
    if (std::none_of(in_force.begin(), in_force.end(),
                     [&](const sema::Assumption& b) { return b.name == a.name; }))
      out.push_back({"assumption '" + a.name + "' is cited (by " + a.name + ")", a});
  for (const auto& nv : prog.names) {
    if (out.size() >= 8) break;
    if (!nv.declared || !(nv.term->type.is_vector() || nv.term->type.is_quaternion())) continue;
    if (!mentions_all(*st.lhs, *nv.term) && !mentions_all(*st.rhs, *nv.term)) continue;
    sema::Assumption unit;
    unit.name = "|" + nv.name + "| = 1";
    unit.relation = syntax::Relation::Kind::eq;
    unit.lhs = core::Term::make(core::Op::norm2, core::Type::scalar(), {nv.term});
    unit.rhs = core::Term::make(core::Op::number, core::Type::scalar(), {}, 1);
    out.push_back({unit.name, unit});
  }
  return out;
}

// One step: by check_step, or by the claims it cites (cited_step.h). A claim's results are kept
// for the steps that cite it.
StepResult check_one(const sema::Program& prog, const sema::CheckedBlock& cb,
                     const sema::CheckedStep& st, const CheckOptions& options, Lemmas& lemmas) {
  const auto premises = premises_in_force(prog, cb, st);
  auto ordinary = [&] {
    if (st.cases) return check_cases_step(st, prog, premises, options);
    return check_step(st.lhs, st.rhs, prog, premises, candidates_for(prog, st, premises), options,
                      relation_of(st.relation));
  };
  // an instance of a claim proves an equation: an inequality or a case split is checked as usual
  const bool by_instance =
      !st.instances.empty() && st.relation == syntax::Relation::Kind::eq && !st.cases;
  StepResult r =
      by_instance ? check_cited(prog, st, premises, options, lemmas, ordinary) : ordinary();
  if (cb.ast->kind == syntax::Block::Kind::claim) lemmas.store(st, r);
  return r;
}

// One job per step of every well-typed block, in file order.
std::vector<StepJob> step_jobs(const sema::Program& prog, const CheckOptions& options) {
  std::vector<StepJob> jobs;
  auto lemmas = std::make_shared<Lemmas>(Lemmas::Check());
  *lemmas = Lemmas([&prog, &options, weak = std::weak_ptr<Lemmas>(lemmas)](
                       const sema::CheckedBlock& cb, const sema::CheckedStep& st) {
    return check_one(prog, cb, st, options, *weak.lock());
  });
  for (const auto& cb : prog.blocks) {
    if (!cb.well_typed) continue;
    for (const auto& st : cb.steps)
      jobs.push_back([&prog, &cb, &st, &options, lemmas] {
        return check_one(prog, cb, st, options, *lemmas);
      });
  }
  return jobs;
}

std::vector<std::string> names(const std::vector<syntax::Name>& ns) {
  std::vector<std::string> out;
  for (const auto& n : ns) out.push_back(n.text);
  return out;
}

}  // namespace

std::string one_line(std::string_view text) {
  std::string out;
  bool space = false;
  for (char c : text) {
    if (c == ' ' || c == '\n' || c == '\t' || c == '\r') {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

std::vector<sema::Assumption> premises_in_force(const sema::Program& prog,
                                                const sema::CheckedBlock& cb,
                                                const sema::CheckedStep& st) {
  std::vector<sema::Assumption> premises = cb.assumptions;
  for (const auto& c : st.to->by)
    for (const auto& a : prog.assumptions)
      if (a.name == c.text) premises.push_back(a);
  return premises;
}

namespace {

// Phase 1: the file parsed and type-checked into one program; `expand` blocks are written
// by the expander during type checking (sema/expansion.h) and are derivations from then on.
std::shared_ptr<ParsedFile> front_end(std::string path, std::string text,
                                      const CheckOptions& options, diag::Sink& sink) {
  auto parsed = std::make_shared<ParsedFile>(
      ParsedFile{diag::SourceFile(std::move(path), std::move(text)), {}, {}});
  parsed->ast = syntax::parse(parsed->source, sink);
  parsed->program =
      sema::elaborate(parsed->ast, parsed->source, sink,
                      options.unsafe_tex ? sema::TexTrust::trusted : sema::TexTrust::untrusted,
                      &expand::block_expander());
  return parsed;
}

// What a file's steps share while their results are gathered.
struct FileContext {
  const sema::Program& prog;
  const diag::SourceFile& src;
  const CheckOptions& options;
  diag::Sink& sink;
  FileResult& fr;
};

// W401 for an assumption the step needed but did not cite; W402 for one it cited but did not need.
void citation_diagnostics(FileContext& cx, const sema::CheckedStep& st,
                          const std::vector<sema::Assumption>& premises, StepResult& r) {
  for (const auto& u : r.used)
    if (std::find(r.cited.begin(), r.cited.end(), u) == r.cited.end()) {
      cx.sink.warning(diag::Code::uncited_assumption, st.to->span,
                      "this step needs the assumption '" + u + "' but does not cite it",
                      {"add 'by " + u + "' at the end of the step"});
      r.uncited.push_back(u);
    }
  for (const auto& c : st.to->by) {
    const bool is_assumption =
        std::any_of(premises.begin(), premises.end(),
                    [&](const sema::Assumption& a) { return a.name == c.text; });
    if (is_assumption && std::find(r.used.begin(), r.used.end(), c.text) == r.used.end())
      cx.sink.add({diag::Severity::note,
                   diag::Code::unneeded_citation,
                   "this step cites '" + c.text + "' but does not need it",
                   c.span,
                   {}});
  }
}

// E410 at a citation NAME[x := EXPR] whose instance is not the step (what was expected is in the message).
void instance_diagnostic(FileContext& cx, const sema::CheckedStep& st, const StepResult& r) {
  const auto inst =
      std::find_if(st.instances.begin(), st.instances.end(), [](const auto& i) { return i.ast; });
  const diag::Span at =
      inst == st.instances.end() ? st.to->span : inst->citation->span.to(inst->ast->span);
  cx.sink.error(
      diag::Code::instance_mismatch, at, r.instance_error,
      {"a claim is cited as NAME[x := EXPR, ...]; see docs/language.md, 'Citing a claim'"});
}

// E404 once per block and set of assumptions, W403, and the internal errors (exit 70).
void verdict_diagnostics(FileContext& cx, const sema::CheckedStep& st, const StepResult& r,
                         std::vector<std::string>& contradictions) {
  if (!r.contradiction.empty() && std::find(contradictions.begin(), contradictions.end(),
                                            r.contradiction) == contradictions.end()) {
    contradictions.push_back(r.contradiction);  // every later step would say the same
    cx.sink.error(
        diag::Code::contradictory_assumptions, st.to->span, r.contradiction,
        {"a contradiction proves anything, so no step that uses these assumptions is accepted"});
  }
  if (r.verdict() == Verdict::proved && r.no_admissible_point)
    cx.sink.warning(
        diag::Code::no_admissible_point, st.to->span,
        "proved, but no point was found where its assumptions and conditions hold together" +
            (r.cross_check.note.empty() ? std::string() : " (" + r.cross_check.note + ")"),
        {"if they never hold, the proof says nothing; --strict fails such a step"});
  if (r.verdict() == Verdict::error)
    cx.fr.internal_errors.push_back(diag::position(cx.src, st.to->span) + ": " + r.message);
  if (!r.cross_check.agrees)
    cx.fr.internal_errors.push_back(diag::position(cx.src, st.to->span) + ": the exact verdict '" +
                                    std::string(check::verdict_name(r.verdict())) +
                                    "' and the Eigen cross-check disagree (relative difference " +
                                    std::to_string(r.cross_check.max_difference) + ", seed " +
                                    std::to_string(cx.options.seed) + ")");
}

// A step's result: the checker's outcome with its place in the file, its text and citations.
StepResult step_result(FileContext& cx, const sema::CheckedBlock& cb, const sema::CheckedStep& st,
                       StepOutcome& outcome, std::vector<std::string>& contradictions) {
  StepResult r = std::move(outcome.result);
  r.index = st.index;
  // a step is where its '=' is: the column editors and CI annotations jump to
  const auto loc = cx.src.location(
      (st.to->equals.end > st.to->equals.begin ? st.to->equals : st.to->span).begin);
  r.line = loc.line;
  r.column = loc.column;
  r.lhs_text = step_text(cx.src, cb, *st.from);
  r.rhs_text = step_text(cx.src, cb, *st.to);
  r.relation = syntax::relation_text(st.relation);
  r.cited = names(st.to->by);
  if (!r.instance_error.empty()) instance_diagnostic(cx, st, r);
  if (r.verdict() == Verdict::proved)
    citation_diagnostics(cx, st, premises_in_force(cx.prog, cb, st), r);
  verdict_diagnostics(cx, st, r, contradictions);
  return r;
}

// A block's result; its steps take their outcomes from `next` on, in order.
BlockResult block_result(FileContext& cx, const sema::CheckedBlock& cb,
                         std::vector<StepOutcome>::iterator& next) {
  const syntax::Block& b = *cb.ast;
  BlockResult br;
  br.name = b.name.text;
  br.title = b.title;
  br.kind = b.kind == syntax::Block::Kind::claim ? "claim" : "derivation";
  br.line = cx.src.location(b.span.begin).line;
  br.expect = b.expect.value_or(syntax::Expectation::proved);
  br.well_typed = cb.well_typed;
  std::vector<std::string> contradictions;
  for (const auto& st : cb.steps) {
    if (!cb.well_typed) break;  // not checked: no outcomes
    StepOutcome& outcome = *next++;
    if (outcome.input_error) {
      cx.sink.error(outcome.code, st.to->span, outcome.message);
      br.well_typed = false;
      continue;
    }
    br.steps.push_back(step_result(cx, cb, st, outcome, contradictions));
  }
  br.met = block_met(br, cx.options.strict);
  return br;
}

// An emit's value, computed here so that renderers only print; nothing if it cannot be computed.
std::optional<EmitResult> emit_result(FileContext& cx, const sema::CheckedEmit& ce) {
  EmitResult er;
  er.name = ce.ast->name.text;
  er.line = cx.src.location(ce.ast->span.begin).line;
  core::Domain domain;
  try {
    er.value = core::evaluate(*ce.term, domain, cx.options.limits);
  } catch (const core::LimitError& e) {
    cx.sink.error(diag::Code::size_limit, ce.ast->value->span,
                  std::string("cannot compute the value: ") + e.what());
    return std::nullopt;
  } catch (const core::EvalError& e) {
    const bool linear = e.kind == core::EvalError::Kind::not_linear;
    cx.sink.error(eval_error_code(e.kind), ce.ast->value->span, e.what(),
                  linear ? std::vector<std::string>{"matrix_of(e, p) is the matrix M with e = M p; "
                                                    "e must be linear in p"}
                         : std::vector<std::string>{});
    return std::nullopt;
  }
  const TextPrinter printer(cx.prog);
  for (const auto& c : core::nonzero_conditions(domain))
    er.nonzero.push_back(printer.print(c) + " != 0");
  std::sort(er.nonzero.begin(), er.nonzero.end());  // as printed: GiNaC's order varies between runs
  er.shown_conditions =
      show_conditions(core::nonzero_conditions(domain), {}, Recogniser(cx.prog), printer);
  return er;
}

// The diagnostics of every phase, in source order, rendered.
void collect_diagnostics(FileResult& fr, const diag::Sink& sink, const diag::SourceFile& src) {
  fr.diagnostics = sink.all();
  std::stable_sort(fr.diagnostics.begin(), fr.diagnostics.end(),
                   [](const diag::Diagnostic& a, const diag::Diagnostic& b) {
                     return a.span.begin < b.span.begin;
                   });
  for (const auto& d : fr.diagnostics) fr.rendered_diagnostics.push_back(diag::render(d, src));
  fr.diagnostics_dropped = sink.dropped();
  if (sink.dropped() > 0)
    fr.rendered_diagnostics.push_back(fr.path + ": note: " + std::to_string(sink.dropped()) +
                                      " more diagnostics not shown\n");
  fr.bad_input = sink.has_errors();
}

}  // namespace

std::string step_text(const diag::SourceFile& src, const sema::CheckedBlock& cb,
                      const syntax::Step& step) {
  if (cb.generated) return syntax::print_expr(*step.expr);
  return one_line(src.slice(step.expr->span));
}

FileResult check_source(std::string path, std::string text, const CheckOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  diag::Sink sink;
  FileResult fr;
  fr.path = path;
  std::shared_ptr<ParsedFile> parsed = front_end(std::move(path), std::move(text), options, sink);
  const sema::Program& prog = parsed->program;
  fr.title = prog.title;
  fr.source = prog.source;
  FileContext cx{prog, parsed->source, options, sink, fr};
  // every step of the file, checked in one budgeted child process (isolation.h)
  std::vector<StepOutcome> outcomes = run_isolated(step_jobs(prog, options), options.budget);
  auto next = outcomes.begin();
  for (const auto& cb : prog.blocks) fr.blocks.push_back(block_result(cx, cb, next));
  for (const auto& ce : prog.emits)
    if (ce.term)
      if (auto er = emit_result(cx, ce)) fr.emits.push_back(std::move(*er));
  collect_diagnostics(fr, sink, parsed->source);
  fr.parsed = std::move(parsed);
  fr.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return fr;
}

FileResult unreadable_file(const std::string& path, const std::string& what,
                           const std::string& reason) {
  FileResult fr;
  fr.path = path;
  fr.bad_input = true;
  const std::string message = "cannot read " + what + ": " + reason;
  fr.diagnostics.push_back(
      diag::Diagnostic{diag::Severity::error, diag::Code::cannot_read, message, {}, {}});
  fr.rendered_diagnostics.push_back(path + ": error: " + message + " [" +
                                    std::string(diag::code_name(diag::Code::cannot_read)) + "]\n");
  return fr;
}

FileResult check_file(const std::string& path, const CheckOptions& options) {
  InputText in = read_input(path, options.max_input_bytes);
  if (!in.ok()) return unreadable_file(path, "file", in.error);
  return check_source(path, std::move(in.text), options);
}

}  // namespace dc::check
