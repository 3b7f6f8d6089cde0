// Benchmarks of the workloads the issues name: checking the bundled corpus, and single
// identities of growing size. Figures go into the notes of the issues that asked for them.
#include <catch2/catch.hpp>

#include <filesystem>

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
  return decl + "\ndef R(a) = matrix_of(vec(a*pure(p)*inv(a)), p)\nvector p\nclaim c:\n  R(" + lhs + ") = " + rhs + "\nend\n";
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

TEST_CASE("R(q1 ... qk) = R(q1) ... R(qk)", "[bench][composition]") {
  dc::check::CheckOptions options;
  for (int k = 2; k <= 3; ++k) {
    const std::string src = composition_claim(k);
    BENCHMARK("k = " + std::to_string(k)) { return dc::check::check_source("bench.deriv", src, options).blocks[0].met; };
  }
}
