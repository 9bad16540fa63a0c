// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Morton.h
 * @brief (private) Morton (Z-order) codes of 3D points on a grid, for spatially coherent
 * orderings (candidate renumbering, stratified surface sampling).
 */
#ifndef solt_Morton_h
#define solt_Morton_h

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace solt
{
/// Spreads the low 21 bits of v to every third bit.
inline std::uint64_t MortonSpread(std::uint64_t v)
{
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

/// The Morton code of x on cells of size 1 / inv starting at lo (clamped to 21 bits per
/// axis; non-finite coordinates go to cell 0).
inline std::uint64_t MortonCode(const double x[3], const double lo[3], double inv)
{
  std::uint64_t code = 0;
  for (int c = 0; c < 3; ++c)
  {
    double cell = std::floor((x[c] - lo[c]) * inv);
    cell = cell >= 0.0 ? std::min(2097151.0, cell) : 0.0; // also sends NaN to 0
    code |= MortonSpread(static_cast<std::uint64_t>(cell)) << c;
  }
  return code;
}
} // namespace solt

#endif
