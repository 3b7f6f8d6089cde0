#include "diag/diagnostic.h"

namespace dc::diag {

void Sink::error(Code code, Span span, std::string message, std::vector<std::string> notes) {
  add({Severity::error, code, std::move(message), span, std::move(notes)});
}

void Sink::warning(Code code, Span span, std::string message, std::vector<std::string> notes) {
  add({Severity::warning, code, std::move(message), span, std::move(notes)});
}

void Sink::add(Diagnostic d) {
  if (d.severity == Severity::error) ++errors_;
  if (kept_.size() >= max_kept) {
    ++dropped_;
    return;
  }
  kept_.push_back(std::move(d));
}

}  // namespace dc::diag
