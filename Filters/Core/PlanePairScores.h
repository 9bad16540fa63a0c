// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PlanePairScores.h
 * @brief The "plane pairs" feature score of FeatureDetection: from the points alone, for
 * scan-like clouds, thin sheets and chamfers narrower than the spacing, VTK-free.
 *
 * **Why a second score.** FeatureDetection's fan score (the largest angle between two
 * incident SOLT triangles) needs fans that stay on one side of a crease. Where a part is
 * thinner than a neighbourhood, fans mix both sides and the fan score flags wide bands.
 * This score only looks at point positions.
 *
 * **Score of a point p**, from its K = 20 nearest neighbours N (p included):
 *  1. *One-sided normals.* Every point gets the plane through it that most of its
 *     neighbours lie on: hypotheses through p and two of its 8 nearest (28 planes, pairs
 *     at less than 17 degrees to each other skipped), each scored by sum(max(0, 1 -
 *     (d / (0.15 h))^2)) over the K neighbours' distances d (h: the mean nearest-neighbour
 *     distance of the cloud); the best is refit by least squares to its inliers (d < 0.15
 *     h). Unlike the PCA normal this picks one side at a crease instead of their average.
 *  2. *Faces around p.* The neighbours are clustered by normal (unoriented, 20 degrees):
 *     p's own cluster first, then greedily the point of the rest agreeing with most of
 *     the rest and those agreeing with it. Clusters of 3 or more points get a
 *     least-squares plane.
 *  3. *Creases.* Each pair of those planes meets in a line L (pairs less than 10 degrees
 *     apart skipped). Each cluster's centroid, projected across L, gives the direction
 *     from L into that face: the two directions make the crease's deviation angle (180
 *     minus the angle between them: 90 at a cube edge, 0 on a flat continuation).
 *  4. *Extremality.* p is on that crease when no point of the two clusters lies more
 *     than 0.5 h beyond p along m = -(the sum of the two directions), the crease's outer
 *     bisector. A point on a face at distance s from the crease has the face points
 *     between it and the crease ahead of it (by about s cos(deviation / 2)), so only a
 *     band about one spacing wide passes; this also holds on a rounded nose, whose two
 *     fitted planes meet outside it, so a test on the distance to L would fail there.
 *  FeatureScore(p) = the largest deviation of a crease p is on (0 if none), and p's
 *  crease direction is that crease's L (used by FeatureDetection's chaining instead of
 *  the triangle test).
 *
 * Where it is worse than the fan score, hence a choice and not a replacement
 * (vtkFeatureDistanceField::DetectionMethod):
 *  - CAD mesh vertices (long slivers along the creases, a crease vertex's neighbours
 *    strung along its crease).
 *  - Smooth organic scans: every point of a convex bend is extremal along its normal, so
 *    bends tighter than about 20 spacings, where the neighbours' normals split into two
 *    groups 30 degrees apart, score as creases.
 *
 * Plane fits use Eigen's closed-form 3 x 3 eigensolver (computeDirect).
 *
 * **Neighbours.** The exact K nearest by (squared distance, id), as PointGrid's
 * FindKNearest gives them, from the class's own grid (about 2n cells): the points of a
 * cell share the candidates of the 3 x 3 x 3 cells around it; a query proven by the
 * distance to the cells outside that block (98% on a scan) ranks only the candidates
 * inside a radius holding K of them, the others scan shells of cells; badly unbalanced
 * cells go through a PointKdTree. The same neighbours, so the same scores.
 *
 * Threading: three range passes in order (FindNeighbours, ComputeNormals, ComputeScores),
 * each point writing its own slots, with the mean spacing computed sequentially between
 * the first two: deterministic for any thread count. Cost O(n K^2); memory 108 bytes per
 * point plus the grid's (about 40), and 20 more for the scores, directions and leads
 * handed to FeatureDetection.
 *
 * Design notes, measured recall and precision, variants measured and not kept:
 * docs/design/features.md; timings: docs/benchmarks.md.
 */
#ifndef solt_PlanePairScores_h
#define solt_PlanePairScores_h

#include "LargeAllocator.h"
#include "PointKdTree.h"

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace solt
{
class PlanePairScores
{
public:
  using Index = std::int32_t;
  static constexpr int K = 20;

  /// points: 3n finite doubles that must outlive this. Builds the point grid (sequential).
  PlanePairScores(const double* points, Index n);
  ~PlanePairScores();

  /// Pass 1: the K nearest neighbours of the points at positions [begin, end) of the
  /// point grid's cell order (call it over [0, n)).
  void FindNeighbours(Index begin, Index end);
  /// Between passes 1 and 2 (sequential): the mean nearest-neighbour distance.
  void FinishNeighbours();
  /// Pass 2: the one-sided normals of [begin, end).
  void ComputeNormals(Index begin, Index end);
  /// Pass 3: scores (degrees), crease directions (3 per point, 0 without a crease) and
  /// leads (how far, in mean spacings, the farthest point of the crease's two clusters
  /// lies beyond p along the outer bisector: 0 at the crease's apex, at most 0.5) of
  /// [begin, end) into the caller's arrays.
  void ComputeScores(Index begin, Index end, float* scores, float* directions, float* leads) const;

  double GetMeanSpacing() const { return this->Spacing; }
  /// Hands over the K nearest neighbours per point (by increasing distance, -1 past the
  /// end); call after the last pass.
  LargeVector<Index> TakeNeighbours() { return std::move(this->Neighbours); }

private:
  /// The grid of the neighbour search: about 2n cells over the bounding box (flat axes
  /// get one layer), points counting-sorted into them, coordinates copied in cell order.
  void BuildGrid();
  void CellCoordinates(std::int32_t cell, int c[3]) const;
  /// Lower bound of the distance from x (in cell c) to every point outside the cells
  /// within r of c (cell rounding included); *covered when those cells are the grid.
  double OutsideBound(const double* x, const int c[3], int r, bool* covered) const;
  /// The exact K nearest of point i by scanning shells of cells (the general case).
  int ShellSearch(Index i, const int c[3], Index* ids, double* d2) const;

  const double* Points;
  Index N;
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double CellSize = 1.0;
  int Dims[3] = { 1, 1, 1 };
  LargeVector<std::int32_t> CellStart; // cells + 1
  LargeVector<double> Sorted;          // 3n coordinates in cell order
  LargeVector<Index> SortedIds;
  LargeVector<std::int32_t> SortedCell; // the cell of each sorted slot
  std::unique_ptr<PointKdTree> Tree;    // badly unbalanced cells: queries through the tree
  LargeVector<Index> Neighbours; // K per point, -1 past the end
  LargeVector<float> NearestDistance;
  LargeVector<double> Normals; // 3 per point
  double Spacing = 0.0;
};
} // namespace solt

#endif
