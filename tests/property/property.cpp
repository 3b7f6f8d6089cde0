// The grammar-aware property test (tests/property/README.md): generates random well-typed claims
// with known truth (gen.h), runs each as its own .deriv file through the derivcheck binary in a
// subprocess with a wall-clock timeout, and checks the oracle:
//
//   no crash (signal), no exit 70 / internal error, no step verdict "error", no bad input on a
//   generated (well-typed) file, an answer within the timeout, no FALSE claim "proved", no TRUE
//   claim "refuted" or "vacuous". "unknown" and "limit" are allowed and counted.
//
// Every failure prints the generated file, the class, and how to reproduce it (seed + index), and
// is saved to the failures directory.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "gen.h"

namespace fs = std::filesystem;

namespace {

struct Options {
  std::string derivcheck = "derivcheck";
  std::uint64_t seed = 1;
  std::uint64_t count = 300;
  std::uint64_t first = 0;
  std::optional<std::uint64_t> index;  // only this claim
  double timeout = 20;
  std::string checker_seed = "1";
  std::string failures = "property-failures";
  std::string work;
  bool print_only = false;  // print the generated file, do not run
  bool verbose = false;
};

struct Run {
  int exit_code = -1;  // -1: killed by a signal or the timeout
  int signal = 0;
  bool timed_out = false;
  double seconds = 0;
  std::string out, err;
  nlohmann::json report;  // null when none was written
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Run run_derivcheck(const Options& o, const fs::path& file, const fs::path& dir) {
  const fs::path out = dir / "stdout", err = dir / "stderr", json = dir / "report.json";
  fs::remove(json);
  Run r;
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    const int fo = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int fe = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fo, 1);
    dup2(fe, 2);
    const int devnull = open("/dev/null", O_RDONLY);
    dup2(devnull, 0);
    rlimit mem{rlim_t(8) << 30, rlim_t(8) << 30};  // address space: 8 GiB
    setrlimit(RLIMIT_AS, &mem);
    const std::string report = "json=" + json.string();
    std::vector<std::string> args = {o.derivcheck, "check",  file.string(),  "--quiet",  "--color",
                                     "never",      "--seed", o.checker_seed, "--report", report};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(o.derivcheck.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  for (;;) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
        o.timeout) {
      kill(-pid, SIGKILL);
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!r.timed_out) {
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  }
  r.out = slurp(out);
  r.err = slurp(err);
  if (fs::exists(json)) {
    try {
      r.report = nlohmann::json::parse(slurp(json));
    } catch (const std::exception&) {
      r.report = nullptr;
    }
  }
  return r;
}

// digits and quoted names vary between instances of one failure class
std::string normalise(std::string s) {
  s = std::regex_replace(s, std::regex("[0-9]+"), "N");
  s = std::regex_replace(s, std::regex("'[^']*'"), "'…'");
  if (s.size() > 90) s = s.substr(0, 90) + "…";
  return s;
}

std::string first_line_with(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.find(needle) != std::string::npos) return line;
  return {};
}

struct Tally {
  std::map<std::string, std::uint64_t> verdicts;  // "TRUE proved", "FALSE unknown", ...
  std::map<std::string, std::uint64_t> failures;  // class -> count
  std::map<std::string, std::map<std::string, std::uint64_t>>
      by_identity;                             // class -> identity -> count
  std::map<std::string, std::string> example;  // class -> first reproduction command
  std::uint64_t passed = 0, failed = 0;
  std::map<std::string, std::vector<std::uint64_t>>
      unknown;  // "TRUE unknown" -> indices (allowed; listed)
  double slowest = 0;
  std::string slowest_what;
};

/// The oracle. Returns the failure classes of one run (empty: it passed).
std::vector<std::string> judge(const prop::Claim& c, std::uint64_t index, const Run& r, Tally& t) {
  std::vector<std::string> fails;
  const std::string truth = c.truth ? "TRUE" : "FALSE";
  if (r.timed_out) fails.push_back("timeout (no answer within the per-file budget)");
  if (r.signal) fails.push_back(std::string("crash: signal ") + strsignal(r.signal));
  if (r.exit_code == 70) {
    std::string line = first_line_with(r.err, "internal error");
    if (line.empty() && r.report.is_object()) {
      for (const auto& f : r.report["files"])
        for (const auto& e : f["internal_errors"]) {
          line = e.get<std::string>();
          break;
        }
    }
    fails.push_back("exit 70: " + normalise(line.empty() ? "(no message)" : line));
  }
  if (r.exit_code == 65) {
    std::string msg = "(no diagnostic)";
    if (r.report.is_object())
      for (const auto& f : r.report["files"])
        for (const auto& d : f["diagnostics"])
          if (d["severity"] == "error") {
            msg = d["code"].get<std::string>() + " " + d["message"].get<std::string>();
            break;
          }
    fails.push_back("exit 65 (bad input) on a generated well-typed file: " + normalise(msg));
  }
  if (r.exit_code == 2 || r.exit_code == 127)
    fails.push_back("harness: derivcheck could not be run (exit " + std::to_string(r.exit_code) +
                    ")");
  if (!r.timed_out && !r.signal && r.exit_code != 70 && !r.report.is_object())
    fails.push_back("no JSON report written");
  if (r.report.is_object()) {
    for (const auto& f : r.report["files"])
      for (const auto& b : f["blocks"])
        for (const auto& s : b["steps"]) {
          const std::string v = s["verdict"].get<std::string>();
          ++t.verdicts[truth + " " + v];
          if (v == "unknown" || v == "limit") {
            auto& list = t.unknown[truth + " " + v];
            if (list.empty() || list.back() != index) list.push_back(index);
          }
          if (v == "error")
            fails.push_back("step verdict error: " + normalise(s.value("message", std::string())));
          if (!c.truth && v == "proved") fails.push_back("FALSE claim proved");
          if (c.truth && (v == "refuted" || v == "vacuous")) {
            const bool numeric =
                s["counterexample"].is_object() && !s["counterexample"].value("exact", true);
            fails.push_back(std::string("TRUE claim ") + v + (numeric ? " (numerically)" : ""));
          }
        }
  } else {
    ++t.verdicts[truth + " (no report)"];
  }
  return fails;
}

std::string slug(const std::string& s) {
  std::string o;
  for (char ch : s) {
    if (std::isalnum(static_cast<unsigned char>(ch)))
      o += char(std::tolower(static_cast<unsigned char>(ch)));
    else if (!o.empty() && o.back() != '_')
      o += '_';
    if (o.size() > 40) break;
  }
  while (!o.empty() && o.back() == '_') o.pop_back();
  return o;
}

void usage() {
  std::cout
      << "usage: derivcheck_property --derivcheck PATH [--seed S] [--count N] [--first I] [--index "
         "I]\n"
         "                           [--timeout SECONDS] [--checker-seed S] [--failures DIR] "
         "[--print] [-v]\n"
         "  Generates claims I = first .. first+count-1 of seed S (even I: true, odd I: false), "
         "runs\n"
         "  each through `derivcheck check`, and checks the oracle (tests/property/README.md).\n"
         "  --index I      run only claim I (reproduce a failure); --print: only print its file\n";
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        usage();
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--derivcheck")
      o.derivcheck = next();
    else if (a == "--seed")
      o.seed = std::stoull(next());
    else if (a == "--count")
      o.count = std::stoull(next());
    else if (a == "--first")
      o.first = std::stoull(next());
    else if (a == "--index")
      o.index = std::stoull(next());
    else if (a == "--timeout")
      o.timeout = std::stod(next());
    else if (a == "--checker-seed")
      o.checker_seed = next();
    else if (a == "--failures")
      o.failures = next();
    else if (a == "--work")
      o.work = next();
    else if (a == "--print")
      o.print_only = true;
    else if (a == "-v" || a == "--verbose")
      o.verbose = true;
    else if (a == "-h" || a == "--help") {
      usage();
      return 0;
    } else {
      std::cerr << "unknown argument " << a << "\n";
      usage();
      return 2;
    }
  }
  std::uint64_t first = o.first, count = o.count;
  if (o.index) {
    first = *o.index;
    count = 1;
  }

  if (o.print_only) {
    for (std::uint64_t i = first; i < first + count; ++i)
      std::cout << prop::generate(o.seed, i).file_text << "\n";
    return 0;
  }
  if (o.derivcheck.find('/') == std::string::npos || !fs::exists(o.derivcheck)) {
    std::cerr << "derivcheck_property: --derivcheck must name the binary (got '" << o.derivcheck
              << "')\n";
    return 2;
  }
  const fs::path work = o.work.empty() ? fs::temp_directory_path() /
                                             ("derivcheck-property-" + std::to_string(getpid()))
                                       : fs::path(o.work);
  fs::create_directories(work);

  Tally t;
  const auto start = std::chrono::steady_clock::now();
  for (std::uint64_t i = first; i < first + count; ++i) {
    const auto claim = prop::generate(o.seed, i);
    const fs::path file = work / ("prop" + std::to_string(i) + ".deriv");
    { std::ofstream(file) << claim.file_text; }
    const auto r = run_derivcheck(o, file, work);
    if (r.seconds > t.slowest) {
      t.slowest = r.seconds;
      t.slowest_what = "index " + std::to_string(i);
    }
    const auto fails = judge(claim, i, r, t);
    if (o.verbose)
      std::cout << "[" << i << "] " << (claim.truth ? "TRUE " : "FALSE") << " " << claim.identity
                << (claim.truth ? "" : " / " + claim.mutation) << ": exit " << r.exit_code << " in "
                << r.seconds << " s" << (fails.empty() ? "" : "  FAIL") << "\n";
    fs::remove(file);
    if (fails.empty()) {
      ++t.passed;
      continue;
    }
    ++t.failed;
    fs::create_directories(o.failures);
    const std::string base =
        "seed" + std::to_string(o.seed) + "_" + std::to_string(i) + "_" + slug(fails.front());
    const fs::path saved = fs::path(o.failures) / (base + ".deriv");
    { std::ofstream(saved) << claim.file_text; }
    {
      std::ofstream log(fs::path(o.failures) / (base + ".log"));
      log << "classes:\n";
      for (const auto& f : fails) log << "  " << f << "\n";
      log << "exit " << r.exit_code << ", signal " << r.signal << ", " << r.seconds
          << " s\n--- stdout ---\n"
          << r.out << "--- stderr ---\n"
          << r.err;
    }
    for (const auto& f : fails) {
      ++t.failures[f];
      ++t.by_identity[f][claim.identity + (claim.truth ? "" : " / " + claim.mutation)];
      if (!t.example.count(f))
        t.example[f] =
            "scripts/property --seed " + std::to_string(o.seed) + " --index " + std::to_string(i);
    }
    std::cout << "FAIL seed " << o.seed << " index " << i << " ("
              << (claim.truth ? "TRUE" : "FALSE") << " claim, identity " << claim.identity
              << (claim.truth ? "" : ", edit: " + claim.mutation) << ")\n";
    for (const auto& f : fails) std::cout << "  class: " << f << "\n";
    std::cout << "  exit " << r.exit_code
              << (r.signal ? std::string(", signal ") + strsignal(r.signal) : "")
              << (r.timed_out ? ", killed after the timeout" : "") << ", " << r.seconds << " s\n"
              << "  reproduce: scripts/property --seed " << o.seed << " --index " << i
              << "   (or: derivcheck check " << saved.string() << " --seed " << o.checker_seed
              << ")\n"
              << "  saved: " << saved.string() << "\n";
    std::istringstream in(claim.file_text);
    for (std::string line; std::getline(in, line);) std::cout << "  | " << line << "\n";
    const auto e = first_line_with(r.err, "error");
    if (!e.empty()) std::cout << "  stderr: " << e << "\n";
    std::cout.flush();
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::error_code ec;
  if (o.work.empty()) fs::remove_all(work, ec);

  std::cout << "\nproperty test: seed " << o.seed << ", claims " << first << ".."
            << (first + count - 1) << ", " << total << " s (slowest " << t.slowest << " s, "
            << t.slowest_what << ")\n";
  std::cout << "verdicts:\n";
  for (const auto& [k, n] : t.verdicts) std::cout << "  " << k << ": " << n << "\n";
  for (const auto& [k, list] :
       t.unknown) {  // allowed, but worth a look (seed dependence, spellings)
    std::cout << "  " << k << " at indices:";
    for (std::size_t j = 0; j < list.size() && j < 30; ++j) std::cout << " " << list[j];
    std::cout << (list.size() > 30 ? " …" : "") << "\n";
  }
  if (!t.failures.empty()) {
    std::cout << "failure classes:\n";
    for (const auto& [k, n] : t.failures) {
      std::cout << "  " << n << " x " << k << "   e.g. " << t.example[k] << "\n";
      for (const auto& [id, m] : t.by_identity[k])
        std::cout << "        " << m << " x " << id << "\n";
    }
    std::cout << "failing inputs saved in " << o.failures << "/\n";
  }
  std::cout << t.passed << " passed, " << t.failed << " failed\n";
  return t.failed == 0 ? 0 : 1;
}
