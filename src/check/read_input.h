#pragma once
// Reading a derivation file without trusting it: only a regular file is read, never more than
// a limit (so /dev/zero, a FIFO or a file that keeps growing cannot hang the run or exhaust
// memory), and its text must be UTF-8. Every refusal says why, for the E501 diagnostic.
#include <cstdint>
#include <string>

namespace dc::check {

struct InputText {
  std::string text;  // the file's contents, without a leading UTF-8 byte order mark
  std::string
      error;  // why it could not be read ("Permission denied", "not a regular file", ...); "" if read
  bool ok() const { return error.empty(); }
};

/// The default of --max-input-bytes: far above any slide derivation, far below memory.
inline constexpr std::uint64_t kDefaultMaxInputBytes = 4u << 20;

InputText read_input(const std::string& path, std::uint64_t max_bytes);

}  // namespace dc::check
