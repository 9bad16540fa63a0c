// SPDX-License-Identifier: BSD-3-Clause
#include "AdaptiveElimination.h"

#include "GridShells.h"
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
  SampleElimination::ParallelFor parallelFor)
  : Points(points)
  , F(numFixed)
  , M(numCandidates)
  , Sigma(sigma)
  , For(SampleElimination::OrSequential(std::move(parallelFor)))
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
  this->LocalSigma.resize(numCandidates);
  this->For(numCandidates, [&](Index b, Index e) {
    for (Index l = b; l < e; ++l)
    {
      this->Rank[this->Order[l]] = l;
      this->LocalSigma[l] = sigma[numFixed + this->Order[l]];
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
    const double si = g.Sigma[s], r2 = si * si;
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = g.CellOf(x[a] - si, a);
      hi[a] = g.CellOf(x[a] + si, a);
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
            const double d = std::sqrt(dd);
            if (d < std::min(si, g.Sigma[t]))
            {
              writer.Add(g.Key[t], d);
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
    this->Grid->CollectWithinRadius(i, si, scratch);
    writer.Begin();
    for (const auto& q : scratch)
    {
      const double d = std::sqrt(q.first);
      const Index j = q.second;
      if (d < std::min(si, this->Sigma[j]))
      {
        writer.Add(j < this->F ? j : this->F + this->Rank[j - this->F], d);
      }
    }
    this->ListSize[l] = writer.End();
  }
}

//------------------------------------------------------------------------------
std::vector<AdaptiveElimination::Index> AdaptiveElimination::Eliminate(
  Index target, double exclusion)
{
  // In local (cell-order) ids. alive: candidates still in the set.
  auto sigmaOf = [this](Index j) {
    return j < this->F ? this->Sigma[j] : this->LocalSigma[j - this->F];
  };
  LargeVector<std::uint8_t> alive(this->M, 1);
  this->For(this->M, [&](Index b, Index e) {
    for (Index c = b; c < e; ++c)
    {
      // The fixed samples come first in a list (ids < F).
      const double si = this->LocalSigma[c];
      for (std::int32_t q = 0; q < this->ListSize[c] && this->List[c][q].first < this->F; ++q)
      {
        const Pair& nb = this->List[c][q];
        if (nb.second < exclusion * std::min(si, this->Sigma[nb.first]))
        {
          alive[c] = 0;
          break;
        }
      }
    }
  });
  // Pair radius min(sigma_c, sigma_j), the fixed samples weigh, rounds then the heap.
  struct Lists
  {
    const Pair* const* List;
    const std::int32_t* ListSize;
    std::int32_t Size(Index c) const { return this->ListSize[c]; }
    Index Id(Index c, std::int32_t k) const { return this->List[c][k].first; }
    float Distance(Index c, std::int32_t k) const { return this->List[c][k].second; }
  };
  const double ratio =
    this->M > 0 ? static_cast<double>(std::max<Index>(0, target)) / this->M : 1.0;
  const double clampFactor = WeightedElimination::ClampOfPairRadius(ratio);
  const auto scale = [&](Index c, Index j) {
    const double sij = std::min(this->LocalSigma[c], sigmaOf(j));
    return std::make_pair(sij, clampFactor * sij);
  };
  if (!WeightedElimination::Eliminate(Lists{ this->List.data(), this->ListSize.data() }, this->F,
        this->M, alive, target, scale, this->For, true, this->Progress))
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
  // The listed pairs of the candidates left: the smallest float distance first, the exact
  // double distance of those at or below it (rounding to float keeps the order).
  std::mutex mutex;
  double best = std::numeric_limits<double>::infinity();
  this->For(this->M, [&](Index b, Index e) {
    float smallest = std::numeric_limits<float>::infinity();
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
        const float d = this->List[c][q].second;
        if (d > smallest || (j >= this->F && !this->Left[j - this->F]))
        {
          continue;
        }
        smallest = d;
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
  return found < this->SmallestSigma ? found : -1.0;
}
} // namespace solt
