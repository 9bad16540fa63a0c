// SPDX-License-Identifier: BSD-3-Clause
#include "TriangleGrid.h"

#include "GridShells.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace solt
{
namespace
{
inline double Dot3(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
}

//------------------------------------------------------------------------------
double PointTriangleDistance2(
  const double* p, const double* a, const double* b, const double* c, double* q)
{
  // Ericson 5.1.5: closest point by Voronoi regions of the triangle.
  double ab[3], ac[3], ap[3], r[3];
  for (int k = 0; k < 3; ++k)
  {
    ab[k] = b[k] - a[k];
    ac[k] = c[k] - a[k];
    ap[k] = p[k] - a[k];
  }
  auto finish = [&](const double* x) {
    double d = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      d += (p[k] - x[k]) * (p[k] - x[k]);
      if (q)
      {
        q[k] = x[k];
      }
    }
    return d;
  };
  const double d1 = Dot3(ab, ap), d2 = Dot3(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return finish(a);
  }
  double bp[3];
  for (int k = 0; k < 3; ++k)
  {
    bp[k] = p[k] - b[k];
  }
  const double d3 = Dot3(ab, bp), d4 = Dot3(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return finish(b);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double v = (d1 - d3) > 0.0 ? d1 / (d1 - d3) : 0.0;
    for (int k = 0; k < 3; ++k)
    {
      r[k] = a[k] + v * ab[k];
    }
    return finish(r);
  }
  double cp[3];
  for (int k = 0; k < 3; ++k)
  {
    cp[k] = p[k] - c[k];
  }
  const double d5 = Dot3(ab, cp), d6 = Dot3(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return finish(c);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double w = (d2 - d6) > 0.0 ? d2 / (d2 - d6) : 0.0;
    for (int k = 0; k < 3; ++k)
    {
      r[k] = a[k] + w * ac[k];
    }
    return finish(r);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double den = (d4 - d3) + (d5 - d6);
    const double w = den > 0.0 ? (d4 - d3) / den : 0.0;
    for (int k = 0; k < 3; ++k)
    {
      r[k] = b[k] + w * (c[k] - b[k]);
    }
    return finish(r);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0))
  {
    // Degenerate (zero-area) triangle that escaped the edge regions: nearest vertex.
    return std::min(finish(a), std::min(finish(b), finish(c)));
  }
  const double denom = 1.0 / sum;
  const double v = vb * denom, w = vc * denom;
  for (int k = 0; k < 3; ++k)
  {
    r[k] = a[k] + ab[k] * v + ac[k] * w;
  }
  return finish(r);
}

//------------------------------------------------------------------------------
TriangleGrid::TriangleGrid(const double* points, const Index* triangles, std::int64_t numTriangles)
  : Points(points)
  , Triangles(triangles)
  , NumTriangles(numTriangles)
  , CellSize(1.0)
{
  double lo[3] = { 0.0, 0.0, 0.0 }, hi[3] = { 0.0, 0.0, 0.0 };
  double edgeSum = 0.0;
  for (std::int64_t t = 0; t < numTriangles; ++t)
  {
    for (int v = 0; v < 3; ++v)
    {
      const double* x = points + 3 * static_cast<std::size_t>(triangles[3 * t + v]);
      const double* y = points + 3 * static_cast<std::size_t>(triangles[3 * t + (v + 1) % 3]);
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = (t == 0 && v == 0) ? x[k] : std::min(lo[k], x[k]);
        hi[k] = (t == 0 && v == 0) ? x[k] : std::max(hi[k], x[k]);
      }
      edgeSum += std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
        (x[2] - y[2]) * (x[2] - y[2]));
    }
  }
  double maxExt = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    maxExt = std::max(maxExt, hi[k] - lo[k]);
    this->Origin[k] = lo[k];
  }
  // Cells about twice the mean edge length, but no more than ~4 cells per triangle.
  const double meanEdge = numTriangles > 0 ? edgeSum / (3.0 * numTriangles) : 1.0;
  this->CellSize = std::max(2.0 * meanEdge, maxExt * 1e-6);
  if (!(this->CellSize > 0.0) || !std::isfinite(this->CellSize))
  {
    this->CellSize = 1.0;
  }
  std::int64_t cells = 0;
  for (;;)
  {
    cells = 1;
    for (int k = 0; k < 3; ++k)
    {
      this->Dims[k] = static_cast<int>(std::floor((hi[k] - lo[k]) / this->CellSize) + 1.0);
      cells *= this->Dims[k];
    }
    if (cells <= 4 * std::max<std::int64_t>(numTriangles, 1) + 64)
    {
      break;
    }
    this->CellSize *= 1.26;
  }
  // Two passes: count the cells of each triangle's box, then fill.
  this->CellStart.assign(static_cast<std::size_t>(cells) + 1, 0);
  auto forCells = [&](std::int64_t t, auto&& f) {
    double tlo[3], thi[3];
    for (int k = 0; k < 3; ++k)
    {
      tlo[k] = std::numeric_limits<double>::infinity();
      thi[k] = -tlo[k];
    }
    for (int v = 0; v < 3; ++v)
    {
      const double* x = points + 3 * static_cast<std::size_t>(triangles[3 * t + v]);
      for (int k = 0; k < 3; ++k)
      {
        tlo[k] = std::min(tlo[k], x[k]);
        thi[k] = std::max(thi[k], x[k]);
      }
    }
    int c0[3], c1[3];
    this->CellOf(tlo, c0);
    this->CellOf(thi, c1);
    for (int z = c0[2]; z <= c1[2]; ++z)
    {
      for (int y = c0[1]; y <= c1[1]; ++y)
      {
        for (int x = c0[0]; x <= c1[0]; ++x)
        {
          f((static_cast<std::int64_t>(z) * this->Dims[1] + y) * this->Dims[0] + x);
        }
      }
    }
  };
  for (std::int64_t t = 0; t < numTriangles; ++t)
  {
    forCells(t, [this](std::int64_t cell) { ++this->CellStart[cell + 1]; });
  }
  for (std::int64_t c = 0; c < cells; ++c)
  {
    this->CellStart[c + 1] += this->CellStart[c];
  }
  this->CellTriangles.resize(static_cast<std::size_t>(this->CellStart[cells]));
  LargeVector<std::int64_t> cursor(this->CellStart.begin(), this->CellStart.end() - 1);
  for (std::int64_t t = 0; t < numTriangles; ++t)
  {
    forCells(t, [&](std::int64_t cell) { this->CellTriangles[cursor[cell]++] = t; });
  }
}

//------------------------------------------------------------------------------
void TriangleGrid::CellOf(const double* x, int c[3]) const
{
  for (int k = 0; k < 3; ++k)
  {
    c[k] = ClampedCell((x[k] - this->Origin[k]) / this->CellSize, this->Dims[k]);
  }
}

//------------------------------------------------------------------------------
double TriangleGrid::Closest(const double* x, std::int64_t* triangle, double* q) const
{
  double best = std::numeric_limits<double>::infinity();
  std::int64_t bestId = -1;
  if (this->NumTriangles == 0)
  {
    if (triangle)
    {
      *triangle = -1;
    }
    return best;
  }
  int c[3];
  this->CellOf(x, c);
  auto scan = [&](int cx, int cy, int cz) {
    const std::int64_t cell = (static_cast<std::int64_t>(cz) * this->Dims[1] + cy) * this->Dims[0] + cx;
    for (std::int64_t s = this->CellStart[cell]; s < this->CellStart[cell + 1]; ++s)
    {
      const std::int64_t t = this->CellTriangles[s];
      const Index* v = this->Triangles + 3 * t;
      const double d = PointTriangleDistance2(x, this->Points + 3 * static_cast<std::size_t>(v[0]),
        this->Points + 3 * static_cast<std::size_t>(v[1]),
        this->Points + 3 * static_cast<std::size_t>(v[2]));
      if (d < best || (d == best && t < bestId))
      {
        best = d;
        bestId = t;
      }
    }
  };
  const int maxR = std::max(this->Dims[0], std::max(this->Dims[1], this->Dims[2]));
  for (int r = 0; r <= maxR; ++r)
  {
    ForEachShellCell(c, r, this->Dims, scan);
    // Triangles not yet scanned lie entirely in unvisited cells, beyond this bound.
    bool covered;
    const double bound = ShellBound(x, c, r, this->Dims, this->Origin, this->CellSize, &covered);
    if (covered || (bestId >= 0 && best <= bound * bound))
    {
      break;
    }
  }
  if (triangle)
  {
    *triangle = bestId;
  }
  if (q && bestId >= 0)
  {
    const Index* v = this->Triangles + 3 * bestId;
    PointTriangleDistance2(x, this->Points + 3 * static_cast<std::size_t>(v[0]),
      this->Points + 3 * static_cast<std::size_t>(v[1]),
      this->Points + 3 * static_cast<std::size_t>(v[2]), q);
  }
  return best;
}
//------------------------------------------------------------------------------
double TriangleGrid::TriangleDistance2(const double* x, std::int64_t t, double* q) const
{
  const Index* v = this->Triangles + 3 * t;
  return PointTriangleDistance2(x, this->Points + 3 * static_cast<std::size_t>(v[0]),
    this->Points + 3 * static_cast<std::size_t>(v[1]),
    this->Points + 3 * static_cast<std::size_t>(v[2]), q);
}

//------------------------------------------------------------------------------
double TriangleGrid::ClosestNear(
  const double* x, std::int64_t hint, std::int64_t* triangle, double* q) const
{
  if (hint < 0 || hint >= this->NumTriangles)
  {
    return this->Closest(x, triangle, q);
  }
  double best = this->TriangleDistance2(x, hint);
  std::int64_t bestId = hint;
  // A closer triangle has its closest point to x inside the box of half-width sqrt(best)
  // around x, and that point lies in a cell the triangle is binned in: the cells of the
  // box hold every candidate.
  const double h = std::sqrt(best);
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k)
  {
    lo[k] = x[k] - h;
    hi[k] = x[k] + h;
  }
  int c0[3], c1[3];
  this->CellOf(lo, c0);
  this->CellOf(hi, c1);
  for (int z = c0[2]; z <= c1[2]; ++z)
  {
    for (int y = c0[1]; y <= c1[1]; ++y)
    {
      for (int cx = c0[0]; cx <= c1[0]; ++cx)
      {
        const std::int64_t cell =
          (static_cast<std::int64_t>(z) * this->Dims[1] + y) * this->Dims[0] + cx;
        for (std::int64_t s = this->CellStart[cell]; s < this->CellStart[cell + 1]; ++s)
        {
          const std::int64_t t = this->CellTriangles[s];
          const double d = this->TriangleDistance2(x, t);
          if (d < best || (d == best && t < bestId))
          {
            best = d;
            bestId = t;
          }
        }
      }
    }
  }
  if (triangle)
  {
    *triangle = bestId;
  }
  if (q)
  {
    this->TriangleDistance2(x, bestId, q);
  }
  return best;
}
} // namespace solt
