// SPDX-License-Identifier: BSD-3-Clause
#include "FeatureDistanceField.h"

#include "LargeAllocator.h"

#include <algorithm>
#include <cmath>
#include <limits>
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
/// The front of the march: a binary min-heap of (D, id) with each point's position, so a
/// point is in it once and a lower D moves it up in place (the lazy alternative, a
/// std::priority_queue that keeps the stale entries, grows with every update). The order
/// (D, then id) is total: the sequence of accepted points does not depend on the layout.
class FrontHeap
{
public:
  using Index = FeatureDistanceField::Index;
  explicit FrontHeap(Index n)
    : Pos(n, -1)
  {
  }
  bool Empty() const { return this->Keys.empty(); }
  Index Top() const { return this->Ids[0]; }
  /// Inserts i with key v, or lowers its key to v.
  void Update(Index i, double v)
  {
    Index at = this->Pos[i];
    if (at < 0)
    {
      at = static_cast<Index>(this->Keys.size());
      this->Keys.push_back(v);
      this->Ids.push_back(i);
    }
    this->Up(at, v, i);
  }
  /// Removes and returns the smallest (D, id).
  Index Pop()
  {
    const Index top = this->Ids[0];
    this->Pos[top] = -1;
    const double v = this->Keys.back();
    const Index i = this->Ids.back();
    this->Keys.pop_back();
    this->Ids.pop_back();
    if (!this->Keys.empty())
    {
      this->Down(0, v, i);
    }
    return top;
  }

private:
  static bool Less(double va, Index a, double vb, Index b)
  {
    return va < vb || (va == vb && a < b);
  }
  void Place(Index at, double v, Index i)
  {
    this->Keys[at] = v;
    this->Ids[at] = i;
    this->Pos[i] = at;
  }
  void Up(Index at, double v, Index i)
  {
    while (at > 0)
    {
      const Index parent = (at - 1) / 2;
      if (!Less(v, i, this->Keys[parent], this->Ids[parent]))
      {
        break;
      }
      this->Place(at, this->Keys[parent], this->Ids[parent]);
      at = parent;
    }
    this->Place(at, v, i);
  }
  void Down(Index at, double v, Index i)
  {
    const auto n = static_cast<Index>(this->Keys.size());
    for (;;)
    {
      Index child = 2 * at + 1;
      if (child >= n)
      {
        break;
      }
      if (child + 1 < n &&
        Less(this->Keys[child + 1], this->Ids[child + 1], this->Keys[child], this->Ids[child]))
      {
        ++child;
      }
      if (!Less(this->Keys[child], this->Ids[child], v, i))
      {
        break;
      }
      this->Place(at, this->Keys[child], this->Ids[child]);
      at = child;
    }
    this->Place(at, v, i);
  }
  std::vector<double> Keys;
  std::vector<Index> Ids;
  std::vector<Index> Pos; // position in the heap, -1 when out
};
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
  FrontHeap heap(this->N);
  for (Index p = 0; p < this->N && p < static_cast<Index>(sources.size()); ++p)
  {
    if (sources[p])
    {
      d[p] = 0.0;
      heap.Update(p, 0.0);
    }
  }
  // Each point's incident triangles copied in row order, contiguous: the march then
  // reads one run per accepted point instead of a triangle id, then the triangle, per
  // incident triangle (dependent cache misses, most of its time on 871k triangles).
  LargeVector<Index> fans(3 * this->Rows.Incident.size());
  for (std::size_t i = 0; i < this->Rows.Incident.size(); ++i)
  {
    const Index* t = this->Triangles + 3 * this->Rows.Incident[i];
    fans[3 * i] = t[0];
    fans[3 * i + 1] = t[1];
    fans[3 * i + 2] = t[2];
  }
  auto x = [this](Index i) { return this->Points + 3 * static_cast<std::size_t>(i); };
  Index done = 0;
  while (!heap.Empty())
  {
    const Index a = heap.Pop();
    accepted[a] = 1;
    if (!heap.Empty())
    {
      // The next point to accept is most often the heap's top now: start loading its row.
      const Index next = heap.Top();
#if defined(__GNUC__)
      const Index* row = fans.data() + 3 * this->Rows.Offsets[next];
      __builtin_prefetch(row);
      __builtin_prefetch(row + 16);
      __builtin_prefetch(x(next));
#endif
    }
    if (progress && (++done % 4096) == 0 && !progress(static_cast<double>(done) / this->N))
    {
      break;
    }
    const double da = d[a];
    const double* xa = x(a);
    for (std::int64_t i = this->Rows.Offsets[a]; i < this->Rows.Offsets[a + 1]; ++i)
    {
      const Index* t = fans.data() + 3 * i;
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
        const double* xc = x(c);
        double dc = da +
          std::sqrt((xa[0] - xc[0]) * (xa[0] - xc[0]) + (xa[1] - xc[1]) * (xa[1] - xc[1]) +
            (xa[2] - xc[2]) * (xa[2] - xc[2]));
        if (this->PlaneWaveUpdates && b != a && b != c && accepted[b])
        {
          dc = std::min(dc, PlaneWave(xa, x(b), xc, da, d[b]));
        }
        if (dc < d[c])
        {
          d[c] = dc;
          heap.Update(c, dc);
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
