// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AdaptiveElimination.h
 * @brief Weighted sample elimination (Yuksel 2015) with fixed samples and a spatially
 * varying spacing, for feature-aware blue noise (paper section 2.5, Algorithm 4),
 * VTK-free.
 *
 * Input: F fixed samples (the samples on the feature polylines), M candidates, and a
 * local spacing sigma_i for every sample and candidate (the hexagonal-packing spacing of
 * the local target density; sigma = 2 r_max of Yuksel's formulation). Pairs interact
 * within sigma_ij = min(sigma_i, sigma_j) (symmetric, so neighbour lists are found by
 * radius sigma_i queries and agree both ways).
 *
 * 1. Exclusion: a candidate closer than `exclusion` x sigma_ij to a fixed sample is
 *    removed first (the fixed samples' own Poisson disks).
 * 2. Weighted elimination of the rest down to exactly `target` candidates: candidate i
 *    weighs sum_j (1 - dhat_ij / sigma_ij)^8 over the remaining candidates and the fixed
 *    samples j within sigma_ij, dhat_ij = max(d_ij, 0.65 (1 - (target / M)^1.5) sigma_ij / 2)
 *    (Yuksel's r_min clamp); heavy candidates are removed and their neighbours lightened.
 *    Fixed samples weigh on candidates but are never removed, so the result respects
 *    them and the density follows 1 / sigma^2 (elimination equalises sigma-scaled density:
 *    a uniform sigma gives the plain blue noise of SampleElimination's weighted mode).
 *
 * The removal order: Yuksel removes the heaviest candidate one at a time, which on a heap
 * of millions of candidates is all cache misses (1M points on the fandisk, 3.5M
 * candidates: 15 s of a 25 s elimination). Here the bulk goes in synchronous rounds:
 * every live candidate heavier than all its live neighbours (a local maximum of (weight,
 * index); two neighbours cannot both be) is removed at once, and the others' weights
 * then lose the removed neighbours' terms, each summed in its list's order. Removing a
 * local maximum is what the sequential order would do to that neighbourhood. Once a
 * round's maxima reach a quarter of the surplus left, the tail is removed one at a
 * time, heaviest first, on an indexed heap (`IndexedHeap.h`): ending in rounds left
 * close pairs (fandisk, 6,000 points: smallest / mean nearest-neighbour distance of the
 * half farthest from the features 0.17, against 0.64 sequentially; with the heap tail
 * 0.63, uniformity 67.8% against 67.7%; 50,000 points: 0.52 and 84.1% against 0.48 and
 * 83.0%; `Testing/Benchmarks/feature_quality.py`). Every step reads only what the
 * previous one wrote: the result depends only on the inputs, not on threads.
 *
 * Tried and dropped (session 4): building the lists with SampleElimination's sparse
 * Morton cells at the largest sigma, then keeping the pairs within sigma_ij in compressed
 * rows: the same result and time (fandisk, 1M points, 2 threads: elimination 9.1 s
 * either way; 0.3 s instead of 1.15 s to sort the points into cells, but 1.25 s to filter
 * lists twice as long), 26% more peak memory (2.33 GB against 1.85 GB).
 *
 * `BuildNeighbors` is a range function over candidates (parallel, per-candidate slots);
 * `Eliminate`'s rounds run through the ParallelFor, the tail is sequential. Memory: 12
 * bytes per neighbour pair (about 10-15 per candidate at 4 candidates per output point).
 */
#ifndef solt_AdaptiveElimination_h
#define solt_AdaptiveElimination_h

#include "PointGrid.h"
#include "SampleElimination.h"
#include "SOLTCoreExport.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace solt
{
class SOLT_CORE_EXPORT AdaptiveElimination
{
public:
  using Index = std::int32_t;

  /// points: 3 (F + M) doubles, the F fixed samples first; sigma: F + M spacings > 0.
  /// Both must outlive this.
  /// parallelFor: as SampleElimination's (empty: sequential).
  AdaptiveElimination(const double* points, Index numFixed, Index numCandidates, const double* sigma,
    SampleElimination::ParallelFor parallelFor = {});
  ~AdaptiveElimination();

  /// Neighbour lists of the candidates [begin, end) of the internal (cell) order; call it
  /// over [0, number of candidates).
  void BuildNeighbors(Index begin, Index end);

  /// Keeps exactly min(target, candidates left after the exclusion) candidates; returns
  /// their ids (0-based among candidates) in increasing order.
  /// Empty when the progress callback (called between rounds with the share of the
  /// surplus removed) returns false.
  std::vector<Index> Eliminate(Index target, double exclusion) const;
  void SetProgress(std::function<bool(double)> progress) { this->Progress = std::move(progress); }

private:
  const double* Points;
  Index F;
  Index M;
  const double* Sigma;
  SampleElimination::ParallelFor For;
  std::function<bool(double)> Progress;
  std::unique_ptr<PointGrid> Grid;
  // Candidates are processed in the grid's cell order (memory locality: they arrive in
  // random order): local id l <-> candidate Order[l], Rank[c] = l.
  std::vector<Index> Order, Rank;
  std::vector<double> LocalSigma; // sigma of local candidate l
  // Per local candidate: (neighbour, d), the neighbour as a fixed id (< F) or F + local id.
  std::vector<std::vector<std::pair<Index, float>>> Neighbors;
};
} // namespace solt

#endif
