#pragma once
#include <cstdint>

#include "check/isolation.h"
#include "check/read_input.h"
#include "core/evaluate.h"

namespace dc::check {

struct CheckOptions {
  std::uint64_t seed = 1;    // every randomized search is seeded; reports print the seed
  unsigned samples = 24;     // exact points tried when looking for a counterexample
  unsigned twin_points = 6;  // random points at which the Eigen twin confirms a proof
  bool strict = false;       // a step that needs an assumption it does not cite fails
  core::Limits limits;
  StepBudget budget;  // time and memory per step; each step runs in a child process
  std::uint64_t max_input_bytes = kDefaultMaxInputBytes;  // per input file (--max-input-bytes)
  bool unsafe_tex =
      false;  // --unsafe-tex: notation strings and emit titles are trusted TeX (sema/raw_tex.h)
};

}  // namespace dc::check
