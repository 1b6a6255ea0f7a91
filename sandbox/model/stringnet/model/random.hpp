#pragma once
// Named random streams: one seed feeds independent streams ("spawn", "attacker", "sensing", ...),
// so adding a stream never shifts the numbers another one draws.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string_view>

#include "stringnet/model/fnv.hpp"

namespace stringnet {

/// splitmix64 finaliser: a good 64-bit mix of a seed.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// The stream `name` of `seed`. std::mt19937_64 is fully specified by the standard, so the raw
/// numbers are the same everywhere; use `uniform01` below rather than std distributions (whose
/// algorithms are implementation-defined) where results must match across standard libraries.
inline std::mt19937_64 random_stream(std::uint64_t seed, std::string_view name) {
  return std::mt19937_64(mix64(seed ^ fnv1a(name)));
}

/// A double uniform in [0, 1) from 53 random bits.
inline double uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

/// A standard normal draw (Box–Muller on two uniform01 draws).
inline double normal01(std::mt19937_64& g) {
  const double u1 = 1.0 - uniform01(g), u2 = uniform01(g);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace stringnet
