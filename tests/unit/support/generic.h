#pragma once
// Generic symbolic values for tests: vectors and quaternions of fresh symbols, and exact unit
// vectors / orthogonal pairs by rational parametrisation (the substitutions the tests use for
// side conditions).
#include <ginac/ginac.h>

#include <string>

#include "core/algebra.h"
#include "core/theorem.h"

namespace dc::test {

inline core::Value generic_vector(const std::string& name) {
  return core::Value::vector(GiNaC::symbol(name + "1"), GiNaC::symbol(name + "2"), GiNaC::symbol(name + "3"));
}

inline core::Value generic_quaternion(const std::string& name) {
  return core::Value::quaternion(GiNaC::symbol(name + "0"), GiNaC::symbol(name + "1"), GiNaC::symbol(name + "2"),
                                 GiNaC::symbol(name + "3"));
}

/// (2a, 2b, 1 - a^2 - b^2) / (1 + a^2 + b^2): a unit vector for all real a, b.
inline core::Value unit_vector(const std::string& name) {
  GiNaC::symbol a(name + "a"), b(name + "b");
  GiNaC::ex d = 1 + a * a + b * b;
  return core::Value::vector(2 * a / d, 2 * b / d, (1 - a * a - b * b) / d);
}

/// Exact equality of two values (normal form of the difference is zero).
inline bool same(const core::Value& a, const core::Value& b) {
  return core::prove_equal(a, b, core::Domain{}).has_value();
}

}  // namespace dc::test
