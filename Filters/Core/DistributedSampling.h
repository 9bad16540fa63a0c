// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DistributedSampling.h
 * @brief Sample elimination over the ranks of a Communicator: candidates (or samples)
 * owned by the ranks, a halo of the other ranks' ones within a radius, and eliminations
 * whose every decision reads the current state of the neighbours on all ranks, so that no
 * pair of kept points across a piece border is closer than the distance. VTK-free.
 *
 * **Halo** (`BuildSampleHalo`): each rank's points get global ids (the ranks'
 * points in rank order), then DistributedPoints' GatherHalo (one ring, fixed radius)
 * brings every point of the other ranks within the radius of an owned point. A
 * GhostExchange tells every owner which of its points each rank holds as ghosts; a
 * Refresh then overwrites the ghosts' entries of a per-point array with their owners'.
 *
 * **Distance elimination** (`DistributedDistanceElimination`): the min-degree greedy of
 * SampleElimination.h in synchronous rounds: an undecided point is kept when it goes
 * before every undecided point closer than d (fewer undecided conflicts, then smaller
 * closeness weight sum (1 - d_ij / d)^8, then smaller global id), and the undecided points
 * closer than d to a point kept in the round are removed. Every rule reads the ghosts'
 * states, refreshed after each step (three refreshes and one reduction per round), so
 * the kept set is the one the same rounds give on all points in one process: no pair
 * closer than d, maximal, whatever the split.
 *
 * **Count** (`DistributedCountElimination`): SampleElimination's search for the largest
 * distance whose elimination keeps at least the target (first guess from the candidate
 * factor, secant steps on the global count; then again among the kept points, within 1%),
 * then the surplus is removed by weighted elimination in rounds: among the kept points
 * whose Yuksel weight (neighbours within the list radius, pair radius 2 r_max) is the
 * largest among their kept neighbours', the heaviest of all ranks (at most a quarter of
 * the surplus left, a global selection) are removed together, until the count is exact. One process removes the surplus one at
 * a time through a heap; the rounds remove the same kind of point, not the same points.
 *
 * Every function is collective and returns false when the transport failed.
 */
#ifndef solt_DistributedSampling_h
#define solt_DistributedSampling_h

#include "Communicator.h"
#include "DistributedPoints.h"
#include "Execution.h"

#include <cstdint>
#include <vector>

namespace solt
{
/// Which owned points each rank holds as ghosts, and where a rank's ghosts came from.
class GhostExchange
{
public:
  /// Collective.
  bool Build(Communicator& communicator, const HaloCloud& halo);

  /// values: `width` T per halo point; every ghost's entries get its owner's. Collective.
  template <typename T>
  bool Refresh(Communicator& communicator, T* values, int width = 1) const
  {
    const int size = communicator.GetSize();
    std::vector<Bytes> send(size), received;
    for (int r = 0; r < size; ++r)
    {
      for (std::int64_t h : this->SendIndex[r])
      {
        AppendBytes(send[r], values + width * h, static_cast<std::size_t>(width));
      }
    }
    if (!communicator.Exchange(send, received))
    {
      return false;
    }
    for (int r = 0; r < size; ++r)
    {
      if (r == communicator.GetRank())
      {
        continue;
      }
      ByteReader reader(received[r]);
      for (std::int64_t h : this->ReceiveIndex[r])
      {
        reader.Read(values + width * h, static_cast<std::size_t>(width));
      }
    }
    return true;
  }

private:
  std::vector<std::vector<std::int64_t>> SendIndex;    ///< per rank: owned halo indices
  std::vector<std::vector<std::int64_t>> ReceiveIndex; ///< per rank: its ghosts here
};

/// One rank's points with their halo, and the neighbour lists of the owned ones.
struct SampleHalo
{
  HaloCloud Halo;
  GhostExchange Ghosts;
  std::vector<std::int64_t> OwnedIndex; ///< owned point i (input order) -> halo index
  double Radius = 0.0;
  /// Owned halo point h's neighbours within Radius (others: none), by (distance, id):
  /// [ListStart[h], ListStart[h + 1]) in ListIds (halo indices) and ListDistance2.
  std::vector<std::int64_t> ListStart;
  std::vector<std::int64_t> ListIds;
  std::vector<double> ListDistance2;
  std::int64_t GlobalCount = 0;

  std::int64_t GetNumberOfPoints() const { return this->Halo.GetNumberOfPoints(); }
  bool IsOwned(std::int64_t h) const { return this->Halo.Ring[h] == 0; }
};

/// xyz: this rank's n points (3n doubles, one frame on all ranks). Lists are built when
/// `lists` is on. Collective.
bool BuildSampleHalo(Communicator& communicator, const double* xyz, std::int64_t n,
  double radius, bool lists, SampleHalo& points, const Execution& execution = Execution());

/// kept (resized to the halo's points): 1 for the points kept by the distance
/// elimination at d (<= points.Radius) among those `active` flags (null: all; ghosts'
/// flags must be their owners'); ghosts' flags are their owners'. *globalKept: the count
/// over all ranks. Collective.
bool DistributedDistanceElimination(Communicator& communicator, const SampleHalo& points,
  double d, const std::vector<std::uint8_t>* active, std::vector<std::uint8_t>& kept,
  std::int64_t* globalKept, const Execution& execution = Execution());

/// Exactly min(target, all points) points over all ranks (see the file description); area:
/// the surface's (global) area; points.Radius: SampleElimination::ListRadiusForCount.
/// *achieved: the distance of the last elimination kept (0 when none kept the target).
bool DistributedCountElimination(Communicator& communicator, const SampleHalo& points,
  std::int64_t target, double area, std::vector<std::uint8_t>& kept, double* achieved,
  const Execution& execution = Execution());

/// Keeps of this rank's `peaks` (indices into weight and globalRank) those among the `cap`
/// heaviest peaks of all ranks (by weight, then by global rank; cap >= 1 and at most the
/// ranks' total). Collective: every rank calls it with the same cap.
bool KeepHeaviestPeaks(Communicator& communicator, const double* weight,
  const std::int64_t* globalRank, std::int64_t cap, std::vector<std::int64_t>& peaks);

/// The smallest distance between two of the points of all ranks (xyz: this rank's n, in
/// one frame on all ranks); HUGE_VAL for fewer than two. Collective.
bool DistributedSmallestDistance(Communicator& communicator, const double* xyz, std::int64_t n,
  double guess, double* smallest);

/// The integer shares of `total` proportional to the ranks' `weights` (largest remainders,
/// ties to the lower rank): they sum to total exactly when some weight is positive.
std::vector<std::int64_t> SplitByWeight(std::int64_t total, const std::vector<double>& weights);
} // namespace solt

#endif
