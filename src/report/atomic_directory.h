#pragma once
// Writing a directory of files all or nothing (the fragments of `derivcheck latex -o DIR`): a
// reader sees the old set of files or the whole new set, never a mix. A full disk, a quota or
// an I/O error while writing the fifth of twenty fragments must not leave four new fragments
// beside sixteen old ones that no longer match them.
//
// The files are written into a new temporary directory beside the target (DIR.tmp-XXXXXX, on
// the same file system, so that the rename cannot cross file systems) and flushed to disk;
// that directory then takes the target's place in one rename (renameat2 RENAME_EXCHANGE; where
// the file system lacks it, two renames, during which DIR is briefly missing but never mixed),
// and the old directory is removed.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "report/atomic_file.h"

namespace dc::report {

struct NamedContents {
  std::string name;  // a file name, no directory part
  std::string contents;
};

/// Says whether an entry of the existing target directory may be deleted with it.
using Replaceable = std::function<bool(const std::filesystem::directory_entry&)>;

/// The entries of the existing directory `dir` that `replaceable` refuses, sorted; empty if
/// `dir` does not exist, is empty, or holds only replaceable entries.
std::vector<std::filesystem::path> foreign_entries(const std::filesystem::path& dir,
                                                   const Replaceable& replaceable);

/// Makes `dir` a directory holding exactly `files`, or throws WriteError and leaves `dir` (and
/// its parent) as they were. An existing `dir` is replaced only if every entry in it is
/// `replaceable`; otherwise WriteError ("holds files derivcheck did not write: NAME"), and
/// nothing is written. A new `dir` gets the permissions of a new directory (0777 minus the
/// umask), a replaced one keeps its permissions. A symbolic link to a directory is followed:
/// the directory it names is replaced, the link stays. The parent directory must be writable.
void replace_directory_atomically(const std::filesystem::path& dir,
                                  const std::vector<NamedContents>& files,
                                  const Replaceable& replaceable);

}  // namespace dc::report
