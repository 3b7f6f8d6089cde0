#include "report/output_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <iostream>
#include <sys/stat.h>
#include <unistd.h>

#include "report/atomic_file.h"

namespace dc::report {

namespace {

namespace fs = std::filesystem;

/// /proc/<pid>/fd: its entries are a process's open descriptors, not files in a directory.
bool is_descriptor_directory(const fs::path& dir) {
  const std::string s = dir.generic_string();
  return s.rfind("/proc/", 0) == 0 && dir.filename() == "fd";
}

/// Follows the path's symbolic links (as the kernel would, up to its limit of 40) and says
/// whether one of them is an entry of /proc/<pid>/fd. /dev/stdout -> /proc/self/fd/1 is one;
/// its target can be a regular file (stdout redirected to it), which must still not be
/// replaced by a rename: the rename would replace the link /dev/stdout.
bool names_open_descriptor(fs::path p) {
  for (int hop = 0; hop < 40; ++hop) {
    std::error_code ec;
    const fs::path dir = fs::canonical(p.has_parent_path() ? p.parent_path() : fs::path("."), ec);
    if (ec) return false;
    if (is_descriptor_directory(dir)) return true;
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return false;
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) return false;
    p = target.is_absolute() ? target : dir / target;
  }
  return false;
}

/// Not a regular file, nor a directory, nor missing: a FIFO, a device, a socket.
bool is_special_file(const fs::path& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

void write_all(int fd, std::string_view contents, const fs::path& path) {
  while (!contents.empty()) {
    const ssize_t n = ::write(fd, contents.data(), contents.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw WriteError(path, std::strerror(errno));
    contents.remove_prefix(static_cast<std::size_t>(n));
  }
}

/// Writes through the path into whatever it names. O_APPEND: a new open of a redirected
/// stdout starts at offset 0, and would overwrite what the console printed there.
void write_directly(const fs::path& path, std::string_view contents) {
  std::cout.flush();  // the console's text first, where both go to one place
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw WriteError(path, std::strerror(errno));
  try {
    write_all(fd, contents, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) throw WriteError(path, std::strerror(errno));
}

void write_standard_output(std::string_view contents) {
  std::cout.flush();
  write_all(STDOUT_FILENO, contents, "standard output");
}

}  // namespace

bool is_standard_output_name(const fs::path& path) { return path == "-"; }

bool goes_to_standard_output(const fs::path& path) {
  if (is_standard_output_name(path)) return true;
  struct stat target {
  }, out{};
  return ::stat(path.c_str(), &target) == 0 && ::fstat(STDOUT_FILENO, &out) == 0 &&
         target.st_dev == out.st_dev && target.st_ino == out.st_ino;
}

void write_output(const fs::path& path, std::string_view contents) {
  if (is_standard_output_name(path)) return write_standard_output(contents);
  if (is_special_file(path) || names_open_descriptor(path)) return write_directly(path, contents);
  write_atomically(path, contents);
}

}  // namespace dc::report
