// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SampleElimination.h
 * @brief Blue-noise subsets of a dense candidate set: greedy distance elimination at the
 * largest distance that keeps the target, then weighted sample elimination of the surplus
 * (Yuksel 2015, "Sample Elimination for Generating Poisson Disk Sample Sets"), VTK-free.
 *
 * Count mode (`EliminateToCountMaxMin`): distance passes over all candidates until one
 * keeps between the target and 7% more (first guess hex x 0.99 x ExpectedRelativeDistance
 * of the candidate factor), then, on the kept candidates only (a sub-problem with this
 * object's lists restricted to them), the rest of the distance search and the weighted
 * elimination of the last surplus (WeightedElimination.h, uniform pair radius 2 r_max,
 * r_max = sqrt(A / (2 sqrt 3 N)), heap order).
 *
 * Distance elimination (`EliminateToDistance`, and the count search's passes): a
 * min-degree greedy independent set of the "closer than d" graph, in synchronous rounds.
 * In a round, every undecided candidate that goes before all its undecided conflicting
 * neighbours in the order "fewer undecided conflicts, then smaller closeness weight
 * sum (1 - d_ij / d)^8 (fixed at the start), then smaller index" is kept, its undecided
 * conflicting neighbours are removed, and the others' conflict counts drop. The kept set
 * has no pair closer than d (exact double test near d) and is maximal among the
 * candidates.
 *
 * Neighbour search: candidates are renumbered along a Morton curve of cells two list radii
 * wide; occupied cells are found by Morton code in an open-addressing table. Lists hold
 * every candidate within the list radius, sorted by distance, so a pass at distance d
 * reads only the prefix closer than d. Memory: 8 bytes per neighbour (about 9 per
 * candidate at the resampler's 4 candidates per point) + about 70 per candidate.
 * Every step reads only what the previous one wrote and ties are broken by index: the
 * result does not depend on threads.
 *
 * Design notes, the variants measured and dropped: docs/design/resampling.md.
 */
#ifndef solt_SampleElimination_h
#define solt_SampleElimination_h

#include "LargeAllocator.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace solt
{
class SampleElimination
{
public:
  using Index = std::int32_t;

  /// parallelFor(n, f) must call f(begin, end) over disjoint ranges covering [0, n), in
  /// any order and on any threads (the filter passes vtkSMPTools::For); empty: sequential.
  using ParallelFor = std::function<void(Index, const std::function<void(Index, Index)>&)>;
  /// parallelFor itself, or one call f(0, n) on the calling thread when it is empty.
  static ParallelFor OrSequential(ParallelFor parallelFor);

  /// candidates: 3m doubles (copied). radius: the neighbour-list radius: the largest
  /// distance any pass may use (d in distance mode; in count mode ListRadiusForCount).
  SampleElimination(const double* candidates, Index m, double radius, ParallelFor parallelFor = {});
  ~SampleElimination();

  /// The distance / hexagonal spacing at which the distance elimination keeps the target
  /// from f candidates per target point, measured: 0.800 - 0.348 / f (bunny SOLT: 0.713 at
  /// f = 4, 0.755 at 8, 0.766 at 10, 0.790 at 20; the dragon's is ~2% higher).
  static double ExpectedRelativeDistance(double factor);
  /// The count mode's list radius: 10% beyond that distance (at most the spacing).
  static double ListRadiusForCount(double area, std::int64_t n, double factor);
  /// 2 r_max for a target of n points on area a.
  static double RadiusForCount(double area, std::int64_t n);

  ///@{
  /// Neighbour lists (all candidates within the list radius, by increasing distance),
  /// built in one pass: CollectNeighbors over ranges covering all candidates, each once,
  /// on any threads (a caller may batch them for progress); or BuildNeighbors, which
  /// does that through the ParallelFor.
  void CollectNeighbors(Index begin, Index end);
  void BuildNeighbors();
  ///@}

  /// Keeps exactly `target` of the candidates flagged in `active` (all when null) by
  /// weighted elimination with 2 r_max = twoRMax (neighbours beyond the list radius are
  /// not seen); returns their ids in increasing order.
  std::vector<Index> EliminateToCount(
    Index target, double twoRMax, const std::vector<std::uint8_t>* active = nullptr) const;
  /// progress(f) is called between passes and rounds of the eliminations (f in [0, 1],
  /// the share of the current pass's candidates decided) on the calling thread; when it
  /// returns false the elimination stops and returns an empty set (abort).
  void SetProgress(std::function<bool(double)> progress) { this->Progress = std::move(progress); }

  /// The smallest distance between two of `kept` (input ids, as returned above), exact,
  /// when two of them are within the list radius; -1 otherwise.
  double MinimumDistance(const std::vector<Index>& kept) const;
  /// Keeps a subset without pairs closer than d (<= the neighbour radius).
  std::vector<Index> EliminateToDistance(double d) const;
  /// Exactly `target` points with the largest minimum distance this finds: the distance d
  /// is searched for the largest d whose distance elimination keeps at least target
  /// points (first guess from the candidate factor f = m / target, hex (0.761 - 0.32 / f)
  /// less 0.7%, which measured within 2% of the target in one pass on a sphere, a torus,
  /// the bunny and the dragon; else secant steps on count ~ d^slope), then the surplus
  /// (at most 2%) is removed by weighted elimination at 2 r_max = RadiusForCount (on a
  /// sub-problem of the kept candidates with lists of that radius). d never exceeds the
  /// list radius. Falls back to plain weighted elimination (2 r_max clamped to the list
  /// radius) when no d keeps enough. *achieved receives d (0 on fallback).
  std::vector<Index> EliminateToCountMaxMin(Index target, double area, double* achieved) const;

private:
  // The candidates `subset` (increasing local ids of parent) with parent's lists
  // restricted to them (no neighbour search, no cells: CollectNeighbors is not for it).
  SampleElimination(const SampleElimination& parent, const std::vector<Index>& subset);

  // Internally candidates are renumbered in grid-cell order (memory locality: the
  // candidates arrive in random order); the public methods map ids back.
  std::vector<Index> CountLocal(Index target, double twoRMax, const std::vector<std::uint8_t>* active) const;
  std::vector<Index> DistanceLocal(double d) const;
  std::vector<Index> SearchDistance(Index target, double d, double tolerance, int passes, double* found) const;
  std::vector<Index> ToInput(std::vector<Index> local) const;

  struct Block
  {
    LargeVector<Index> Neighbors;
    LargeVector<float> Distances;
  };
  void AdoptBlock(Index begin, Index end, Block&& block);
  bool Continue(double f) const { return !this->Progress || this->Progress(f); }
  ParallelFor For;
  std::function<bool(double)> Progress;
  std::vector<Block> Blocks; // CollectNeighbors' output: the lists' storage
  std::mutex BlocksMutex;
  LargeVector<double> Local; // candidates in cell order
  LargeVector<Index> Order;  // local id -> input id
  const double* Candidates;  // = Local
  Index M;
  double Radius;
  // Sparse grid of cells of twice the list radius, in Morton order: candidates [CellStart[c],
  // CellStart[c + 1]) are in cell c (integer coordinates CellXYZ); occupied cells are
  // found by Morton code in an open-addressing table (dense grids over a surface's box
  // need far too many cells at small radii).
  // Blocks of 8^3 cells (the code's low 9 bits) take consecutive slots from a scrambled
  // start: a cell's 27 neighbours fall in a few cached windows of the table.
  std::size_t Hash(std::uint64_t code) const
  {
    const std::uint64_t start = ((code >> 9) * 0x9E3779B97F4A7C15ULL) >> (64 - this->HashBits);
    return static_cast<std::size_t>((start + (code & 511)) & ((std::uint64_t(1) << this->HashBits) - 1));
  }
  Index FindCell(std::uint64_t code) const
  {
    std::size_t h = this->Hash(code);
    const std::size_t mask = (std::size_t(1) << this->HashBits) - 1;
    while (this->HashCell[h] >= 0)
    {
      if (this->HashCode[h] == code)
      {
        return this->HashCell[h];
      }
      h = (h + 1) & mask;
    }
    return -1;
  }
  LargeVector<Index> CellStart;
  LargeVector<std::int32_t> CellXYZ;
  LargeVector<Index> CellOf;
  LargeVector<std::uint64_t> HashCode;
  LargeVector<Index> HashCell;
  int HashBits = 4;
  double Lo[3] = { 0.0, 0.0, 0.0 }; // cell (0, 0, 0)'s corner
  double Inv = 1.0;                  // 1 / cell size
  // Candidate i's list: ListSize[i] ids and float distances, stored in a Block.
  LargeVector<const Index*> ListIds;
  LargeVector<const float*> ListDistances;
  LargeVector<std::int32_t> ListSize;
};
} // namespace solt

#endif
