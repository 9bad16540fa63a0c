// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SpatialOrder.h
 * @brief A spatial order of a point set that depends only on the coordinates
 * (Morton order, ties by coordinates), for order-independent and cache-friendly
 * processing. VTK-free.
 *
 * The points are ranked by the Morton (Z-order) code of their cell on a grid of
 * 2^21 cubic cells per axis over their bounding box, then, for equal codes, by
 * their coordinates (x, then y, then z). Exact duplicates (equal coordinates)
 * keep their relative input order: they are interchangeable for any computation
 * on coordinates. A permuted input thus gives the same sequence of coordinates,
 * so a computation run in this order (tie-breaks by rank, jitter seeded by
 * rank, ...) gives the same result for every input order, up to exchanging
 * exact duplicates. The grid cells are about extent / 2e6: points closer than
 * that share a code and are ordered by coordinates.
 *
 * Cost: one pass for the codes (parallel through Execution), an LSD radix sort
 * of the 63-bit codes (11-bit digits, passes whose digit is the same for every
 * point skipped), and a comparison sort of each run of equal codes. Memory: 24
 * bytes per point.
 */
#ifndef solt_SpatialOrder_h
#define solt_SpatialOrder_h

#include "Execution.h"
#include "LargeAllocator.h"

#include <cstdint>

namespace solt
{
/// order (resized to n) gets the indices of the n points of xyz (3n doubles,
/// NaN not allowed; Inf gives an order by coordinates only) in spatial order:
/// order[r] is the point of rank r. execution: how the code pass runs (default
/// sequential).
void SpatialOrder(const double* xyz, std::int64_t n, LargeVector<std::int64_t>& order,
  const Execution& execution = Execution());
} // namespace solt

#endif
