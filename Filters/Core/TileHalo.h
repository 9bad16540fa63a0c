// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TileHalo.h
 * @brief The halo of one tile of a cloud held in one process: what GatherHalo
 * (DistributedPoints.h) gives a rank, with the tiles of one process in place of the
 * ranks. VTK-free.
 *
 * The cloud is given in global spatial order (PartitionInSpatialOrder on one rank); a
 * tile is a range [first, last) of it. Every point's reach is computed once for the whole
 * cloud: the exact distance to its k-th nearest neighbour (or the fixed radius), slightly
 * inflated for rounding. Ring 1 of a tile holds every other point within the reach of a
 * tile point (its k nearest) and, with ReverseNeighbors, every point whose reach holds a
 * tile point; ring r + 1 every point within the reach of a ring-r point. After r rings the
 * halo holds the neighbourhoods of every point within r - 1 hops of the tile, as
 * GatherHalo's rings do (its balls are upper bounds of these reaches: its halos may hold
 * more points, never fewer that a computation reads).
 *
 * Memory: PointGrid's 40 bytes per point and 8 per point for the reaches, for the whole
 * cloud; a byte per point of scratch. The reaches run in parallel through Execution;
 * the halo does not depend on the split (its points are sorted by global rank).
 */
#ifndef solt_TileHalo_h
#define solt_TileHalo_h

#include "DistributedPoints.h"
#include "Execution.h"
#include "PointGrid.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace solt
{
class TileHalo
{
public:
  /// xyz: the n points of the whole cloud in global spatial order (3n finite doubles,
  /// kept by the caller for the life of this object); options as GatherHalo's.
  TileHalo(const double* xyz, std::int64_t n, const HaloOptions& options,
    const Execution& execution = Execution());

  /// The tile [starts[tile], starts[tile + 1]) with its halo: coordinates, global ranks,
  /// Owner = the tile of each point (starts as TilePlan.h's TileStarts), Ring.
  void Gather(const std::vector<std::int64_t>& starts, int tile, HaloCloud& halo) const;

  /// Point i's reach (the radius of the ball that holds its neighbourhood).
  double GetReach(std::int64_t i) const { return this->Reach[static_cast<std::size_t>(i)]; }

private:
  void Expand(const std::vector<PointGrid::Index>& frontier, std::uint8_t ring,
    std::vector<std::uint8_t>& known, std::vector<PointGrid::Index>& next) const;
  void AddReverse(std::int64_t first, std::int64_t last, std::vector<std::uint8_t>& known,
    std::vector<PointGrid::Index>& next) const;

  const double* XYZ;
  std::int64_t N;
  HaloOptions Options;
  Execution Exec;
  std::unique_ptr<PointGrid> Grid;
  std::vector<double> Reach;
};
} // namespace solt

#endif
