// Reading an input file: every refusal says why, nothing is read without bound, and a FIFO or
// device never blocks the run.
#include <catch2/catch.hpp>

#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

#include "check/read_input.h"
#include "support/temp_dir.h"

namespace {

using dc::check::read_input;
using dc::test::TempDir;

constexpr std::uint64_t kLimit = dc::check::kDefaultMaxInputBytes;

std::string write(const TempDir& dir, const std::string& name, const std::string& contents) {
  const auto path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << contents;
  return path;
}

}  // namespace

TEST_CASE("a regular UTF-8 file is read whole, a leading byte order mark is dropped", "[input]") {
  TempDir dir;
  const auto in =
      read_input(write(dir, "a.deriv", "real a\n# \xC3\xA9\xE2\x80\xA0\xF0\x9F\x98\x80\n"), kLimit);
  REQUIRE(in.ok());
  CHECK(in.text == "real a\n# \xC3\xA9\xE2\x80\xA0\xF0\x9F\x98\x80\n");
  const auto bom = read_input(write(dir, "b.deriv", "\xEF\xBB\xBFreal a\n"), kLimit);
  REQUIRE(bom.ok());
  CHECK(bom.text == "real a\n");
  CHECK(read_input(write(dir, "empty.deriv", ""), kLimit).ok());
}

TEST_CASE("text that is not UTF-8 is refused with the position of the first bad byte", "[input]") {
  TempDir dir;
  CHECK(read_input(write(dir, "a", "real a\nclaim \xFF"), kLimit).error ==
        "not UTF-8 (line 2, column 7)");
  CHECK(read_input(write(dir, "b", "ab\xC3 "), kLimit).error ==
        "not UTF-8 (line 1, column 3)");  // cut short
  CHECK(read_input(write(dir, "c", "\xC0\xAF"), kLimit).error ==
        "not UTF-8 (line 1, column 1)");  // overlong
  CHECK(read_input(write(dir, "d", "\xE0\x80\xAF"), kLimit).error ==
        "not UTF-8 (line 1, column 1)");  // overlong
  CHECK(read_input(write(dir, "e", "\xED\xA0\x80"), kLimit).error ==
        "not UTF-8 (line 1, column 1)");  // surrogate
  CHECK(read_input(write(dir, "f", "\xF4\x90\x80\x80"), kLimit).error ==
        "not UTF-8 (line 1, column 1)");  // > U+10FFFF
  CHECK(read_input(write(dir, "g", "\xEF\xBB\xBFx\xFF"), kLimit).error ==
        "not UTF-8 (line 1, column 2)");  // after a BOM
  CHECK(read_input(write(dir, "h", "x\xEF\xBB\xBF"), kLimit)
            .ok());  // a BOM later on is a character (U+FEFF)
}

TEST_CASE("a file larger than the limit is refused before it is read", "[input]") {
  TempDir dir;
  const auto path = write(dir, "big.deriv", std::string(200, 'a'));
  CHECK(read_input(path, 200).ok());
  CHECK(read_input(path, 199).error ==
        "too large (200 bytes; the limit is 199, --max-input-bytes)");
}

TEST_CASE("a file whose size fstat() does not tell is read only up to the limit", "[input]") {
  // /proc files are regular files of size 0 with contents: as a file that grows after fstat()
  const auto in = read_input("/proc/self/maps", 10);
  CHECK(in.error == "too large (more than 10 bytes; the limit is 10, --max-input-bytes)");
}

TEST_CASE("a FIFO, a device or a directory is refused without reading it", "[input]") {
  TempDir dir;
  const auto fifo = (dir / "f.deriv").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(read_input(fifo, kLimit).error ==
        "not a regular file");  // returns at once: no writer needed
  CHECK(read_input("/dev/zero", kLimit).error == "not a regular file");
  CHECK(read_input("/dev/null", kLimit).error == "not a regular file");
  CHECK(read_input(dir.path().string(), kLimit).error == "is a directory");
}

TEST_CASE("a missing file, a dangling symbolic link and a loop say why", "[input]") {
  TempDir dir;
  CHECK(read_input((dir / "missing.deriv").string(), kLimit).error == "No such file or directory");
  std::filesystem::create_symlink(dir / "nowhere", dir / "dangling.deriv");
  CHECK(read_input((dir / "dangling.deriv").string(), kLimit).error == "No such file or directory");
  std::filesystem::create_symlink(dir / "loop.deriv", dir / "loop.deriv");
  CHECK(read_input((dir / "loop.deriv").string(), kLimit).error ==
        "Too many levels of symbolic links");
}

TEST_CASE("a file without read permission says so", "[input]") {
  if (::geteuid() == 0) {
    WARN(
        "skipped: root reads files without permission (tests/cli/inputs_cli_test.sh tests it with "
        "setpriv)");
    return;
  }
  TempDir dir;
  const auto path = write(dir, "secret.deriv", "real a\n");
  ::chmod(path.c_str(), 0);
  CHECK(read_input(path, kLimit).error == "Permission denied");
}
