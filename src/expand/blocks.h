#pragma once
// `expand` blocks in files:
//
//   expand NAME "title":
//     EXPR [towards matrix_of p]
//   end
//
// Before a file is checked, every expand block is replaced by the derivation `derivcheck
// expand` generates for it, in place and keeping every line number (the steps go on the
// expression's line, as a one-line chain), so the generated steps are checked like any
// derivation on every run. The parser itself does not know the block: this pre-pass is the
// only reader of it, and it lives above the checker.
#include <string>

#include "check/options.h"
#include "check/result.h"

namespace dc::expand {

/// True if the text has a line starting with `expand` (outside a block).
bool has_expand_blocks(const std::string& text);

/// Checks the text with every expand block replaced by its generated derivation. A block that
/// is malformed or cannot be expanded is an error (E101, E302) and the file is bad input.
check::FileResult check_source_with_expansions(const std::string& path, const std::string& text,
                                               const check::CheckOptions& options);

/// Reads the file as check::check_file does (E501, with the reason, when it cannot) and checks it as above; without expand blocks this is
/// check::check_file.
check::FileResult check_file_with_expansions(const std::string& path, const check::CheckOptions& options);

}  // namespace dc::expand
