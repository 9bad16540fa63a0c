// SPDX-License-Identifier: BSD-3-Clause
#include "WindingNumberVolume.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace solt
{
namespace
{
constexpr double kPi = 3.14159265358979323846;
constexpr std::int64_t kLeafSize = 8;
constexpr double kOpenFactor = 2.0; // open a node seen from closer than 2 radii
constexpr std::int64_t kTriData = 7;  // per triangle: centroid, weight x area vector, area
constexpr int kParallelDepth = 4;     // 16 subtrees built in parallel

inline const double* P(const double* points, std::int32_t i)
{
  return points + 3 * static_cast<std::int64_t>(i);
}

// The number of nodes of the tree over m triangles (median splits, leaves of kLeafSize).
std::int64_t SubtreeNodes(std::int64_t m)
{
  return m > kLeafSize ? 1 + SubtreeNodes(m / 2) + SubtreeNodes(m - m / 2) : 1;
}

//------------------------------------------------------------------------------
// Every undirected edge used by exactly two triangles, once in each direction: every
// directed edge (a, b) occurs once and so does (b, a). The directed edges are grouped by
// their first vertex (a counting sort), each group sorted: a duplicate is a repeat in its
// group, a missing reverse a failed search in the group of b. Stops at the first failure.
bool ClosedAndOriented(const std::int32_t* triangles, std::int64_t nTriangles)
{
  std::int32_t n = 0;
  for (std::int64_t i = 0; i < 3 * nTriangles; ++i)
  {
    if (triangles[i] < 0)
    {
      return false;
    }
    n = std::max(n, triangles[i] + 1);
  }
  std::vector<std::int64_t> start(static_cast<std::size_t>(n) + 1, 0);
  for (std::int64_t i = 0; i < 3 * nTriangles; ++i)
  {
    ++start[triangles[i] + 1];
  }
  for (std::int32_t a = 0; a < n; ++a)
  {
    start[a + 1] += start[a];
  }
  std::vector<std::int32_t> to(static_cast<std::size_t>(3 * nTriangles));
  std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
  for (std::int64_t t = 0; t < nTriangles; ++t)
  {
    const std::int32_t* v = triangles + 3 * t;
    for (int k = 0; k < 3; ++k)
    {
      to[fill[v[k]]++] = v[(k + 1) % 3];
    }
  }
  for (std::int32_t a = 0; a < n; ++a)
  {
    std::sort(to.begin() + start[a], to.begin() + start[a + 1]);
    if (std::adjacent_find(to.begin() + start[a], to.begin() + start[a + 1]) !=
      to.begin() + start[a + 1])
    {
      return false;
    }
  }
  for (std::int32_t a = 0; a < n; ++a)
  {
    for (std::int64_t i = start[a]; i < start[a + 1]; ++i)
    {
      const std::int32_t b = to[i];
      if (b == a || !std::binary_search(to.begin() + start[b], to.begin() + start[b + 1], a))
      {
        return false;
      }
    }
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
double SignedMeshVolume(
  const double* points, const std::int32_t* triangles, std::int64_t nTriangles, bool* closedAndOriented)
{
  double sixV = 0.0;
  for (std::int64_t t = 0; t < nTriangles; ++t)
  {
    const std::int32_t* v = triangles + 3 * t;
    const double *a = P(points, v[0]), *b = P(points, v[1]), *c = P(points, v[2]);
    sixV += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
      a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  if (closedAndOriented)
  {
    *closedAndOriented = nTriangles > 0 && ClosedAndOriented(triangles, nTriangles);
  }
  return sixV / 6.0;
}

//------------------------------------------------------------------------------
WindingNumberVolume::WindingNumberVolume(const double* points, const std::int32_t* triangles,
  const double* weights, std::int64_t nTriangles, int resolution, const Execution* execution)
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
  // Per triangle, computed once for every node: centroid, weight x area vector, area.
  std::vector<double> data(static_cast<std::size_t>(kTriData * nTriangles));
  for (std::int64_t t = 0; t < nTriangles; ++t)
  {
    double* tri = &data[kTriData * t];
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
      tri[j] = s / 3.0;
    }
    const std::int32_t* v = triangles + 3 * t;
    const double *a = P(points, v[0]), *b = P(points, v[1]), *e = P(points, v[2]);
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double w[3] = { e[0] - a[0], e[1] - a[1], e[2] - a[2] };
    const double n[3] = { 0.5 * (u[1] * w[2] - u[2] * w[1]), 0.5 * (u[2] * w[0] - u[0] * w[2]),
      0.5 * (u[0] * w[1] - u[1] * w[0]) };
    const double weight = weights ? weights[t] : 1.0;
    for (int j = 0; j < 3; ++j)
    {
      tri[3 + j] = weight * n[j];
    }
    tri[6] = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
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
  std::vector<double> centroids(static_cast<std::size_t>(3 * nTriangles)); // compact keys
  for (std::int64_t t = 0; t < nTriangles; ++t)
  {
    std::copy(&data[kTriData * t], &data[kTriData * t] + 3, &centroids[3 * t]);
  }
  std::vector<std::pair<double, std::int64_t>> keys(static_cast<std::size_t>(nTriangles));
  // Nodes in preorder (a node, its left subtree, its right subtree): the ids follow from
  // the sizes alone, so the subtrees below the top levels are built in parallel into
  // their own slots, the same tree as a sequential build.
  this->Nodes.assign(static_cast<std::size_t>(SubtreeNodes(nTriangles)), Node());
  const BuildData in{ &data, &centroids, &keys };
  std::vector<Subtree> deferred;
  this->Build({ 0, nTriangles, 0 }, in, execution ? kParallelDepth : -1,
    execution ? &deferred : nullptr);
  if (!deferred.empty())
  {
    execution->For(0, static_cast<std::int64_t>(deferred.size()),
      [&](std::int64_t b, std::int64_t e) {
        for (std::int64_t k = b; k < e; ++k)
        {
          this->Build(deferred[k], in, -1, nullptr);
        }
      },
      1);
  }
}

//------------------------------------------------------------------------------
void WindingNumberVolume::Build(
  const Subtree& at, const BuildData& in, int depth, std::vector<Subtree>* deferred)
{
  if (deferred && depth == 0)
  {
    deferred->push_back(at);
    return;
  }
  const std::int64_t begin = at.Begin, end = at.End;
  const std::vector<double>& data = *in.Data;
  const std::vector<double>& centroids = *in.Centroids;
  std::vector<std::pair<double, std::int64_t>>& keys = *in.Keys;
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
    const double* tri = &data[kTriData * t]; // centroid, weighted area vector, area
    const double area = tri[6];
    for (int j = 0; j < 3; ++j)
    {
      d[j] += tri[3 + j];
      c[j] += area * tri[j];
      lo[j] = std::min(lo[j], tri[j]);
      hi[j] = std::max(hi[j], tri[j]);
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
    // Ties broken by triangle id, so the tree (and every sum) is deterministic. The
    // split runs on (key, id) pairs in a contiguous buffer: comparisons that read the
    // centroids through the ids were cache misses.
    for (std::int64_t i = begin; i < end; ++i)
    {
      keys[i] = { centroids[3 * this->Order[i] + axis], this->Order[i] };
    }
    std::nth_element(keys.begin() + begin, keys.begin() + mid, keys.begin() + end);
    for (std::int64_t i = begin; i < end; ++i)
    {
      this->Order[i] = keys[i].second;
    }
    node.Left = at.Id + 1;
    node.Right = at.Id + 1 + static_cast<std::int32_t>(SubtreeNodes(mid - begin));
    this->Build({ begin, mid, node.Left }, in, depth - 1, deferred);
    this->Build({ mid, end, node.Right }, in, depth - 1, deferred);
  }
  this->Nodes[at.Id] = node;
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
  WindingNumberVolume wn(points, triangles, weights, nTriangles, resolution, &execution);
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
