// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DistributedAdaptive.h
 * @brief AdaptiveElimination (fixed samples, a spatially varying spacing) over the ranks
 * of a Communicator, VTK-free.
 *
 * The points are the ranks' fixed samples (feature samples) and candidates, with a halo
 * (DistributedSampling.h) whose list radius is at least the largest spacing sigma of all
 * ranks, so that every pair within sigma_ij = min(sigma_i, sigma_j) is in the lists, on
 * both sides of a border. As AdaptiveElimination: (1) a candidate closer than
 * `exclusion` x sigma_ij to a fixed sample goes; (2) distance passes at alpha (conflict
 * d_ij < alpha sigma_ij, DistributedDistanceElimination's rounds, ties to the smaller
 * global id, the fixed samples kept from the start), alpha searched over the count of all
 * ranks to keep between the target and 7% more, then 1% more among those; (3) Yuksel's
 * weights with pair radius sigma_ij and the clamp ClampOfPairRadius(target / candidates
 * left) x sigma_ij, the fixed samples weighing but never removed; the surplus goes in
 * synchronous rounds: among the
 * live candidates heavier than every live candidate within sigma_ij (ties to the larger
 * global id), the heaviest of all ranks (at most a quarter of the surplus left, a global
 * selection) are removed together and the weights recomputed, until exactly `target`
 * candidates are left over all ranks. One process removes the tail one at a time through
 * a heap: the rounds remove the same kind of candidate, not always the same ones.
 *
 * Collective; returns false when the transport failed or the run was aborted (on any
 * rank: every rank leaves together).
 */
#ifndef solt_DistributedAdaptive_h
#define solt_DistributedAdaptive_h

#include "DistributedSampling.h"

#include <cstdint>
#include <vector>

namespace solt
{
/// sigma, fixed: one per halo point of `points` (ghosts' = their owners'). alive
/// (resized to the halo): 1 for the candidates kept (0 for the fixed samples); ghosts'
/// entries are their owners'. *kept: the candidates kept over all ranks.
bool DistributedAdaptiveElimination(Communicator& communicator, const SampleHalo& points,
  const std::vector<double>& sigma, const std::vector<std::uint8_t>& fixed, std::int64_t target,
  double exclusion, std::vector<std::uint8_t>& alive, std::int64_t* kept,
  const Execution& execution = Execution());
} // namespace solt

#endif
