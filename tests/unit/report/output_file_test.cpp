// Outputs that are not files in a directory are written into, never renamed over: a FIFO, a
// device, a descriptor under /proc (what /dev/stdout links to), and "-".
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

#include "report/atomic_file.h"
#include "report/output_file.h"
#include "support/temp_dir.h"

namespace {

using dc::report::write_output;
using dc::test::read_file;
using dc::test::TempDir;

mode_t type_of(const std::filesystem::path& p) {
  struct stat st {};
  REQUIRE(::lstat(p.c_str(), &st) == 0);
  return st.st_mode & S_IFMT;
}

/// Makes descriptor `fd` (stdout) point into a file while it lives, so that a test can see what
/// was written to it.
class Redirect {
 public:
  Redirect(int fd, const std::filesystem::path& to) : fd_(fd), saved_(::dup(fd)) {
    const int target = ::open(to.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ::dup2(target, fd_);
    ::close(target);
  }
  Redirect(const Redirect&) = delete;
  Redirect& operator=(const Redirect&) = delete;
  ~Redirect() {
    ::dup2(saved_, fd_);
    ::close(saved_);
  }

 private:
  int fd_, saved_;
};

}  // namespace

TEST_CASE("a FIFO is written into and stays a FIFO", "[output]") {
  TempDir dir;
  const auto fifo = dir / "report.fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  std::string received;
  std::thread reader([&] { received = read_file(fifo); });
  write_output(fifo, "{\"a\": 1}\n");
  reader.join();
  CHECK(received == "{\"a\": 1}\n");
  CHECK(type_of(fifo) == S_IFIFO);
  CHECK(dir.names() == std::vector<std::string>{"report.fifo"});  // no temporary file
}

TEST_CASE("a character device is written into, not replaced", "[output]") {
  write_output("/dev/null", "discarded\n");
  CHECK(type_of("/dev/null") == S_IFCHR);
}

TEST_CASE("a link to an open descriptor is written through, appending, the link stays",
          "[output]") {
  // what /dev/stdout is when stdout is redirected to a file: a link to /proc/self/fd/1, whose
  // target is a regular file; a rename would replace the link
  TempDir dir;
  const auto redirected = dir / "stdout.txt";
  const int fd = ::open(redirected.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  REQUIRE(fd >= 0);
  REQUIRE(::write(fd, "console\n", 8) == 8);
  const auto link = dir / "stdout-link";
  std::filesystem::create_symlink("/proc/self/fd/" + std::to_string(fd), link);
  write_output(link, "report\n");
  ::close(fd);
  CHECK(read_file(redirected) == "console\nreport\n");
  CHECK(type_of(link) == S_IFLNK);
  CHECK(dir.names() == std::vector<std::string>{"stdout-link", "stdout.txt"});
}

TEST_CASE("\"-\" and /dev/stdout write to standard output", "[output]") {
  TempDir dir;
  const auto captured = dir / "captured";
  {
    Redirect r(STDOUT_FILENO, captured);
    CHECK(dc::report::goes_to_standard_output("-"));
    CHECK(dc::report::goes_to_standard_output("/dev/stdout"));
    CHECK_FALSE(dc::report::goes_to_standard_output(dir / "other"));
    write_output("-", "one\n");
    write_output("/dev/stdout", "two\n");
  }
  CHECK(read_file(captured) == "one\ntwo\n");
  CHECK(type_of("/dev/stdout") == S_IFLNK);
}

TEST_CASE("a regular file is still replaced atomically", "[output]") {
  TempDir dir;
  const auto target = dir / "report.json";
  write_output(target, "old, and longer\n");
  write_output(target, "new\n");
  CHECK(read_file(target) == "new\n");
  CHECK_THROWS_AS(write_output(dir / "missing" / "r.json", "x"), dc::report::WriteError);
  CHECK(dir.names() == std::vector<std::string>{"report.json"});
}
