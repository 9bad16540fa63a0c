// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Neighborhoods.h
 * @brief Point neighbourhoods in compressed rows: the input of LocalTriangulation, filled
 * by any neighbour search (PointGrid, a VTK locator, a brute-force reference).
 *
 * Row p holds the ids of p's neighbours sorted by increasing distance to p, p itself
 * excluded. The two layouts below are those of SOLT's neighbourhood modes: k nearest
 * (rows of exactly k ids) and radius (rows of up to a cap of ids).
 */
#ifndef solt_Neighborhoods_h
#define solt_Neighborhoods_h

#include "LargeAllocator.h"

#include <cstdint>

namespace solt
{
/// Point id in the SOLT core (clouds of up to 2^31 - 2 points).
using Index = std::int32_t;

/// Neighbourhoods in compressed rows: ids of point p are Ids[Offsets[p] .. Offsets[p+1]),
/// sorted by increasing distance to p, p itself excluded, at most
/// LocalTriangulation::MaxNeighbors each.
struct Neighborhoods
{
  LargeVector<std::int64_t> Offsets; // size n + 1
  LargeVector<Index> Ids;

  /// k-nearest layout: n rows of exactly k ids (Offsets[p] = p k). Ids is sized n k and
  /// left for the caller to fill (row p starts at Ids.data() + p k).
  void AllocateFixedRows(Index n, int k);

  /// Radius layout: row p is the first counts[p] ids of slots[p cap .. (p + 1) cap), the
  /// fixed-capacity rows a parallel search filled.
  void AssignFromSlots(Index n, int cap, const Index* slots, const std::uint8_t* counts);

  /// Keeps only the first min(sizes[p], row length) ids of each row p (e.g. the fan
  /// rings LocalTriangulation writes at the start of the rows), in the same order; the
  /// ids move down in place, Ids is resized to the kept count and the pages of its tail
  /// go back to the system (ReleasePages; its capacity stays). Sequential, O(n + kept).
  void CompactRows(const std::uint8_t* sizes);

  /// Frees both arrays (no row left), for a caller whose last reader of the rows is done.
  void Release();
};

/// Completes row p of a k-nearest layout that a search filled only up to `found` (< k,
/// possible with a locator that returns fewer points than asked): the remaining slots
/// repeat the last id found, or (p + 1) mod n when none was. Duplicated ids are harmless
/// to the fans. Does nothing when found >= k.
inline void PadRow(Index p, Index n, int found, int k, Index* row)
{
  for (; found < k; ++found)
  {
    row[found] = found > 0 ? row[found - 1] : static_cast<Index>((p + 1) % n);
  }
}
} // namespace solt

#endif
