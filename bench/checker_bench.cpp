// Benchmarks of the workloads the issues name: checking the bundled corpus, and single
// identities of growing size. Figures go into the notes of the issues that asked for them.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "check/check_file.h"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> corpus() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(fs::path(DERIVCHECK_SOURCE_DIR) / "derivations"))
    if (e.path().extension() == ".deriv") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::string composition_claim(int k) {
  std::string decl = "quaternion", lhs, rhs;
  for (int i = 1; i <= k; ++i) {
    decl += std::string(i > 1 ? "," : "") + " g" + std::to_string(i);
    lhs += std::string(i > 1 ? "*" : "") + "g" + std::to_string(i);
    rhs += std::string(i > 1 ? "*" : "") + "R(g" + std::to_string(i) + ")";
  }
  return decl + "\ndef R(a) = matrix_of(vec(a*pure(p)*inv(a)), p)\nvector p\nclaim c:\n  R(" + lhs +
         ") = " + rhs + "\nend\n";
}

}  // namespace

TEST_CASE("check the bundled corpus", "[bench][corpus]") {
  const auto files = corpus();
  dc::check::CheckOptions options;
  BENCHMARK("derivations/ (all files)") {
    std::size_t met = 0;
    for (const auto& f : files)
      for (const auto& b : dc::check::check_file(f, options).blocks) met += b.met;
    return met;
  };
}

std::string corpus_block(const std::string& file, const std::vector<std::string>& blocks) {
  // the file's declarations and the one block: a single workload from the corpus
  std::ifstream in(fs::path(DERIVCHECK_SOURCE_DIR) / "derivations" / file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::string head, body;
  std::istringstream lines(text);
  std::string line;
  bool in_block = false, seen_block = false;
  while (std::getline(lines, line)) {
    const bool starts = line.rfind("claim ", 0) == 0 || line.rfind("derivation ", 0) == 0 ||
                        line.rfind("emit ", 0) == 0 || line.rfind("table ", 0) == 0;
    if (starts) {
      seen_block = true;
      in_block = false;
      for (const auto& block : blocks)
        in_block = in_block || line.find(" " + block + " ") != std::string::npos ||
                   line.find(" " + block + ":") != std::string::npos;
    }
    if (in_block)
      body += line + "\n";
    else if (!seen_block)
      head += line + "\n";
    if (in_block && line == "end") in_block = false;
  }
  return head + body;
}

TEST_CASE("the q p conj(q) derivation with its |q| = 1 line", "[bench][qpq]") {
  const std::string src = corpus_block("rotation_unit.deriv", {"outer", "qpq"});
  dc::check::CheckOptions options;
  for (const auto& b : dc::check::check_source("qpq.deriv", src, options).blocks) REQUIRE(b.met);
  BENCHMARK("rotation_unit.deriv: qpq (6 steps)") {
    return dc::check::check_source("qpq.deriv", src, options).blocks.size();
  };
}

TEST_CASE("the axis-angle identity", "[bench][axis-angle]") {
  const std::string src = corpus_block("rotation_unit.deriv", {"axis_angle"});
  dc::check::CheckOptions options;
  for (const auto& b : dc::check::check_source("aa.deriv", src, options).blocks) REQUIRE(b.met);
  BENCHMARK("rotation_unit.deriv: axis_angle") {
    return dc::check::check_source("aa.deriv", src, options).blocks.size();
  };
}

TEST_CASE("R(q1 ... qk) = R(q1) ... R(qk)", "[bench][composition]") {
  dc::check::CheckOptions options;
  for (int k = 2; k <= 3; ++k) {
    const std::string src = composition_claim(k);
    REQUIRE(dc::check::check_source("bench.deriv", src, options).blocks[0].met);
    BENCHMARK("k = " + std::to_string(k)) {
      return dc::check::check_source("bench.deriv", src, options).blocks[0].met;
    };
  }
}

// k = 4..6: opt-in ([.] hides them from a plain run: k = 6 takes seconds); FLINT's polynomial
// products dominate (the product has 4^k-term components) and grow steeply with k.
TEST_CASE("R(q1 ... qk) = R(q1) ... R(qk), large k", "[.][bench][composition-large]") {
  dc::check::CheckOptions options;
  for (int k = 4; k <= 6; ++k) {
    const std::string src = composition_claim(k);
    REQUIRE(dc::check::check_source("bench.deriv", src, options).blocks[0].met);
    BENCHMARK("k = " + std::to_string(k)) {
      return dc::check::check_source("bench.deriv", src, options).blocks[0].met;
    };
  }
}
