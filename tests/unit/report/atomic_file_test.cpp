// Atomic writes: the target is either the old file or the whole new one, and no temporary file
// is left behind, whether the write succeeds or fails.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include "report/atomic_file.h"
#include "support/file_size_limit.h"
#include "support/temp_dir.h"

namespace {

using dc::report::write_atomically;
using dc::report::WriteError;
using dc::test::FileSizeLimit;
using dc::test::read_file;
using dc::test::TempDir;

mode_t mode_of(const std::filesystem::path& p) {
  struct stat st {};
  REQUIRE(::stat(p.c_str(), &st) == 0);
  return st.st_mode & 07777;
}

mode_t current_umask() {
  const mode_t m = ::umask(0);
  ::umask(m);
  return m;
}

}  // namespace

TEST_CASE("write_atomically creates a file with the contents and nothing else", "[atomic]") {
  TempDir dir;
  const auto target = dir / "report.json";
  write_atomically(target, "{\"a\": 1}\n");
  CHECK(read_file(target) == "{\"a\": 1}\n");
  CHECK(dir.names() == std::vector<std::string>{"report.json"});
  // As open(..., 0666) would, not mkstemp's 0600: CI publishes the file as another user.
  CHECK(mode_of(target) == (0666 & ~current_umask()));

  write_atomically(dir / "empty.xml", "");
  CHECK(read_file(dir / "empty.xml").empty());
}

TEST_CASE("write_atomically replaces an existing file whole and keeps its permissions",
          "[atomic]") {
  TempDir dir;
  const auto target = dir / "report.xml";
  write_atomically(target, std::string(100000, 'a'));
  ::chmod(target.c_str(), 0640);
  write_atomically(target, "short");
  CHECK(read_file(target) == "short");
  CHECK(mode_of(target) == 0640);
  CHECK(dir.names() == std::vector<std::string>{"report.xml"});
}

TEST_CASE("write_atomically into a directory that does not exist fails and creates nothing",
          "[atomic]") {
  TempDir dir;
  const auto target = dir / "missing" / "report.json";
  try {
    write_atomically(target, "x");
    FAIL("no error");
  } catch (const WriteError& e) {
    CHECK(e.path() == target);
    CHECK(e.reason() == "No such file or directory");
    CHECK(std::string(e.what()) ==
          "cannot write " + target.string() + ": No such file or directory");
  }
  CHECK_FALSE(std::filesystem::exists(dir / "missing"));
  CHECK(dir.names().empty());
}

TEST_CASE("write_atomically over a directory fails and leaves it alone", "[atomic]") {
  TempDir dir;
  std::filesystem::create_directory(dir / "out");
  write_atomically(dir / "out" / "keep", "kept");
  CHECK_THROWS_AS(write_atomically(dir / "out", "x"), WriteError);
  CHECK(std::filesystem::is_directory(dir / "out"));
  CHECK(read_file(dir / "out" / "keep") == "kept");
  CHECK(dir.names() == std::vector<std::string>{"out"});
}

TEST_CASE("a write that fails midway leaves the old file and no temporary file", "[atomic]") {
  TempDir dir;
  const auto target = dir / "report.json";
  write_atomically(target, "old contents\n");
  {
    const FileSizeLimit limit(16);
    try {
      write_atomically(target, std::string(4096, 'n'));
      FAIL("no error");
    } catch (const WriteError& e) {
      CHECK(e.reason() == "File too large");
    }
  }
  CHECK(read_file(target) == "old contents\n");
  CHECK(dir.names() == std::vector<std::string>{"report.json"});

  // Also when there was no old file: nothing at all is left.
  {
    const FileSizeLimit limit(16);
    CHECK_THROWS_AS(write_atomically(dir / "new.json", std::string(4096, 'n')), WriteError);
  }
  CHECK(dir.names() == std::vector<std::string>{"report.json"});
}

TEST_CASE("write_atomically accepts a bare file name (the current directory)", "[atomic]") {
  TempDir dir;
  const auto old_cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  try {
    write_atomically("bare.json", "b");
  } catch (...) {
    std::filesystem::current_path(old_cwd);
    throw;
  }
  std::filesystem::current_path(old_cwd);
  CHECK(read_file(dir / "bare.json") == "b");
  CHECK(dir.names() == std::vector<std::string>{"bare.json"});
  CHECK_THROWS_AS(write_atomically("", "x"), WriteError);
}
