#pragma once
// The verdicts. Only a core Theorem turns a step into `proved`; `refuted` needs a point
// where the sides differ; `vacuous` means the step's conditions can never hold together with
// its assumptions (core-checked certificate), so a "proof" would say nothing: it fails like
// `refuted`; `unknown` is neither (never shown as false); `limit` means a size, time or memory
// budget was hit first; `error` means checking the step failed inside derivcheck (a bug,
// reported with its message; the other steps are still checked).
#include <string_view>

namespace dc::check {

enum class Verdict { proved, refuted, vacuous, unknown, limit, error };

constexpr std::string_view verdict_name(Verdict v) {
  switch (v) {
    case Verdict::proved: return "proved";
    case Verdict::refuted: return "refuted";
    case Verdict::vacuous: return "vacuous";
    case Verdict::unknown: return "unknown";
    case Verdict::limit: return "limit";
    case Verdict::error: return "error";
  }
  return "unknown";
}

}  // namespace dc::check
