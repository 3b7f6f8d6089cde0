#pragma once
// The checker's driver: a file's text in, its result tree out. Parse and type errors become
// diagnostics; every step of every well-typed block is checked, independently, so one run
// reports every wrong line.
#include <string>
#include <string_view>
#include <vector>

#include "check/options.h"
#include "check/result.h"

namespace dc::check {

/// Source text on one line: a step written over several lines is shown with single spaces.
std::string one_line(std::string_view text);

/// The assumptions in force for a step: its block's, and the file-level ones it cites with `by`
/// (check, spot and every other user of a step agree on this one rule).
std::vector<sema::Assumption> premises_in_force(const sema::Program& prog,
                                                const sema::CheckedBlock& cb,
                                                const sema::CheckedStep& st);

/// A step's expression as reports show it: its source on one line; a step that expand wrote
/// has no source of its own (its span is the expand block's) and is printed.
std::string step_text(const diag::SourceFile& src, const sema::CheckedBlock& cb,
                      const syntax::Step& step);

/// Parses and type-checks the text (expand blocks written by the expander on the way), checks
/// every step, computes every emit, and gathers the diagnostics of all of it.
FileResult check_source(std::string path, std::string text, const CheckOptions& options);

/// Reads the file (check/read_input.h; a file that cannot be read becomes an E501 diagnostic
/// that says why) and checks it.
FileResult check_file(const std::string& path, const CheckOptions& options);

/// The result for an input that could not be read: no blocks, one E501 diagnostic
/// "cannot read WHAT: REASON", e.g. what = "file", reason = "Permission denied".
FileResult unreadable_file(const std::string& path, const std::string& what,
                           const std::string& reason);

}  // namespace dc::check
