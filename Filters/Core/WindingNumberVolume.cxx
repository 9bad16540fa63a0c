// SPDX-License-Identifier: BSD-3-Clause
#include "WindingNumberVolume.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace solt
{
namespace
{
constexpr double kPi = 3.14159265358979323846;
constexpr std::int64_t kLeafSize = 8;
constexpr double kOpenFactor = 2.0; // open a node seen from closer than 2 radii

inline const double* P(const double* points, std::int32_t i)
{
  return points + 3 * static_cast<std::int64_t>(i);
}
} // namespace

//------------------------------------------------------------------------------
double SignedMeshVolume(
  const double* points, const std::int32_t* triangles, std::int64_t nTriangles, bool* closedAndOriented)
{
  // Each directed edge (a, b) adds +1 to key (min, max) when a < b and -1 otherwise,
  // and 1 to its use count: closed and oriented means count 2 and balance 0 everywhere.
  std::unordered_map<std::uint64_t, std::pair<int, int>> edges;
  edges.reserve(static_cast<std::size_t>(3 * nTriangles));
  double sixV = 0.0;
  for (std::int64_t t = 0; t < nTriangles; ++t)
  {
    const std::int32_t* v = triangles + 3 * t;
    const double *a = P(points, v[0]), *b = P(points, v[1]), *c = P(points, v[2]);
    sixV += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
      a[2] * (b[0] * c[1] - b[1] * c[0]);
    if (closedAndOriented)
    {
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t p = static_cast<std::uint32_t>(v[k]);
        const std::uint32_t q = static_cast<std::uint32_t>(v[(k + 1) % 3]);
        const std::uint64_t key = (static_cast<std::uint64_t>(std::min(p, q)) << 32) | std::max(p, q);
        auto& e = edges[key];
        e.first += 1;
        e.second += p < q ? 1 : -1;
      }
    }
  }
  if (closedAndOriented)
  {
    bool ok = nTriangles > 0;
    for (const auto& e : edges)
    {
      ok = ok && e.second.first == 2 && e.second.second == 0;
    }
    *closedAndOriented = ok;
  }
  return sixV / 6.0;
}

//------------------------------------------------------------------------------
WindingNumberVolume::WindingNumberVolume(const double* points, const std::int32_t* triangles,
  const double* weights, std::int64_t nTriangles, int resolution)
  : Points(points)
  , Triangles(triangles)
  , Weights(weights)
  , NTriangles(nTriangles)
{
  if (nTriangles <= 0 || resolution < 1)
  {
    return;
  }
  double lo[3] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  std::vector<double> centroids(static_cast<std::size_t>(3 * nTriangles));
  for (std::int64_t t = 0; t < nTriangles; ++t)
  {
    for (int j = 0; j < 3; ++j)
    {
      double s = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        const double x = P(points, triangles[3 * t + k])[j];
        lo[j] = std::min(lo[j], x);
        hi[j] = std::max(hi[j], x);
        s += x;
      }
      centroids[3 * t + j] = s / 3.0;
    }
  }
  const double longest = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
  if (!(longest > 0.0))
  {
    return;
  }
  this->Spacing = longest / resolution;
  for (int j = 0; j < 3; ++j)
  {
    this->Dims[j] = static_cast<std::int64_t>(std::ceil((hi[j] - lo[j]) / this->Spacing)) + 2;
    const double span = this->Dims[j] * this->Spacing;
    this->Origin[j] = 0.5 * (lo[j] + hi[j]) - 0.5 * span;
  }
  this->NCells = this->Dims[0] * this->Dims[1] * this->Dims[2];
  this->W.assign(static_cast<std::size_t>(this->NCells), 0.0f);

  this->Order.resize(static_cast<std::size_t>(nTriangles));
  for (std::int64_t t = 0; t < nTriangles; ++t)
  {
    this->Order[t] = t;
  }
  this->Nodes.reserve(static_cast<std::size_t>(2 * (nTriangles / kLeafSize + 1)));
  this->Build(0, nTriangles, centroids);
}

//------------------------------------------------------------------------------
std::int32_t WindingNumberVolume::Build(
  std::int64_t begin, std::int64_t end, std::vector<double>& centroids)
{
  const std::int32_t id = static_cast<std::int32_t>(this->Nodes.size());
  this->Nodes.emplace_back();
  Node node;
  node.Begin = begin;
  node.End = end;
  double c[3] = { 0, 0, 0 }, areaSum = 0.0, d[3] = { 0, 0, 0 };
  double lo[3] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  for (std::int64_t i = begin; i < end; ++i)
  {
    const std::int64_t t = this->Order[i];
    const std::int32_t* v = this->Triangles + 3 * t;
    const double *a = P(this->Points, v[0]), *b = P(this->Points, v[1]), *e = P(this->Points, v[2]);
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double w[3] = { e[0] - a[0], e[1] - a[1], e[2] - a[2] };
    const double n[3] = { 0.5 * (u[1] * w[2] - u[2] * w[1]), 0.5 * (u[2] * w[0] - u[0] * w[2]),
      0.5 * (u[0] * w[1] - u[1] * w[0]) };
    const double weight = this->Weights ? this->Weights[t] : 1.0;
    const double area = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int j = 0; j < 3; ++j)
    {
      d[j] += weight * n[j];
      c[j] += area * centroids[3 * t + j];
      lo[j] = std::min(lo[j], centroids[3 * t + j]);
      hi[j] = std::max(hi[j], centroids[3 * t + j]);
    }
    areaSum += area;
  }
  for (int j = 0; j < 3; ++j)
  {
    node.Center[j] = areaSum > 0.0 ? c[j] / areaSum : 0.5 * (lo[j] + hi[j]);
    node.Dipole[j] = d[j];
  }
  double r2 = 0.0;
  for (std::int64_t i = begin; i < end; ++i)
  {
    const std::int32_t* v = this->Triangles + 3 * this->Order[i];
    for (int k = 0; k < 3; ++k)
    {
      const double* x = P(this->Points, v[k]);
      const double dx = x[0] - node.Center[0], dy = x[1] - node.Center[1], dz = x[2] - node.Center[2];
      r2 = std::max(r2, dx * dx + dy * dy + dz * dz);
    }
  }
  node.Radius = std::sqrt(r2);
  if (end - begin > kLeafSize)
  {
    int axis = 0;
    for (int j = 1; j < 3; ++j)
    {
      if (hi[j] - lo[j] > hi[axis] - lo[axis])
      {
        axis = j;
      }
    }
    const std::int64_t mid = begin + (end - begin) / 2;
    // Ties broken by triangle id, so the tree (and every sum) is deterministic.
    std::nth_element(this->Order.begin() + begin, this->Order.begin() + mid,
      this->Order.begin() + end, [&](std::int64_t s, std::int64_t t) {
        const double cs = centroids[3 * s + axis], ct = centroids[3 * t + axis];
        return cs < ct || (cs == ct && s < t);
      });
    node.Left = this->Build(begin, mid, centroids);
    node.Right = this->Build(mid, end, centroids);
  }
  this->Nodes[id] = node;
  return id;
}

//------------------------------------------------------------------------------
double WindingNumberVolume::Exact(std::int64_t t, const double x[3]) const
{
  const std::int32_t* v = this->Triangles + 3 * t;
  double a[3], b[3], c[3];
  for (int j = 0; j < 3; ++j)
  {
    a[j] = P(this->Points, v[0])[j] - x[j];
    b[j] = P(this->Points, v[1])[j] - x[j];
    c[j] = P(this->Points, v[2])[j] - x[j];
  }
  const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  const double lc = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  const double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
    a[2] * (b[0] * c[1] - b[1] * c[0]);
  const double ab = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const double ac = a[0] * c[0] + a[1] * c[1] + a[2] * c[2];
  const double bc = b[0] * c[0] + b[1] * c[1] + b[2] * c[2];
  const double den = la * lb * lc + ab * lc + ac * lb + bc * la;
  const double omega = 2.0 * std::atan2(det, den);
  return (this->Weights ? this->Weights[t] : 1.0) * omega;
}

//------------------------------------------------------------------------------
double WindingNumberVolume::WindingNumber(const double x[3]) const
{
  if (this->Nodes.empty())
  {
    return 0.0;
  }
  double omega = 0.0;
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    const double d[3] = { node.Center[0] - x[0], node.Center[1] - x[1], node.Center[2] - x[2] };
    const double dist2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const double open = kOpenFactor * node.Radius;
    if (dist2 > open * open)
    {
      const double dist = std::sqrt(dist2);
      omega += (node.Dipole[0] * d[0] + node.Dipole[1] * d[1] + node.Dipole[2] * d[2]) /
        (dist2 * dist);
    }
    else if (node.Left < 0)
    {
      for (std::int64_t i = node.Begin; i < node.End; ++i)
      {
        omega += this->Exact(this->Order[i], x);
      }
    }
    else
    {
      stack[top++] = node.Left;
      stack[top++] = node.Right;
    }
  }
  return omega / (4.0 * kPi);
}

//------------------------------------------------------------------------------
void WindingNumberVolume::Evaluate(std::int64_t begin, std::int64_t end)
{
  const std::int64_t nx = this->Dims[0], ny = this->Dims[1];
  for (std::int64_t cell = begin; cell < end; ++cell)
  {
    const std::int64_t i = cell % nx, j = (cell / nx) % ny, k = cell / (nx * ny);
    const double x[3] = { this->Origin[0] + (i + 0.5) * this->Spacing,
      this->Origin[1] + (j + 0.5) * this->Spacing, this->Origin[2] + (k + 0.5) * this->Spacing };
    this->W[cell] = static_cast<float>(this->WindingNumber(x));
  }
}

//------------------------------------------------------------------------------
WindingNumberVolume::Estimate WindingNumberVolume::Finish() const
{
  Estimate e;
  e.CellVolume = this->Spacing * this->Spacing * this->Spacing;
  std::int64_t inside = 0, ambiguous = 0;
  for (std::int64_t cell = 0; cell < this->NCells; ++cell)
  {
    const float w = std::fabs(this->W[cell]);
    inside += w >= 0.5f ? 1 : 0;
    ambiguous += (w > 0.25f && w < 0.75f) ? 1 : 0;
  }
  e.Volume = static_cast<double>(inside) * e.CellVolume;
  e.Ambiguity = inside > 0 ? 100.0 * static_cast<double>(ambiguous) / static_cast<double>(inside)
                           : (ambiguous > 0 ? 100.0 : 0.0);
  return e;
}

//------------------------------------------------------------------------------
VolumeEstimate SoupVolume(const double* points, const std::int32_t* triangles,
  const double* weights, std::int64_t nTriangles, int resolution, const Execution& execution,
  double p0, double p1)
{
  VolumeEstimate out;
  if (nTriangles <= 0)
  {
    return out;
  }
  WindingNumberVolume wn(points, triangles, weights, nTriangles, resolution);
  if (wn.GetNumberOfCells() == 0)
  {
    return out; // a degenerate box
  }
  // A cell evaluates the winding number over the whole soup: batches of 2,048 cells keep
  // an abort request waiting well under a second on large soups.
  if (!execution.BatchedFor(wn.GetNumberOfCells(), p0, p1, true,
        [&wn](std::int64_t b, std::int64_t e) { wn.Evaluate(b, e); }, 2048, 512))
  {
    return out;
  }
  const WindingNumberVolume::Estimate e = wn.Finish();
  out = { e.Volume, e.Ambiguity, false, true };
  return out;
}

//------------------------------------------------------------------------------
VolumeEstimate SurfaceVolume(const double* points, const std::int32_t* triangles,
  const double* weights, std::int64_t nTriangles, int resolution, const Execution& execution,
  double p0, double p1)
{
  bool closed = false;
  const double v = SignedMeshVolume(points, triangles, nTriangles, &closed);
  if (closed)
  {
    return { std::fabs(v), 0.0, true, true };
  }
  return SoupVolume(points, triangles, weights, nTriangles, resolution, execution, p0, p1);
}

//------------------------------------------------------------------------------
VolumePreservation CompareVolumes(const VolumeEstimate& reference, const VolumeEstimate& result)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool both = reference.Valid && result.Valid;
  VolumePreservation p;
  p.ReferenceVolume = reference.Valid ? reference.Volume : nan;
  p.ResultVolume = result.Valid ? result.Volume : nan;
  p.Error = both && reference.Volume > 0.0
    ? 100.0 * std::fabs(result.Volume - reference.Volume) / reference.Volume
    : nan;
  p.Ambiguity = both ? std::max(reference.Ambiguity, result.Ambiguity) : nan;
  p.ReferenceExact = reference.Valid ? (reference.Exact ? 1.0 : 0.0) : nan;
  return p;
}
} // namespace solt
