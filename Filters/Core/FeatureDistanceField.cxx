// SPDX-License-Identifier: BSD-3-Clause
#include "FeatureDistanceField.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace solt
{
namespace
{
// Plane-wave update of c from accepted a and b (see the header); +inf when not causal.
double PlaneWave(const double* a, const double* b, const double* c, double da, double db)
{
  double e[3], f[3];
  for (int k = 0; k < 3; ++k)
  {
    e[k] = b[k] - a[k];
    f[k] = c[k] - a[k];
  }
  const double l2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
  if (!(l2 > 0.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  const double l = std::sqrt(l2);
  // c in the frame (x along ab, y towards c).
  const double cx = (f[0] * e[0] + f[1] * e[1] + f[2] * e[2]) / l;
  const double cy2 = f[0] * f[0] + f[1] * f[1] + f[2] * f[2] - cx * cx;
  if (!(cy2 > 1e-12 * l2))
  {
    return std::numeric_limits<double>::infinity();
  }
  const double cy = std::sqrt(cy2);
  const double gx = (db - da) / l;
  if (!(std::fabs(gx) < 1.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  const double gy = std::sqrt(1.0 - gx * gx);
  // The characteristic through c, followed backwards, must cross the segment ab.
  const double xCross = cx - gx * cy / gy;
  if (xCross < 0.0 || xCross > l)
  {
    return std::numeric_limits<double>::infinity();
  }
  const double dc = da + gx * cx + gy * cy;
  return dc >= std::max(da, db) ? dc : std::numeric_limits<double>::infinity();
}
} // namespace

//------------------------------------------------------------------------------
FeatureDistanceField::FeatureDistanceField(const double* points, Index n, const Index* triangles,
  std::int64_t numTriangles, const PointTriangles* rows)
  : Points(points)
  , N(n)
  , Triangles(triangles)
  , NumTriangles(numTriangles)
  , OwnRows(rows ? nullptr : new PointTriangles(n, triangles, numTriangles))
  , Rows(rows ? *rows : *OwnRows)
{
}

//------------------------------------------------------------------------------
std::vector<double> FeatureDistanceField::Compute(
  const std::vector<std::uint8_t>& sources, const std::function<bool(double)>& progress) const
{
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(this->N, inf);
  std::vector<std::uint8_t> accepted(this->N, 0);
  using Entry = std::pair<double, Index>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  for (Index p = 0; p < this->N && p < static_cast<Index>(sources.size()); ++p)
  {
    if (sources[p])
    {
      d[p] = 0.0;
      heap.emplace(0.0, p);
    }
  }
  auto x = [this](Index i) { return this->Points + 3 * static_cast<std::size_t>(i); };
  auto dist = [&](Index i, Index j) {
    const double* a = x(i);
    const double* b = x(j);
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
      (a[2] - b[2]) * (a[2] - b[2]));
  };
  Index done = 0;
  while (!heap.empty())
  {
    const Entry top = heap.top();
    heap.pop();
    const Index a = top.second;
    if (accepted[a] || top.first > d[a])
    {
      continue;
    }
    accepted[a] = 1;
    if (progress && (++done % 4096) == 0 && !progress(static_cast<double>(done) / this->N))
    {
      break;
    }
    for (std::int64_t i = this->Rows.Offsets[a]; i < this->Rows.Offsets[a + 1]; ++i)
    {
      const Index* t = this->Triangles + 3 * this->Rows.Incident[i];
      for (int k = 0; k < 3; ++k)
      {
        const Index c = t[k];
        if (c == a || accepted[c])
        {
          continue;
        }
        // The triangle's third vertex.
        Index b = t[0];
        for (int j = 0; j < 3; ++j)
        {
          if (t[j] != a && t[j] != c)
          {
            b = t[j];
          }
        }
        double dc = d[a] + dist(a, c);
        if (this->PlaneWaveUpdates && b != a && b != c && accepted[b])
        {
          dc = std::min(dc, PlaneWave(x(a), x(b), x(c), d[a], d[b]));
        }
        if (dc < d[c])
        {
          d[c] = dc;
          heap.emplace(dc, c);
        }
      }
    }
  }
  return d;
}

//------------------------------------------------------------------------------
double FeatureDistanceField::Interpolate(
  const std::vector<double>& d, std::int64_t t, const double* w) const
{
  const Index* v = this->Triangles + 3 * t;
  return w[0] * d[v[0]] + w[1] * d[v[1]] + w[2] * d[v[2]];
}
} // namespace solt
