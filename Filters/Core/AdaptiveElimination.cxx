// SPDX-License-Identifier: BSD-3-Clause
#include "AdaptiveElimination.h"

#include "IndexedHeap.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace solt
{
namespace
{
inline double Pow8(double x)
{
  const double x2 = x * x, x4 = x2 * x2;
  return x4 * x4;
}
} // namespace

//------------------------------------------------------------------------------
AdaptiveElimination::AdaptiveElimination(
  const double* points, Index numFixed, Index numCandidates, const double* sigma,
  SampleElimination::ParallelFor parallelFor)
  : Points(points)
  , F(numFixed)
  , M(numCandidates)
  , Sigma(sigma)
  , For(SampleElimination::OrSequential(std::move(parallelFor)))
  , Neighbors(static_cast<std::size_t>(numCandidates))
{
  double hi = 0.0;
  for (Index i = 0; i < numFixed + numCandidates; ++i)
  {
    hi = std::max(hi, sigma[i]);
  }
  // Cells of the largest interaction radius: a query scans at most 3 x 3 x 3 cells (cells
  // of the smallest radius, half of it at the default FeatureDensityFactor, made every
  // query scan 5 x 5 x 5 cells, mostly empty).
  this->Grid.reset(new PointGrid(points, numFixed + numCandidates, hi > 0.0 ? hi : 0.0));
  this->Order.reserve(numCandidates);
  for (const Index id : this->Grid->GetSortedIds())
  {
    if (id >= numFixed)
    {
      this->Order.push_back(id - numFixed);
    }
  }
  this->Rank.assign(numCandidates, 0);
  this->LocalSigma.resize(numCandidates);
  for (Index l = 0; l < numCandidates; ++l)
  {
    this->Rank[this->Order[l]] = l;
    this->LocalSigma[l] = sigma[numFixed + this->Order[l]];
  }
}

AdaptiveElimination::~AdaptiveElimination() = default;

//------------------------------------------------------------------------------
void AdaptiveElimination::BuildNeighbors(Index begin, Index end)
{
  std::vector<std::pair<double, Index>> scratch;
  std::vector<Index> ids;
  for (Index l = begin; l < end; ++l)
  {
    const Index i = this->F + this->Order[l];
    const double si = this->Sigma[i];
    ids.resize(static_cast<std::size_t>(this->F + this->M));
    bool truncated = false;
    const int found = this->Grid->FindWithinRadius(
      i, si, static_cast<int>(ids.size()), ids.data(), &truncated, scratch);
    auto& list = this->Neighbors[l];
    list.clear();
    list.reserve(static_cast<std::size_t>(found)); // one allocation per list
    const double* x = this->Points + 3 * static_cast<std::size_t>(i);
    for (int k = 0; k < found; ++k)
    {
      const Index j = ids[k];
      const double* y = this->Points + 3 * static_cast<std::size_t>(j);
      const double d = std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
        (x[2] - y[2]) * (x[2] - y[2]));
      if (d < std::min(si, this->Sigma[j]))
      {
        list.emplace_back(j < this->F ? j : this->F + this->Rank[j - this->F], static_cast<float>(d));
      }
    }
    std::sort(list.begin(), list.end());
  }
}

//------------------------------------------------------------------------------
std::vector<AdaptiveElimination::Index> AdaptiveElimination::Eliminate(
  Index target, double exclusion) const
{
  // In local (cell-order) ids. alive: candidates still in the set.
  auto sigmaOf = [this](Index j) { return j < this->F ? this->Sigma[j] : this->LocalSigma[j - this->F]; };
  std::vector<std::uint8_t> alive(this->M, 1);
  this->For(this->M, [&](Index b, Index e) {
    for (Index c = b; c < e; ++c)
    {
      const double si = this->LocalSigma[c];
      for (const auto& nb : this->Neighbors[c])
      {
        if (nb.first < this->F && nb.second < exclusion * std::min(si, this->Sigma[nb.first]))
        {
          alive[c] = 0;
          break;
        }
      }
    }
  });
  std::vector<Index> live; // the alive candidates, increasing
  live.reserve(static_cast<std::size_t>(this->M));
  for (Index c = 0; c < this->M; ++c)
  {
    if (alive[c])
    {
      live.push_back(c);
    }
  }
  target = std::max<Index>(0, target);
  const Index start = static_cast<Index>(live.size());
  if (start > target)
  {
    const double ratio = this->M > 0 ? static_cast<double>(target) / this->M : 1.0;
    const double clampFactor = 0.5 * 0.65 * (1.0 - std::pow(std::min(1.0, ratio), 1.5));
    auto pairWeight = [&](Index c, Index j, float d) {
      const double sij = std::min(this->LocalSigma[c], sigmaOf(j));
      const double dh = std::max(static_cast<double>(d), clampFactor * sij);
      return Pow8(std::max(0.0, 1.0 - dh / sij));
    };
    std::vector<double> weight(this->M, 0.0);
    this->For(start, [&](Index b, Index e) {
      for (Index k = b; k < e; ++k)
      {
        const Index c = live[k];
        for (const auto& nb : this->Neighbors[c])
        {
          if (nb.first < this->F || alive[nb.first - this->F])
          {
            weight[c] += pairWeight(c, nb.first, nb.second);
          }
        }
      }
    });
    auto above = [&weight](Index a, Index b) {
      return weight[a] != weight[b] ? weight[a] > weight[b] : a > b;
    };
    // Rounds: every live candidate heavier than all its live neighbours (a local maximum
    // of (weight, index); no two are neighbours) is removed at once, then the others'
    // weights lose the removed neighbours' terms, each summed in its list's order; once a
    // round's maxima reach 1 / TailFactor of the surplus left, the rest goes one at a time.
    std::vector<std::uint8_t> removing(this->M, 0);
    std::vector<Index> maxima;
    while (static_cast<Index>(live.size()) > target)
    {
      const Index n = static_cast<Index>(live.size());
      this->For(n, [&](Index b, Index e) {
        for (Index k = b; k < e; ++k)
        {
          const Index c = live[k];
          bool top = true;
          for (const auto& nb : this->Neighbors[c])
          {
            if (nb.first >= this->F && alive[nb.first - this->F] && !above(c, nb.first - this->F))
            {
              top = false;
              break;
            }
          }
          removing[c] = top;
        }
      });
      maxima.clear();
      for (const Index c : live)
      {
        if (removing[c])
        {
          maxima.push_back(c);
        }
      }
      const Index surplus = n - target;
      if (static_cast<Index>(maxima.size()) * TailFactor > surplus)
      {
        // The tail: one at a time, the heaviest first (Yuksel's order), on an indexed heap.
        std::vector<std::int32_t> rank(this->M, -1); // not live: below every live one
        for (const Index c : live)
        {
          rank[c] = 0;
        }
        IndexedHeap heap(weight, rank);
        for (Index left = surplus; left > 0; --left)
        {
          const Index c = heap.Top();
          heap.Pop();
          alive[c] = 0;
          for (const auto& nb : this->Neighbors[c])
          {
            const Index o = nb.first - this->F;
            if (nb.first >= this->F && alive[o])
            {
              weight[o] -= pairWeight(o, this->F + c, nb.second);
              heap.Decreased(o);
            }
          }
        }
        for (const Index c : maxima)
        {
          removing[c] = 0;
        }
        live.erase(std::remove_if(live.begin(), live.end(), [&alive](Index c) { return !alive[c]; }),
          live.end());
        break;
      }
      for (const Index c : maxima)
      {
        alive[c] = 0;
      }
      this->For(n, [&](Index b, Index e) {
        for (Index k = b; k < e; ++k)
        {
          const Index c = live[k];
          if (!alive[c])
          {
            continue;
          }
          for (const auto& nb : this->Neighbors[c])
          {
            if (nb.first >= this->F && removing[nb.first - this->F])
            {
              weight[c] -= pairWeight(c, nb.first, nb.second);
            }
          }
        }
      });
      for (const Index c : maxima)
      {
        removing[c] = 0;
      }
      live.erase(std::remove_if(live.begin(), live.end(), [&alive](Index c) { return !alive[c]; }),
        live.end());
      if (this->Progress &&
        !this->Progress(static_cast<double>(start - static_cast<Index>(live.size())) / (start - target)))
      {
        return {};
      }
    }
  }
  std::vector<Index> kept;
  kept.reserve(live.size());
  for (const Index c : live)
  {
    kept.push_back(this->Order[c]);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}
} // namespace solt
