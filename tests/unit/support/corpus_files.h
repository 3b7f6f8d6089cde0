#pragma once
// The bundled corpus's files (derivations/*.deriv), sorted, for the tests that run all of it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace dc::test {

inline std::vector<std::string> corpus_files() {
  namespace fs = std::filesystem;
  const char* root = std::getenv("DERIVCHECK_SOURCE_DIR");
  REQUIRE(root != nullptr);
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(fs::path(root) / "derivations"))
    if (e.path().extension() == ".deriv") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace dc::test
