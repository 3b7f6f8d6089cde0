#include "report/atomic_directory.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <set>
#include <sys/stat.h>
#include <unistd.h>

namespace dc::report {

namespace {

namespace fs = std::filesystem;

std::string errno_text(int err) { return std::strerror(err); }

/// The directory to replace: absolute, its symbolic links resolved (the link stays, the
/// directory it names is replaced), without a trailing slash.
fs::path resolve_target(const fs::path& dir) {
  if (dir.empty()) throw WriteError(dir, "empty directory name");
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  if (ec) throw WriteError(dir, ec.message());
  if (p.filename().empty()) p = p.parent_path();
  if (p == p.root_path()) throw WriteError(dir, "the root directory cannot be replaced");
  return p;
}

/// A directory created beside the target, removed with all it holds unless released.
class ScratchDirectory {
 public:
  ScratchDirectory(const fs::path& target, const char* suffix, const fs::path& reported_as)
      : path_(target.string() + suffix) {
    std::string name = path_.string();
    if (!::mkdtemp(name.data())) throw WriteError(reported_as, errno_text(errno));
    path_ = name;
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  ~ScratchDirectory() {
    if (released_) return;
    std::error_code ec;
    fs::remove_all(path_, ec);  // best effort: nothing else can be done in a destructor
  }
  const fs::path& path() const { return path_; }
  void release() { released_ = true; }

 private:
  fs::path path_;
  bool released_ = false;
};

void check_names(const std::vector<NamedContents>& files, const fs::path& reported_as) {
  std::set<std::string> seen;
  for (const auto& f : files) {
    if (f.name.empty() || f.name == "." || f.name == ".." || f.name.find('/') != std::string::npos)
      throw WriteError(reported_as / f.name, "not a plain file name");
    if (!seen.insert(f.name).second)
      throw WriteError(reported_as / f.name, "two files of the same name");
  }
}

std::string foreign_message(const std::vector<fs::path>& foreign) {
  std::string s = "it holds files derivcheck did not write (" + foreign.front().filename().string();
  if (foreign.size() > 1) s += " and " + std::to_string(foreign.size() - 1) + " more";
  return s + "); write the fragments into a directory of their own";
}

/// Puts `fresh` where `target` is and the old directory where `fresh` was, in one rename.
/// Where the file system cannot exchange (EINVAL), moves the old one aside first; `target` is
/// then missing for a moment, but never mixed.
void exchange(const fs::path& fresh, const fs::path& target, const fs::path& reported_as) {
  if (::renameat2(AT_FDCWD, fresh.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) return;
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    throw WriteError(reported_as, errno_text(errno));
  ScratchDirectory aside(target, ".old-XXXXXX", reported_as);
  if (::rename(target.c_str(), aside.path().c_str()) != 0)
    throw WriteError(reported_as, errno_text(errno));
  if (::rename(fresh.c_str(), target.c_str()) != 0) {
    const int err = errno;
    if (::rename(aside.path().c_str(), target.c_str()) == 0) aside.release();
    throw WriteError(reported_as, errno_text(err));
  }
  // the old directory is now `aside`, removed on return; `fresh` no longer exists
}

}  // namespace

std::vector<fs::path> foreign_entries(const fs::path& dir, const Replaceable& replaceable) {
  std::vector<fs::path> foreign;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return foreign;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (!replaceable(entry)) foreign.push_back(entry.path());
  std::sort(foreign.begin(), foreign.end());
  return foreign;
}

void replace_directory_atomically(const fs::path& dir, const std::vector<NamedContents>& files,
                                  const Replaceable& replaceable) {
  const fs::path target = resolve_target(dir);
  check_names(files, dir);
  struct stat existing {};
  const bool exists = ::stat(target.c_str(), &existing) == 0;
  if (exists && !S_ISDIR(existing.st_mode)) throw WriteError(dir, errno_text(ENOTDIR));
  if (exists)
    if (const auto foreign = foreign_entries(target, replaceable); !foreign.empty())
      throw WriteError(dir, foreign_message(foreign));

  ScratchDirectory fresh(target, ".tmp-XXXXXX", dir);
  for (const auto& f : files) write_new_file(fresh.path() / f.name, f.contents, dir / f.name);
  sync_directory(fresh.path());
  const mode_t mode = exists ? (existing.st_mode & 07777) : (0777 & ~current_umask());
  if (::chmod(fresh.path().c_str(), mode) != 0) throw WriteError(dir, errno_text(errno));

  if (!exists) {
    if (::rename(fresh.path().c_str(), target.c_str()) != 0)
      throw WriteError(dir, errno_text(errno));
    fresh.release();
  } else {
    // what was added since the first look would be deleted with the old directory
    if (const auto foreign = foreign_entries(target, replaceable); !foreign.empty())
      throw WriteError(dir, foreign_message(foreign));
    exchange(fresh.path(), target, dir);  // `fresh` now names the old directory, removed on return
  }
  sync_directory(target.parent_path());
}

}  // namespace dc::report
