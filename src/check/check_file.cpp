#include "check/check_file.h"

#include <chrono>
#include <fstream>
#include <sstream>

#include "check/format.h"
#include "check/step_checker.h"
#include "core/evaluate.h"
#include "diag/render.h"
#include "sema/elaborate.h"
#include "syntax/parser.h"

namespace dc::check {

namespace {

using core::Verdict;

bool block_met(const BlockResult& b) {
  if (!b.well_typed || b.steps.empty()) return false;
  if (b.expect == syntax::Expectation::refuted) {
    for (const auto& s : b.steps)
      if (s.verdict == Verdict::refuted) return true;
    return false;
  }
  for (const auto& s : b.steps)
    if (s.verdict != Verdict::proved) return false;
  return true;
}

std::vector<std::string> names(const std::vector<syntax::Name>& ns) {
  std::vector<std::string> out;
  for (const auto& n : ns) out.push_back(n.text);
  return out;
}

}  // namespace

FileResult check_source(std::string path, std::string text, const CheckOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  auto parsed = std::make_shared<ParsedFile>(ParsedFile{diag::SourceFile(path, std::move(text)), {}, {}});
  diag::Sink sink;
  parsed->ast = syntax::parse(parsed->source, sink);
  parsed->program = sema::elaborate(parsed->ast, parsed->source, sink);
  const sema::Program& prog = parsed->program;
  const diag::SourceFile& src = parsed->source;

  FileResult fr;
  fr.path = path;
  fr.title = prog.title;
  fr.source = prog.source;
  for (const auto& cb : prog.blocks) {
    const syntax::Block& b = *cb.ast;
    BlockResult br;
    br.name = b.name.text;
    br.title = b.title;
    br.kind = b.kind == syntax::Block::Kind::claim ? "claim" : "derivation";
    br.line = src.location(b.span.begin).line;
    br.expect = b.expect.value_or(syntax::Expectation::proved);
    br.well_typed = cb.well_typed;
    if (cb.well_typed) {
      for (const auto& st : cb.steps) {
        StepResult r;
        try {
          r = check_step(st.lhs, st.rhs, prog, cb.assumptions, options);
        } catch (const StepInputError& e) {
          sink.error(e.code, st.to->span, e.what());
          br.well_typed = false;
          continue;
        }
        r.index = st.index;
        const auto loc = src.location(st.to->span.begin);
        r.line = loc.line;
        r.column = loc.column;
        r.lhs_text = std::string(src.slice(st.from->expr->span));
        r.rhs_text = std::string(src.slice(st.to->expr->span));
        r.cited = names(st.to->by);
        if (!r.cross_check.agrees) {
          fr.internal_errors.push_back(diag::position(src, st.to->span) + ": the exact verdict '" +
                                       std::string(core::verdict_name(r.verdict)) +
                                       "' and the Eigen cross-check disagree (relative difference " +
                                       std::to_string(r.cross_check.max_difference) + ", seed " +
                                       std::to_string(options.seed) + ")");
        }
        br.steps.push_back(std::move(r));
      }
    }
    br.met = block_met(br);
    fr.blocks.push_back(std::move(br));
  }
  // emit blocks: the value is computed here so that renderers only print
  for (const auto& ce : prog.emits) {
    if (!ce.term) continue;
    EmitResult er;
    er.name = ce.ast->name.text;
    er.line = src.location(ce.ast->span.begin).line;
    core::Domain domain;
    try {
      er.value = core::evaluate(*ce.term, domain, options.limits);
    } catch (const core::LimitError& e) {
      sink.error(diag::Code::size_limit, ce.ast->value->span, std::string("cannot compute the value: ") + e.what());
      continue;
    } catch (const core::EvalError& e) {
      const std::string what = e.what();
      sink.error(what.rfind("matrix_of", 0) == 0 ? diag::Code::not_linear : diag::Code::division_by_zero,
                 ce.ast->value->span, what,
                 what.rfind("matrix_of", 0) == 0
                     ? std::vector<std::string>{"matrix_of(e, p) is the matrix M with e = M p; e must be linear in p"}
                     : std::vector<std::string>{});
      continue;
    }
    for (const auto& c : core::nonzero_conditions(domain)) er.nonzero.push_back(to_text(c) + " != 0");
    fr.emits.push_back(std::move(er));
  }
  fr.diagnostics = sink.all();
  for (const auto& d : sink.all()) fr.rendered_diagnostics.push_back(diag::render(d, src));
  if (sink.dropped() > 0)
    fr.rendered_diagnostics.push_back(path + ": note: " + std::to_string(sink.dropped()) + " more diagnostics not shown\n");
  fr.bad_input = sink.has_errors();
  fr.parsed = std::move(parsed);
  fr.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return fr;
}

FileResult check_file(const std::string& path, const CheckOptions& options) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  if (in.is_open()) ss << in.rdbuf();
  if (!in.is_open() || in.bad()) {
    FileResult fr;
    fr.path = path;
    fr.bad_input = true;
    diag::Diagnostic d{diag::Severity::error, diag::Code::cannot_read, "cannot read file", {}, {}};
    fr.diagnostics.push_back(d);
    fr.rendered_diagnostics.push_back(path + ": error: cannot read file [E501]\n");
    return fr;
  }
  return check_source(path, ss.str(), options);
}

}  // namespace dc::check
