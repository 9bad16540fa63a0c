// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PointGrid.h
 * @brief A uniform bucket grid over a point set for exact k-nearest and radius queries
 * (the neighbourhood stage of SOLT, paper section 2.1 step 1), VTK-free.
 *
 * Points are counting-sorted into a dense grid of about 2n cells over their bounding box
 * (flat boxes get a single layer), with the coordinates copied in cell order so a query
 * scans contiguous memory. A k-nearest query visits shells of cells around the query's
 * cell until the k-th distance is below the distance to the unvisited cells, so the
 * result is exact. Ties are broken by id, so results do not depend on anything but the
 * data. Queries are const and thread safe.
 *
 * When the cells are badly unbalanced (a point's cell holds, on average, more than
 * UnbalancedCellLoad points: garbage values spread over many orders of magnitude, or a
 * few points astronomically far from the rest), queries go through a k-d tree
 * (PointKdTree.h) with the same exact results, so the cost stays O(log n + k) per query
 * whatever the distribution.
 *
 * Memory: 32 bytes per point (sorted coordinates and ids) plus 4 bytes per cell (plus 16
 * per point for the tree when it is built).
 */
#ifndef solt_PointGrid_h
#define solt_PointGrid_h

#include "LargeAllocator.h"
#include "PointKdTree.h"

#include <memory>

#include <cstdint>
#include <utility>
#include <vector>

namespace solt
{
class PointGrid
{
public:
  using Index = std::int32_t;

  /// points: 3n finite doubles; they must outlive the grid. cellSize > 0 overrides the
  /// automatic cell size (about 2n cells): radius queries of a known radius are fastest
  /// with cells of about that radius.
  PointGrid(const double* points, Index n, double cellSize = 0.0);

  /// Up to k nearest points of point i (i excluded) into ids, by increasing (distance,
  /// id); squared distances into d2 when given. Returns how many were found (k unless the
  /// set has fewer than k + 1 points).
  int FindKNearest(Index i, int k, Index* ids, double* d2 = nullptr) const
  {
    return this->FindKNearest(this->Points + 3 * static_cast<std::size_t>(i), i, k, ids, d2);
  }

  /// Up to k nearest points of an arbitrary position x, point `exclude` left out (-1:
  /// none), by increasing (distance, id).
  int FindKNearest(const double* x, Index exclude, int k, Index* ids, double* d2 = nullptr) const;

  /// Points within radius r of point i (i excluded), the cap nearest by (distance, id)
  /// into ids. Returns how many; *truncated tells whether more were inside. scratch is
  /// reused storage (one per thread).
  int FindWithinRadius(Index i, double r, int cap, Index* ids, bool* truncated,
    std::vector<std::pair<double, Index>>& scratch) const;

  /// Every point within radius r of an arbitrary position x (point `exclude` left out,
  /// -1: none), appended to out as (squared distance, id) in no particular order.
  void CollectWithinRadius(
    const double* x, Index exclude, double r, std::vector<std::pair<double, Index>>& out) const;
  /// Every point within radius r of point i (i excluded) as (squared distance, id) into
  /// scratch (cleared first), in no particular order: FindWithinRadius without its sort.
  void CollectWithinRadius(Index i, double r, std::vector<std::pair<double, Index>>& scratch) const;

  double GetCellSize() const { return this->CellSize; }
  /// Whether queries go through the k-d tree (unbalanced cells).
  bool UsesTree() const { return this->Tree != nullptr; }
  /// The mean number of points in a point's own cell above which the tree is used.
  static constexpr double UnbalancedCellLoad = 2048.0;
  /// The points in cell order: ids and coordinates (for callers that want locality).
  const LargeVector<Index>& GetSortedIds() const { return this->SortedIds; }
  const LargeVector<double>& GetSortedPoints() const { return this->Sorted; }

private:
  void CellOf(const double* x, int c[3]) const;
  double RoundingMargin(const double* x) const;
  double CellGap2(const double* x, int cx, int cy, int cz, double margin) const;
  void ScanWithinRadius(const double* x, Index i, double r,
    std::vector<std::pair<double, Index>>& scratch) const;

  const double* Points;
  Index N;
  double Origin[3];
  double CellSize;
  int Dims[3];
  LargeVector<std::int32_t> CellStart; // size cells + 1
  LargeVector<double> Sorted;          // 3n coordinates in cell order
  LargeVector<Index> SortedIds;
  std::unique_ptr<PointKdTree> Tree;
};
} // namespace solt

#endif
