#pragma once
// A double drawn uniformly from [-2, 2): the tests' random point coordinates (twin and tape).
#include <cstdint>
#include <random>

namespace dc::test {

inline double uniform(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53 * 4 - 2; }

}  // namespace dc::test
