// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TilePlan.h
 * @brief How many spatial tiles a cloud is cut into so that a SOLT run holds no more
 * than a memory bound (docs/design/distributed.md, "Tiles"). VTK-free.
 *
 * A tiled run keeps some state for the whole cloud (its coordinates in global spatial
 * order, the neighbour grid of the halos, the output surface: WholeCloudBytesPerPoint per
 * point) and runs the one-process SOLT on one tile and its halo at a time
 * (TileBytesPerPoint per point of the tile, its halo included, HaloAllowance times the
 * tile's own points). The tiles are contiguous ranges of the global spatial order of
 * about equal size: tile t is [n t / T, n (t + 1) / T).
 */
#ifndef solt_TilePlan_h
#define solt_TilePlan_h

#include <cstdint>
#include <string>
#include <vector>

namespace solt
{
struct TilePlan
{
  /// Bytes per point held for the whole cloud while the tiles run.
  static constexpr double WholeCloudBytesPerPoint = 200.0;
  /// Bytes per point of one tile's SOLT (the one-process peak, docs/performance.md).
  static constexpr double TileBytesPerPoint = 217.0;
  /// Points of a tile's halo per point of the tile, at most (the planning margin).
  static constexpr double HaloAllowance = 0.5;
  /// Fewest points a tile may have (below, the halo outweighs the tile).
  static constexpr std::int64_t MinimumTilePoints = 64;

  int NumberOfTiles = 1;
  /// Bytes the plan expects at its peak.
  double PeakBytes = 0.0;
};

/// The plan for n points under maxBytes. False, with the reason in *why, when even the
/// smallest tiles do not fit (the whole-cloud state alone exceeds the bound, or the
/// tiles would need fewer than MinimumTilePoints points).
bool PlanTiles(std::int64_t n, double maxBytes, TilePlan& plan, std::string* why);

/// The first global rank of every tile, and n at the end (tiles + 1 values).
std::vector<std::int64_t> TileStarts(std::int64_t n, int tiles);
} // namespace solt

#endif
