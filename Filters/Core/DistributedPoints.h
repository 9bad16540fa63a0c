// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DistributedPoints.h
 * @brief A point cloud spread over the ranks of a Communicator: one global spatial order,
 * contiguous ranges of it owned by the ranks, and halos of ghost points around each
 * range, so that a computation on a rank's owned and ghost points gives, for its owned
 * points, what the same computation gives on the whole cloud in one process. VTK-free.
 *
 * **Partition** (`PartitionInSpatialOrder`): whatever the input distribution (compact
 * pieces, scattered ones, empty ranks, one rank holding everything), the points are
 * ranked in the order SpatialOrder.h gives the whole cloud: the Morton code on the grid
 * of the global bounding box, then the coordinates, then (exact duplicates) the input
 * rank and the index there, which for one rank is SpatialOrder's own order. A sample sort
 * splits that order into one range per rank (regular samples of every rank's sorted
 * points, 32 per rank, gathered everywhere; the range ends are the samples' quantiles),
 * and the points move to the rank of their range. Each rank's range is then a stretch of
 * the Morton curve: spatially compact, of about n / ranks points (sampling error only).
 * A point's global rank (its position in the global order) is the same for every number
 * of ranks, which is what makes the results independent of it: every rule that breaks
 * ties or seeds a hash by a point's id uses the global rank.
 *
 * **Halo** (`GatherHalo`): ring by ring, each rank asks the others for the points its
 * newest ring needs: for every point p of the ring, the ball around p whose radius is
 * the distance from p to its k-th nearest known point (an upper bound of the true k-th
 * distance, since the known points are a subset of the cloud), slightly inflated for the
 * rounding of coordinates; a ball is sent only to the ranks whose range's bounding box it
 * meets. A rank answers with its owned points inside the balls it got (each point once
 * per asking rank over all rings). After ring 1 the known points hold the exact k nearest
 * neighbours of every owned point (and, with ReverseNeighbors, every point that has an
 * owned point among its k nearest: each rank pushes its owned points whose k-nearest
 * ball meets another rank's box there); after ring r, the neighbours of every point
 * within r - 1 hops.
 * A computation that reads, for a point, its neighbours' neighbours up to depth d is
 * exact on the owned points with d rings.
 *
 * Cost: the partition moves every point once (32 bytes); a ring costs one neighbour query
 * per ring point and two exchanges. Memory: the halo's points, a byte per owned point and
 * asking rank.
 */
#ifndef solt_DistributedPoints_h
#define solt_DistributedPoints_h

#include "Communicator.h"
#include "Execution.h"
#include "LargeAllocator.h"

#include <cstdint>
#include <vector>

namespace solt
{
/// The points one rank owns after the partition, in global spatial order.
struct DistributedCloud
{
  /// Bounding box of all ranks' points (xmin, ymin, zmin, xmax, ymax, zmax); inverted
  /// (min > max) when the cloud is empty.
  double Box[6] = { 0.0, 0.0, 0.0, -1.0, -1.0, -1.0 };
  std::int64_t GlobalCount = 0; ///< points over all ranks
  std::int64_t FirstRank = 0;   ///< global rank of this rank's first owned point
  LargeVector<double> XYZ;      ///< 3 per owned point, global rank FirstRank + i
  std::vector<std::int32_t> SourceRank;  ///< the rank owned point i came from
  std::vector<std::int64_t> SourceIndex; ///< and its index in that rank's input
  std::size_t RecordSize = 0;            ///< bytes of the record carried with each point
  std::vector<std::uint8_t> Records;     ///< RecordSize per owned point

  std::int64_t GetNumberOfPoints() const { return static_cast<std::int64_t>(this->XYZ.size() / 3); }
};

/// xyz: this rank's n input points (3n finite doubles). records (optional): recordSize
/// bytes per point that travel with it (its attributes); recordSize must be the same on
/// every rank (records may be null where n is 0). Collective. Returns false when the transport failed or the run was aborted
/// (cloud then empty).
bool PartitionInSpatialOrder(Communicator& communicator, const double* xyz, std::int64_t n,
  DistributedCloud& cloud, const Execution& execution = Execution(),
  const std::uint8_t* records = nullptr, std::size_t recordSize = 0);

struct HaloOptions
{
  int Neighbors = 16; ///< k of the neighbourhoods the computation reads
  int Rings = 4;      ///< hops of neighbourhoods it reads beyond the owned points
  /// > 0: the neighbourhoods are (at most 64 of) the points within this radius, and
  /// the balls have this radius instead of the k-th distance.
  double Radius = 0.0;
  /// Ring 1 also holds the reverse neighbours: the other ranks' points that have an
  /// owned point among their k nearest (whose fans, say, name an owned point).
  bool ReverseNeighbors = false;
};

/// One rank's owned and ghost points, together in global spatial order.
struct HaloCloud
{
  LargeVector<double> XYZ;               ///< 3 per point
  std::vector<std::int64_t> GlobalRank;  ///< increasing
  std::vector<std::int32_t> Owner;       ///< the rank that owns the point
  std::vector<std::uint8_t> Ring;        ///< 0: owned here, r: reached at ring r
  std::vector<std::uint8_t> Records;     ///< the cloud's RecordSize bytes per point
  std::int64_t NumberOfOwned = 0;

  std::int64_t GetNumberOfPoints() const { return static_cast<std::int64_t>(this->GlobalRank.size()); }
};

/// The k-th smallest (0-based) of the values of all ranks together (no NaN), exact: a
/// radix selection on the values' order-preserving 64-bit keys, eight rounds of 256-bucket
/// counts summed over the ranks. *result is NaN when the ranks hold k or fewer values.
/// Collective. The median of the core (the element at m / 2 of m values) is k = m / 2.
bool GlobalOrderStatistic(
  Communicator& communicator, const std::vector<double>& values, std::int64_t k, double* result);

/// The median (element m / 2 of the m values of all ranks, NaN for none). Collective.
bool GlobalMedian(Communicator& communicator, const std::vector<double>& values, double* result);

/// Every rank agrees to go on unless one of them was asked to stop (a rank alone leaving
/// a collective sequence would leave the others waiting). Collective.
bool AgreeToGoOn(Communicator& communicator, const Execution& execution);

/// The bounds (lows, then highs) of n points (3n doubles); inverted (+inf lows, -inf
/// highs) for none.
void BoundsOf(const double* xyz, std::int64_t n, double box[6]);

/// box (this rank's bounds, inverted for none) becomes the bounds over all ranks: one
/// minimum of (lows, negated highs), which is exact. Collective.
bool ReduceBounds(Communicator& communicator, double box[6]);

/// Collective. Returns false when the transport failed or the run was aborted.
bool GatherHalo(Communicator& communicator, const DistributedCloud& cloud,
  const HaloOptions& options, HaloCloud& halo, const Execution& execution = Execution());
} // namespace solt

#endif
