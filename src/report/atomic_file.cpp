#include "report/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace dc::report {

namespace {

std::string errno_text(int err) { return std::strerror(err); }

/// The temporary file: closed and removed on every path out except a successful commit, so an
/// error (or an exception) anywhere leaves the directory as it was.
class TempFile {
 public:
  explicit TempFile(const std::filesystem::path& target) : name_(target.string() + ".tmp.XXXXXX") {
    fd_ = ::mkstemp(name_.data());
    if (fd_ < 0) throw WriteError(target, errno_text(errno));
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(name_.c_str());
  }

  int fd() const { return fd_; }
  const std::string& name() const { return name_; }

  /// Closes the descriptor, reporting the errors close() can report late (NFS, quotas).
  int close() {
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc;
  }
  void committed() { committed_ = true; }

 private:
  std::string name_;
  int fd_ = -1;
  bool committed_ = false;
};

/// The mode a newly created file would get from open(..., 0666): mkstemp makes its file 0600,
/// which would keep a CI artifact from being read by the user who publishes it.
mode_t default_mode() { return 0666 & ~current_umask(); }

/// write() until everything is written; the errno of a failure.
int write_fully(int fd, std::string_view contents) {
  while (!contents.empty()) {
    const ssize_t n = ::write(fd, contents.data(), contents.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    contents.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

}  // namespace

mode_t current_umask() {
  // umask() can only be read by setting it; the umask is not changed by any other thread of
  // derivcheck, so restoring it at once is safe.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return mask;
}

void sync_directory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

void write_new_file(const std::filesystem::path& path, std::string_view contents,
                    const std::filesystem::path& reported_as) {
  const int fd =
      ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, default_mode());
  if (fd < 0) throw WriteError(reported_as, errno_text(errno));
  int err = write_fully(fd, contents);
  if (!err && ::fsync(fd) != 0) err = errno;
  if (::close(fd) != 0 && !err) err = errno;
  if (err) throw WriteError(reported_as, errno_text(err));
}

WriteError::WriteError(std::filesystem::path path, std::string reason)
    : std::runtime_error("cannot write " + path.string() + ": " + reason),
      path_(std::move(path)),
      reason_(std::move(reason)) {}

void write_atomically(const std::filesystem::path& path, std::string_view contents) {
  if (path.empty()) throw WriteError(path, "empty file name");
  const auto fail = [&](int err) { throw WriteError(path, errno_text(err)); };

  struct stat existing {};
  const bool exists = ::stat(path.c_str(), &existing) == 0;
  if (exists && S_ISDIR(existing.st_mode)) fail(EISDIR);

  TempFile tmp(path);
  const mode_t mode =
      exists && S_ISREG(existing.st_mode) ? (existing.st_mode & 07777) : default_mode();
  if (::fchmod(tmp.fd(), mode) != 0) fail(errno);

  if (const int err = write_fully(tmp.fd(), contents)) fail(err);
  if (::fsync(tmp.fd()) != 0) fail(errno);
  if (tmp.close() != 0) fail(errno);
  if (::rename(tmp.name().c_str(), path.c_str()) != 0) fail(errno);
  tmp.committed();

  const auto dir = path.parent_path();
  sync_directory(dir.empty() ? std::filesystem::path(".") : dir);
}

}  // namespace dc::report
