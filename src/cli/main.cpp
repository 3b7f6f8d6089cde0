// derivcheck's command line: options and exit codes only; the work is done by the layers below.
#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <unistd.h>

#include "check/check_file.h"
#include "cli/exit_codes.h"
#include "cli/inputs.h"
#include "report/console.h"

namespace {

constexpr const char* kVersion = DERIVCHECK_VERSION;

constexpr const char* kExitCodes =
    "Exit codes:\n"
    "  0   every block met its expectation\n"
    "  1   some block did not (a step not proved, or an expected refutation missing)\n"
    "  2   usage error\n"
    "  65  bad input: parse, type or evaluation errors, or an unreadable file\n"
    "  70  internal error: the exact verdict and the Eigen cross-check disagree\n";

int run_check(const std::vector<std::string>& paths, const dc::check::CheckOptions& options,
              const dc::report::ConsoleOptions& console) {
  using namespace dc;
  check::RunResult run;
  run.seed = options.seed;
  run.version = kVersion;
  const auto start = std::chrono::steady_clock::now();
  for (const auto& p : cli::collect_inputs(paths)) run.files.push_back(check::check_file(p, options));
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report::print_console(std::cout, run, console);

  bool internal = false, bad = false, unmet = false;
  for (const auto& f : run.files) {
    internal = internal || !f.internal_errors.empty();
    bad = bad || f.bad_input;
    for (const auto& b : f.blocks) unmet = unmet || !b.met;
  }
  if (run.files.empty()) {
    std::cerr << "derivcheck: no .deriv files found\n";
    return cli::bad_input;
  }
  if (internal) return cli::internal_error;
  if (bad) return cli::bad_input;
  return unmet ? cli::not_met : cli::ok;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"derivcheck: proves or refutes every line of the derivations on your slides"};
  app.set_version_flag("--version", std::string("derivcheck ") + kVersion);
  app.require_subcommand(1);
  app.footer("Exit codes and options: derivcheck check --help.\n"
             "In CI: `cmake --install` installs a CMake package; with find_package(derivcheck) a\n"
             "CMakeLists.txt calls derivcheck_add_tests(DIRECTORY <dir>) for one CTest test per\n"
             ".deriv file (docs/ci.md).");

  dc::check::CheckOptions options;
  dc::report::ConsoleOptions console;
  std::string color = "auto";
  std::vector<std::string> paths;

  CLI::App* check = app.add_subcommand("check", "check every step of the given .deriv files (directories: recursively)");
  check->add_option("paths", paths, "files or directories")->required();
  check->add_option("--seed", options.seed, "seed of every randomized search (printed in every report)");
  check->add_flag("--quiet,-q", console.quiet, "print only blocks that did not meet their expectation, and the summary");
  check->add_option("--color", color, "auto, always or never")->check(CLI::IsMember({"auto", "always", "never"}));
  check->add_flag("--certificate", console.certificates, "print the cofactors of proofs that used assumptions");
  check->footer(kExitCodes);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : dc::cli::usage;
  }
  console.color = color == "always" || (color == "auto" && isatty(STDOUT_FILENO));
  try {
    if (*check) return run_check(paths, options, console);
  } catch (const std::exception& e) {
    std::cerr << "derivcheck: internal error: " << e.what() << "\n";
    return dc::cli::internal_error;
  }
  return dc::cli::usage;
}
