#pragma once
// Diagnostics as data: what went wrong, where, and what would help. Rendering is separate
// (render.h) so that the console, JSON and JUnit reports show the same facts.
#include <string>
#include <vector>

#include "diag/codes.h"
#include "diag/source.h"

namespace dc::diag {

enum class Severity { error, warning, note };

struct Diagnostic {
  Severity severity = Severity::error;
  Code code = Code::none;
  std::string message;
  Span span;
  std::vector<std::string> notes;
};

/// Collects the diagnostics of one file. Stops collecting (but keeps counting) after a cap, so
/// that arbitrary bytes cannot produce an unbounded report.
class Sink {
 public:
  static constexpr std::size_t max_kept = 50;

  void error(Code code, Span span, std::string message, std::vector<std::string> notes = {});
  void warning(Code code, Span span, std::string message, std::vector<std::string> notes = {});
  void add(Diagnostic d);

  const std::vector<Diagnostic>& all() const { return kept_; }
  std::size_t error_count() const { return errors_; }
  std::size_t dropped() const { return dropped_; }
  bool has_errors() const { return errors_ > 0; }

 private:
  std::vector<Diagnostic> kept_;
  std::size_t errors_ = 0, dropped_ = 0;
};

}  // namespace dc::diag
