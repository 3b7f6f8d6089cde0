#include "check/read_input.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string_view>
#include <sys/stat.h>
#include <unistd.h>

#include "diag/source.h"

namespace dc::check {

namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

/// Closes the descriptor on every way out.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string too_large(const std::string& size, std::uint64_t max_bytes) {
  return "too large (" + size + " bytes; the limit is " + std::to_string(max_bytes) +
         ", --max-input-bytes)";
}

/// Why a file of this type is not read, or "" for a regular file.
std::string refusal(const struct stat& st) {
  if (S_ISDIR(st.st_mode)) return "is a directory";
  if (!S_ISREG(st.st_mode))
    return "not a regular file";  // FIFO, device, socket: could block or never end
  return "";
}

/// Reads at most max_bytes + 1 bytes: one more than allowed is enough to know the file is too
/// large, also when it grew after fstat() or its size was not what fstat() said.
std::string read_bounded(int fd, std::uint64_t max_bytes, std::string& error) {
  std::string text;
  char buffer[1 << 16];
  while (text.size() <= max_bytes) {
    const std::size_t want = std::min<std::uint64_t>(sizeof buffer, max_bytes + 1 - text.size());
    const ssize_t n = ::read(fd, buffer, want);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error = std::strerror(errno);
      return {};
    }
    if (n == 0) return text;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  error = too_large("more than " + std::to_string(max_bytes), max_bytes);
  return {};
}

/// "not UTF-8 (line 3, column 7)" for the first byte that is not, or "".
std::string utf8_problem(const std::string& path, const std::string& text) {
  const std::size_t bad = diag::first_invalid_utf8(text);
  if (bad == std::string::npos) return "";
  const diag::Location at = diag::SourceFile(path, text).location(static_cast<std::uint32_t>(bad));
  return "not UTF-8 (line " + std::to_string(at.line) + ", column " + std::to_string(at.column) +
         ")";
}

}  // namespace

InputText read_input(const std::string& path, std::uint64_t max_bytes) {
  InputText in;
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer; its type is
  // refused right after. It has no effect on reading a regular file.
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) {
    in.error = std::strerror(errno);
    return in;
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) {
    in.error = std::strerror(errno);
    return in;
  }
  if (in.error = refusal(st); !in.ok()) return in;
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    in.error = too_large(std::to_string(st.st_size), max_bytes);
    return in;
  }
  in.text = read_bounded(fd.get(), max_bytes, in.error);
  if (!in.ok()) return in;
  if (std::string_view(in.text).substr(0, kByteOrderMark.size()) == kByteOrderMark)
    in.text.erase(0, kByteOrderMark.size());
  if (in.error = utf8_problem(path, in.text); !in.ok()) in.text.clear();
  return in;
}

}  // namespace dc::check
