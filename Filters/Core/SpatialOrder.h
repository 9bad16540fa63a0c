// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SpatialOrder.h
 * @brief A spatial order of a point set that depends only on the coordinates (Morton
 * order, ties by coordinates), for order-independent and cache-friendly processing.
 * VTK-free.
 *
 * The points are ranked by the Morton (Z-order) code of their cell on a grid of 2^21
 * cubic cells per axis over their bounding box, then, for equal codes, by their
 * coordinates (x, then y, then z). Exact duplicates (equal coordinates; 0 and -0 count as
 * equal) keep their relative input order: they are interchangeable for any computation
 * on coordinates. A permuted input thus gives the same sequence of coordinates, so a
 * computation run in this order (ties broken by rank, jitter seeded by rank, ...) gives
 * the same result for every input order, up to exchanging exact duplicates. The cells are
 * extent / 2^21 wide: points closer than that may share a code and are then ordered by
 * coordinates. A box of zero or infinite size orders by coordinates alone.
 *
 * Cost: one pass for the codes, a stable most-significant-digit pass on the 11 highest
 * bits that differ (at most 2048 spatial buckets), then each bucket sorted in cache
 * (least-significant-digit passes of 11 bits, or std::sort up to 4096 points), and a
 * comparison sort of each run of equal codes. The code pass, the distribution and the
 * buckets run in parallel through Execution; the result does not depend on the split.
 * Scratch memory: 24 bytes per point. Measured figures: docs/design/solt-surface.md.
 */
#ifndef solt_SpatialOrder_h
#define solt_SpatialOrder_h

#include "Execution.h"
#include "LargeAllocator.h"

#include <cstdint>

namespace solt
{
/// order (resized to n) gets the indices of the n points of xyz (3n doubles, no NaN) in
/// spatial order: order[r] is the point of rank r. execution: how the parallel passes run
/// (default: sequentially). box (xmin, ymin, zmin, xmax, ymax, zmax), optional: the codes'
/// grid spans this box instead of the points' own bounding box (a subset of a larger
/// cloud ordered with the whole cloud's box keeps the relative order it has there).
void SpatialOrder(const double* xyz, std::int64_t n, LargeVector<std::int64_t>& order,
  const Execution& execution = Execution(), const double* box = nullptr);

/// The grid of the codes over a box (xmin, ymin, zmin, xmax, ymax, zmax): its lowest
/// corner and cells per unit length (0 for a box of zero or infinite size: one code).
struct SpatialGrid
{
  double Lo[3] = { 0.0, 0.0, 0.0 };
  double Inv = 0.0;
};
SpatialGrid SpatialGridOf(const double box[6]);

/// The Morton code SpatialOrder ranks x by first (then by coordinates, then by index).
std::uint64_t SpatialCode(const double x[3], const SpatialGrid& grid);
} // namespace solt

#endif
