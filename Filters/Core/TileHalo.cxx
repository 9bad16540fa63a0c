// SPDX-License-Identifier: BSD-3-Clause
#include "TileHalo.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <utility>

namespace solt
{
namespace
{
// A reach inflated for the rounding of the distances the computation compares.
double Inflated(double r)
{
  return r * (1.0 + 1e-9) + 1e-300;
}
} // namespace

//------------------------------------------------------------------------------
TileHalo::TileHalo(
  const double* xyz, std::int64_t n, const HaloOptions& options, const Execution& execution)
  : XYZ(xyz)
  , N(n)
  , Options(options)
  , Exec(execution)
{
  this->Grid.reset(new PointGrid(xyz, static_cast<PointGrid::Index>(n)));
  this->Reach.assign(static_cast<std::size_t>(n), Inflated(options.Radius));
  if (options.Radius > 0.0)
  {
    return;
  }
  const int k = std::max(1, options.Neighbors);
  execution.For(0, n, [&](std::int64_t begin, std::int64_t end) {
    std::vector<PointGrid::Index> ids(static_cast<std::size_t>(k));
    std::vector<double> d2(static_cast<std::size_t>(k));
    for (std::int64_t i = begin; i < end; ++i)
    {
      const int found =
        this->Grid->FindKNearest(static_cast<PointGrid::Index>(i), k, ids.data(), d2.data());
      this->Reach[i] = found > 0 ? Inflated(std::sqrt(d2[found - 1])) : 0.0;
    }
  });
}

//------------------------------------------------------------------------------
// The unknown points within the reach of the frontier's points become ring `ring`.
void TileHalo::Expand(const std::vector<PointGrid::Index>& frontier, std::uint8_t ring,
  std::vector<std::uint8_t>& known, std::vector<PointGrid::Index>& next) const
{
  std::mutex guard;
  const auto m = static_cast<std::int64_t>(frontier.size());
  this->Exec.For(0, m, [&](std::int64_t begin, std::int64_t end) {
    std::vector<std::pair<double, PointGrid::Index>> found;
    std::vector<PointGrid::Index> mine;
    for (std::int64_t f = begin; f < end; ++f)
    {
      const PointGrid::Index p = frontier[f];
      this->Grid->CollectWithinRadius(p, this->Reach[p], found);
      for (const auto& hit : found)
      {
        if (known[hit.second] == 0)
        {
          mine.push_back(hit.second);
        }
      }
    }
    std::lock_guard<std::mutex> lock(guard);
    next.insert(next.end(), mine.begin(), mine.end());
  });
  std::sort(next.begin(), next.end());
  next.erase(std::unique(next.begin(), next.end()), next.end());
  for (const PointGrid::Index q : next)
  {
    known[q] = ring;
  }
}

//------------------------------------------------------------------------------
// The points outside [first, last) whose reach holds a point of it.
void TileHalo::AddReverse(std::int64_t first, std::int64_t last, std::vector<std::uint8_t>& known,
  std::vector<PointGrid::Index>& next) const
{
  double box[6];
  BoundsOf(this->XYZ + 3 * first, last - first, box);
  std::mutex guard;
  this->Exec.For(0, this->N, [&](std::int64_t begin, std::int64_t end) {
    std::vector<std::pair<double, PointGrid::Index>> found;
    std::vector<PointGrid::Index> mine;
    for (std::int64_t q = begin; q < end; ++q)
    {
      if (known[q] != 0)
      {
        continue;
      }
      const double* x = this->XYZ + 3 * q;
      double gap2 = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        const double g = std::max({ box[c] - x[c], x[c] - box[3 + c], 0.0 });
        gap2 += g * g;
      }
      const double r = this->Reach[q];
      if (gap2 > r * r)
      {
        continue;
      }
      this->Grid->CollectWithinRadius(static_cast<PointGrid::Index>(q), r, found);
      for (const auto& hit : found)
      {
        if (hit.second >= first && hit.second < last)
        {
          mine.push_back(static_cast<PointGrid::Index>(q));
          break;
        }
      }
    }
    std::lock_guard<std::mutex> lock(guard);
    next.insert(next.end(), mine.begin(), mine.end());
  });
}

//------------------------------------------------------------------------------
void TileHalo::Gather(const std::vector<std::int64_t>& starts, int tile, HaloCloud& halo) const
{
  const std::int64_t first = starts[tile], last = starts[tile + 1];
  std::vector<std::uint8_t> known(static_cast<std::size_t>(this->N), 0);
  constexpr std::uint8_t owned = 255; // Ring 0, marked apart from "unknown"
  std::vector<PointGrid::Index> frontier;
  for (std::int64_t i = first; i < last; ++i)
  {
    known[i] = owned;
    frontier.push_back(static_cast<PointGrid::Index>(i));
  }
  for (int r = 1; r <= this->Options.Rings && r < owned; ++r)
  {
    std::vector<PointGrid::Index> next;
    if (r == 1 && this->Options.ReverseNeighbors)
    {
      this->AddReverse(first, last, known, next);
    }
    this->Expand(frontier, static_cast<std::uint8_t>(r), known, next);
    frontier.swap(next);
  }
  halo = HaloCloud();
  for (std::int64_t i = 0; i < this->N; ++i)
  {
    if (known[i] == 0)
    {
      continue;
    }
    halo.XYZ.insert(halo.XYZ.end(), this->XYZ + 3 * i, this->XYZ + 3 * i + 3);
    halo.GlobalRank.push_back(i);
    halo.Owner.push_back(static_cast<std::int32_t>(
      std::upper_bound(starts.begin(), starts.end(), i) - starts.begin() - 1));
    halo.Ring.push_back(known[i] == owned ? 0 : known[i]);
  }
  halo.NumberOfOwned = last - first;
}
} // namespace solt
