#pragma once
// Writing a report file atomically: the text goes to a temporary file in the same directory,
// which is then renamed over the target, so a failed or interrupted run never leaves a
// half-written file (a half-written .tex would break a course's CI in confusing ways).
#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace dc::report {

struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Writes text to path atomically; throws WriteError (with the path and reason) on failure,
/// leaving any previous file at path untouched and no temporary file behind.
void write_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace dc::report
