// libFuzzer harness over the checker's driver: any bytes in, a result tree out. A crash, an
// exception escaping check_source, a sanitizer report, a leak or a timeout is a finding.
//
// Each input's work is kept small (few sample points, few twin points, tight exponent limits)
// so that an input is slow only when derivcheck itself is: libFuzzer's -timeout then means
// "this input hangs", not "this input is big". See tests/fuzz/README.md.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "check/check_file.h"
#include "check/options.h"

namespace {

dc::check::CheckOptions fuzz_options() {
  dc::check::CheckOptions options;
  options.seed = 1;         // deterministic: a crash reproduces from the input alone
  options.samples = 4;      // counterexample search: a few exact points
  options.twin_points = 2;  // Eigen cross-check of a proof: a few points
  options.strict = false;
  options.limits.max_symbolic_exponent = 20;  // q^200, S(x)^200 would be slow, not wrong
  options.limits.max_exponent = 200;
  // every step in this process: a crash inside the step checker must reach libFuzzer and the
  // sanitizers, not become a step's `error` verdict in a child process
  options.budget.isolate = false;
  return options;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const dc::check::CheckOptions options = fuzz_options();
  std::string text(reinterpret_cast<const char*>(data), size);
  // No try/catch: an exception out of check_source is a bug (the CLI turns it into exit 70
  // "internal error" and loses every other file's result); libFuzzer reports it as a crash.
  const auto result = dc::check::check_source("fuzz.deriv", std::move(text), options);
  // Touch the result so that nothing is optimised away.
  volatile std::size_t blocks = result.blocks.size() + result.internal_errors.size();
  (void)blocks;
  // An internal error (exact verdict and Eigen twin disagree) is a finding too: exit 70.
  if (!result.internal_errors.empty()) {
    for (const auto& e : result.internal_errors)
      std::fprintf(stderr, "derivcheck internal error: %s\n", e.c_str());
    std::abort();
  }
  return 0;
}
