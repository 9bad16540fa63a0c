// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PointKdTree.h
 * @brief A static k-d tree over a point set for exact k-nearest and radius queries whose
 * cost does not depend on how the points are spread, VTK-free.
 *
 * PointGrid answers through this tree when its uniform cells are badly unbalanced (a
 * cloud of garbage values from 1e-38 to 1e38, a few points astronomically far from the
 * rest): the grid's shell search degenerates to a scan of nearly all points per query,
 * the tree stays O(log n + k). Median splits on the widest axis, leaves of at most 8
 * points (a leaf of identical points may be larger: it is kept in id order and a query
 * reads only its first k + 1); the results (ids by increasing (squared distance, id))
 * are the grid's exactly.
 * Build O(n log n), 16 bytes per point; queries const and thread safe.
 */
#ifndef solt_PointKdTree_h
#define solt_PointKdTree_h

#include <cstdint>
#include <utility>
#include <vector>

namespace solt
{
class PointKdTree
{
public:
  using Index = std::int32_t;

  /// points: 3n finite doubles that outlive the tree.
  PointKdTree(const double* points, Index n);

  /// Up to k (<= 128) nearest points of x, `exclude` left out (-1: none), by increasing
  /// (squared distance, id) into ids and d2. Returns how many.
  int FindKNearest(const double* x, Index exclude, int k, Index* ids, double* d2) const;

  /// Every point within squared distance r2 of x (`exclude` left out), unsorted, appended
  /// to out as (squared distance, id).
  void FindWithinRadius(const double* x, Index exclude, double r2,
    std::vector<std::pair<double, Index>>& out) const;

private:
  struct Node
  {
    double Lo[3], Hi[3]; // bounding box of the node's points
    Index Begin, End;    // the node's points: Order[Begin, End)
    Index MinId;         // the smallest id among them (ties at the k-th distance)
    Index Left = -1, Right = -1;
    bool Coincident = false; // a leaf of identical points, in increasing id order
  };
  Index Build(Index begin, Index end, int depth);
  const double* Points;
  std::vector<Index> Order;
  std::vector<Node> Nodes;
};
} // namespace solt

#endif
