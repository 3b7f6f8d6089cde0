#pragma once
#include <string>
#include <vector>

namespace dc::cli {

/// Files named on the command line, with directories expanded recursively to their *.deriv
/// files in sorted order. Paths that do not exist are returned as they are (reading them then
/// fails with a diagnostic).
std::vector<std::string> collect_inputs(const std::vector<std::string>& args);

}  // namespace dc::cli
