#pragma once
// Writing an output file so that readers see either the old file or the whole new one, never
// a prefix: a CI job that reads a report after a crashed or failed run must not parse half of
// it. The contents go to a temporary file in the same directory (so that the rename cannot
// cross file systems), are flushed to disk, and the temporary file is then renamed over the
// target.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <sys/types.h>

namespace dc::report {

/// A file could not be written. what() is "cannot write PATH: REASON".
class WriteError : public std::runtime_error {
 public:
  WriteError(std::filesystem::path path, std::string reason);
  const std::filesystem::path& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::filesystem::path path_;
  std::string reason_;
};

/// Replaces `path` by a file holding exactly `contents`, or throws WriteError and leaves both
/// `path` and its directory as they were (no temporary file is left behind, except when the
/// process is killed mid-write, when a PATH.tmp.XXXXXX may remain, but never a partial PATH).
/// A new file gets the permissions 0666 minus the umask; a replaced file keeps its permissions.
/// If `path` is a symbolic link, the link itself is replaced, not its target.
void write_atomically(const std::filesystem::path& path, std::string_view contents);

// The building blocks, shared with atomic_directory.h.

/// Creates `path`, which must not exist, with exactly `contents`, the permissions of a new file
/// (0666 minus the umask), flushed to disk. Throws WriteError naming `reported_as` (the file the
/// user asked for, when `path` is a temporary one); a failure may leave a partial `path`.
void write_new_file(const std::filesystem::path& path, std::string_view contents,
                    const std::filesystem::path& reported_as);

/// Makes renames in `dir` durable. Best effort: what was renamed is complete and in place by
/// then, so a failure here is not a failure to write it.
void sync_directory(const std::filesystem::path& dir);

/// The process's umask (read without changing it for longer than two system calls).
mode_t current_umask();

}  // namespace dc::report
