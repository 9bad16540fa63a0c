// SPDX-License-Identifier: BSD-3-Clause
#include "PointGrid.h"

#include "GridShells.h"
#include "NearestSet.h"
#include "PointKdTree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace solt
{
//------------------------------------------------------------------------------
PointGrid::PointGrid(const double* points, Index n, double cellSize)
  : Points(points)
  , N(n)
  , CellSize(1.0)
{
  double lo[3] = { 0.0, 0.0, 0.0 }, hi[3] = { 0.0, 0.0, 0.0 };
  if (n > 0)
  {
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = hi[c] = points[c];
    }
  }
  for (Index i = 1; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = std::min(lo[c], points[3 * static_cast<std::size_t>(i) + c]);
      hi[c] = std::max(hi[c], points[3 * static_cast<std::size_t>(i) + c]);
    }
  }
  double ext[3];
  double maxExt = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    ext[c] = hi[c] - lo[c];
    maxExt = std::max(maxExt, ext[c]);
  }
  if (!(maxExt > 0.0))
  {
    maxExt = 1.0; // all points coincide: one cell
  }
  // About 2n cells over the box; dimensions below 1e-3 of the largest are flat.
  const double target = 2.0 * std::max<Index>(n, 1);
  int flatDims = 0;
  double volume = 1.0;
  for (double e : ext)
  {
    if (e > 1e-3 * maxExt)
    {
      volume *= e;
    }
    else
    {
      ++flatDims;
    }
  }
  const int activeDims = 3 - flatDims;
  this->CellSize = std::pow(volume / target, 1.0 / std::max(1, activeDims));
  if (cellSize > 0.0 && std::isfinite(cellSize))
  {
    this->CellSize = std::max(cellSize, maxExt * 1e-6);
  }
  if (!(this->CellSize > 0.0) || !std::isfinite(this->CellSize))
  {
    this->CellSize = maxExt;
  }
  std::int64_t cells = 1;
  for (int c = 0; c < 3; ++c)
  {
    const double d = std::floor(ext[c] / this->CellSize) + 1.0;
    this->Dims[c] = static_cast<int>(std::min(d, 1024.0 * 1024.0));
    cells *= this->Dims[c];
    this->Origin[c] = lo[c];
  }
  while (cells > 8 * static_cast<std::int64_t>(target) + 64)
  {
    // Guard against rounding on elongated boxes: coarsen until the grid is small.
    this->CellSize *= 1.25;
    cells = 1;
    for (int c = 0; c < 3; ++c)
    {
      this->Dims[c] = static_cast<int>(std::floor(ext[c] / this->CellSize) + 1.0);
      cells *= this->Dims[c];
    }
  }

  // Counting sort of the points into cells.
  this->CellStart.assign(static_cast<std::size_t>(cells) + 1, 0);
  LargeVector<std::int32_t> cellOf(n);
  for (Index i = 0; i < n; ++i)
  {
    int c[3];
    this->CellOf(points + 3 * static_cast<std::size_t>(i), c);
    cellOf[i] = (c[2] * this->Dims[1] + c[1]) * this->Dims[0] + c[0];
    ++this->CellStart[cellOf[i] + 1];
  }
  for (std::int64_t c = 0; c < cells; ++c)
  {
    this->CellStart[c + 1] += this->CellStart[c];
  }
  // The mean load of a point's own cell, sum of count^2 / n: a few tens on a surface.
  double load = 0.0;
  for (std::int64_t c = 0; c < cells; ++c)
  {
    const double count = this->CellStart[c + 1] - this->CellStart[c];
    load += count * count;
  }
  if (n > 0 && load / n > UnbalancedCellLoad)
  {
    this->Tree.reset(new PointKdTree(points, n));
  }
  this->Sorted.resize(3 * static_cast<std::size_t>(n));
  this->SortedIds.resize(n);
  LargeVector<std::int32_t> cursor(this->CellStart.begin(), this->CellStart.end() - 1);
  for (Index i = 0; i < n; ++i)
  {
    const std::int32_t slot = cursor[cellOf[i]]++;
    this->SortedIds[slot] = i;
    for (int c = 0; c < 3; ++c)
    {
      this->Sorted[3 * static_cast<std::size_t>(slot) + c] =
        points[3 * static_cast<std::size_t>(i) + c];
    }
  }
}

//------------------------------------------------------------------------------
void PointGrid::CellOf(const double* x, int c[3]) const
{
  for (int k = 0; k < 3; ++k)
  {
    c[k] = ClampedCell((x[k] - this->Origin[k]) / this->CellSize, this->Dims[k]);
  }
}

//------------------------------------------------------------------------------
int PointGrid::FindKNearest(const double* x, Index i, int k, Index* ids, double* d2) const
{
  if (this->Tree)
  {
    return this->Tree->FindKNearest(x, i, k, ids, d2);
  }
  int c[3];
  this->CellOf(x, c);
  NearestSet best(k); // top-k by (squared distance, id)
  k = best.K;
  auto scanCell = [&](int cx, int cy, int cz) {
    const std::int32_t cell = (cz * this->Dims[1] + cy) * this->Dims[0] + cx;
    for (std::int32_t s = this->CellStart[cell]; s < this->CellStart[cell + 1]; ++s)
    {
      const Index id = this->SortedIds[s];
      if (id == i)
      {
        continue;
      }
      const double* y = this->Sorted.data() + 3 * static_cast<std::size_t>(s);
      const double dx = y[0] - x[0], dy = y[1] - x[1], dz = y[2] - x[2];
      best.Offer(dx * dx + dy * dy + dz * dz, id);
    }
  };
  if (k == 0)
  {
    return 0;
  }
  const int maxR = std::max(this->Dims[0], std::max(this->Dims[1], this->Dims[2]));
  for (int r = 0; r <= maxR; ++r)
  {
    ForEachShellCell(c, r, this->Dims, scanCell);
    bool covered;
    const double bound = ShellBound(x, c, r, this->Dims, this->Origin, this->CellSize, &covered);
    if (covered || (best.Full() && best.Worst() <= bound * bound))
    {
      break;
    }
  }
  return best.Write(ids, d2);
}

//------------------------------------------------------------------------------
void PointGrid::ScanWithinRadius(const double* x, Index i, double r,
  std::vector<std::pair<double, Index>>& scratch) const
{
  const double r2 = r * r;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    // Clamping is monotonic: the clamped range holds every cell the ball meets, also
    // for an x outside the grid.
    lo[a] = ClampedCell((x[a] - r - this->Origin[a]) / this->CellSize, this->Dims[a]);
    hi[a] = ClampedCell((x[a] + r - this->Origin[a]) / this->CellSize, this->Dims[a]);
  }
  for (int cz = lo[2]; cz <= hi[2]; ++cz)
  {
    for (int cy = lo[1]; cy <= hi[1]; ++cy)
    {
      for (int cx = lo[0]; cx <= hi[0]; ++cx)
      {
        const std::int32_t cell = (cz * this->Dims[1] + cy) * this->Dims[0] + cx;
        for (std::int32_t s = this->CellStart[cell]; s < this->CellStart[cell + 1]; ++s)
        {
          const Index id = this->SortedIds[s];
          const double* y = this->Sorted.data() + 3 * static_cast<std::size_t>(s);
          const double dx = y[0] - x[0], dy = y[1] - x[1], dz = y[2] - x[2];
          const double d = dx * dx + dy * dy + dz * dz;
          if (id != i && d <= r2)
          {
            scratch.emplace_back(d, id);
          }
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
void PointGrid::CollectWithinRadius(
  const double* x, Index exclude, double r, std::vector<std::pair<double, Index>>& out) const
{
  if (this->N == 0 || !(r >= 0.0))
  {
    return;
  }
  if (this->Tree)
  {
    this->Tree->FindWithinRadius(x, exclude, r * r, out);
  }
  else
  {
    this->ScanWithinRadius(x, exclude, r, out);
  }
}

//------------------------------------------------------------------------------
void PointGrid::CollectWithinRadius(
  Index i, double r, std::vector<std::pair<double, Index>>& scratch) const
{
  scratch.clear();
  this->CollectWithinRadius(this->Points + 3 * static_cast<std::size_t>(i), i, r, scratch);
}

//------------------------------------------------------------------------------
int PointGrid::FindWithinRadius(Index i, double r, int cap, Index* ids, bool* truncated,
  std::vector<std::pair<double, Index>>& scratch) const
{
  const double* x = this->Points + 3 * static_cast<std::size_t>(i);
  const double r2 = r * r;
  scratch.clear();
  if (this->Tree)
  {
    this->Tree->FindWithinRadius(x, i, r2, scratch);
  }
  else
  {
    this->ScanWithinRadius(x, i, r, scratch);
  }
  const std::size_t keep = std::min<std::size_t>(scratch.size(), static_cast<std::size_t>(cap));
  if (keep == scratch.size())
  {
    std::sort(scratch.begin(), scratch.end()); // same order, much faster than a heap
  }
  else if (keep > 0)
  {
    std::partial_sort(scratch.begin(), scratch.begin() + keep, scratch.end());
  }
  for (std::size_t j = 0; j < keep; ++j)
  {
    ids[j] = scratch[j].second;
  }
  if (truncated)
  {
    *truncated = scratch.size() > keep;
  }
  return static_cast<int>(keep);
}
} // namespace solt
