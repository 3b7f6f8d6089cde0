#pragma once
// Admissible points in double precision, by the million: random points at which the
// assumptions in force hold (to a relative 1e-10), for `derivcheck spot`. The constructions are
// those of check/constrained_sampler.h, in doubles: a sphere |x|^2 = r (also |x| = r and
// dot(x, x) = r) puts x on it along a uniform direction; dot(x, y) = 0 makes y orthogonal to x
// (Gram-Schmidt, keeping y's sphere); any other equation is solved by Gauss-Newton steps over
// its free symbols (cos(alpha) = dot(m, n) for alpha, say). Every condition is then checked at
// the point, inequalities and `!=` included; a point that fails is dropped, never used.
// Untrusted like every sampler: spot's output is evidence, never a proof.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/term.h"
#include "numeric/tape.h"
#include "numeric/xoshiro.h"

namespace dc::numeric {

/// lhs REL rhs, componentwise; lhs < rhs is given as rhs > lhs.
struct SpotCondition {
  enum class Rel { eq, ne, gt, ge } rel = Rel::eq;
  core::TermPtr lhs, rhs;
  std::string name;
};

class SpotSampler {
 public:
  /// Points for these symbols (the step's and the conditions'). Throws std::invalid_argument
  /// when a condition is not something the tape can evaluate (the message names it).
  SpotSampler(std::vector<GiNaC::symbol> symbols, const std::vector<SpotCondition>& conditions,
              std::uint64_t seed);

  const std::vector<GiNaC::symbol>& symbols() const { return symbols_; }
  /// Fills `values` (one per symbol) with the next candidate; false if it is not admissible.
  bool next(std::vector<double>& values);

 private:
  struct Sphere {
    std::vector<int> vars;  // indices into symbols_
    double radius = 1;
  };
  struct Orthogonal {
    std::vector<int> a, b;
  };
  double uniform() { return double(rng_() >> 11) * 0x1.0p-53; }  // [0, 1)
  bool construct(const SpotCondition& c, std::vector<int>& locked);
  void place_sphere(const Sphere& s, std::vector<double>& x);
  bool orthogonalise(const Orthogonal& o, std::vector<double>& x);
  bool newton(std::vector<double>& x);
  bool admissible(const std::vector<double>& x);
  bool only_squared_spheres(const std::vector<SpotCondition>& conditions);
  void load(TapeRunner& r, const std::vector<double>& x, unsigned lane);

  std::vector<GiNaC::symbol> symbols_;
  std::vector<SpotCondition::Rel> rels_;
  std::optional<Tape> tape_;     // both sides of every condition, in order
  std::vector<int> tape_input_;  // tape input -> index into symbols_
  std::vector<Sphere> spheres_;
  std::vector<Orthogonal> orthogonal_;
  std::vector<int> solved_;       // conditions left to Gauss-Newton
  std::vector<int> newton_vars_;  // their free symbols
  std::optional<TapeRunner> check_, jacobian_;
  bool spheres_only_ = false;  // every condition a sphere place_sphere constructs: no test
  Xoshiro256 rng_;
};

}  // namespace dc::numeric
