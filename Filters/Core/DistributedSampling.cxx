// SPDX-License-Identifier: BSD-3-Clause
#include "DistributedSampling.h"

#include "CountRadiusSearch.h"
#include "PointGrid.h"
#include "SampleElimination.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace solt
{
//------------------------------------------------------------------------------
bool GhostExchange::Build(Communicator& communicator, const HaloCloud& halo)
{
  const int size = communicator.GetSize(), me = communicator.GetRank();
  this->SendIndex.assign(size, {});
  this->ReceiveIndex.assign(size, {});
  std::vector<Bytes> ask(size), asked;
  for (std::int64_t h = 0; h < halo.GetNumberOfPoints(); ++h)
  {
    const int owner = halo.Owner[h];
    if (owner != me)
    {
      AppendBytes(ask[owner], halo.GlobalRank[h]);
      this->ReceiveIndex[owner].push_back(h);
    }
  }
  if (!communicator.Exchange(ask, asked))
  {
    return false;
  }
  for (int r = 0; r < size; ++r)
  {
    ByteReader reader(asked[r]);
    while (r != me && !reader.AtEnd() && reader.Ok())
    {
      const auto global = reader.Read<std::int64_t>();
      const auto at = std::lower_bound(halo.GlobalRank.begin(), halo.GlobalRank.end(), global);
      this->SendIndex[r].push_back(at - halo.GlobalRank.begin());
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool BuildSampleHalo(Communicator& communicator, const double* xyz, std::int64_t n,
  double radius, bool lists, SampleHalo& points, const Execution& execution)
{
  points = SampleHalo();
  points.Radius = radius;
  DistributedCloud cloud;
  Bytes count;
  AppendBytes(count, n);
  std::vector<Bytes> counts;
  double box[6] = { HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL };
  for (std::int64_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      box[c] = std::min(box[c], xyz[3 * i + c]);
      box[3 + c] = std::min(box[3 + c], -xyz[3 * i + c]);
    }
  }
  if (!communicator.AllGather(count, counts) || !communicator.AllReduce(box, 6, Reduction::Min))
  {
    return false;
  }
  for (int r = 0; r < communicator.GetSize(); ++r)
  {
    const auto m = ByteReader(counts[r]).Read<std::int64_t>();
    cloud.FirstRank += r < communicator.GetRank() ? m : 0;
    cloud.GlobalCount += m;
  }
  for (int c = 0; c < 3; ++c)
  {
    cloud.Box[c] = box[c];
    cloud.Box[3 + c] = -box[3 + c];
  }
  points.GlobalCount = cloud.GlobalCount;
  cloud.XYZ.assign(xyz, xyz + 3 * n);
  HaloOptions options;
  options.Neighbors = 1;
  options.Rings = 1;
  options.Radius = radius;
  if (!GatherHalo(communicator, cloud, options, points.Halo, execution) ||
    !points.Ghosts.Build(communicator, points.Halo))
  {
    return false;
  }
  const HaloCloud& halo = points.Halo;
  const std::int64_t nh = halo.GetNumberOfPoints();
  points.OwnedIndex.resize(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i)
  {
    const auto at =
      std::lower_bound(halo.GlobalRank.begin(), halo.GlobalRank.end(), cloud.FirstRank + i);
    points.OwnedIndex[i] = at - halo.GlobalRank.begin();
  }
  points.ListStart.assign(static_cast<std::size_t>(nh) + 1, 0);
  if (!lists)
  {
    return true;
  }
  const PointGrid grid(halo.XYZ.data(), static_cast<PointGrid::Index>(nh), radius);
  std::vector<std::vector<std::pair<double, PointGrid::Index>>> found(static_cast<std::size_t>(nh));
  execution.For(0, nh, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t h = b; h < e; ++h)
    {
      if (halo.Ring[h] != 0)
      {
        continue;
      }
      auto& f = found[h];
      grid.CollectWithinRadius(static_cast<PointGrid::Index>(h), radius, f);
      std::sort(f.begin(), f.end()); // by distance, then halo index: global id order
    }
  });
  for (std::int64_t h = 0; h < nh; ++h)
  {
    points.ListStart[h + 1] = points.ListStart[h] + static_cast<std::int64_t>(found[h].size());
  }
  points.ListIds.reserve(static_cast<std::size_t>(points.ListStart[nh]));
  points.ListDistance2.reserve(static_cast<std::size_t>(points.ListStart[nh]));
  for (auto& f : found)
  {
    for (const auto& hit : f)
    {
      points.ListIds.push_back(hit.second);
      points.ListDistance2.push_back(hit.first);
    }
    std::vector<std::pair<double, PointGrid::Index>>().swap(f);
  }
  return true;
}

namespace
{
double Pow8(double x)
{
  const double x2 = x * x, x4 = x2 * x2;
  return x4 * x4;
}

// The rounds of DistributedDistanceElimination on one rank's halo (owned points decide,
// ghosts mirror their owners). Mark: 0 undecided, r > 0 kept in round r, -1 removed.
struct DistanceRounds
{
  Communicator& Comm;
  const SampleHalo& P;
  double D2;
  std::vector<std::int32_t> Mark, Degree;
  std::vector<double> Weight;

  bool Conflict(std::int64_t k) const { return this->P.ListDistance2[k] < this->D2; }

  // a goes before b: fewer undecided conflicts, smaller weight, smaller global id.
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

  template <typename F>
  void ForOwnedUndecided(F f) const
  {
    for (std::int64_t a : this->P.OwnedIndex)
    {
      if (this->Mark[a] == 0)
      {
        f(a);
      }
    }
  }

  bool CountConflicts(double d)
  {
    const std::vector<std::int64_t>& ids = this->P.ListIds;
    this->ForOwnedUndecided([&](std::int64_t a) {
      for (std::int64_t k = this->P.ListStart[a]; k < this->P.ListStart[a + 1]; ++k)
      {
        if (this->Conflict(k) && this->Mark[ids[k]] == 0)
        {
          ++this->Degree[a];
          this->Weight[a] += Pow8(1.0 - std::min(1.0, std::sqrt(this->P.ListDistance2[k]) / d));
        }
      }
    });
    return this->P.Ghosts.Refresh(this->Comm, this->Degree.data()) &&
      this->P.Ghosts.Refresh(this->Comm, this->Weight.data());
  }

  bool Round(std::int32_t round)
  {
    const std::vector<std::int64_t>& ids = this->P.ListIds;
    std::vector<std::int64_t> keep;
    this->ForOwnedUndecided([&](std::int64_t a) {
      bool first = true;
      for (std::int64_t k = this->P.ListStart[a]; k < this->P.ListStart[a + 1] && first; ++k)
      {
        const std::int64_t j = ids[k];
        first = this->Mark[j] != 0 || !this->Conflict(k) || this->Before(a, j);
      }
      if (first)
      {
        keep.push_back(a);
      }
    });
    for (std::int64_t a : keep)
    {
      this->Mark[a] = round;
    }
    if (!this->P.Ghosts.Refresh(this->Comm, this->Mark.data()))
    {
      return false;
    }
    std::vector<std::int64_t> removed;
    this->ForOwnedUndecided([&](std::int64_t a) {
      for (std::int64_t k = this->P.ListStart[a]; k < this->P.ListStart[a + 1]; ++k)
      {
        if (this->Mark[ids[k]] == round && this->Conflict(k))
        {
          removed.push_back(a);
          break;
        }
      }
    });
    for (std::int64_t a : removed)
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
        degree += this->Conflict(k) && this->Mark[ids[k]] == 0 ? 1 : 0;
      }
      this->Degree[a] = degree;
    });
    return this->P.Ghosts.Refresh(this->Comm, this->Degree.data());
  }
};
} // namespace

//------------------------------------------------------------------------------
bool DistributedDistanceElimination(Communicator& communicator, const SampleHalo& points,
  double d, const std::vector<std::uint8_t>* active, std::vector<std::uint8_t>& kept,
  std::int64_t* globalKept, const Execution& execution)
{
  const std::int64_t nh = points.GetNumberOfPoints();
  DistanceRounds rounds{ communicator, points, d * d, std::vector<std::int32_t>(nh, 0),
    std::vector<std::int32_t>(nh, 0), std::vector<double>(nh, 0.0) };
  for (std::int64_t h = 0; active && h < nh; ++h)
  {
    rounds.Mark[h] = (*active)[h] ? 0 : -1;
  }
  if (!rounds.CountConflicts(d))
  {
    return false;
  }
  for (std::int32_t round = 1;; ++round)
  {
    std::int64_t undecided[2] = { 0, execution.Aborted() ? 1 : 0 };
    rounds.ForOwnedUndecided([&](std::int64_t) { ++undecided[0]; });
    if (!communicator.AllReduce(undecided, 2, Reduction::Sum))
    {
      return false;
    }
    if (undecided[1] > 0)
    {
      return false; // aborted on some rank: every rank stops here
    }
    if (undecided[0] == 0)
    {
      break;
    }
    if (!rounds.Round(round))
    {
      return false;
    }
  }
  kept.assign(static_cast<std::size_t>(nh), 0);
  std::int64_t count = 0;
  for (std::int64_t h = 0; h < nh; ++h)
  {
    kept[h] = rounds.Mark[h] > 0 ? 1 : 0;
    count += kept[h] && points.IsOwned(h) ? 1 : 0;
  }
  *globalKept = count;
  return communicator.AllReduce(globalKept, 1, Reduction::Sum);
}

namespace
{
// SampleElimination::SearchDistance with the count of all ranks: the largest d tried whose
// elimination keeps at least target, stopping once a pass keeps at most tolerance x target.
bool SearchDistance(Communicator& communicator, const SampleHalo& points, std::int64_t target,
  double d, double tolerance, const std::vector<std::uint8_t>* active,
  std::vector<std::uint8_t>& best, std::int64_t* bestCount, double* found,
  const Execution& execution)
{
  d = std::min(d, points.Radius);
  double bestD = 0.0;
  CountRadiusSearch search{ points.Radius };
  best.clear();
  *bestCount = 0;
  for (int pass = 0; pass < 8; ++pass)
  {
    std::vector<std::uint8_t> kept;
    std::int64_t global = 0;
    if (!DistributedDistanceElimination(communicator, points, d, active, kept, &global, execution))
    {
      return false;
    }
    const double count = static_cast<double>(global);
    if (global >= target && d > bestD)
    {
      bestD = d;
      best.swap(kept);
      *bestCount = global;
      if (count <= tolerance * target || d >= points.Radius)
      {
        break;
      }
    }
    if (count <= 0.0)
    {
      d *= 0.5;
      continue;
    }
    d = search.Next(d, count, static_cast<double>(target));
  }
  *found = bestD;
  return true;
}

// Removes `surplus` of the alive points (all ranks together) by weighted elimination in
// rounds (the file description); alive's ghosts mirror their owners throughout.
bool RemoveSurplus(Communicator& communicator, const SampleHalo& points, std::int64_t surplus,
  std::int64_t available, double twoRMax, std::vector<std::uint8_t>& alive)
{
  const std::int64_t nh = points.GetNumberOfPoints();
  const std::int64_t target = available - surplus;
  const double ratio = available > 0 ? static_cast<double>(target) / available : 1.0;
  const double twoRMin = twoRMax * (1.0 - std::pow(ratio, 1.5)) * 0.65;
  std::vector<double> weight(static_cast<std::size_t>(nh), 0.0);
  while (surplus > 0)
  {
    for (std::int64_t a : points.OwnedIndex)
    {
      double w = 0.0;
      for (std::int64_t k = points.ListStart[a]; alive[a] && k < points.ListStart[a + 1]; ++k)
      {
        if (alive[points.ListIds[k]])
        {
          const double dk = std::max(std::sqrt(points.ListDistance2[k]), twoRMin);
          w += Pow8(1.0 - std::min(1.0, dk / twoRMax));
        }
      }
      weight[a] = w;
    }
    if (!points.Ghosts.Refresh(communicator, weight.data()))
    {
      return false;
    }
    // Heavier first, ties to the larger global id.
    auto heavier = [&](std::int64_t a, std::int64_t b) {
      return weight[a] != weight[b] ? weight[a] > weight[b]
                                    : points.Halo.GlobalRank[a] > points.Halo.GlobalRank[b];
    };
    std::vector<std::int64_t> peaks;
    for (std::int64_t a : points.OwnedIndex)
    {
      bool peak = alive[a] != 0;
      for (std::int64_t k = points.ListStart[a]; peak && k < points.ListStart[a + 1]; ++k)
      {
        const std::int64_t j = points.ListIds[k];
        peak = !alive[j] || heavier(a, j);
      }
      if (peak)
      {
        peaks.push_back(a);
      }
    }
    std::int64_t total = static_cast<std::int64_t>(peaks.size());
    if (!communicator.AllReduce(&total, 1, Reduction::Sum))
    {
      return false;
    }
    // At most a quarter of the surplus left per round (at least one), the heaviest peaks
    // of all ranks: closer to the heap's one at a time, heaviest first, than all peaks at
    // once, in a few rounds.
    const std::int64_t cap = std::max<std::int64_t>(1, (surplus + 3) / 4);
    if (total > cap)
    {
      // Only the `cap` heaviest peaks of all ranks: the threshold from all of them.
      if (!KeepHeaviestPeaks(communicator, weight.data(), points.Halo.GlobalRank.data(), cap, peaks))
      {
        return false;
      }
      total = cap;
    }
    for (std::int64_t a : peaks)
    {
      alive[a] = 0;
    }
    surplus -= total;
    if (total == 0 || !points.Ghosts.Refresh(communicator, alive.data()))
    {
      return total == 0 ? true : false;
    }
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
bool KeepHeaviestPeaks(Communicator& communicator, const double* weight,
  const std::int64_t* globalRank, std::int64_t cap, std::vector<std::int64_t>& peaks)
{
  Bytes mine;
  for (std::int64_t a : peaks)
  {
    AppendBytes(mine, weight[a]);
    AppendBytes(mine, globalRank[a]);
  }
  std::vector<Bytes> all;
  if (!communicator.AllGather(mine, all))
  {
    return false;
  }
  std::vector<std::pair<double, std::int64_t>> keys;
  for (const Bytes& b : all)
  {
    ByteReader reader(b);
    while (!reader.AtEnd() && reader.Ok())
    {
      const double w = reader.Read<double>();
      keys.emplace_back(w, reader.Read<std::int64_t>());
    }
  }
  std::nth_element(keys.begin(), keys.begin() + (cap - 1), keys.end(),
    [](const auto& a, const auto& b) { return a > b; });
  const auto threshold = keys[static_cast<std::size_t>(cap - 1)];
  peaks.erase(std::remove_if(peaks.begin(), peaks.end(),
                [&](std::int64_t a) { return std::make_pair(weight[a], globalRank[a]) < threshold; }),
    peaks.end());
  return true;
}

//------------------------------------------------------------------------------
bool DistributedCountElimination(Communicator& communicator, const SampleHalo& points,
  std::int64_t target, double area, std::vector<std::uint8_t>& kept, double* achieved,
  const Execution& execution)
{
  *achieved = 0.0;
  const std::int64_t nh = points.GetNumberOfPoints();
  const std::int64_t m = points.GlobalCount;
  target = std::max<std::int64_t>(0, std::min(target, m));
  const double hex =
    std::sqrt(2.0 * area / (std::sqrt(3.0) * static_cast<double>(std::max<std::int64_t>(target, 1))));
  const double factor = static_cast<double>(m) / std::max<std::int64_t>(target, 1);
  const double guess =
    hex * std::max(0.3, 0.99 * SampleElimination::ExpectedRelativeDistance(factor));
  std::int64_t count = 0;
  double d1 = 0.0;
  if (!SearchDistance(
        communicator, points, target, guess, 1.07, nullptr, kept, &count, &d1, execution))
  {
    return false;
  }
  if (count == 0) // no distance kept the target: weighted elimination of all
  {
    kept.assign(static_cast<std::size_t>(nh), 1);
    count = m;
  }
  else if (count > target)
  {
    // Among the kept points, the rest of the search within 1%.
    std::vector<std::uint8_t> second;
    std::int64_t count2 = 0;
    double d2 = 0.0;
    const double start = d1 * std::sqrt(static_cast<double>(count) / (1.005 * target));
    if (!SearchDistance(communicator, points, target, std::max(d1, start), 1.01, &kept, second,
          &count2, &d2, execution))
    {
      return false;
    }
    if (count2 > 0 && d2 >= d1) // (a global decision: an empty rank's flags are empty)
    {
      kept.swap(second);
      count = count2;
      d1 = d2;
    }
  }
  *achieved = d1;
  return RemoveSurplus(communicator, points, count - target, count,
    SampleElimination::RadiusForCount(area, target), kept);
}

//------------------------------------------------------------------------------
bool DistributedSmallestDistance(Communicator& communicator, const double* xyz, std::int64_t n,
  double guess, double* smallest)
{
  *smallest = HUGE_VAL;
  std::int64_t total = n;
  if (!communicator.AllReduce(&total, 1, Reduction::Sum))
  {
    return false;
  }
  double radius = guess > 0.0 && std::isfinite(guess) ? guess : 1.0;
  for (int attempt = 0; total >= 2 && attempt < 12; ++attempt, radius *= 4.0)
  {
    SampleHalo halo;
    if (!BuildSampleHalo(communicator, xyz, n, radius, false, halo))
    {
      return false;
    }
    const std::int64_t nh = halo.GetNumberOfPoints();
    double best = HUGE_VAL;
    if (nh >= 2)
    {
      const PointGrid grid(halo.Halo.XYZ.data(), static_cast<PointGrid::Index>(nh));
      for (std::int64_t h : halo.OwnedIndex)
      {
        PointGrid::Index id;
        double d2 = 0.0;
        if (grid.FindKNearest(static_cast<PointGrid::Index>(h), 1, &id, &d2) && d2 <= radius * radius)
        {
          best = std::min(best, d2);
        }
      }
    }
    if (!communicator.AllReduce(&best, 1, Reduction::Min))
    {
      return false;
    }
    if (best < HUGE_VAL)
    {
      *smallest = std::sqrt(best);
      break;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
std::vector<std::int64_t> SplitByWeight(std::int64_t total, const std::vector<double>& weights)
{
  const std::size_t size = weights.size();
  std::vector<std::int64_t> share(size, 0);
  double sum = 0.0;
  for (double w : weights)
  {
    sum += w > 0.0 ? w : 0.0;
  }
  if (!(sum > 0.0) || total <= 0)
  {
    return share;
  }
  std::vector<std::pair<double, std::size_t>> remainder;
  std::int64_t given = 0;
  for (std::size_t r = 0; r < size; ++r)
  {
    const double exact = weights[r] > 0.0 ? static_cast<double>(total) * (weights[r] / sum) : 0.0;
    share[r] = std::min(total, static_cast<std::int64_t>(std::floor(exact)));
    given += share[r];
    remainder.emplace_back(weights[r] > 0.0 ? exact - std::floor(exact) : -1.0, r);
  }
  std::stable_sort(remainder.begin(), remainder.end(),
    [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t k = 0; given < total; k = (k + 1) % size)
  {
    if (remainder[k].first >= 0.0 || k == 0)
    {
      ++share[remainder[k].second];
      ++given;
    }
  }
  while (given > total) // rounding of floor(exact) above the total: take back from the largest
  {
    auto largest = std::max_element(share.begin(), share.end());
    --*largest;
    --given;
  }
  return share;
}
} // namespace solt
