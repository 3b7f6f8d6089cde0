#pragma once
// Text rendering of diagnostics, compiler style:
//   file:line:col: error: message [E204]
//    12 |   dot(x, M)
//       |   ^~~~~~~~~
//   note: ...
#include <string>

#include "diag/diagnostic.h"
#include "diag/source.h"

namespace dc::diag {

std::string render(const Diagnostic& d, const SourceFile& file, bool color = false);

/// "file:line:col" for a span.
std::string position(const SourceFile& file, Span span);

}  // namespace dc::diag
