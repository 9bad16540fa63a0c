// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CounterRandom.h
 * @brief Counter-based random numbers: value i of a stream depends only on (seed, i,
 * stream), so samples can be drawn in parallel in any order with identical results
 * (splitmix64 finaliser).
 */
#ifndef solt_CounterRandom_h
#define solt_CounterRandom_h

#include <cstdint>

namespace solt
{
inline std::uint64_t CounterHash(std::uint64_t seed, std::uint64_t i, std::uint64_t stream)
{
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + i * 0xD1B54A32D192ED03ull +
    stream * 0x8CB92BA72F3D8DD7ull + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Uniform double in [0, 1).
inline double CounterUniform(std::uint64_t seed, std::uint64_t i, std::uint64_t stream)
{
  return static_cast<double>(CounterHash(seed, i, stream) >> 11) / static_cast<double>(1ull << 53);
}
} // namespace solt

#endif
