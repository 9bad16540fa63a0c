// SPDX-License-Identifier: BSD-3-Clause
#include "AdaptiveElimination.h"

#include "CountRadiusSearch.h"
#include "GridShells.h"
#include "VaryingRadiusPass.h"
#include "WeightedElimination.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace solt
{
//------------------------------------------------------------------------------
struct AdaptiveElimination::Cells
{
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Size = 1.0;
  int Dims[3] = { 1, 1, 1 };
  LargeVector<std::int32_t> Start; // cells + 1
  LargeVector<double> XYZ;         // 3 per sorted point
  LargeVector<double> Sigma;       // per sorted point
  LargeVector<Index> Key;          // per sorted point: fixed id, or F + local id
  LargeVector<Index> Ids;          // per sorted point: the input id
  std::vector<std::int32_t> Slot;  // per local candidate: its sorted position
  double Load = 0.0;               // sum of count^2 / n (PointGrid's balance measure)

  int CellOf(double x, int axis) const
  {
    return ClampedCell((x - this->Origin[axis]) / this->Size, this->Dims[axis]);
  }

  // The distance from coordinate x to the slab of cell c along axis, less margin, at least
  // 0 (the first and last cells are open outward: clamping puts everything beyond there).
  double Gap(double x, int c, int axis, double margin) const
  {
    const double c0 = this->Origin[axis] + c * this->Size;
    const double below = c > 0 ? c0 - x : 0.0;
    const double above = c + 1 < this->Dims[axis] ? x - (c0 + this->Size) : 0.0;
    return std::max(0.0, std::max(below, above) - margin);
  }

  // PointGrid(points, n, cellSize)'s cells: the same origin, size and dimensions, and the
  // same stable counting sort, so the same order.
  Cells(const double* points, Index n, double cellSize)
  {
    double lo[3] = { 0.0, 0.0, 0.0 }, hi[3] = { 0.0, 0.0, 0.0 };
    for (int c = 0; c < 3 && n > 0; ++c)
    {
      lo[c] = hi[c] = points[c];
    }
    for (Index i = 1; i < n; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        lo[c] = std::min(lo[c], points[3 * static_cast<std::size_t>(i) + c]);
        hi[c] = std::max(hi[c], points[3 * static_cast<std::size_t>(i) + c]);
      }
    }
    double ext[3], maxExt = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      ext[c] = hi[c] - lo[c];
      maxExt = std::max(maxExt, ext[c]);
      this->Origin[c] = lo[c];
    }
    maxExt = maxExt > 0.0 ? maxExt : 1.0;
    this->Size = std::max(cellSize, maxExt * 1e-6);
    const double target = 2.0 * std::max<Index>(n, 1);
    std::int64_t cells = 1;
    for (int c = 0; c < 3; ++c)
    {
      const double d = std::floor(ext[c] / this->Size) + 1.0;
      this->Dims[c] = static_cast<int>(std::min(d, 1024.0 * 1024.0));
      cells *= this->Dims[c];
    }
    while (cells > 8 * static_cast<std::int64_t>(target) + 64)
    {
      this->Size *= 1.25;
      cells = 1;
      for (int c = 0; c < 3; ++c)
      {
        this->Dims[c] = static_cast<int>(std::floor(ext[c] / this->Size) + 1.0);
        cells *= this->Dims[c];
      }
    }
    this->Start.assign(static_cast<std::size_t>(cells) + 1, 0);
    LargeVector<std::int32_t> cellOf(static_cast<std::size_t>(n));
    for (Index i = 0; i < n; ++i)
    {
      const double* x = points + 3 * static_cast<std::size_t>(i);
      cellOf[i] = (this->CellOf(x[2], 2) * this->Dims[1] + this->CellOf(x[1], 1)) * this->Dims[0] +
        this->CellOf(x[0], 0);
      ++this->Start[cellOf[i] + 1];
    }
    for (std::int64_t c = 0; c < cells; ++c)
    {
      const double count = this->Start[c + 1];
      this->Load += count * count;
      this->Start[c + 1] += this->Start[c];
    }
    this->Load /= std::max<Index>(n, 1);
    // The stable scatter with Start[c] as cell c's cursor (no copy of the cells' array):
    // it ends at cell c + 1's start; the shift by one entry restores the starts.
    this->Ids.resize(static_cast<std::size_t>(n));
    for (Index i = 0; i < n; ++i)
    {
      this->Ids[this->Start[cellOf[i]]++] = i;
    }
    std::copy_backward(this->Start.begin(), this->Start.end() - 1, this->Start.end());
    this->Start[0] = 0;
  }
};

//------------------------------------------------------------------------------
AdaptiveElimination::AdaptiveElimination(
  const double* points, Index numFixed, Index numCandidates, const double* sigma,
  SampleElimination::ParallelFor parallelFor, double listFactor)
  : Points(points)
  , F(numFixed)
  , M(numCandidates)
  , Sigma(sigma)
  , For(SampleElimination::OrSequential(std::move(parallelFor)))
  , ListFactor(std::isnan(listFactor) ? 1.0 : std::max(0.5, std::min(1.0, listFactor)))
  , List(static_cast<std::size_t>(numCandidates), nullptr)
  , ListSize(static_cast<std::size_t>(numCandidates), 0)
{
  const Index n = numFixed + numCandidates;
  double hi = 0.0, lo = n > 0 ? sigma[0] : 0.0;
  for (Index i = 0; i < n; ++i)
  {
    hi = std::max(hi, sigma[i]);
    lo = std::min(lo, sigma[i]);
  }
  this->SmallestSigma = lo;
  // Cells of the largest interaction radius: a query scans at most 3 x 3 x 3 cells (cells
  // of the smallest radius, half of it at the default FeatureDensityFactor, made every
  // query scan 5 x 5 x 5 cells, mostly empty).
  const LargeVector<Index>* sortedIds = nullptr;
  if (hi > 0.0 && std::isfinite(hi))
  {
    this->Sorted.reset(new Cells(points, n, hi));
    sortedIds = &this->Sorted->Ids;
  }
  if (!this->Sorted || this->Sorted->Load > PointGrid::UnbalancedCellLoad)
  {
    this->Sorted.reset();
    this->Grid.reset(new PointGrid(points, n, hi > 0.0 ? hi : 0.0));
    sortedIds = &this->Grid->GetSortedIds();
  }
  this->Order.reserve(numCandidates);
  for (const Index id : *sortedIds)
  {
    if (id >= numFixed)
    {
      this->Order.push_back(id - numFixed);
    }
  }
  this->Rank.assign(numCandidates, 0);
  this->For(numCandidates, [&](Index b, Index e) {
    for (Index l = b; l < e; ++l)
    {
      this->Rank[this->Order[l]] = l;
    }
  });
  if (this->Sorted)
  {
    Cells& cells = *this->Sorted;
    cells.XYZ.resize(3 * static_cast<std::size_t>(n));
    cells.Sigma.resize(static_cast<std::size_t>(n));
    cells.Key.resize(static_cast<std::size_t>(n));
    cells.Slot.resize(static_cast<std::size_t>(numCandidates));
    this->For(n, [&](Index b, Index e) {
      for (Index s = b; s < e; ++s)
      {
        const Index id = cells.Ids[s];
        std::copy_n(points + 3 * static_cast<std::size_t>(id), 3,
          &cells.XYZ[3 * static_cast<std::size_t>(s)]);
        cells.Sigma[s] = sigma[id];
        if (id < numFixed)
        {
          cells.Key[s] = id;
        }
        else
        {
          const Index l = this->Rank[id - numFixed];
          cells.Key[s] = numFixed + l;
          cells.Slot[l] = s;
        }
      }
    });
  }
}

AdaptiveElimination::~AdaptiveElimination() = default;

//------------------------------------------------------------------------------
void AdaptiveElimination::BuildNeighbors(Index begin, Index end)
{
  // A list is ordered by neighbour id. The cells are scanned by increasing index and each
  // cell in its sorted order, and local ids follow that order, so the candidates arrive
  // sorted; only the few fixed samples (ids < F, before every candidate) need a sort (a k-d
  // tree fallback scans in another order: then the list is sorted whole).
  LargeVector<Pair> block;
  if (this->Sorted)
  {
    this->BuildFromCells(begin, end, block);
  }
  else
  {
    this->BuildFromGrid(begin, end, block);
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

namespace
{
// Appends the list of one candidate from its hits: candidates (ids >= numFixed) in the
// order found, fixed samples sorted in front; the candidates sorted when not found in order.
struct ListWriter
{
  LargeVector<std::pair<std::int32_t, float>>& Block;
  std::vector<std::pair<std::int32_t, float>> Fixed;
  std::size_t First = 0;
  bool InOrder = true;
  std::int32_t NumFixed;

  void Begin()
  {
    this->First = this->Block.size();
    this->Fixed.clear();
    this->InOrder = true;
  }
  void Add(std::int32_t id, double d)
  {
    if (id < this->NumFixed)
    {
      this->Fixed.emplace_back(id, static_cast<float>(d));
      return;
    }
    this->InOrder =
      this->InOrder && (this->Block.size() == this->First || this->Block.back().first < id);
    this->Block.emplace_back(id, static_cast<float>(d));
  }
  std::int32_t End()
  {
    if (!this->InOrder)
    {
      std::sort(this->Block.begin() + static_cast<std::ptrdiff_t>(this->First), this->Block.end());
    }
    if (!this->Fixed.empty())
    {
      std::sort(this->Fixed.begin(), this->Fixed.end());
      this->Block.insert(this->Block.begin() + static_cast<std::ptrdiff_t>(this->First),
        this->Fixed.begin(), this->Fixed.end());
    }
    return static_cast<std::int32_t>(this->Block.size() - this->First);
  }
};

void ReserveFromFirst(LargeVector<std::pair<std::int32_t, float>>& block, std::int32_t done,
  std::int32_t count)
{
  if (done == 64 && count > 256)
  {
    // Reserve from the first lists (no regrowth copies; 25% margin).
    const double perCandidate = static_cast<double>(block.size()) / 64.0;
    block.reserve(static_cast<std::size_t>(1.25 * perCandidate * count) + 64);
  }
}
} // namespace

//------------------------------------------------------------------------------
void AdaptiveElimination::BuildFromCells(Index begin, Index end, LargeVector<Pair>& block)
{
  // The cells PointGrid::CollectWithinRadius scans, in its order and with its squared
  // distances (y - x), less the rows and row ends the ball cannot reach (tested with a
  // margin of 1e-7 cells for rounding): the same hits.
  const Cells& g = *this->Sorted;
  const double margin = 1e-7 * g.Size;
  ListWriter writer{ block, {}, 0, true, this->F };
  for (Index l = begin; l < end; ++l)
  {
    ReserveFromFirst(block, l - begin, end - begin);
    const std::int32_t s = g.Slot[l];
    const double* x = &g.XYZ[3 * static_cast<std::size_t>(s)];
    const double si = g.Sigma[s], ri = this->ListFactor * si, r2 = ri * ri;
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = g.CellOf(x[a] - ri, a);
      hi[a] = g.CellOf(x[a] + ri, a);
    }
    writer.Begin();
    for (int cz = lo[2]; cz <= hi[2]; ++cz)
    {
      const double gz = g.Gap(x[2], cz, 2, margin);
      for (int cy = lo[1]; cy <= hi[1]; ++cy)
      {
        const double gy = g.Gap(x[1], cy, 1, margin);
        const double rest = r2 - gy * gy - gz * gz;
        if (rest < 0.0)
        {
          continue;
        }
        const double w = std::sqrt(rest) + margin;
        const int x0 = std::max(lo[0], g.CellOf(x[0] - w, 0));
        const int x1 = std::min(hi[0], g.CellOf(x[0] + w, 0));
        const std::int32_t row = (cz * g.Dims[1] + cy) * g.Dims[0];
        if (x0 > x1)
        {
          continue;
        }
        const std::int32_t t1 = g.Start[row + x1 + 1];
        for (std::int32_t t = g.Start[row + x0]; t < t1; ++t)
        {
          const double* y = &g.XYZ[3 * static_cast<std::size_t>(t)];
          const double dx = y[0] - x[0], dy = y[1] - x[1], dz = y[2] - x[2];
          const double dd = dx * dx + dy * dy + dz * dz;
          if (dd <= r2 && t != s)
          {
            const double d = std::sqrt(dd), sij = std::min(si, g.Sigma[t]);
            if (d < this->ListFactor * sij)
            {
              writer.Add(g.Key[t], d / sij);
            }
          }
        }
      }
    }
    this->ListSize[l] = writer.End();
  }
}

//------------------------------------------------------------------------------
void AdaptiveElimination::BuildFromGrid(Index begin, Index end, LargeVector<Pair>& block)
{
  // The grid's squared distances are those of (y - x), bit for bit those of (x - y).
  std::vector<std::pair<double, Index>> scratch;
  ListWriter writer{ block, {}, 0, true, this->F };
  for (Index l = begin; l < end; ++l)
  {
    ReserveFromFirst(block, l - begin, end - begin);
    const Index i = this->F + this->Order[l];
    const double si = this->Sigma[i];
    this->Grid->CollectWithinRadius(i, this->ListFactor * si, scratch);
    writer.Begin();
    for (const auto& q : scratch)
    {
      const double d = std::sqrt(q.first);
      const Index j = q.second;
      const double sij = std::min(si, this->Sigma[j]);
      if (d < this->ListFactor * sij)
      {
        writer.Add(j < this->F ? j : this->F + this->Rank[j - this->F], d / sij);
      }
    }
    this->ListSize[l] = writer.End();
  }
}

//------------------------------------------------------------------------------
double AdaptiveElimination::ListFactorFor(double factor, double exclusion)
{
  const double reach = SampleElimination::ExpectedRelativeDistance(factor);
  return std::max(exclusion, std::min(1.0, 1.1 * reach));
}

//------------------------------------------------------------------------------
bool AdaptiveElimination::DistancePasses(Index target, LargeVector<std::uint8_t>& alive)
{
  const Index available = static_cast<Index>(std::count(alive.begin(), alive.end(), 1));
  if (available <= target || target <= 0)
  {
    return true;
  }
  VaryingRadiusPass pass{ this->List.data(), this->ListSize.data(), this->F, this->M, this->For };
  int done = 0; // passes run, for the progress share
  // The largest alpha tried whose pass keeps at least target, stopping early once a pass
  // keeps at most tolerance x target (SampleElimination::SearchDistance's steps).
  auto search = [&](const LargeVector<std::uint8_t>& in, double alpha, double tolerance,
                  LargeVector<std::uint8_t>& best, Index& bestCount) {
    double bestAlpha = 0.0;
    bestCount = 0;
    CountRadiusSearch step{ this->ListFactor };
    LargeVector<std::uint8_t> kept;
    alpha = std::min(alpha, this->ListFactor);
    for (int k = 0; k < 8; ++k)
    {
      const Index count = pass.Run(static_cast<float>(alpha), in, kept);
      ++done;
      if (this->Progress && !this->Progress(0.25 * done / (done + 4.0)))
      {
        return -1.0;
      }
      if (count >= target && alpha > bestAlpha)
      {
        bestAlpha = alpha;
        best.swap(kept);
        bestCount = count;
        if (count <= tolerance * target || alpha >= this->ListFactor)
        {
          break;
        }
      }
      if (count <= 0)
      {
        alpha *= 0.5;
        continue;
      }
      alpha = step.Next(alpha, static_cast<double>(count), static_cast<double>(target));
    }
    return bestAlpha;
  };
  // 1. Over all the candidates left by the exclusion, aimed a little low (a surplus of a
  // few percent).
  const double factor = static_cast<double>(available) / target;
  const double guess = std::max(0.3, 0.99 * SampleElimination::ExpectedRelativeDistance(factor));
  LargeVector<std::uint8_t> first, second;
  Index firstCount = 0, secondCount = 0;
  const double a1 = search(alive, guess, 1.07, first, firstCount);
  if (a1 < 0.0)
  {
    return false;
  }
  if (a1 == 0.0)
  {
    return true; // no pass kept the target: the weighted elimination removes it all
  }
  // 2. Among those, on to the largest alpha that still keeps the target (cheap passes: a
  // few conflicts each), then the weighted elimination of at most about 1%.
  const double start = a1 * std::sqrt(static_cast<double>(firstCount) / (1.005 * target));
  const double a2 = firstCount <= 1.01 * target
    ? 0.0
    : search(first, std::max(a1, start), 1.01, second, secondCount);
  if (a2 < 0.0)
  {
    return false;
  }
  alive.swap(a2 > a1 ? second : first);
  this->PassDistance = std::max(a1, a2);
  return true;
}

//------------------------------------------------------------------------------
std::vector<AdaptiveElimination::Index> AdaptiveElimination::Eliminate(
  Index target, double exclusion)
{
  // In local (cell-order) ids. alive: candidates still in the set. The fixed samples come
  // first in a list (ids < F); the lists hold relative distances d / sigma_ij.
  LargeVector<std::uint8_t> alive(this->M, 1);
  this->For(this->M, [&](Index b, Index e) {
    for (Index c = b; c < e; ++c)
    {
      for (std::int32_t q = 0; q < this->ListSize[c] && this->List[c][q].first < this->F; ++q)
      {
        if (this->List[c][q].second < exclusion)
        {
          alive[c] = 0;
          break;
        }
      }
    }
  });
  target = std::max<Index>(0, target);
  if (this->Passes && !this->DistancePasses(target, alive))
  {
    return {};
  }
  // Pair radius sigma_ij (1 in the lists' relative distances), the fixed samples weigh,
  // rounds then the heap; Yuksel's clamp from the share of the candidates kept.
  struct Lists
  {
    const Pair* const* List;
    const std::int32_t* ListSize;
    std::int32_t Size(Index c) const { return this->ListSize[c]; }
    Index Id(Index c, std::int32_t k) const { return this->List[c][k].first; }
    float Distance(Index c, std::int32_t k) const { return this->List[c][k].second; }
  };
  const Index entering = static_cast<Index>(std::count(alive.begin(), alive.end(), 1));
  const double ratio = entering > 0 ? static_cast<double>(target) / entering : 1.0;
  const auto scale = [clamp = WeightedElimination::ClampOfPairRadius(ratio)](Index, Index) {
    return std::make_pair(1.0, clamp);
  };
  const double passShare = this->Passes ? 0.25 : 0.0;
  std::function<bool(double)> progress;
  if (this->Progress)
  {
    progress = [this, passShare](double f) {
      return this->Progress(passShare + (1.0 - passShare) * f);
    };
  }
  if (!WeightedElimination::Eliminate(Lists{ this->List.data(), this->ListSize.data() }, this->F,
        this->M, alive, target, scale, this->For, true, progress))
  {
    return {};
  }
  this->Left = alive;
  std::vector<Index> kept; // input ids of the candidates left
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

//------------------------------------------------------------------------------
double AdaptiveElimination::MinimumDistance() const
{
  if (this->Left.size() != static_cast<std::size_t>(this->M))
  {
    return -1.0;
  }
  auto at = [this](Index j) {
    return this->Points +
      3 * static_cast<std::size_t>(j < this->F ? j : this->F + this->Order[j - this->F]);
  };
  // The listed pairs of the candidates left (relative distances in the lists: every such
  // pair's exact double distance).
  std::mutex mutex;
  double best = std::numeric_limits<double>::infinity();
  this->For(this->M, [&](Index b, Index e) {
    double exact = std::numeric_limits<double>::infinity();
    for (Index c = b; c < e; ++c)
    {
      if (!this->Left[c])
      {
        continue;
      }
      const double* x = at(this->F + c);
      for (std::int32_t q = 0; q < this->ListSize[c]; ++q)
      {
        const Index j = this->List[c][q].first;
        if (j >= this->F && !this->Left[j - this->F])
        {
          continue;
        }
        const double* y = at(j);
        const double dx = y[0] - x[0], dy = y[1] - x[1], dz = y[2] - x[2];
        exact = std::min(exact, std::sqrt(dx * dx + dy * dy + dz * dz));
      }
    }
    std::lock_guard<std::mutex> lock(mutex);
    best = std::min(best, exact);
  });
  // The fixed samples among themselves (not listed).
  double fixedBest = std::numeric_limits<double>::infinity();
  if (this->F >= 2)
  {
    const PointGrid grid(this->Points, this->F);
    std::vector<double> nearest(static_cast<std::size_t>(this->F), fixedBest);
    this->For(this->F, [&](Index b, Index e) {
      for (Index i = b; i < e; ++i)
      {
        PointGrid::Index id;
        double d2 = 0.0;
        if (grid.FindKNearest(i, 1, &id, &d2))
        {
          nearest[i] = std::sqrt(d2);
        }
      }
    });
    fixedBest = *std::min_element(nearest.begin(), nearest.end());
  }
  const double found = std::min(best, fixedBest);
  return found < this->ListFactor * this->SmallestSigma ? found : -1.0;
}
} // namespace solt
