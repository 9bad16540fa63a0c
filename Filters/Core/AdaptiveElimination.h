// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AdaptiveElimination.h
 * @brief Weighted sample elimination (Yuksel 2015) with fixed samples and a spatially
 * varying spacing, for feature-aware blue noise (paper section 2.5, Algorithm 4),
 * VTK-free.
 *
 * Input: F fixed samples (the samples on the feature polylines), M candidates, and a
 * local spacing sigma_i for every sample and candidate. Pairs interact within sigma_ij =
 * min(sigma_i, sigma_j) (symmetric, so neighbour lists found by radius sigma_i queries
 * agree both ways).
 * The neighbour lists hold the pairs closer than `listFactor` x sigma_ij (default 1: every
 * pair that interacts), with their relative distance d / sigma_ij.
 * 1. Exclusion: a candidate closer than `exclusion` x sigma_ij to a fixed sample goes.
 * 2. Distance passes (on by default, SetDistancePasses): the varying-radius form of
 *    SampleElimination's count mode. A pass at alpha keeps a min-degree greedy maximal
 *    independent set of the graph "d_ij < alpha sigma_ij" (the fixed samples kept from
 *    the start), in synchronous rounds; alpha is searched (first guess 0.99 x
 *    SampleElimination::ExpectedRelativeDistance of the candidates per target point,
 *    then CountRadiusSearch's secant steps, alpha <= listFactor) for a pass that keeps
 *    between the target and 7% more, then again among those candidates for 1% more.
 * 3. Weighted elimination of what is left down to exactly `target` candidates
 *    (WeightedElimination.h with pair radius sigma_ij, Yuksel's clamp scaled alike, the
 *    fixed samples weighing but never removed; rounds of local maxima, then the heap).
 *    Elimination equalises the sigma-scaled density, so the density follows 1 / sigma^2.
 *    Without the passes (or when no pass keeps the target) it removes the whole surplus.
 *
 * `BuildNeighbors` is a range function over candidates (parallel, per-candidate slots);
 * the passes' and `Eliminate`'s rounds run through the ParallelFor, the heap tail is
 * sequential. Memory: 8 bytes per neighbour pair (about 8-10 per candidate at 4
 * candidates per output point and the list factor ListFactorFor gives, 14 at 1) plus 12
 * per candidate, and about 14 per candidate during a pass; the lists of one
 * BuildNeighbors range are contiguous in one block (in cell order), which the rounds
 * sweep in place. The points are copied into cells of the largest sigma (44 bytes per
 * point, 4 per cell) for the queries.
 * The result depends only on the inputs, not on threads.
 *
 * Design notes and measurements: docs/design/resampling.md ("Feature-aware blue noise").
 */
#ifndef solt_AdaptiveElimination_h
#define solt_AdaptiveElimination_h

#include "LargeAllocator.h"
#include "PointGrid.h"
#include "SampleElimination.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace solt
{
class AdaptiveElimination
{
public:
  using Index = std::int32_t;

  /// points: 3 (F + M) doubles, the F fixed samples first; sigma: F + M spacings > 0.
  /// Both must outlive this.
  /// parallelFor: as SampleElimination's (empty: sequential). listFactor: the lists hold
  /// the pairs closer than listFactor x sigma_ij, clamped to [0.5, 1] (default 1); it
  /// must be at least the exclusion Eliminate is given.
  AdaptiveElimination(const double* points, Index numFixed, Index numCandidates, const double* sigma,
    SampleElimination::ParallelFor parallelFor = {}, double listFactor = 1.0);
  ~AdaptiveElimination();

  /// The list factor for f candidates per target point and a given exclusion: 10% beyond
  /// the distance (in sigma) the passes are expected to reach, as SampleElimination's
  /// ListRadiusForCount, at least the exclusion and at most 1 (0.784 at f = 4).
  static double ListFactorFor(double factor, double exclusion);

  /// The distance passes before the weighted elimination (default on); off, the weighted
  /// elimination removes the whole surplus (Yuksel's algorithm as such).
  void SetDistancePasses(bool on) { this->Passes = on; }

  /// Neighbour lists of the candidates [begin, end) of the internal (cell) order; call it
  /// over [0, number of candidates).
  void BuildNeighbors(Index begin, Index end);

  /// Keeps exactly min(target, candidates left after the exclusion) candidates; returns
  /// their ids (0-based among candidates) in increasing order.
  /// Empty when the progress callback (called between passes and rounds with a share in
  /// [0, 1] that never decreases) returns false. Call it once.
  std::vector<Index> Eliminate(Index target, double exclusion);
  void SetProgress(std::function<bool(double)> progress) { this->Progress = std::move(progress); }

  /// After Eliminate: the alpha of the distance pass whose set the weighted elimination
  /// reduced (no two kept candidates, and no kept candidate and fixed sample, are closer
  /// than alpha sigma_ij, up to float rounding of the relative distances), 0 when no pass
  /// ran or none kept the target.
  double GetPassDistance() const { return this->PassDistance; }

  /// After Eliminate: the smallest distance between two of the samples left (the fixed
  /// ones and the kept candidates), exact (the double distance of their coordinates, as a
  /// search of the result would find it), or -1 when the lists cannot prove it. A pair
  /// that involves a candidate and is not listed is at least listFactor x min sigma apart,
  /// so the smallest listed distance below that is the smallest of those pairs; the fixed
  /// samples' own smallest distance comes from a grid of them alone.
  double MinimumDistance() const;

private:
  const double* Points;
  Index F;
  Index M;
  const double* Sigma;
  SampleElimination::ParallelFor For;
  std::function<bool(double)> Progress;
  double ListFactor = 1.0;
  bool Passes = true;
  double PassDistance = 0.0;
  // The passes' search for alpha (step 2), on the candidates flagged in `alive`, which
  // receives the chosen pass's set. False: aborted.
  bool DistancePasses(Index target, LargeVector<std::uint8_t>& alive);
  // The points counting-sorted into cells of the largest sigma (PointGrid's cells and
  // order), with coordinates, sigma and list id in that order, so a query reads them in
  // sequence; the PointGrid itself only when its cells are unbalanced (k-d tree queries).
  struct Cells;
  std::unique_ptr<Cells> Sorted;
  std::unique_ptr<PointGrid> Grid;
  void BuildFromCells(Index begin, Index end, LargeVector<std::pair<Index, float>>& block);
  void BuildFromGrid(Index begin, Index end, LargeVector<std::pair<Index, float>>& block);
  // Candidates are processed in the grid's cell order (memory locality: they arrive in
  // random order): local id l <-> candidate Order[l], Rank[c] = l.
  LargeVector<Index> Order, Rank;
  // Per local candidate l: ListSize[l] pairs (neighbour, d / sigma_ij) at List[l], by
  // increasing neighbour, the neighbour as a fixed id (< F) or F + local id. The pairs of one
  // BuildNeighbors range are contiguous in a block of their own (no list is copied).
  using Pair = std::pair<Index, float>;
  LargeVector<const Pair*> List;
  LargeVector<std::int32_t> ListSize;
  std::vector<LargeVector<Pair>> Blocks;
  std::mutex BlocksMutex;
  double SmallestSigma = 0.0;
  LargeVector<std::uint8_t> Left; // Eliminate's result per local candidate
};
} // namespace solt

#endif
