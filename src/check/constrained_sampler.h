#pragma once
// Exact sample points that satisfy the assumptions in force, so that a counterexample under
// assumptions really is one (and the Eigen cross-check samples where the claim is meant to
// hold). Untrusted: every point is verified exactly against every assumption before use.
//
// Constructions: vectors constrained by unit length and orthogonality become columns of a
// rational rotation matrix (the rotation of a random rational quaternion: rational and
// orthonormal); other sphere conditions get stereographic rational points; a condition linear
// in a free symbol is solved for it; cos(k a) = r and sin(k a) = r are solved for the angle
// a; a quadratic with a square discriminant is solved exactly. When that places no point, the
// same attempt is tried with one declared vector or quaternion set to 0 (f g = f h at f = 0).
#include <cstdint>
#include <optional>
#include <random>

#include "check/sampler.h"
#include "sema/program.h"

namespace dc::check {

struct Condition {
  enum class Kind { zero, nonzero, positive, nonnegative } kind;
  GiNaC::ex e;  // e = 0, e != 0, e > 0, e >= 0
};

/// The conditions a list of assumptions imposes, componentwise, as expressions in symbols.
std::vector<Condition> conditions_of(
    const std::vector<std::pair<std::vector<GiNaC::ex>, int>>& sides);

class ConstrainedSampler {
 public:
  ConstrainedSampler(const sema::Program& program, std::uint64_t seed,
                     std::vector<Condition> conditions);

  /// The n-th attempt; nullopt when this attempt could not satisfy every condition exactly.
  std::optional<ExactPoint> point(unsigned n, const std::vector<GiNaC::symbol>& symbols,
                                  const std::set<GiNaC::ex, GiNaC::ex_is_less>& angles);

  /// Every condition holds exactly at p.
  bool satisfies(const ExactPoint& p) const;

 private:
  std::optional<ExactPoint> place(ExactPoint p, const std::vector<GiNaC::symbol>& zero);
  std::optional<ExactPoint> place_locked(ExactPoint p, SymbolSet locked);
  std::optional<ExactPoint> place_identified(const ExactPoint& base);
  // (from, to): giving `to`'s components `from`'s values makes some equation an identity
  using Identification = std::pair<std::vector<GiNaC::symbol>, std::vector<GiNaC::symbol>>;
  const std::vector<Identification>& identifications();
  std::vector<std::pair<int, std::vector<GiNaC::symbol>>> units_of_equations() const;
  std::vector<std::vector<GiNaC::symbol>> groups_among(
      const std::vector<GiNaC::symbol>& symbols) const;
  struct Placed;
  bool solve(const Placed& g, ExactPoint& p, SymbolSet& locked);
  bool solve_shapes(const Placed& g, ExactPoint& p, SymbolSet& locked);
  bool solve_sphere(const Placed& g, ExactPoint& p, SymbolSet& locked);
  bool solve_trigonometric(const GiNaC::ex& g, const std::vector<GiNaC::ex>& free, ExactPoint& p);
  bool solve_angle(const GiNaC::ex& n, const GiNaC::ex& f, const GiNaC::ex& v, ExactPoint& p);
  bool solve_polynomial(const Placed& g, const std::vector<GiNaC::ex>& free, ExactPoint& p);
  void frame(ExactPoint& p, SymbolSet& locked);
  GiNaC::numeric small_rational();

  // sum a*v_i^2 - a*r2 over distinct symbols v_i (by name), r2 > 0
  struct Sphere {
    std::vector<GiNaC::ex> vars;
    GiNaC::numeric r2;
  };
  // sum a_i b_i over disjoint symbol triples, paired by the names of a
  struct Dot {
    std::vector<GiNaC::ex> a, b;
  };
  // a condition, and the polynomial form the constructions match and solve (premise_shape.h);
  // points are checked against the condition itself. What the constructions read off the form
  // does not depend on the point: it is read once here, not at every attempt (the cross-check
  // draws up to 960 attempts under the same conditions).
  struct Placed {
    Condition c;
    GiNaC::ex solve;
    GiNaC::ex numer;                           // of solve, expanded (zero conditions only)
    std::optional<Sphere> sphere;              // the shape of numer, if a sphere
    std::optional<Dot> dot;                    // the shape of numer, if a bilinear dot
    std::vector<GiNaC::ex> symbols;            // of solve, by name
    std::vector<GiNaC::ex> condition_symbols;  // of c.e, by name
  };
  static Placed read_shapes(const Condition& c, const GiNaC::ex& solve);

  const sema::Program& program_;
  Sampler base_;
  std::mt19937_64 rng_;
  std::vector<Placed> conditions_;
  std::optional<std::vector<Identification>> identifications_;  // found at the first need
};

/// The value of an exact expression at a point is zero (decided exactly where possible).
/// `exact` is cleared when only a numeric test at high precision was possible.
bool is_zero_at(const GiNaC::ex& e, const ExactPoint& at, bool& exact);

}  // namespace dc::check
