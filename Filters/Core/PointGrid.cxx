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
namespace
{
// The 26 cells around a cell: the 6 sharing a face, the 12 sharing an edge, the 8
// sharing a corner.
constexpr int NeighborCellsNearestFirst[26][3] = { { -1, 0, 0 }, { 1, 0, 0 }, { 0, -1, 0 },
  { 0, 1, 0 }, { 0, 0, -1 }, { 0, 0, 1 }, { -1, -1, 0 }, { 1, -1, 0 }, { -1, 1, 0 },
  { 1, 1, 0 }, { -1, 0, -1 }, { 1, 0, -1 }, { -1, 0, 1 }, { 1, 0, 1 }, { 0, -1, -1 },
  { 0, 1, -1 }, { 0, -1, 1 }, { 0, 1, 1 }, { -1, -1, -1 }, { 1, -1, -1 }, { -1, 1, -1 },
  { 1, 1, -1 }, { -1, -1, 1 }, { 1, -1, 1 }, { -1, 1, 1 }, { 1, 1, 1 } };
} // namespace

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
// How much the cell of a point may differ from its box through the rounding of
// (x - Origin) / CellSize and of Origin + c CellSize: far more than a few ulps of the
// magnitudes involved.
double PointGrid::RoundingMargin(const double* x) const
{
  double scale = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    scale = std::max(scale,
      std::fabs(this->Origin[a]) + this->Dims[a] * this->CellSize + std::fabs(x[a]));
  }
  return 1e-12 * scale;
}

//------------------------------------------------------------------------------
// A lower bound of the squared distance from x to every point of cell c: the gap to the
// cell's box, less the rounding margin on each axis. The border cells are open outwards
// (they hold the points that the clamping of ClampedCell put there).
double PointGrid::CellGap2(const double* x, int cx, int cy, int cz, double margin) const
{
  const int c[3] = { cx, cy, cz };
  double gap2 = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double lo = this->Origin[a] + c[a] * this->CellSize;
    double gap = 0.0;
    if (c[a] > 0 && x[a] < lo)
    {
      gap = lo - x[a];
    }
    else if (c[a] + 1 < this->Dims[a] && x[a] > lo + this->CellSize)
    {
      gap = x[a] - (lo + this->CellSize);
    }
    gap = std::max(0.0, gap - margin);
    gap2 += gap * gap;
  }
  return gap2;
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
  const double margin = this->RoundingMargin(x);
  // Scans a cell unless it is farther (gap2: a lower bound of its squared distance)
  // than the k-th distance found so far: it then holds no better point.
  auto scanCellAt = [&](int cx, int cy, int cz, double gap2) {
    const std::int32_t cell = (cz * this->Dims[1] + cy) * this->Dims[0] + cx;
    const std::int32_t first = this->CellStart[cell], last = this->CellStart[cell + 1];
    if (first == last || (best.Full() && gap2 > best.Worst()))
    {
      return;
    }
    for (std::int32_t s = first; s < last; ++s)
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
  auto scanCell = [&](int cx, int cy, int cz) {
    scanCellAt(cx, cy, cz, best.Full() ? this->CellGap2(x, cx, cy, cz, margin) : 0.0);
  };
  if (k == 0)
  {
    return 0;
  }
  // Shells 0 and 1 nearest first: the own cell, then the face, edge and corner
  // neighbours, so that most of them are skipped on a surface. gap[a][o + 1]: the
  // squared distance from x to the face of its cell towards offset o on axis a (x is
  // inside its cell but for the rounding margin; a clamped x has no neighbour there).
  double gap[3][3];
  for (int a = 0; a < 3; ++a)
  {
    const double lo = this->Origin[a] + c[a] * this->CellSize;
    const double below = std::max(0.0, x[a] - lo - margin);
    const double above = std::max(0.0, lo + this->CellSize - x[a] - margin);
    gap[a][0] = below * below;
    gap[a][1] = 0.0;
    gap[a][2] = above * above;
  }
  scanCellAt(c[0], c[1], c[2], 0.0);
  for (const auto& o : NeighborCellsNearestFirst)
  {
    const int cx = c[0] + o[0], cy = c[1] + o[1], cz = c[2] + o[2];
    if (cx >= 0 && cy >= 0 && cz >= 0 && cx < this->Dims[0] && cy < this->Dims[1] &&
      cz < this->Dims[2])
    {
      scanCellAt(cx, cy, cz, gap[0][o[0] + 1] + gap[1][o[1] + 1] + gap[2][o[2] + 1]);
    }
  }
  const int maxR = std::max(this->Dims[0], std::max(this->Dims[1], this->Dims[2]));
  for (int r = 1; r <= maxR; ++r)
  {
    if (r > 1)
    {
      ForEachShellCell(c, r, this->Dims, scanCell);
    }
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
