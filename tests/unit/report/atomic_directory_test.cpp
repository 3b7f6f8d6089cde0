// A directory of fragments written all or nothing: after a failure anywhere (a full disk, a
// foreign file, a file in the way) the old directory is as it was and no temporary directory
// is left; after success it holds exactly the new files.
#include <catch2/catch.hpp>

#include <fstream>
#include <sys/stat.h>

#include "report/atomic_directory.h"
#include "support/file_size_limit.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using dc::report::foreign_entries, dc::report::NamedContents,
    dc::report::replace_directory_atomically, dc::report::WriteError, dc::test::FileSizeLimit,
    dc::test::read_file, dc::test::TempDir;

// In these tests an entry is ours if its name ends in .tex.
bool tex_file(const fs::directory_entry& e) { return e.path().extension() == ".tex"; }

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// tmp/out, an existing fragment directory holding these files (name, contents)
void make_out(const TempDir& tmp, const std::vector<std::pair<std::string, std::string>>& files) {
  fs::create_directory(tmp / "out");
  for (const auto& [name, text] : files) write(tmp / "out" / name, text);
}

mode_t mode_of(const fs::path& p) {
  struct stat st {};
  REQUIRE(::stat(p.c_str(), &st) == 0);
  return st.st_mode & 07777;
}

const std::vector<NamedContents> kNew = {
    {"a.tex", "new a"}, {"b.tex", "new b"}, {"c.tex", std::string(8192, 'c')}};

}  // namespace

TEST_CASE("a new fragment directory holds exactly the files, with a new directory's permissions",
          "[atomic][dir]") {
  TempDir tmp;
  replace_directory_atomically(tmp / "out", kNew, tex_file);
  CHECK(names_in(tmp / "out") == std::vector<std::string>{"a.tex", "b.tex", "c.tex"});
  CHECK(read_file(tmp / "out" / "a.tex") == "new a");
  CHECK(mode_of(tmp / "out") == (0777 & ~dc::report::current_umask()));
  CHECK(mode_of(tmp / "out" / "a.tex") == (0666 & ~dc::report::current_umask()));
  CHECK(tmp.names() == std::vector<std::string>{"out"});  // no temporary directory left
}

TEST_CASE("an existing fragment directory is replaced whole: stale fragments go, its mode stays",
          "[atomic][dir]") {
  TempDir tmp;
  make_out(tmp, {{"a.tex", "old a"}, {"gone.tex", "a block that no longer exists"}});
  ::chmod((tmp / "out").c_str(), 0750);
  replace_directory_atomically(tmp / "out/", kNew,
                               tex_file);  // a trailing slash names the same directory
  CHECK(names_in(tmp / "out") == std::vector<std::string>{"a.tex", "b.tex", "c.tex"});
  CHECK(read_file(tmp / "out" / "a.tex") == "new a");
  CHECK(mode_of(tmp / "out") == 0750);
  CHECK(tmp.names() == std::vector<std::string>{"out"});
}

TEST_CASE("a write that fails midway leaves the old fragments, all of them, and nothing else",
          "[atomic][dir]") {
  TempDir tmp;
  make_out(tmp, {{"a.tex", "old a"}, {"b.tex", "old b"}, {"c.tex", "old c"}});
  {
    const FileSizeLimit full_disk(4096);  // a.tex and b.tex fit, c.tex does not
    try {
      replace_directory_atomically(tmp / "out", kNew, tex_file);
      FAIL("no error");
    } catch (const WriteError& e) {
      CHECK(e.path() ==
            tmp / "out" / "c.tex");  // the file the user asked for, not the temporary one
      CHECK(e.reason() == "File too large");
    }
  }
  CHECK(read_file(tmp / "out" / "a.tex") == "old a");
  CHECK(read_file(tmp / "out" / "b.tex") == "old b");
  CHECK(read_file(tmp / "out" / "c.tex") == "old c");
  CHECK(tmp.names() == std::vector<std::string>{"out"});

  // no old directory: none is created
  {
    const FileSizeLimit full_disk(4096);
    CHECK_THROWS_AS(replace_directory_atomically(tmp / "new", kNew, tex_file), WriteError);
  }
  CHECK(tmp.names() == std::vector<std::string>{"out"});
}

TEST_CASE("a directory with files that are not fragments is not replaced", "[atomic][dir]") {
  TempDir tmp;
  make_out(tmp, {{"a.tex", "old a"}, {"slides.pdf", "the user's"}});
  fs::create_directory(tmp / "out" / "images");
  CHECK(foreign_entries(tmp / "out", tex_file) ==
        std::vector<fs::path>{tmp / "out" / "images", tmp / "out" / "slides.pdf"});
  try {
    replace_directory_atomically(tmp / "out", kNew, tex_file);
    FAIL("no error");
  } catch (const WriteError& e) {
    CHECK(std::string(e.what()).find("derivcheck did not write (images and 1 more)") !=
          std::string::npos);
  }
  CHECK(names_in(tmp / "out") == std::vector<std::string>{"a.tex", "images", "slides.pdf"});
  CHECK(read_file(tmp / "out" / "a.tex") == "old a");
  CHECK(tmp.names() == std::vector<std::string>{"out"});
  CHECK(foreign_entries(tmp / "missing", tex_file).empty());
}

TEST_CASE("a symbolic link to the fragment directory stays a link to the new fragments",
          "[atomic][dir]") {
  TempDir tmp;
  fs::create_directory(tmp / "real");
  write(tmp / "real" / "a.tex", "old a");
  fs::create_directory_symlink("real", tmp / "link");
  replace_directory_atomically(tmp / "link", kNew, tex_file);
  CHECK(fs::is_symlink(tmp / "link"));
  CHECK(read_file(tmp / "link" / "b.tex") == "new b");
  CHECK(read_file(tmp / "real" / "a.tex") == "new a");
  CHECK(tmp.names() == std::vector<std::string>{"link", "real"});
}

TEST_CASE("a file where the directory should be, or a bad name, is an error that changes nothing",
          "[atomic][dir]") {
  TempDir tmp;
  write(tmp / "out", "a file");
  CHECK_THROWS_AS(replace_directory_atomically(tmp / "out", kNew, tex_file), WriteError);
  CHECK(read_file(tmp / "out") == "a file");
  CHECK_THROWS_AS(replace_directory_atomically(tmp / "dir", {{"../escape.tex", "x"}}, tex_file),
                  WriteError);
  CHECK_THROWS_AS(
      replace_directory_atomically(tmp / "dir", {{"a.tex", "1"}, {"a.tex", "2"}}, tex_file),
      WriteError);
  CHECK(tmp.names() == std::vector<std::string>{"out"});
}
