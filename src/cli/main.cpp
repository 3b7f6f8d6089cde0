// derivcheck's command line: options and exit codes only; the work is done by the layers below.
#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <unistd.h>

#include "check/check_file.h"
#include "check/read_input.h"
#include "cli/exit_codes.h"
#include "cli/inputs.h"
#include "cli/large_stack.h"
#include "cli/number_checks.h"
#include "cli/report_request.h"
#include "cli/spot_command.h"
#include "diag/codes.h"
#include "expand/command.h"
#include "cli/latex_output.h"
#include "report/atomic_directory.h"
#include "report/atomic_file.h"
#include "report/output_file.h"
#include "report/console.h"
#include "report/gcc_report.h"
#include "report/latex/latex_document.h"
#include "sema/raw_tex.h"
#include "tex/annotate.h"
#include "tex/check_tex.h"

namespace {

constexpr const char* kVersion = DERIVCHECK_VERSION;

constexpr const char* kExitCodes =
    "Exit codes:\n"
    "  0   every block met its expectation\n"
    "  1   some block did not (a step refuted or unknown, or an expected refutation missing)\n"
    "  2   usage error\n"
    "  3   the only blocks that did not are those with steps that hit a size or time limit\n"
    "      (verdict limit): nothing was found wrong, but not everything was decided\n"
    "  65  bad input: parse, type or evaluation errors, or a file that cannot be read (E501:\n"
    "      missing, unreadable, not a regular file, not UTF-8, larger than --max-input-bytes);\n"
    "      a file that is not a derivation (E503: .tex, .md, ...); or an output file that could\n"
    "      not be written (E502)\n"
    "  70  internal error: the exact verdict and the Eigen cross-check disagree, or checking a\n"
    "      step failed inside derivcheck (verdict error)\n"
    "  When several apply, the first of 70, 65, 1, 3 wins.\n";

constexpr const char* kReports =
    "Reports (--report, repeatable; docs/report-format.md):\n"
    "  json=FILE   the whole result tree as JSON (schema: docs/report.schema.json)\n"
    "  junit=FILE  JUnit XML for CI test views: a testsuite per file, a testcase per block\n"
    "  Reports are written after checking, for every run, each atomically: a run that fails\n"
    "  leaves the old file or none, never part of one. FILE '-' is standard output (the console\n"
    "  text then goes to stderr); a FIFO or device such as /dev/stdout is written directly.\n"
    "\n"
    "Other options: --strict makes a step that needs an assumption it does not cite (W401) a\n"
    "failure; --max-input-bytes N refuses larger input files (E501; default 4 MiB);\n"
    "DERIVCHECK_TRACE=1 prints the time of each phase of each step to stderr.\n"
    "\n";

/// Writes every requested report; false if any could not be written (each failure is printed,
/// and the others are still written).
bool write_reports(const dc::check::RunResult& run,
                   const std::vector<dc::cli::ReportRequest>& reports) {
  bool ok = true;
  for (const auto& r : reports) {
    try {
      dc::report::write_output(r.file, dc::cli::render_report(r.kind, run));
    } catch (const dc::report::WriteError& e) {
      std::cerr << "derivcheck: error: " << e.what() << " ["
                << dc::diag::code_name(dc::diag::Code::cannot_write) << "]\n";
      ok = false;
    }
  }
  return ok;
}

/// A file named on the command line that is no derivation (E503): one error, not one per line.
dc::check::FileResult wrong_kind_of_file(const std::string& path, const std::string& why) {
  dc::check::FileResult fr;
  fr.path = path;
  fr.bad_input = true;
  fr.diagnostics.push_back(
      {dc::diag::Severity::error, dc::diag::Code::not_a_derivation, why, {}, {}});
  fr.rendered_diagnostics.push_back(
      path + ": error: " + why + " [" +
      std::string(dc::diag::code_name(dc::diag::Code::not_a_derivation)) + "]\n");
  return fr;
}

dc::check::RunResult check_all(const std::vector<std::string>& paths,
                               const dc::check::CheckOptions& options) {
  using namespace dc;
  check::RunResult run;
  run.seed = options.seed;
  run.version = kVersion;
  const auto start = std::chrono::steady_clock::now();
  for (const auto& in : cli::collect_inputs(paths)) {
    if (!in.unlisted.empty())
      run.files.push_back(check::unreadable_file(in.path, "directory", in.unlisted));
    else if (const std::string why = cli::not_a_derivation(in.path); !why.empty())
      run.files.push_back(wrong_kind_of_file(in.path, why));
    else
      run.files.push_back(check::check_file(in.path, options));
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

// derivcheck tex: each LaTeX file's displays, checked in place (tex/check_tex.h).
dc::check::RunResult check_all_tex(const std::vector<std::string>& paths,
                                   const dc::check::CheckOptions& options) {
  dc::check::RunResult run;
  run.seed = options.seed;
  run.version = kVersion;
  const auto start = std::chrono::steady_clock::now();
  for (const auto& p : paths) {
    if (std::filesystem::path(p).extension() == ".deriv")
      run.files.push_back(wrong_kind_of_file(
          p, "not a LaTeX file: this is a derivation file; derivcheck check reads it"));
    else
      run.files.push_back(dc::tex::check_tex_file(p, options));
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

// The exit code of a run, the same for every subcommand (cli/exit_codes.h).
int exit_code(const dc::check::RunResult& run, const dc::check::CheckOptions& options) {
  if (run.files.empty()) std::cerr << "derivcheck: no .deriv files found\n";
  return dc::cli::exit_code_of(run, options.strict);
}

// The console's text goes to stderr when a report is written to standard output, so that a
// report piped into another program is not mixed with it.
std::ostream& console_stream(const std::vector<dc::cli::ReportRequest>& reports) {
  for (const auto& r : reports)
    if (dc::report::goes_to_standard_output(r.file)) return std::cerr;
  return std::cout;
}

// Prints a run in the chosen format and writes its reports: the exit code.
int report_run(const dc::check::RunResult& run, const dc::check::CheckOptions& options,
               const dc::report::ConsoleOptions& console, const std::string& format,
               const std::vector<dc::cli::ReportRequest>& reports) {
  if (format == "gcc")
    dc::report::print_gcc(console_stream(reports), run);
  else
    dc::report::print_console(console_stream(reports), run, console);
  const bool written = write_reports(run, reports);
  const int code = exit_code(run, options);
  if (!written && code != dc::cli::internal_error) return dc::cli::bad_input;
  return code;
}

int run_check(const std::vector<std::string>& paths, const dc::check::CheckOptions& options,
              const dc::report::ConsoleOptions& console, const std::string& format,
              const std::vector<dc::cli::ReportRequest>& reports) {
  return report_run(check_all(paths, options), options, console, format, reports);
}

// derivcheck tex: check, report, and with --annotate OUT write the annotated copy of the one
// input (atomically: a failed run leaves the old file or none).
int run_tex(const std::vector<std::string>& paths, const dc::check::CheckOptions& options,
            const dc::report::ConsoleOptions& console, const std::string& format,
            const std::vector<dc::cli::ReportRequest>& reports, const std::string& annotated) {
  if (!annotated.empty() && paths.size() != 1) {
    std::cerr << "derivcheck: error: --annotate writes the copy of one .tex file; " << paths.size()
              << " given\n";
    return dc::cli::usage;
  }
  const auto run = check_all_tex(paths, options);
  int code = report_run(run, options, console, format, reports);
  if (annotated.empty() || !run.files.front().parsed) return code;
  try {
    const dc::check::InputText in = dc::check::read_input(paths.front(), options.max_input_bytes);
    dc::report::write_output(annotated, dc::tex::annotate(in.text, run.files.front()));
    std::cerr << "derivcheck: wrote " << annotated << "\n";
  } catch (const dc::report::WriteError& e) {
    std::cerr << "derivcheck: error: " << e.what() << " [E502]\n";
    if (code != dc::cli::internal_error) code = dc::cli::bad_input;
  }
  return code;
}

// --max-input-bytes, the same for every subcommand that reads .deriv files.
void add_max_input_bytes(CLI::App& cmd, dc::check::CheckOptions& options) {
  cmd.add_option("--max-input-bytes", options.max_input_bytes,
                 "refuse input files larger than this (E501; default 4194304, 4 MiB)")
      ->check(dc::cli::kPositive);
}

// What is typeset and how it is laid out: the options `latex` shares with nothing else.
void add_layout_options(CLI::App& cmd, dc::report::latex::Layout& layout) {
  using dc::report::latex::ParenStyle;
  static const std::map<std::string, ParenStyle> styles{{"author", ParenStyle::author},
                                                        {"minimal", ParenStyle::minimal}};
  cmd.add_option("--parens", layout.parens,
                 "author (default): every pair of parentheses the source has; minimal: only those "
                 "precedence needs")
      ->transform(CLI::CheckedTransformer(styles, CLI::ignore_case));
  cmd.add_flag(
      "--beamer", layout.beamer,
      "with --standalone: a Beamer document, one frame per block; fragments: sized for a frame");
  cmd.add_option_function<std::string>(
      "--width",
      [&layout](const std::string& text) {
        const auto points = dc::report::latex::parse_tex_length(text);
        if (!points)
          throw CLI::ValidationError("--width",
                                     "'" + text + "' is not a length such as 300pt, 11cm or 30em");
        layout.width_pt = *points;
      },
      "break steps wider than this at top-level + and - (300pt, 11cm, 30em; default: the text "
      "width of the "
      "standalone document or Beamer frame; fragments: only where the author wrote \\\\)");
  cmd.add_option("--blocks", layout.blocks,
                 "typeset only these blocks, emits and tables (comma-separated names)")
      ->delimiter(',');
  cmd.add_flag("--exclude-expected-refuted", layout.exclude_expected_refuted,
               "leave out the blocks marked `expect refuted` (the deliberately wrong twins)");
}

// --unsafe-tex, the same for every subcommand that reads .deriv files: raw TeX is validated
// when a file is checked, so `check` refuses what `latex` would refuse.
void add_unsafe_tex(CLI::App& cmd, dc::check::CheckOptions& options) {
  cmd.add_flag("--unsafe-tex", options.unsafe_tex,
               "trust the raw TeX of notation strings and emit titles (and --mark): accept any TeX "
               "whose braces "
               "balance, not only the allowlisted math (E213; only for sources you trust)");
}

struct LatexArgs {
  std::string out;
  bool standalone = false;
  std::string env = "align*";
  std::string mark = "\\overset{*}{=}";
  dc::report::latex::Layout
      layout;  // --parens, --beamer, --width, --blocks, --exclude-expected-refuted
};

// --mark's TeX, validated like a notation string: the problem with a caret under it.
bool mark_is_valid(const std::string& mark, dc::sema::TexTrust trust) {
  const auto p = dc::sema::check_raw_tex(mark, trust);
  if (!p) return true;
  std::cerr << "derivcheck: error: invalid --mark: " << p->message << " [E213]\n"
            << "  --mark " << mark << "\n"
            << "         " << std::string(p->offset, ' ') << '^'
            << std::string(p->length > 1 ? p->length - 1 : 0, '~') << "\n";
  for (const auto& n : p->notes) std::cerr << "note: " << n << "\n";
  return false;
}

// -o OUT that cannot be what the other options ask for: a usage error before any checking.
bool output_is_usable(const LatexArgs& args) {
  namespace fs = std::filesystem;
  if (dc::report::is_standard_output_name(args.out)) return true;
  std::error_code ec;
  if (args.standalone && fs::is_directory(args.out, ec)) {
    std::cerr << "derivcheck: error: -o " << args.out
              << " is a directory; --standalone writes one .tex file\n";
    return false;
  }
  if (args.standalone) return true;
  if (fs::exists(args.out, ec) && !fs::is_directory(args.out, ec)) {
    std::cerr << "derivcheck: error: -o " << args.out
              << " is a file; without --standalone derivcheck writes one fragment per block into a "
                 "directory\n";
    return false;
  }
  if (const auto foreign = dc::report::foreign_entries(args.out, dc::cli::is_generated_fragment);
      !foreign.empty()) {
    std::cerr << "derivcheck: error: -o " << args.out << " holds files derivcheck did not write ("
              << foreign.front().filename().string() << (foreign.size() > 1 ? " and others" : "")
              << "); the fragment directory is replaced as a whole, so give the fragments a "
                 "directory of their own\n";
    return false;
  }
  return true;
}

// Writes the LaTeX of the typesettable files: cli::ok, or (after printing why) the exit code of
// the failure: usage for two inputs of the same name, bad_input for an output not written.
int write_latex(const dc::check::RunResult& typeset, const LatexArgs& args,
                const dc::report::latex::LatexOptions& opt, std::ostream& messages) {
  using namespace dc;
  const bool to_stdout = report::is_standard_output_name(args.out);
  try {
    if (args.standalone) {
      report::write_output(args.out, report::latex::render_document(typeset, opt));
      messages << "wrote " << (to_stdout ? "standard output" : args.out) << "\n";
      return cli::ok;
    }
    const auto files = report::latex::render_fragments(typeset, opt);
    if (const std::string twice = cli::duplicate_fragment_name(files); !twice.empty()) {
      std::cerr << "derivcheck: error: two inputs would both write " << twice
                << " (input files with the same name); no LaTeX written\n";
      return cli::usage;
    }
    if (to_stdout) {
      report::write_output(args.out, cli::concatenated_fragments(files));
      messages << "wrote " << files.size() << (files.size() == 1 ? " fragment" : " fragments")
               << " to standard output\n";
      return cli::ok;
    }
    std::vector<report::NamedContents> named;
    for (const auto& f : files) named.push_back({f.name, f.text});
    // -o a/b/tex: a and b are created as before; only tex itself is replaced all or nothing
    std::filesystem::path dir = std::filesystem::absolute(args.out).lexically_normal();
    if (dir.filename().empty()) dir = dir.parent_path();  // tex/ is tex
    std::filesystem::create_directories(dir.parent_path());
    report::replace_directory_atomically(args.out, named, cli::is_generated_fragment);
    messages << "wrote " << files.size() << (files.size() == 1 ? " fragment" : " fragments")
             << " to " << args.out << "\n";
    return cli::ok;
  } catch (const report::WriteError& e) {
    std::cerr << "derivcheck: error: " << e.what() << " [E502]\n";
    return cli::bad_input;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "derivcheck: error: cannot write " << args.out << ": " << e.code().message()
              << " [E502]\n";
    return cli::bad_input;
  }
}

// derivcheck latex: check, then typeset from the result tree. A file with bad input is left
// out (the others are typeset, and the exit code is 65); an internal error anywhere writes
// nothing. Each output is written all or nothing: the document atomically, the fragments as a
// directory replaced whole (report/atomic_directory.h).
int run_latex(const std::vector<std::string>& paths, const dc::check::CheckOptions& options,
              const LatexArgs& args, dc::report::ConsoleOptions console) {
  using namespace dc;
  if (!mark_is_valid(args.mark,
                     options.unsafe_tex ? sema::TexTrust::trusted : sema::TexTrust::untrusted))
    return cli::usage;
  if (!output_is_usable(args)) return cli::usage;
  const auto run = check_all(paths, options);
  if (auto unknown = report::latex::unknown_block_names(run, args.layout); !unknown.empty()) {
    std::cerr << "derivcheck: error: --blocks: no block, emit or table named " << unknown
              << " in the inputs\n";
    return cli::usage;
  }
  console.quiet = true;
  // with -o - the LaTeX alone goes to stdout
  std::ostream& messages = report::goes_to_standard_output(args.out) ? std::cerr : std::cout;
  report::print_console(messages, run, console);
  const int code = exit_code(run, options);
  const auto typeset = cli::typesettable_files(run);
  if (code == cli::internal_error || typeset.files.empty()) {
    std::cerr << "derivcheck: no LaTeX written\n";
    return code;
  }
  for (const auto& f : run.files)
    if (f.bad_input || !f.parsed)
      std::cerr << "derivcheck: " << f.path << " has errors; its blocks are not typeset\n";
  report::latex::LatexOptions opt;
  opt.standalone = args.standalone;
  opt.env = args.env;
  opt.mark = args.mark;
  opt.layout = args.layout;
  opt.version = kVersion;
  const int written = write_latex(typeset, args, opt, messages);
  return written == cli::ok ? code : written;
}

struct ExpandArgs {
  std::string file, expr, target, emit = "deriv", out, name, title;
  bool verbose = false;
};

/// expand's diagnostics: errors, and what concerns the generated block (appended after the
/// file's text); the file's own warnings and notes only with --verbose, since `derivcheck
/// check` shows them and every expand run would repeat them. Returns how many it left out.
std::size_t print_expand_diagnostics(const dc::check::FileResult& checked, std::size_t file_size,
                                     bool verbose) {
  std::size_t left_out = 0;
  const auto& ds = checked.diagnostics;
  for (std::size_t i = 0; i < checked.rendered_diagnostics.size(); ++i) {
    const bool of_the_file = i < ds.size() && ds[i].severity != dc::diag::Severity::error &&
                             ds[i].span.begin < file_size;
    if (of_the_file && !verbose)
      ++left_out;
    else
      std::cerr << checked.rendered_diagnostics[i];
  }
  return left_out;
}

// derivcheck expand: generate the steps (untrusted), check them in-process with the file's
// declarations, print the block (or its LaTeX). Exit 0 only if every generated step is proved.
int run_expand(const ExpandArgs& args, const dc::check::CheckOptions& options) {
  using namespace dc;
  const check::InputText in = check::read_input(args.file, options.max_input_bytes);
  if (!in.ok()) {
    for (const auto& d : check::unreadable_file(args.file, "file", in.error).rendered_diagnostics)
      std::cerr << d;
    return cli::bad_input;
  }
  std::string target = args.target;
  if (target.rfind("matrix-of ", 0) == 0)
    target = target.substr(10);
  else if (target.rfind("matrix_of ", 0) == 0)
    target = target.substr(10);
  else if (!target.empty()) {
    std::cerr << "derivcheck: error: --target expects 'matrix-of NAME', found '" << args.target
              << "'\n";
    return cli::usage;
  }
  expand::Outcome out;
  try {
    out = expand::expand_in_file(args.file, in.text,
                                 {args.expr, target, args.name, args.title, kVersion}, options);
  } catch (const expand::ExpandError& e) {
    std::cerr << "derivcheck: expand: error: " << e.what() << "\n";
    return cli::bad_input;
  }
  const auto& r = out.result();
  unsigned proved = 0, limited = 0, failed = 0;
  for (const auto& st : r.steps) {
    limited += st.verdict() == check::Verdict::limit;
    failed += st.verdict() == check::Verdict::error;
    if (st.verdict() == check::Verdict::proved)
      ++proved;
    else
      std::cerr << "derivcheck: expand: step " << st.index << " (line " << st.line
                << " after appending): " << check::verdict_name(st.verdict())
                << (st.message.empty() ? "" : ": " + st.message) << "\n";
  }
  if (const std::size_t n = print_expand_diagnostics(out.checked, in.text.size(), args.verbose))
    std::cerr
        << "derivcheck: expand: " << n << (n == 1 ? " warning" : " warnings")
        << " about the file itself not shown (derivcheck check shows them, expand --verbose too)\n";
  std::cerr << "derivcheck: expand: derivcheck check "
            << (out.proved ? "accepted" : "did NOT accept") << " the generated derivation '"
            << out.name << "': " << proved << " of " << r.steps.size() << " steps proved (seed "
            << options.seed << ")\n";
  const std::string text = args.emit == "latex" ? out.latex : out.block;
  try {
    report::write_output(args.out.empty() ? "-" : args.out, text);
  } catch (const report::WriteError& e) {
    std::cerr << "derivcheck: error: " << e.what() << " [E502]\n";
    return cli::bad_input;
  }
  if (!out.checked.internal_errors.empty() || failed > 0) return cli::internal_error;
  if (out.checked.bad_input) return cli::bad_input;  // e.g. --name of an existing block
  if (out.proved) return cli::ok;
  return limited > 0 && proved + limited == r.steps.size() ? cli::limit_only : cli::not_met;
}

}  // namespace

namespace {

// Per-step budgets: --step-timeout SECONDS, --step-memory MiB.
void add_budget_options(CLI::App* cmd, dc::check::CheckOptions& options, double& memory_mib) {
  cmd->add_option(
         "--step-timeout", options.budget.seconds,
         "wall-clock budget of one step, in seconds (default 10); past it the step is 'limit'")
      ->check(dc::cli::kPositive);
  cmd->add_option("--step-memory", memory_mib,
                  "memory budget of one step, in MiB (default 2048); past it the step is 'limit'")
      ->check(dc::cli::kPositive);
  cmd->add_flag_function(
      "--in-process", [&options](std::int64_t) { options.budget.isolate = false; },
      "check every step in this process, without the budgets (for a debugger)");
}

// The options of `check` and `tex`, which run the same checker on different inputs.
void add_check_options(CLI::App* cmd, dc::check::CheckOptions& options,
                       dc::report::ConsoleOptions& console, std::string& color, std::string& format,
                       std::vector<std::string>& report_specs, double& memory_mib) {
  cmd->add_option("--seed", options.seed,
                  "seed of every randomized search (printed in every report)");
  cmd->add_flag("--quiet,-q", console.quiet,
                "print only blocks that did not meet their expectation, and the summary");
  cmd->add_option("--color", color, "auto, always or never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  cmd->add_option("--format", format,
                  "console (default), or gcc: only diagnostics and failing steps, one per line, as "
                  "file:line:col: error: ... (for editors and CI annotations, docs/ci.md)")
      ->check(CLI::IsMember({"console", "gcc"}));
  cmd->add_flag("--certificate", console.certificates,
                "print the cofactors of proofs that used assumptions");
  cmd->add_flag("--strict", options.strict,
                "a step that needs an assumption it does not cite fails");
  add_max_input_bytes(*cmd, options);
  add_unsafe_tex(*cmd, options);
  // A validator, so that a bad KIND is a usage error with CLI11's usual message and exit code.
  const CLI::Validator report_spec(
      [](std::string& spec) {
        const auto r = dc::cli::parse_report_request(spec);
        return std::holds_alternative<std::string>(r) ? std::get<std::string>(r) : std::string();
      },
      "");
  cmd->add_option(
         "--report", report_specs,
         "also write a report: json=FILE or junit=FILE, FILE - for standard output (repeatable)")
      ->type_name("KIND=FILE")
      ->allow_extra_args(false)  // one KIND=FILE per --report, so it cannot swallow the paths
      ->check(report_spec);
  add_budget_options(cmd, options, memory_mib);
}

// Everything the command line sets, for every subcommand.
struct Args {
  dc::check::CheckOptions options;
  dc::report::ConsoleOptions console;
  std::string color = "auto", format = "console", annotated;
  std::vector<std::string> paths, latex_paths, report_specs;
  double memory_mib = double(dc::check::CheckOptions{}.budget.memory_bytes >> 20);
  LatexArgs latex;
  ExpandArgs expand;
  dc::cli::SpotArgs spot;
};

struct Subcommands {
  CLI::App *check = nullptr, *tex = nullptr, *latex = nullptr, *expand = nullptr, *spot = nullptr;
};

// check and tex: the same checker, on .deriv files and on the displays of LaTeX sources.
void add_check_and_tex(CLI::App& app, Args& a, Subcommands& s) {
  s.check = app.add_subcommand(
      "check", "check every step of the given .deriv files (directories: recursively)");
  s.check->add_option("paths", a.paths, "files or directories")->required();
  s.tex = app.add_subcommand(
      "tex", "check the equations of LaTeX (Beamer) sources where they stand (docs/tex.md)");
  s.tex->add_option("paths", a.paths, ".tex files")->required();
  s.tex->add_option("--annotate", a.annotated,
                    "also write a copy of the (one) input with a mark on each checked row (proved, "
                    "refuted, ?) and "
                    "a footnote for each step not proved; it compiles as the original does");
  for (CLI::App* cmd : {s.check, s.tex})
    add_check_options(cmd, a.options, a.console, a.color, a.format, a.report_specs, a.memory_mib);
  s.check->footer(std::string(kReports) + kExitCodes);
  s.tex->footer(
      std::string(kReports) + kExitCodes +
      "A display that is found but not understood is warning W601; --strict makes it a failure.\n");
}

void add_latex(CLI::App& app, Args& a, Subcommands& s) {
  CLI::App* latex = s.latex = app.add_subcommand(
      "latex", "check the given .deriv files and typeset them in LaTeX, in their notation");
  latex->add_option("paths", a.latex_paths, "files or directories")->required();
  latex
      ->add_option(
          "-o,--output", a.latex.out,
          "with --standalone: the .tex file; otherwise the directory for one fragment per block, "
          "replaced as a whole; - for standard output (the fragments one after the other)")
      ->required();
  latex->add_flag("--standalone", a.latex.standalone, "write one document that compiles as is");
  latex
      ->add_option("--env", a.latex.env,
                   "the math environment of each block: align* (default) or aligned")
      ->check(CLI::IsMember({"align*", "aligned"}));
  latex->add_option(
      "--mark", a.latex.mark,
      "the TeX for a step that needed an assumption (default \\overset{*}{=}; the note repeats the "
      "symbol above the relation of \\overset or \\stackrel)");
  add_layout_options(*latex, a.latex.layout);
  latex->add_option("--seed", a.options.seed, "seed of every randomized search");
  add_budget_options(latex, a.options, a.memory_mib);
  add_max_input_bytes(*latex, a.options);
  add_unsafe_tex(*latex, a.options);
  latex->footer(
      std::string(kExitCodes) +
      "A file with bad input (65) is left out and reported; the others are typeset. Nothing is\n"
      "written on exit 70, or when no file could be typeset. Outputs are written all or nothing:\n"
      "the document atomically; the fragment directory is replaced whole, and only if it holds\n"
      "nothing but fragments derivcheck wrote. -o - is standard output (messages go to stderr).\n");
}

void add_expand(CLI::App& app, Args& a, Subcommands& s) {
  CLI::App* expand = s.expand = app.add_subcommand(
      "expand",
      "rewrite a quaternion product in small named steps, print it as a derivation, and check it");
  expand
      ->add_option("file", a.expand.file,
                   "the .deriv file whose declarations, claims and assumptions are used")
      ->required();
  expand->add_option("--expr", a.expand.expr, "the expression, e.g. 'q*pure(p)*conj(q)'")
      ->required();
  expand->add_option("--target", a.expand.target,
                     "'matrix-of p': bring the vector part to the form (M) p");
  expand
      ->add_option("--emit", a.expand.emit,
                   "deriv (default): the block in the file language; latex: its LaTeX")
      ->check(CLI::IsMember({"deriv", "latex"}));
  expand->add_option("-o,--output", a.expand.out,
                     "write to this file (atomically; - is stdout) instead of stdout");
  expand->add_option("--name", a.expand.name, "the generated block's name (default: expansion)");
  expand->add_option("--title", a.expand.title, "the generated block's title");
  expand->add_option("--seed", a.options.seed, "seed of the checker's randomized search");
  expand->add_flag("--verbose,-v", a.expand.verbose,
                   "also print the file's own warnings (derivcheck check shows them)");
  add_max_input_bytes(*expand, a.options);
  add_unsafe_tex(*expand, a.options);
  expand->footer(
      "Exit codes:\n  0   every generated step was proved\n  1   some step was not\n  2   usage "
      "error\n"
      "  3   the steps not proved all hit a size or time limit (verdict limit)\n"
      "  65  bad input: the file has errors or cannot be read, or the expression cannot be "
      "expanded\n"
      "  70  internal error\n");
}

// The chosen subcommand, once what CLI11 cannot check is settled: distinct report files, the
// colour, the memory budget in bytes.
int dispatch(const Subcommands& s, Args& a) {
  std::vector<dc::cli::ReportRequest> reports;
  for (const auto& spec : a.report_specs)
    reports.push_back(std::get<dc::cli::ReportRequest>(dc::cli::parse_report_request(spec)));
  if (const std::string e = dc::cli::check_distinct_files(reports); !e.empty()) {
    std::cerr << "derivcheck: error: " << e << "\n";
    return dc::cli::usage;
  }
  a.console.color = a.color == "always" || (a.color == "auto" && isatty(STDOUT_FILENO));
  a.options.budget.memory_bytes = std::size_t(a.memory_mib * double(1 << 20));
  try {
    if (*s.check) return run_check(a.paths, a.options, a.console, a.format, reports);
    if (*s.tex) return run_tex(a.paths, a.options, a.console, a.format, reports, a.annotated);
    if (*s.latex) return run_latex(a.latex_paths, a.options, a.latex, a.console);
    if (*s.expand) return run_expand(a.expand, a.options);
    if (*s.spot) return dc::cli::run_spot(a.spot, kVersion);
  } catch (const std::exception& e) {
    std::cerr << "derivcheck: internal error: " << e.what() << "\n";
    return dc::cli::internal_error;
  }
  return dc::cli::usage;
}

int run_main(int argc, char** argv) {
  CLI::App app{"derivcheck: proves or refutes every line of the derivations on your slides"};
  app.set_version_flag("--version", std::string("derivcheck ") + kVersion);
  app.require_subcommand(1);
  app.footer(
      "Exit codes and options: derivcheck check --help.\n"
      "In CI: `cmake --install` installs a CMake package; with find_package(derivcheck) a\n"
      "CMakeLists.txt calls derivcheck_add_tests(DIRECTORY <dir>) for one CTest test per\n"
      ".deriv file (docs/ci.md).");
  Args a;
  Subcommands s;
  add_check_and_tex(app, a, s);
  add_latex(app, a, s);
  add_expand(app, a, s);
  s.spot = dc::cli::add_spot_command(app, a.spot);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : dc::cli::usage;
  }
  return dispatch(s, a);
}

}  // namespace

// Deep expressions recurse deeply in the passes after the parser: the work runs on a thread
// whose stack is large enough for the deepest input the parser accepts (cli/large_stack.h).
int main(int argc, char** argv) {
  return dc::cli::run_with_stack(dc::cli::kWorkStackBytes, [&] { return run_main(argc, argv); });
}
