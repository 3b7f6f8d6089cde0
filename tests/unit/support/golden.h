#pragma once
// Golden-file comparison with a review step: a mismatch prints a unified diff and the command
// that accepts the new output (scripts/update-golden, which reruns the golden tests with
// DERIVCHECK_UPDATE_GOLDEN=1 so that they write their output instead of comparing it).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace dc::test {

inline std::filesystem::path source_dir() {
  const char* d = std::getenv("DERIVCHECK_SOURCE_DIR");
  return d ? std::filesystem::path(d) : std::filesystem::path(".");
}

inline bool updating_golden() {
  const char* u = std::getenv("DERIVCHECK_UPDATE_GOLDEN");
  return u && std::string(u) == "1";
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

/// Compares text with the golden file (a path relative to the source tree), byte for byte.
inline void check_golden(const std::string& relative, const std::string& actual) {
  const auto golden = source_dir() / relative;
  if (updating_golden()) {
    write_text(golden, actual);
    WARN("updated " << relative);
    return;
  }
  const bool exists = std::filesystem::exists(golden);
  const std::string expected = exists ? read_text(golden) : std::string();
  if (exists && expected == actual) {
    SUCCEED(relative);
    return;
  }
  const auto actual_path =
      std::filesystem::temp_directory_path() /
      ("derivcheck-golden-" + std::filesystem::path(relative).filename().string());
  write_text(actual_path, actual);
  std::string diff;
  if (exists) {
    const std::string cmd = "diff -u '" + golden.string() + "' '" + actual_path.string() + "' 2>&1";
    if (FILE* p = ::popen(cmd.c_str(), "r")) {
      char buf[4096];
      std::size_t n;
      while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) diff.append(buf, n);
      ::pclose(p);
    }
  }
  FAIL_CHECK((exists ? "golden file differs: " : "golden file missing: ")
             << relative << "\n"
             << diff << "\nthe new output is in " << actual_path.string()
             << "\nreview it, then accept it with: scripts/update-golden");
}

}  // namespace dc::test
