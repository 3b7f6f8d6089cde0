#pragma once
// Exact sample points for refutation. Untrusted: a point only ever serves as a counterexample
// after the two sides have been evaluated there exactly.
//
// Points are chosen so that exact evaluation stays rational where it can: vectors and
// quaternions often get components whose squares sum to a square (so |x| is rational), and
// symbols inside sin/cos/tan get angles whose sines and cosines GiNaC knows exactly.
#include <ginac/ginac.h>

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <random>
#include <set>
#include <vector>

#include "core/symbol_order.h"
#include "sema/program.h"

namespace dc::check {

using ExactPoint = GiNaC::exmap;  // symbol -> exact value; also cos(a)/sin(a) -> exact value

/// Symbols in an order that is the same in every run (core/symbol_order.h): points drawn in
/// GiNaC's order would differ between runs of the same seed, and so could verdicts.
using SymbolSet = std::set<GiNaC::ex, core::ByName>;

/// e at the point. Entries for cos(a) and sin(a) go first: GiNaC substitutes bottom-up, so
/// after a -> acos(r) the node cos(a) would no longer match, and sin(acos(r)) would be
/// evaluated in floating point.
GiNaC::ex substitute(const GiNaC::ex& e, const ExactPoint& p);

class Sampler {
 public:
  Sampler(const sema::Program& program, std::uint64_t seed) : program_(program), rng_(seed) {}

  /// The n-th sample point for the given symbols (those not listed are left alone). `angles`
  /// are the symbols that occur inside trigonometric functions.
  ExactPoint point(unsigned n, const std::vector<GiNaC::symbol>& symbols,
                   const std::set<GiNaC::ex, GiNaC::ex_is_less>& angles);

 private:
  using GroupValues = std::map<std::string, std::array<GiNaC::numeric, 4>>;   // per tuple key
  using AngleVectors = std::map<std::string, std::array<GiNaC::numeric, 3>>;  // per vector
  struct TuplePlace {
    std::string key;    // the group, or "#k" for the k-th four plain reals
    unsigned position;  // index into the tuple
    bool quaternion;    // a tuple of four (else three)
  };

  GiNaC::numeric small_rational();
  std::optional<GiNaC::ex> angle_vector_component(const GiNaC::symbol& s, AngleVectors& drawn);
  GiNaC::ex exact_angle(unsigned n);
  TuplePlace tuple_place(const GiNaC::symbol& s, const sema::SymbolInfo& info) const;
  GiNaC::numeric pythagorean_value(const GiNaC::symbol& s, const sema::SymbolInfo& info,
                                   GroupValues& drawn);
  std::uint64_t below(std::uint64_t n) { return rng_() % n; }

  const sema::Program& program_;
  std::mt19937_64 rng_;
};

/// The symbols occurring inside sin, cos or tan in any of the expressions.
std::set<GiNaC::ex, GiNaC::ex_is_less> angle_symbols(const std::vector<GiNaC::ex>& exprs);

}  // namespace dc::check
