#pragma once
/// @file hash.hpp
/// @brief FNV-1a, 64 bits (Fowler, Noll & Vo): the digests that tell whether two maps or two convoy
/// trajectories are the same (the map's digest goes on the wire, the trajectory's into the report).
#include <cstdint>

namespace escort {

/// @brief escort's offset basis: the standard 14695981039346656037 without its last digit, kept so
/// that every digest stays equal to those of earlier builds and reports.
inline constexpr std::uint64_t kFnv1aBasis = 1469598103934665603ULL;
/// @brief The 64-bit FNV prime.
inline constexpr std::uint64_t kFnv1aPrime = 1099511628211ULL;

/// @brief One FNV-1a step: folds @p unit into the digest @p h (a byte, or a whole word where a
/// digest has always folded one at once).
constexpr std::uint64_t fnv1aMix(std::uint64_t h, std::uint64_t unit) { return (h ^ unit) * kFnv1aPrime; }

/// @brief Folds the 8 bytes of @p v (two's complement), least significant first.
constexpr std::uint64_t fnv1aMixBytes(std::uint64_t h, std::int64_t v) {
  const auto u = static_cast<std::uint64_t>(v);
  for (int b = 0; b < 8; ++b) h = fnv1aMix(h, (u >> (8 * b)) & 0xFF);
  return h;
}

}  // namespace escort
