#pragma once
// Where an output goes: a report (--report KIND=FILE), a LaTeX document (latex -o) or an
// expansion (expand -o). A file in a directory is replaced atomically (atomic_file.h); anything
// else is written into directly, because renaming over it would destroy it: /dev/stdout, a
// FIFO, a terminal or another character device, /dev/fd/N. As root, the rename would replace
// the device node /dev/stdout itself with a regular file.
#include <filesystem>
#include <string_view>

namespace dc::report {

/// "-": the process's standard output.
bool is_standard_output_name(const std::filesystem::path& path);

/// The path is "-", or names the same file as the standard output (/dev/stdout, a terminal
/// that is also stdout, the file stdout is redirected to): writing it would mix with the
/// console's output, which then goes to stderr instead.
bool goes_to_standard_output(const std::filesystem::path& path);

/// Writes `contents` to `path`: "-" to standard output; a FIFO, device or /proc/.../fd/N (and
/// symbolic links to them, such as /dev/stdout) directly, appending, so that output already
/// written to a redirected stdout is kept; anything else with write_atomically. Throws
/// WriteError (atomic_file.h), with nothing partial left behind in the atomic case.
void write_output(const std::filesystem::path& path, std::string_view contents);

}  // namespace dc::report
