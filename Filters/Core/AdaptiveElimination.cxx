// SPDX-License-Identifier: BSD-3-Clause
#include "AdaptiveElimination.h"

#include <algorithm>
#include <cmath>
#include <queue>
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
  const double* points, Index numFixed, Index numCandidates, const double* sigma)
  : Points(points)
  , F(numFixed)
  , M(numCandidates)
  , Sigma(sigma)
  , Neighbors(static_cast<std::size_t>(numCandidates))
{
  double lo = 0.0;
  for (Index i = 0; i < numFixed + numCandidates; ++i)
  {
    lo = (i == 0) ? sigma[i] : std::min(lo, sigma[i]);
  }
  // Cells of the smallest interaction radius: the dense (feature) regions dominate.
  this->Grid.reset(new PointGrid(points, numFixed + numCandidates, lo > 0.0 ? lo : 0.0));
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
  Index count = this->M;
  for (Index c = 0; c < this->M; ++c)
  {
    const double si = this->LocalSigma[c];
    for (const auto& nb : this->Neighbors[c])
    {
      if (nb.first < this->F && nb.second < exclusion * std::min(si, this->Sigma[nb.first]))
      {
        alive[c] = 0;
        --count;
        break;
      }
    }
  }
  target = std::max<Index>(0, target);
  if (count > target)
  {
    const double ratio = this->M > 0 ? static_cast<double>(target) / this->M : 1.0;
    const double clampFactor = 0.5 * 0.65 * (1.0 - std::pow(std::min(1.0, ratio), 1.5));
    auto pairWeight = [&](Index c, Index j, float d) {
      const double sij = std::min(this->LocalSigma[c], sigmaOf(j));
      const double dh = std::max(static_cast<double>(d), clampFactor * sij);
      return Pow8(std::max(0.0, 1.0 - dh / sij));
    };
    std::vector<double> weight(this->M, 0.0);
    for (Index c = 0; c < this->M; ++c)
    {
      if (!alive[c])
      {
        continue;
      }
      for (const auto& nb : this->Neighbors[c])
      {
        if (nb.first < this->F || alive[nb.first - this->F])
        {
          weight[c] += pairWeight(c, nb.first, nb.second);
        }
      }
    }
    using Entry = std::pair<double, Index>;
    std::priority_queue<Entry> heap; // max weight first, ties by the larger index
    for (Index c = 0; c < this->M; ++c)
    {
      if (alive[c])
      {
        heap.emplace(weight[c], c);
      }
    }
    while (count > target && !heap.empty())
    {
      const Entry top = heap.top();
      heap.pop();
      const Index c = top.second;
      if (!alive[c] || top.first != weight[c])
      {
        continue;
      }
      alive[c] = 0;
      --count;
      for (const auto& nb : this->Neighbors[c])
      {
        if (nb.first >= this->F)
        {
          const Index o = nb.first - this->F;
          if (alive[o])
          {
            weight[o] -= pairWeight(o, this->F + c, nb.second);
            heap.emplace(weight[o], o);
          }
        }
      }
    }
  }
  std::vector<Index> kept;
  kept.reserve(static_cast<std::size_t>(count));
  for (Index c = 0; c < this->M; ++c)
  {
    if (alive[c])
    {
      kept.push_back(this->Order[c]);
    }
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}
} // namespace solt
