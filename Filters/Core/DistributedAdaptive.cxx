// SPDX-License-Identifier: BSD-3-Clause
#include "DistributedAdaptive.h"

#include "WeightedElimination.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace solt
{
namespace
{
struct AdaptiveRounds
{
  Communicator& Comm;
  const SampleHalo& P;
  const std::vector<double>& Sigma;
  const std::vector<std::uint8_t>& Fixed;
  std::vector<std::uint8_t>& Alive;
  double Clamp = 0.0;
  std::vector<double> Weight;

  bool Candidate(std::int64_t h) const { return !this->Fixed[h]; }

  double Pair(std::int64_t a, std::int64_t j) const
  {
    return std::min(this->Sigma[a], this->Sigma[j]);
  }

  // Heavier first, ties to the larger global id.
  bool Heavier(std::int64_t a, std::int64_t b) const
  {
    return this->Weight[a] != this->Weight[b]
      ? this->Weight[a] > this->Weight[b]
      : this->P.Halo.GlobalRank[a] > this->P.Halo.GlobalRank[b];
  }

  std::int64_t Exclude(double exclusion)
  {
    std::int64_t live = 0;
    for (std::int64_t a : this->P.OwnedIndex)
    {
      this->Alive[a] = this->Candidate(a) ? 1 : 0;
      for (std::int64_t k = this->P.ListStart[a]; this->Alive[a] && k < this->P.ListStart[a + 1]; ++k)
      {
        const std::int64_t j = this->P.ListIds[k];
        if (this->Fixed[j] &&
          std::sqrt(this->P.ListDistance2[k]) < exclusion * this->Pair(a, j))
        {
          this->Alive[a] = 0;
        }
      }
      live += this->Alive[a];
    }
    return live;
  }

  bool Weigh()
  {
    for (std::int64_t a : this->P.OwnedIndex)
    {
      double w = 0.0;
      for (std::int64_t k = this->P.ListStart[a]; this->Alive[a] && k < this->P.ListStart[a + 1]; ++k)
      {
        const std::int64_t j = this->P.ListIds[k];
        if (j != a && (this->Fixed[j] || this->Alive[j]))
        {
          const double s = this->Pair(a, j);
          w += WeightedElimination::PairWeight(std::sqrt(this->P.ListDistance2[k]), s, this->Clamp * s);
        }
      }
      this->Weight[a] = w;
    }
    return this->P.Ghosts.Refresh(this->Comm, this->Weight.data());
  }

  // The live candidates heavier than every live candidate they interact with.
  std::vector<std::int64_t> Peaks() const
  {
    std::vector<std::int64_t> peaks;
    for (std::int64_t a : this->P.OwnedIndex)
    {
      bool peak = this->Alive[a] != 0;
      for (std::int64_t k = this->P.ListStart[a]; peak && k < this->P.ListStart[a + 1]; ++k)
      {
        const std::int64_t j = this->P.ListIds[k];
        peak = j == a || !this->Alive[j] ||
          !(std::sqrt(this->P.ListDistance2[k]) < this->Pair(a, j)) || this->Heavier(a, j);
      }
      if (peak)
      {
        peaks.push_back(a);
      }
    }
    return peaks;
  }

  // Keeps the `cap` heaviest of all ranks' peaks.
  bool Heaviest(std::vector<std::int64_t>& peaks, std::int64_t cap) const
  {
    return KeepHeaviestPeaks(
      this->Comm, this->Weight.data(), this->P.Halo.GlobalRank.data(), cap, peaks);
  }
};
} // namespace

//------------------------------------------------------------------------------
bool DistributedAdaptiveElimination(Communicator& communicator, const SampleHalo& points,
  const std::vector<double>& sigma, const std::vector<std::uint8_t>& fixed, std::int64_t target,
  double exclusion, std::vector<std::uint8_t>& alive, std::int64_t* kept, const Execution& execution)
{
  const std::int64_t nh = points.GetNumberOfPoints();
  alive.assign(static_cast<std::size_t>(nh), 0);
  AdaptiveRounds rounds{ communicator, points, sigma, fixed, alive };
  rounds.Weight.assign(static_cast<std::size_t>(nh), 0.0);
  std::int64_t counts[2] = { rounds.Exclude(exclusion), 0 }; // live, all candidates
  for (std::int64_t a : points.OwnedIndex)
  {
    counts[1] += fixed[a] ? 0 : 1;
  }
  if (!communicator.AllReduce(counts, 2, Reduction::Sum) ||
    !points.Ghosts.Refresh(communicator, alive.data()))
  {
    return false;
  }
  target = std::max<std::int64_t>(0, target);
  const double ratio = counts[1] > 0 ? static_cast<double>(target) / counts[1] : 1.0;
  rounds.Clamp = WeightedElimination::ClampOfPairRadius(ratio);
  std::int64_t surplus = counts[0] - target;
  const std::int64_t initial = std::max<std::int64_t>(1, surplus);
  while (surplus > 0)
  {
    if (!rounds.Weigh())
    {
      return false;
    }
    std::vector<std::int64_t> peaks = rounds.Peaks();
    // The peaks of all ranks, and whether some rank was asked to stop (every rank leaves).
    std::int64_t sums[2] = { static_cast<std::int64_t>(peaks.size()), execution.Aborted() ? 1 : 0 };
    if (!communicator.AllReduce(sums, 2, Reduction::Sum) || sums[1] > 0)
    {
      return false;
    }
    std::int64_t total = sums[0];
    const std::int64_t cap = std::max<std::int64_t>(1, (surplus + 3) / 4);
    if (total > cap)
    {
      if (!rounds.Heaviest(peaks, cap))
      {
        return false;
      }
      total = cap;
    }
    if (total == 0)
    {
      break; // no live candidate left anywhere
    }
    for (std::int64_t a : peaks)
    {
      alive[a] = 0;
    }
    surplus -= total;
    if (!points.Ghosts.Refresh(communicator, alive.data()))
    {
      return false;
    }
    execution.Report(0.5 + 0.1 * (1.0 - static_cast<double>(surplus) / initial));
  }
  *kept = 0;
  for (std::int64_t a : points.OwnedIndex)
  {
    *kept += alive[a];
  }
  return communicator.AllReduce(kept, 1, Reduction::Sum);
}
} // namespace solt
