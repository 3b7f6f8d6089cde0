#pragma once
// The checker's tests run small sources in-process through check_source.
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

#include "check/check_file.h"

namespace dc::test {

inline check::FileResult run(const std::string& text, std::uint64_t seed = 1) {
  check::CheckOptions o;
  o.seed = seed;
  return check::check_source("t.deriv", text, o);
}

inline const check::StepResult& first_step(const check::FileResult& r) {
  REQUIRE_FALSE(r.blocks.empty());
  REQUIRE_FALSE(r.blocks[0].steps.empty());
  return r.blocks[0].steps[0];
}

}  // namespace dc::test
