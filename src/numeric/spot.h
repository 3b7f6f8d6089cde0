#pragma once
// Numeric spot checks (`derivcheck spot`): both sides of a step evaluated by the compiled twin
// (tape.h) at many random admissible points (spot_sampler.h), and the largest differences.
// Evidence only, never a proof: agreement at a million points is not an identity, and nothing
// here can make a step `proved`.
#include <cstdint>
#include <string>
#include <vector>

#include "core/term.h"
#include "numeric/spot_sampler.h"

namespace dc::numeric {

struct SpotOptions {
  unsigned points = 1000;  // admissible points per step
  std::uint64_t seed = 1;  // of the step's points (spot_step's caller mixes in the step)
  unsigned batch = 64;     // points per run of the tape
  double seconds = 0;      // time budget of the step (0: none); past it, fewer points
  bool force_tree_walk =
      false;  // evaluate by the tree walk even where the tape compiles (tests, bench)
};

struct SpotResult {
  std::string error;                   // the step could not be spot-checked (why), or empty
  bool tape = true;                    // false: a term the tape does not compile, tree walk used
  unsigned points = 0;                 // admissible points at which both sides were compared
  std::uint64_t drawn = 0;             // candidates drawn
  std::uint64_t not_admissible = 0;    // an assumption did not hold (or could not be met)
  std::uint64_t outside = 0;           // outside the domain (a divisor near zero, ...)
  std::uint64_t not_finite = 0;        // a side was not finite (overflow)
  bool out_of_time = false;            // the time budget ended the step before `points`
  double max_abs = 0;                  // largest |a - b| over components and points
  double max_rel = 0;                  // largest |a - b| / max(1, |a|, |b|)
  std::vector<GiNaC::symbol> symbols;  // of the worst point
  std::vector<double> worst;           // the point of max_rel (the first such)

  bool within(double tolerance) const {
    return error.empty() && points > 0 && max_rel <= tolerance;
  }
};

SpotResult spot_step(const core::Term& lhs, const core::Term& rhs,
                     const std::vector<SpotCondition>& conditions, const SpotOptions& options);

}  // namespace dc::numeric
