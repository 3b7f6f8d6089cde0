#pragma once
// Generic symbolic values for tests: vectors and quaternions of fresh symbols, and exact unit
// vectors / orthogonal pairs by rational parametrisation (the substitutions the tests use for
// side conditions).
#include <ginac/ginac.h>

#include <string>

#include "core/algebra.h"
#include "core/fraction.h"

namespace dc::test {

inline core::Value generic_vector(const std::string& name) {
  return core::Value::vector(GiNaC::symbol(name + "1"), GiNaC::symbol(name + "2"),
                             GiNaC::symbol(name + "3"));
}

inline core::Value generic_quaternion(const std::string& name) {
  return core::Value::quaternion(GiNaC::symbol(name + "0"), GiNaC::symbol(name + "1"),
                                 GiNaC::symbol(name + "2"), GiNaC::symbol(name + "3"));
}

/// (2a, 2b, 1 - a^2 - b^2) / (1 + a^2 + b^2): a unit vector for all real a, b.
inline core::Value unit_vector(const std::string& name) {
  GiNaC::symbol a(name + "a"), b(name + "b");
  GiNaC::ex d = 1 + a * a + b * b;
  return core::Value::vector(2 * a / d, 2 * b / d, (1 - a * a - b * b) / d);
}

/// Exact equality of two values, component by component, as prove_equal decides it (FLINT for
/// rational functions, GiNaC's normal form of the difference otherwise). Not a Theorem: the
/// tests compare values the core's door does not take.
inline bool same(const core::Value& a, const core::Value& b) {
  if (!(a.type == b.type)) return false;
  for (std::size_t i = 0; i < a.c.size(); ++i) {
    if (const auto eq = core::equal_rational_functions(a.c[i], b.c[i])) {
      if (!*eq) return false;
    } else if (!GiNaC::normal(GiNaC::expand(a.c[i] - b.c[i])).is_zero()) {
      return false;
    }
  }
  return true;
}

}  // namespace dc::test
