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
  , List(static_cast<std::size_t>(numCandidates), nullptr)
  , ListSize(static_cast<std::size_t>(numCandidates), 0)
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
  // A list is ordered by neighbour id. The grid scans its cells by increasing index and
  // each cell in its sorted order, and local ids follow that order, so the candidates
  // arrive sorted; only the few fixed samples (ids < F, before every candidate) need a
  // sort (a k-d tree fallback scans in another order: then the list is sorted whole).
  LargeVector<Pair> block;
  std::vector<std::pair<double, Index>> scratch;
  std::vector<Pair> fixed;
  for (Index l = begin; l < end; ++l)
  {
    if (l == begin + 64 && end - begin > 256)
    {
      // Reserve from the first lists (no regrowth copies; 25% margin).
      const double perCandidate = static_cast<double>(block.size()) / 64.0;
      block.reserve(static_cast<std::size_t>(1.25 * perCandidate * (end - begin)) + 64);
    }
    const Index i = this->F + this->Order[l];
    const double si = this->Sigma[i];
    this->Grid->CollectWithinRadius(i, si, scratch);
    const std::size_t first = block.size();
    fixed.clear();
    bool sorted = true;
    for (const auto& q : scratch)
    {
      const double d = std::sqrt(q.first);
      const Index j = q.second;
      if (d < std::min(si, this->Sigma[j]))
      {
        if (j < this->F)
        {
          fixed.emplace_back(j, static_cast<float>(d));
        }
        else
        {
          const Index id = this->F + this->Rank[j - this->F];
          sorted = sorted && (block.size() == first || block.back().first < id);
          block.emplace_back(id, static_cast<float>(d));
        }
      }
    }
    if (!sorted)
    {
      std::sort(block.begin() + static_cast<std::ptrdiff_t>(first), block.end());
    }
    if (!fixed.empty())
    {
      std::sort(fixed.begin(), fixed.end());
      block.insert(block.begin() + static_cast<std::ptrdiff_t>(first), fixed.begin(), fixed.end());
    }
    this->ListSize[l] = static_cast<std::int32_t>(block.size() - first);
  }
  // The block's buffer is final (moving the vector keeps it).
  std::size_t o = 0;
  for (Index l = begin; l < end; ++l)
  {
    this->List[l] = block.data() + o;
    o += static_cast<std::size_t>(this->ListSize[l]);
  }
  std::lock_guard<std::mutex> lock(this->BlocksMutex);
  this->Blocks.push_back(std::move(block));
}

//------------------------------------------------------------------------------
std::vector<AdaptiveElimination::Index> AdaptiveElimination::Eliminate(
  Index target, double exclusion)
{
  // In local (cell-order) ids. alive: candidates still in the set.
  auto sigmaOf = [this](Index j) { return j < this->F ? this->Sigma[j] : this->LocalSigma[j - this->F]; };
  std::vector<std::uint8_t> alive(this->M, 1);
  this->For(this->M, [&](Index b, Index e) {
    for (Index c = b; c < e; ++c)
    {
      const double si = this->LocalSigma[c];
      for (std::int32_t q = 0; q < this->ListSize[c]; ++q)
      {
        const Pair& nb = this->List[c][q];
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
    const Pair* const* List;
    const std::int32_t* ListSize;
    std::int32_t Size(Index c) const { return this->ListSize[c]; }
    Index Id(Index c, std::int32_t k) const { return this->List[c][k].first; }
    float Distance(Index c, std::int32_t k) const { return this->List[c][k].second; }
  };
  const double ratio = this->M > 0 ? static_cast<double>(std::max<Index>(0, target)) / this->M : 1.0;
  const double clampFactor = WeightedElimination::ClampOfPairRadius(ratio);
  const auto scale = [&](Index c, Index j) {
    const double sij = std::min(this->LocalSigma[c], sigmaOf(j));
    return std::make_pair(sij, clampFactor * sij);
  };
  if (!WeightedElimination::Eliminate(Lists{ this->List.data(), this->ListSize.data() }, this->F, this->M,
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
