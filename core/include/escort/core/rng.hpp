#pragma once
/// @file rng.hpp
/// @brief splitmix64: a tiny, fully specified generator, so that "same seed, same run" holds on
/// every platform and standard library (std::uniform_*_distribution is implementation-defined).
#include <cstdint>

namespace escort {

/// @brief splitmix64 (Steele, Lea & Flood 2014).
struct SplitMix {
  std::uint64_t state = 0;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// @brief Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
  /// @brief Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// @brief Uniform integer in [lo, hi].
  int range(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)); }
};

/// @brief A generator for stream @p stream of @p seed (independent streams per agent).
inline SplitMix seededStream(std::uint64_t seed, std::uint64_t stream) {
  SplitMix s{seed * 0xD1342543DE82EF95ULL + stream * 0x9E3779B97F4A7C15ULL + 0x5EED};
  s.next();
  return s;
}

}  // namespace escort
