// libFuzzer harness over derivcheck tex: any bytes as a LaTeX source, a result tree out. The
// scanner (comments, displays, rows, directives), the TeX reader, the transcription and the
// mapping of every location back to the .tex file must never crash, throw or hang; the
// checking of what was read is the other harness's (check_source_fuzzer). tests/fuzz/README.md.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "check/options.h"
#include "tex/check_tex.h"

namespace {

dc::check::CheckOptions fuzz_options() {
  dc::check::CheckOptions options;
  options.seed = 1;
  options.samples = 4;
  options.twin_points = 2;
  options.limits.max_symbolic_exponent = 20;
  options.limits.max_exponent = 200;
  options.budget.isolate = false;  // a crash must reach libFuzzer, not become a step's verdict
  return options;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const dc::check::CheckOptions options = fuzz_options();
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto result = dc::tex::check_tex_source("fuzz.tex", text, options);
  // every location a report prints must be inside the file
  for (const auto& d : result.diagnostics) {
    const auto at = result.location(d.span.begin);
    if (at.line == 0 || at.line > 1 + std::size_t(std::count(text.begin(), text.end(), '\n')))
      __builtin_trap();
  }
  volatile std::size_t n = result.blocks.size() + result.rendered_diagnostics.size();
  (void)n;
  return 0;
}
