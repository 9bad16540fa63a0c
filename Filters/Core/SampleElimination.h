// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SampleElimination.h
 * @brief Blue-noise subsets of a dense candidate set by weighted sample elimination
 * (Yuksel 2015, "Sample Elimination for Generating Poisson Disk Sample Sets"), VTK-free.
 *
 * Why elimination rather than Bridson dart throwing (paper Algorithm 3): it reaches an
 * exact target count (no radius search loop), it works directly on 3D surface samples
 * with Euclidean distances, its elimination order adapts to any candidate density (so
 * overlapping SOLT fans, which only change the candidate density, do not change the
 * output density), and the result is deterministic for a given candidate set.
 *
 * Count mode (`EliminateToCountMaxMin`, used by the resampler): distance elimination at
 * the largest distance that still keeps the target, then weighted elimination of the
 * surplus (this raises the relative radius from ~0.62 for plain weighted elimination to
 * ~0.75 on a sphere). Plain weighted elimination (`EliminateToCount`): with A the surface area, N the target and M the
 * candidate count, r_max = sqrt(A / (2 sqrt 3 N)) (2D hexagonal packing radius); each
 * candidate's weight is sum_j (1 - d_ij / (2 r_max))^8 over neighbours within 2 r_max,
 * with d_ij clamped below at r_min = r_max (1 - (N / M)^1.5) 0.65. The heaviest candidate
 * is removed and its neighbours' weights lowered until exactly N remain.
 *
 * Distance mode (`EliminateToDistance`): a candidate's key is (number of neighbours
 * strictly closer than d, sum of (1 - d_ij / d)^8); the heaviest is removed while any
 * candidate has a neighbour closer than d. The result never violates the minimum distance
 * (exact integer test), and is maximal up to the candidate density.
 *
 * Tried and dropped: a candidate-swap refinement after the count search (each kept sample
 * moving to the unkept candidate near it with the largest clearance, a candidate-restricted
 * farthest-point optimisation) changed nothing measurable (bunny SOLT, 20k points:
 * uniformity 90.7% vs 90.8%, relative radius 0.68 either way); more candidates do help
 * (sphere: factor 4 -> 90.8% / 0.68, factor 10 -> 92.5% / 0.73) at linear cost. Also
 * dropped: farthest-point insertion among the candidates, seeded by the greedy Poisson disc
 * at the neighbour radius (bunny SOLT, 20k points: factor 4 86.0% / 0.61, factor 10
 * 89.4% / 0.67, against 90.6% / 0.68 and 92.4% / 0.73 for the scheme below).
 *
 * Candidates are renumbered along a Morton curve of radius-sized cells (locality), and
 * neighbour lists are sorted by distance, so a pass at distance d reads only the prefix
 * closer than d, deciding by the stored float distance except within 1e-5 d of d, where the
 * exact double test decides. Torus, 800k candidates for 200k points, one thread: the count
 * search went from 1.36 s (3 passes from 0.75 hex, full lists, coordinates re-read) to
 * 0.54 s (one pass).
 *
 * The neighbour lists are built by range functions (parallel); the elimination itself is
 * sequential (a bucket queue by conflict count for distance elimination, an indexed heap
 * for weighted elimination) with ties broken by index. Memory: ~4 bytes per neighbour
 * (about 15 per candidate at the default 4 candidates per output point) + 24 per candidate.
 */
#ifndef solt_SampleElimination_h
#define solt_SampleElimination_h

#include "LargeAllocator.h"
#include "PointGrid.h"
#include "SOLTCoreExport.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace solt
{
class SOLT_CORE_EXPORT SampleElimination
{
public:
  using Index = std::int32_t;

  /// candidates: 3m doubles (must outlive this). radius: the neighbour radius (2 r_max in
  /// count mode, d in distance mode; see RadiusForCount).
  SampleElimination(const double* candidates, Index m, double radius);
  ~SampleElimination();

  /// 2 r_max for a target of n points on area a.
  static double RadiusForCount(double area, std::int64_t n);

  ///@{
  /// Neighbour lists: CountNeighbors over all candidates, PrepareNeighbors, then
  /// FillNeighbors over all candidates.
  void CountNeighbors(Index begin, Index end);
  void PrepareNeighbors();
  void FillNeighbors(Index begin, Index end);
  ///@}

  /// Keeps exactly `target` of the candidates flagged in `active` (all when null) by
  /// weighted elimination with 2 r_max = twoRMax (<= the neighbour radius); returns their
  /// ids in increasing order.
  std::vector<Index> EliminateToCount(
    Index target, double twoRMax, const std::vector<std::uint8_t>* active = nullptr) const;
  /// Keeps a subset without pairs closer than d (<= the neighbour radius).
  std::vector<Index> EliminateToDistance(double d) const;
  /// Exactly `target` points with the largest minimum distance this finds: the distance d
  /// is searched for the largest d whose distance elimination keeps at least target
  /// points (first guess from the candidate factor f = m / target, hex (0.761 - 0.32 / f)
  /// less 0.7%, which measured within 2% of the target in one pass on a sphere, a torus,
  /// the bunny and the dragon; else secant steps on count ~ d^slope), then the surplus
  /// (at most 2%) is removed by weighted elimination. Falls back to plain weighted
  /// elimination when no d keeps enough. *achieved receives d (0 on fallback).
  std::vector<Index> EliminateToCountMaxMin(Index target, double area, double* achieved) const;

private:
  // Internally candidates are renumbered in grid-cell order (memory locality: the
  // candidates arrive in random order); the public methods map ids back.
  std::vector<Index> CountLocal(Index target, double twoRMax, const std::vector<std::uint8_t>* active) const;
  std::vector<Index> DistanceLocal(double d) const;
  std::vector<Index> ToInput(std::vector<Index> local) const;

  LargeVector<double> Local; // candidates in cell order
  LargeVector<Index> Order;  // local id -> input id
  const double* Candidates;  // = Local
  Index M;
  double Radius;
  std::unique_ptr<PointGrid> Grid;
  LargeVector<std::int64_t> Offsets;
  LargeVector<Index> Neighbors;
  LargeVector<float> Distances;
};
} // namespace solt

#endif
