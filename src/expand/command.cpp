#include "expand/command.h"

#include <algorithm>
#include <filesystem>

#include "check/check_file.h"
#include "diag/render.h"
#include "expand/block_expander.h"
#include "report/latex/latex_document.h"
#include "sema/elaborate.h"
#include "syntax/parser.h"

namespace dc::expand {

namespace {

// The file's program: what the expression is read in. Nothing is checked yet.
struct FileProgram {
  diag::SourceFile source;
  syntax::File ast;
  sema::Program program;
};

std::unique_ptr<FileProgram> read_program(const std::string& path, const std::string& text,
                                          const check::CheckOptions& options) {
  auto f = std::make_unique<FileProgram>(FileProgram{diag::SourceFile(path, text), {}, {}});
  diag::Sink sink;
  f->ast = syntax::parse(f->source, sink);
  f->program = sema::elaborate(
      f->ast, f->source, sink,
      options.unsafe_tex ? sema::TexTrust::trusted : sema::TexTrust::untrusted, &block_expander());
  if (!sink.has_errors()) return f;
  std::string msg = path + " has errors; fix them before expanding in it";
  for (const auto& d : sink.all())
    if (d.severity == diag::Severity::error) msg += "\n" + diag::render(d, f->source);
  throw ExpandError(msg);
}

// "expansion", or "expansion2", ... if the name is taken
std::string free_name(const sema::Program& program) {
  auto taken = [&](const std::string& n) {
    return std::any_of(program.blocks.begin(), program.blocks.end(),
                       [&](const sema::CheckedBlock& b) { return b.ast->name.text == n; }) ||
           program.named_value(n) || program.assumption(n, nullptr);
  };
  std::string name = "expansion";
  for (int i = 2; taken(name); ++i) name = "expansion" + std::to_string(i);
  return name;
}

// The block rendered as `derivcheck latex` renders it, in the file's notation.
std::string latex_of(const Outcome& out, const std::string& path, const std::string& version) {
  check::RunResult run;
  run.files.push_back(out.checked);
  report::latex::LatexOptions lo;
  lo.version = version;
  const std::string want = std::filesystem::path(path).stem().string() + "-" + out.name + ".tex";
  for (const auto& f : report::latex::render_fragments(run, lo))
    if (f.name == want) return f.text;
  return {};
}

bool all_proved(const Outcome& out, std::size_t generated_steps) {
  const check::BlockResult& r = out.result();
  return !out.checked.bad_input && r.well_typed && r.steps.size() + 1 == generated_steps &&
         std::all_of(r.steps.begin(), r.steps.end(), [](const check::StepResult& s) {
           return s.verdict() == check::Verdict::proved && s.uncited.empty();
         });
}

}  // namespace

Outcome expand_in_file(const std::string& path, const std::string& text, const Request& request,
                       const check::CheckOptions& options) {
  const auto file = read_program(path, text, options);
  const syntax::ExprPtr e = parse_expression(request.expr);
  const auto steps = expand_steps(file->program, *e, {request.target});
  Outcome out;
  out.name = request.name.empty() ? free_name(file->program) : request.name;
  out.block = format_block(steps, out.name, request.title);
  std::string combined = text;
  if (!combined.empty() && combined.back() != '\n') combined += '\n';
  combined += "\n" + out.block;
  out.checked = check::check_source(path, combined, options);
  bool found = false;
  for (std::size_t i = 0; i < out.checked.blocks.size(); ++i)
    if (out.checked.blocks[i].name == out.name) out.block_index = i, found = true;
  if (!found) {
    std::string msg = "internal error: the generated block does not parse back";
    for (const auto& d : out.checked.rendered_diagnostics) msg += "\n" + d;
    throw std::logic_error(msg);
  }
  out.proved = all_proved(out, steps.size());
  out.latex = latex_of(out, path, request.version);
  return out;
}

}  // namespace dc::expand
