// SPDX-License-Identifier: BSD-3-Clause
#include "AdaptiveElimination.h"

#include "WeightedElimination.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace solt
{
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
  // The grid's squared distances are those of (y - x), bit for bit those of (x - y).
  std::vector<std::pair<double, Index>> scratch;
  for (Index l = begin; l < end; ++l)
  {
    const Index i = this->F + this->Order[l];
    const double si = this->Sigma[i];
    this->Grid->CollectWithinRadius(i, si, scratch);
    auto& list = this->Neighbors[l];
    list.clear();
    std::size_t inside = 0;
    for (auto& q : scratch)
    {
      const double d = std::sqrt(q.first);
      q.first = d;
      inside += d < std::min(si, this->Sigma[q.second]) ? 1 : 0;
    }
    list.reserve(inside); // one allocation per list
    for (const auto& q : scratch)
    {
      const Index j = q.second;
      if (q.first < std::min(si, this->Sigma[j]))
      {
        list.emplace_back(
          j < this->F ? j : this->F + this->Rank[j - this->F], static_cast<float>(q.first));
      }
    }
    std::sort(list.begin(), list.end());
  }
}

//------------------------------------------------------------------------------
std::vector<AdaptiveElimination::Index> AdaptiveElimination::Eliminate(
  Index target, double exclusion)
{
  // The lists, one contiguous array in local order (each list released as it is copied):
  // the rounds below sweep them many times.
  std::vector<std::int64_t> offsets(static_cast<std::size_t>(this->M) + 1, 0);
  for (Index c = 0; c < this->M; ++c)
  {
    offsets[c + 1] = offsets[c] + static_cast<std::int64_t>(this->Neighbors[c].size());
  }
  std::vector<std::pair<Index, float>> flat(static_cast<std::size_t>(offsets[this->M]));
  for (Index c = 0; c < this->M; ++c)
  {
    std::copy(this->Neighbors[c].begin(), this->Neighbors[c].end(), flat.begin() + offsets[c]);
    std::vector<std::pair<Index, float>>().swap(this->Neighbors[c]);
  }
  // In local (cell-order) ids. alive: candidates still in the set.
  auto sigmaOf = [this](Index j) { return j < this->F ? this->Sigma[j] : this->LocalSigma[j - this->F]; };
  std::vector<std::uint8_t> alive(this->M, 1);
  this->For(this->M, [&](Index b, Index e) {
    for (Index c = b; c < e; ++c)
    {
      const double si = this->LocalSigma[c];
      for (std::int64_t q = offsets[c]; q < offsets[c + 1]; ++q)
      {
        const auto& nb = flat[q];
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
  // Pair radius min(sigma_c, sigma_j), the fixed samples weigh, rounds then the heap.
  struct Lists
  {
    const std::int64_t* Offsets;
    const std::pair<Index, float>* Flat;
    std::int32_t Size(Index c) const
    {
      return static_cast<std::int32_t>(this->Offsets[c + 1] - this->Offsets[c]);
    }
    Index Id(Index c, std::int32_t k) const { return this->Flat[this->Offsets[c] + k].first; }
    float Distance(Index c, std::int32_t k) const
    {
      return this->Flat[this->Offsets[c] + k].second;
    }
  };
  const double ratio = this->M > 0 ? static_cast<double>(std::max<Index>(0, target)) / this->M : 1.0;
  const double clampFactor = WeightedElimination::ClampOfPairRadius(ratio);
  const auto scale = [&](Index c, Index j) {
    const double sij = std::min(this->LocalSigma[c], sigmaOf(j));
    return std::make_pair(sij, clampFactor * sij);
  };
  if (!WeightedElimination::Eliminate(Lists{ offsets.data(), flat.data() }, this->F, this->M,
        alive, target, scale, this->For, true, this->Progress))
  {
    return {};
  }
  live.clear();
  for (Index c = 0; c < this->M; ++c)
  {
    if (alive[c])
    {
      live.push_back(c);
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
