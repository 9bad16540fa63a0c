// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DistributedMetrics.h
 * @brief The resampling metrics of ResamplingMetrics.h on a reference and a result spread
 * over the ranks of a Communicator, equal to the one-process metrics of the union of the
 * pieces, by reductions rather than by gathering the clouds. VTK-free.
 *
 * Each rank holds its piece: its own reference points (no ghost copies), its reference
 * triangles (on its soup of points, ghost copies of other ranks' points included), and
 * its own result points, all translated by one centre on every rank. The union is the
 * pieces appended in rank order (the order matters only for the coverage samples, drawn
 * through the cumulative area of the triangles in that order, as one process draws them).
 *
 *  - **Nearest distances across borders, exact.** For every query (a result point, a
 *    reference point, a coverage sample) the nearest target of its own rank bounds the
 *    true nearest (infinity without any); the query goes to the ranks whose targets' box
 *    lies within that bound (inflated by 1e-9 for rounding), and each answers with the
 *    squared distance to its own nearest target (a point, or the exact point-triangle
 *    distance). The smallest answer is the one-process distance, bit for bit: the same
 *    formula on the same coordinates, whichever rank evaluates it.
 *  - **Sums** (means, the spread of the nearest-neighbour distances, the mean angles and
 *    areas of a result mesh) are exact sums (ExactSum.h), reduced as integer digits: the
 *    same bits as one process for any split and thread count.
 *  - **Maxima, minima and counts** by reductions; the 99th percentiles by the exact global
 *    order statistic (DistributedPoints.h); the nearest-neighbour histogram's counts by an
 *    integer sum on the global maximum's bins.
 *  - **Coverage samples**: the cumulative area is chained rank after rank (each rank
 *    continues the running sum of the ranks before it: one gather per rank), so every rank
 *    holds the very CDF values one process computes; a rank draws the samples (of the
 *    counter-based generator) whose area position falls in its stretch of the CDF.
 *  - **Diagonal and area**: the global box (min/max reductions) and the CDF's total.
 *
 * Collective (every rank calls with its piece, possibly empty). Cost: two exchanges per
 * target set (reference points, result points, triangles) of the queries whose own-rank
 * bound reaches another rank's box (few on compact pieces, all of them on scattered ones),
 * one gather per rank for the CDF, about 20 small reductions.
 */
#ifndef solt_DistributedMetrics_h
#define solt_DistributedMetrics_h

#include "Communicator.h"
#include "Execution.h"
#include "ResamplingMetrics.h"

#include <cstdint>

namespace solt
{
/// One rank's piece of the two inputs (3 doubles per point, one frame on all ranks).
struct MetricsPiece
{
  const double* ReferencePoints = nullptr; ///< the reference points this rank owns
  std::int32_t NumberOfReferencePoints = 0;
  const double* SurfacePoints = nullptr;   ///< the points the triangles name (ghosts too)
  const std::int32_t* Triangles = nullptr; ///< 3 ids into SurfacePoints per triangle
  std::int64_t NumberOfTriangles = 0;
  const double* ResultPoints = nullptr;    ///< the result points this rank owns
  std::int32_t NumberOfResultPoints = 0;
};

struct DistributedMetricsResult
{
  ResamplingMetricsValues Values;
  DistanceHistogram Histogram;      ///< of the nearest-neighbour distances, all ranks'
  std::int64_t ReferencePoints = 0; ///< over all ranks
  std::int64_t ResultPoints = 0;
  std::int64_t Triangles = 0;
};

/// The global counts of the pieces (every rank gets the same). Collective.
bool DistributedMetricsCounts(Communicator& communicator, const MetricsPiece& piece,
  DistributedMetricsResult& result);

/// Every metric of ResamplingMetrics::Finish and its histogram for the union of the
/// pieces (needs at least 1 reference and 2 result points over all ranks: check with
/// DistributedMetricsCounts first). Collective. False when the transport failed or the
/// run was aborted.
bool ComputeDistributedMetrics(Communicator& communicator, const MetricsPiece& piece,
  std::int64_t coverageSamples, std::uint64_t seed, int bins, DistributedMetricsResult& result,
  const Execution& execution = Execution());

/// MeasureTriangles of the union of the ranks' triangles (each rank its own, on its
/// points). Collective.
bool MeasureTrianglesDistributed(Communicator& communicator, const double* points,
  const std::int32_t* triangles, std::int64_t nTriangles, TriangleQuality& quality,
  int bins = 30, double binWidth = 0.1);

/// values[0, n) replaced by their sums over the ranks, exact. Collective.
bool AllReduceExactSums(Communicator& communicator, ExactSum* values, int n);
} // namespace solt

#endif
