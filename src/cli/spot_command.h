#pragma once
// `derivcheck spot FILE`: every step of every block evaluated numerically, by the compiled Eigen
// twin, at N random points where the step's assumptions hold; per step the largest absolute
// and relative differences and the worst point. Numeric evidence, never a proof: it cannot
// make a step `proved`, and every line of its output says "numeric".
#include <cstdint>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace dc::cli {

struct SpotArgs {
  std::string file;
  unsigned points = 1000;
  std::uint64_t seed = 1;
  std::vector<std::string> blocks;   // --block NAME (repeatable); empty: every block
  double tolerance = 1e-9;           // relative: |a - b| / max(1, |a|, |b|)
  double step_seconds = 10;          // time budget of one step's points
  std::vector<std::string> reports;  // json=FILE
  std::uint64_t max_input_bytes = 4u << 20;
};

/// Registers the subcommand and its options on `app`.
CLI::App* add_spot_command(CLI::App& app, SpotArgs& args);

/// Runs it: the exit code (0 only if every step is within tolerance; 1 if some step is not or
/// had no admissible point; 2 usage; 65 bad input or an output not written; cli/exit_codes.h).
int run_spot(const SpotArgs& args, const std::string& version);

}  // namespace dc::cli
