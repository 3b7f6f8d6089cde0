#pragma once
#include <string>
#include <vector>

namespace dc::cli {

/// One input of a run: a file to check, or a directory that could not be listed.
struct Input {
  std::string path;
  std::string unlisted;  // why the directory at `path` could not be listed; "" for a file to check
};

/// Files named on the command line, with directories expanded recursively to their *.deriv
/// entries, in sorted order. Nothing is skipped silently: an entry named *.deriv that is not a
/// regular file (a dangling or looping symbolic link, a FIFO) and a file that cannot be read are
/// returned like any other, so that reading them reports why (E501); a subdirectory that cannot
/// be listed is returned with the reason. Symbolic links to directories are not followed inside
/// a directory argument. Paths that do not exist are returned as they are.
std::vector<Input> collect_inputs(const std::vector<std::string>& args);

/// Why the file named `path` is certainly not a derivation (its extension says LaTeX, Markdown,
/// PDF or an image), as the text of error E503; "" for anything else, which is read and
/// parsed (a .deriv file, but also a name without extension, a FIFO, /dev/stdin).
std::string not_a_derivation(const std::string& path);

}  // namespace dc::cli
