// SPDX-License-Identifier: BSD-3-Clause
#include "DistributedAdaptive.h"

#include "CountRadiusSearch.h"
#include "SampleElimination.h"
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

// AdaptiveElimination's distance pass at alpha on one rank's halo (owned points decide,
// ghosts mirror their owners), DistributedDistanceElimination's rounds with the conflict
// rule d_ij < alpha min(sigma_i, sigma_j): the fixed samples are kept from the start, the
// candidates within alpha of one removed. Mark: 0 undecided, r > 0 kept in round r, -1
// removed or not in the set.
struct VaryingRadiusPass
{
  Communicator& Comm;
  const SampleHalo& P;
  const std::vector<double>& Sigma;
  const std::vector<std::uint8_t>& Fixed;
  double Alpha = 0.0;
  std::vector<std::int32_t> Mark, Degree;
  std::vector<double> Weight;

  // The relative distance of a's k-th neighbour, or a value beyond every alpha for a itself.
  double Relative(std::int64_t a, std::int64_t k) const
  {
    const std::int64_t j = this->P.ListIds[k];
    return j == a ? HUGE_VAL
                  : std::sqrt(this->P.ListDistance2[k]) / std::min(this->Sigma[a], this->Sigma[j]);
  }
  bool Conflict(std::int64_t a, std::int64_t k) const
  {
    return !this->Fixed[this->P.ListIds[k]] && this->Relative(a, k) < this->Alpha;
  }
  bool Before(std::int64_t a, std::int64_t b) const
  {
    if (this->Degree[a] != this->Degree[b])
    {
      return this->Degree[a] < this->Degree[b];
    }
    if (this->Weight[a] != this->Weight[b])
    {
      return this->Weight[a] < this->Weight[b];
    }
    return this->P.Halo.GlobalRank[a] < this->P.Halo.GlobalRank[b];
  }
  template <typename Visit>
  void ForOwnedUndecided(const Visit& f) const
  {
    for (std::int64_t a : this->P.OwnedIndex)
    {
      if (this->Mark[a] == 0)
      {
        f(a);
      }
    }
  }

  bool Start(const std::vector<std::uint8_t>& in)
  {
    const std::size_t nh = static_cast<std::size_t>(this->P.GetNumberOfPoints());
    this->Mark.assign(nh, -1);
    this->Degree.assign(nh, 0);
    this->Weight.assign(nh, 0.0);
    for (std::int64_t a : this->P.OwnedIndex)
    {
      bool free = in[a] != 0 && !this->Fixed[a];
      for (std::int64_t k = this->P.ListStart[a]; free && k < this->P.ListStart[a + 1]; ++k)
      {
        free = !(this->Fixed[this->P.ListIds[k]] && this->Relative(a, k) < this->Alpha);
      }
      this->Mark[a] = free ? 0 : -1;
    }
    if (!this->P.Ghosts.Refresh(this->Comm, this->Mark.data()))
    {
      return false;
    }
    this->ForOwnedUndecided([&](std::int64_t a) {
      for (std::int64_t k = this->P.ListStart[a]; k < this->P.ListStart[a + 1]; ++k)
      {
        if (this->Conflict(a, k) && this->Mark[this->P.ListIds[k]] == 0)
        {
          ++this->Degree[a];
          this->Weight[a] += WeightedElimination::Pow8(1.0 - this->Relative(a, k) / this->Alpha);
        }
      }
    });
    return this->P.Ghosts.Refresh(this->Comm, this->Degree.data()) &&
      this->P.Ghosts.Refresh(this->Comm, this->Weight.data());
  }

  bool Round(std::int32_t round)
  {
    const std::vector<std::int64_t>& ids = this->P.ListIds;
    std::vector<std::int64_t> decided;
    this->ForOwnedUndecided([&](std::int64_t a) {
      bool first = true;
      for (std::int64_t k = this->P.ListStart[a]; k < this->P.ListStart[a + 1] && first; ++k)
      {
        first = this->Mark[ids[k]] != 0 || !this->Conflict(a, k) || this->Before(a, ids[k]);
      }
      if (first)
      {
        decided.push_back(a);
      }
    });
    for (std::int64_t a : decided)
    {
      this->Mark[a] = round;
    }
    if (!this->P.Ghosts.Refresh(this->Comm, this->Mark.data()))
    {
      return false;
    }
    decided.clear();
    this->ForOwnedUndecided([&](std::int64_t a) {
      for (std::int64_t k = this->P.ListStart[a]; k < this->P.ListStart[a + 1]; ++k)
      {
        if (this->Mark[ids[k]] == round && this->Conflict(a, k))
        {
          decided.push_back(a);
          break;
        }
      }
    });
    for (std::int64_t a : decided)
    {
      this->Mark[a] = -1;
    }
    if (!this->P.Ghosts.Refresh(this->Comm, this->Mark.data()))
    {
      return false;
    }
    this->ForOwnedUndecided([&](std::int64_t a) {
      std::int32_t degree = 0;
      for (std::int64_t k = this->P.ListStart[a]; k < this->P.ListStart[a + 1]; ++k)
      {
        degree += this->Conflict(a, k) && this->Mark[ids[k]] == 0 ? 1 : 0;
      }
      this->Degree[a] = degree;
    });
    return this->P.Ghosts.Refresh(this->Comm, this->Degree.data());
  }

  // The pass at alpha over the candidates flagged in `in`: kept (ghosts mirrored) and the
  // count of all ranks.
  bool Run(double alpha, const std::vector<std::uint8_t>& in, std::vector<std::uint8_t>& kept,
    std::int64_t* global, const Execution& execution)
  {
    this->Alpha = alpha;
    if (!this->Start(in))
    {
      return false;
    }
    for (std::int32_t round = 1;; ++round)
    {
      std::int64_t undecided[2] = { 0, execution.Aborted() ? 1 : 0 };
      this->ForOwnedUndecided([&](std::int64_t) { ++undecided[0]; });
      if (!this->Comm.AllReduce(undecided, 2, Reduction::Sum) || undecided[1] > 0)
      {
        return false; // the transport failed, or some rank was asked to stop
      }
      if (undecided[0] == 0)
      {
        break;
      }
      if (!this->Round(round))
      {
        return false;
      }
    }
    kept.assign(this->Mark.size(), 0);
    *global = 0;
    for (std::size_t h = 0; h < this->Mark.size(); ++h)
    {
      kept[h] = this->Mark[h] > 0 ? 1 : 0;
      *global += kept[h] && this->P.IsOwned(static_cast<std::int64_t>(h)) ? 1 : 0;
    }
    return this->Comm.AllReduce(global, 1, Reduction::Sum);
  }

  // AdaptiveElimination's search: the largest alpha tried whose pass keeps at least target
  // over all ranks (best, *count), stopping once one keeps at most tolerance x target;
  // *found = 0 when none did.
  bool Search(std::int64_t target, double alpha, double tolerance,
    const std::vector<std::uint8_t>& in, std::vector<std::uint8_t>& best, std::int64_t* count,
    double* found, const Execution& execution)
  {
    *found = 0.0;
    *count = 0;
    CountRadiusSearch step{ 1.0 };
    alpha = std::min(alpha, 1.0);
    for (int pass = 0; pass < 8; ++pass)
    {
      std::vector<std::uint8_t> kept;
      std::int64_t global = 0;
      if (!this->Run(alpha, in, kept, &global, execution))
      {
        return false;
      }
      if (global >= target && alpha > *found)
      {
        *found = alpha;
        best.swap(kept);
        *count = global;
        if (global <= tolerance * target || alpha >= 1.0)
        {
          break;
        }
      }
      if (global <= 0)
      {
        alpha *= 0.5;
        continue;
      }
      alpha = step.Next(alpha, static_cast<double>(global), static_cast<double>(target));
    }
    return true;
  }
};

// AdaptiveElimination's distance passes over the candidates flagged in alive (ghosts
// mirrored; *live of all ranks), which receives the chosen pass's set and count.
bool DistancePasses(Communicator& communicator, const SampleHalo& points,
  const std::vector<double>& sigma, const std::vector<std::uint8_t>& fixed, std::int64_t target,
  std::vector<std::uint8_t>& alive, std::int64_t* live, const Execution& execution)
{
  if (*live <= target || target <= 0)
  {
    return true;
  }
  VaryingRadiusPass pass{ communicator, points, sigma, fixed };
  const double factor = static_cast<double>(*live) / target;
  const double guess = std::max(0.3, 0.99 * SampleElimination::ExpectedRelativeDistance(factor));
  std::vector<std::uint8_t> first, second;
  std::int64_t firstCount = 0, secondCount = 0;
  double a1 = 0.0, a2 = 0.0;
  if (!pass.Search(target, guess, 1.07, alive, first, &firstCount, &a1, execution))
  {
    return false;
  }
  if (a1 == 0.0)
  {
    return true;
  }
  const double start = a1 * std::sqrt(static_cast<double>(firstCount) / (1.005 * target));
  if (firstCount > 1.01 * target &&
    !pass.Search(target, std::max(a1, start), 1.01, first, second, &secondCount, &a2, execution))
  {
    return false;
  }
  const bool refined = a2 > a1;
  alive.swap(refined ? second : first);
  *live = refined ? secondCount : firstCount;
  return true;
}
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
  std::int64_t counts[1] = { rounds.Exclude(exclusion) }; // live candidates
  if (!communicator.AllReduce(counts, 1, Reduction::Sum) ||
    !points.Ghosts.Refresh(communicator, alive.data()))
  {
    return false;
  }
  target = std::max<std::int64_t>(0, target);
  if (!DistancePasses(communicator, points, sigma, fixed, target, alive, &counts[0], execution))
  {
    return false;
  }
  // Yuksel's clamp from the share of the candidates entering the weighted elimination.
  const double ratio = counts[0] > 0 ? static_cast<double>(target) / counts[0] : 1.0;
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
