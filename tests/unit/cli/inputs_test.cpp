// Expanding directory arguments: nothing named *.deriv is skipped silently, and a directory
// that cannot be listed is an input too (its error is reported as E501).
#include <catch2/catch.hpp>

#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/inputs.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using dc::test::TempDir;

void touch(const fs::path& p) { std::ofstream(p) << "real a\n"; }

/// The inputs with the directory's path replaced by "D", to compare with literals.
std::vector<std::string> relative(const std::vector<dc::cli::Input>& inputs, const TempDir& dir) {
  std::vector<std::string> out;
  const std::string prefix = dir.path().generic_string();
  for (const auto& in : inputs) {
    std::string p = in.path;
    if (p.rfind(prefix, 0) == 0) p = "D" + p.substr(prefix.size());
    out.push_back(in.unlisted.empty() ? p : p + " (" + in.unlisted + ")");
  }
  return out;
}

}  // namespace

TEST_CASE("a directory expands to its *.deriv entries of every kind, recursively, sorted",
          "[inputs]") {
  TempDir dir;
  touch(dir / "b.deriv");
  touch(dir / "notes.txt");
  fs::create_directories(dir / "sub");
  touch(dir / "sub" / "a.deriv");
  fs::create_symlink(dir / "nowhere", dir / "dangling.deriv");
  fs::create_symlink(dir / "loop.deriv", dir / "loop.deriv");
  REQUIRE(::mkfifo((dir / "fifo.deriv").c_str(), 0600) == 0);
  fs::create_directories(dir / "elsewhere");
  touch(dir / "elsewhere" / "x.deriv");
  fs::create_directory_symlink(dir / "elsewhere",
                               dir / "linked");  // not followed: x.deriv is found once
  CHECK(relative(dc::cli::collect_inputs({dir.path().string()}), dir) ==
        std::vector<std::string>{"D/b.deriv", "D/dangling.deriv", "D/elsewhere/x.deriv",
                                 "D/fifo.deriv", "D/loop.deriv", "D/sub/a.deriv"});
}

TEST_CASE("a file argument is kept as given, also when it does not exist", "[inputs]") {
  const auto in = dc::cli::collect_inputs({"/nonexistent/x.deriv", "y.txt"});
  REQUIRE(in.size() == 2);
  CHECK(in[0].path == "/nonexistent/x.deriv");
  CHECK(in[0].unlisted.empty());
  CHECK(in[1].path == "y.txt");
}

TEST_CASE("a subdirectory that cannot be listed is an input with the reason", "[inputs]") {
  if (::geteuid() == 0) {
    WARN(
        "skipped: root lists directories without permission (tests/cli/inputs_cli_test.sh tests it "
        "with setpriv)");
    return;
  }
  TempDir dir;
  touch(dir / "a.deriv");
  fs::create_directories(dir / "locked");
  touch(dir / "locked" / "b.deriv");
  ::chmod((dir / "locked").c_str(), 0);
  const auto found = relative(dc::cli::collect_inputs({dir.path().string()}), dir);
  ::chmod((dir / "locked").c_str(), 0700);  // so that TempDir can remove it
  CHECK(found == std::vector<std::string>{"D/a.deriv", "D/locked (Permission denied)"});
}
