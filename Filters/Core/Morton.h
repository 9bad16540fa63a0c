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

/// Largest cell coordinate per axis (21 bits).
constexpr std::int64_t MortonMaxCell = 2097151;

/// The cell coordinate of v on cells of size 1 / inv starting at lo, clamped to
/// [0, MortonMaxCell] (a non-finite v goes to cell 0).
inline std::int64_t MortonCell(double v, double lo, double inv)
{
  const double cell = std::floor((v - lo) * inv);
  return cell >= 0.0 ? static_cast<std::int64_t>(std::min(static_cast<double>(MortonMaxCell), cell))
                     : 0; // also sends NaN to 0
}

/// The Morton code of the cell (c[0], c[1], c[2]), each in [0, MortonMaxCell].
inline std::uint64_t MortonCodeOfCell(const std::int64_t c[3])
{
  return MortonSpread(static_cast<std::uint64_t>(c[0])) |
    MortonSpread(static_cast<std::uint64_t>(c[1])) << 1 |
    MortonSpread(static_cast<std::uint64_t>(c[2])) << 2;
}

/// The Morton code of x on cells of size 1 / inv starting at lo.
inline std::uint64_t MortonCode(const double x[3], const double lo[3], double inv)
{
  const std::int64_t c[3] = { MortonCell(x[0], lo[0], inv), MortonCell(x[1], lo[1], inv),
    MortonCell(x[2], lo[2], inv) };
  return MortonCodeOfCell(c);
}
} // namespace solt

#endif
