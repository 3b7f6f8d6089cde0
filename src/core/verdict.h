#pragma once
// The four verdicts. Only a core Theorem turns a step into `proved`; `refuted` needs a point
// where the sides differ; `unknown` is neither (never shown as false); `limit` means a size or
// time cap was hit first.
#include <string_view>

namespace dc::core {

enum class Verdict { proved, refuted, unknown, limit };

constexpr std::string_view verdict_name(Verdict v) {
  switch (v) {
    case Verdict::proved: return "proved";
    case Verdict::refuted: return "refuted";
    case Verdict::unknown: return "unknown";
    case Verdict::limit: return "limit";
  }
  return "unknown";
}

}  // namespace dc::core
