// SPDX-License-Identifier: BSD-3-Clause
#include "NormalOrientation.h"

#include "Vector3.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace solt
{
namespace
{
using vector3::Cross;
using vector3::Dot;
using vector3::Sub;

//------------------------------------------------------------------------------
// The sign propagation of OrientNormalsPerComponent over one fan graph: the priority
// queue, the per-point state and the component being oriented.
class SignPropagation
{
public:
  SignPropagation(const FanRings& fans, double* normals)
    : Fans(fans)
    , Normals(normals)
    , Oriented(fans.NumberOfPoints, 0)
    , Flipped(fans.NumberOfPoints, 0)
  {
  }

  void Run()
  {
    for (Index seed = 0; seed < this->Fans.NumberOfPoints; ++seed)
    {
      if (this->Oriented[seed] || !this->Fans.HasPlane[seed])
      {
        continue;
      }
      this->Propagate(seed);
      this->FlipComponentIfInward();
      for (Index p : this->Component)
      {
        if (this->Labels)
        {
          this->Labels[p] = seed;
        }
      }
    }
  }

private:
  static constexpr int Levels = 64;
  struct Item
  {
    Index From, To;
    std::int32_t Agree; // relation of the PCA signs: 1 agree, -1 differ, 0 by dot product
  };

  const double* Normal(Index p) const { return this->Normals + 3 * static_cast<std::size_t>(p); }
  const double* Point(Index p) const
  {
    return this->Fans.Points + 3 * static_cast<std::size_t>(p);
  }
  const Index* Ring(Index p) const
  {
    return this->Fans.Rings->Ids.data() + this->Fans.Rings->Offsets[p];
  }
  std::uint64_t IsClosed(Index p, int j) const
  {
    return (this->Fans.ClosedWedges[p] >> j) & std::uint64_t(1);
  }

  int WindingRelation(Index p, int j) const;
  void Push(Index from);
  void Propagate(Index seed);
  void FlipComponentIfInward();

  void Flip(Index p)
  {
    double* np = this->Normals + 3 * static_cast<std::size_t>(p);
    np[0] = -np[0];
    np[1] = -np[1];
    np[2] = -np[2];
    this->Flipped[p] ^= 1;
  }

  const FanRings& Fans;
  double* Normals;
  std::array<std::vector<Item>, Levels> Queue;
  int Top = -1; // highest level that may hold items
  std::vector<std::uint8_t> Oriented;
  std::vector<std::uint8_t> Flipped;
  std::vector<Index> Component;

public:
  Index* Labels = nullptr; // optional: every point's component (its seed), -1 for none
};

//------------------------------------------------------------------------------
// Relation between the PCA signs of n_p and n_q, q = ring(p)[j], read from the two fans:
// 1 when a triangle common to both fans has the same winding in each (the normals agree),
// -1 when the windings differ, 0 when the fans share no triangle.
int SignPropagation::WindingRelation(Index p, int j) const
{
  const int mp = this->Fans.RingSize[p];
  const Index* rp = this->Ring(p);
  const Index q = rp[j];
  const int mq = this->Fans.RingSize[q];
  const Index* rq = this->Ring(q);
  int i = 0;
  while (i < mq && rq[i] != p)
  {
    ++i;
  }
  if (i == mq)
  {
    return 0;
  }
  const Index qNext = rq[(i + 1) % mq], qPrev = rq[(i + mq - 1) % mq];
  const bool qNextClosed = this->IsClosed(q, i);
  const bool qPrevClosed = this->IsClosed(q, (i + mq - 1) % mq);
  if (this->IsClosed(p, j))
  {
    // (p, q, r) counter-clockwise about n_p; q's fan has (q, r, p) (same) or (q, p, r).
    const Index r = rp[(j + 1) % mp];
    if (qPrevClosed && qPrev == r)
    {
      return 1;
    }
    if (qNextClosed && qNext == r)
    {
      return -1;
    }
  }
  const int jp = (j + mp - 1) % mp;
  if (this->IsClosed(p, jp))
  {
    // (p, r, q) about n_p; q's fan has (q, p, r) (same) or (q, r, p).
    const Index r = rp[jp];
    if (qNextClosed && qNext == r)
    {
      return 1;
    }
    if (qPrevClosed && qPrev == r)
    {
      return -1;
    }
  }
  return 0;
}

//------------------------------------------------------------------------------
// Queues the relations from `from` to its not yet oriented ring neighbours: winding
// relations in the upper half of the levels, dot-product ones in the lower half, each
// by |n_from . n_q|.
void SignPropagation::Push(Index from)
{
  const Index* ring = this->Ring(from);
  for (int j = 0; j < this->Fans.RingSize[from]; ++j)
  {
    const Index q = ring[j];
    if (this->Oriented[q] || !this->Fans.HasPlane[q])
    {
      continue;
    }
    const int agree = this->WindingRelation(from, j);
    const double similarity = std::fabs(Dot(this->Normal(from), this->Normal(q)));
    const int w = std::min(Levels / 2 - 1, static_cast<int>(similarity * (Levels / 2)));
    const int level = agree ? Levels / 2 + w : w;
    this->Queue[level].push_back({ from, q, agree });
    this->Top = std::max(this->Top, level);
  }
}

//------------------------------------------------------------------------------
// Orients the component of `seed` relative to the seed's sign, most trusted relation
// first, and collects it in Component.
void SignPropagation::Propagate(Index seed)
{
  this->Component.clear();
  this->Component.push_back(seed);
  this->Oriented[seed] = 1;
  this->Push(seed);
  while (this->Top >= 0)
  {
    std::vector<Item>& level = this->Queue[this->Top];
    if (level.empty())
    {
      --this->Top;
      continue;
    }
    const Item item = level.back();
    level.pop_back();
    if (this->Oriented[item.To])
    {
      continue;
    }
    this->Oriented[item.To] = 1;
    this->Component.push_back(item.To);
    // A winding relation refers to the PCA signs: flip q when they differ, unless
    // 'from' was itself flipped (and vice versa).
    const bool mustFlip = item.Agree != 0
      ? ((item.Agree < 0) != (this->Flipped[item.From] != 0))
      : Dot(this->Normal(item.From), this->Normal(item.To)) < 0.0;
    if (mustFlip)
    {
      this->Flip(item.To);
    }
    this->Push(item.To);
  }
}

//------------------------------------------------------------------------------
// Global sign, by the divergence theorem: for outward normals the flux of (x - c)
// through the surface, sum_p n_p . (x_p - c) h_p^2, is 3x the enclosed volume > 0.
// (A farthest-point rule fails on thin parts, such as a blade's sharp edge.)
void SignPropagation::FlipComponentIfInward()
{
  double centroid[3] = { 0.0, 0.0, 0.0 };
  for (Index p : this->Component)
  {
    for (int c = 0; c < 3; ++c)
    {
      centroid[c] += this->Point(p)[c];
    }
  }
  for (double& c : centroid)
  {
    c /= static_cast<double>(this->Component.size());
  }
  double flux = 0.0;
  for (Index p : this->Component)
  {
    double d[3];
    Sub(this->Point(p), centroid, d);
    const double h = this->Fans.LengthScales[p];
    flux += Dot(this->Normal(p), d) * h * h;
  }
  if (flux < 0.0)
  {
    for (Index p : this->Component)
    {
      this->Flip(p);
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
void OrientNormalsPerComponent(const FanRings& fans, double* normals, Index* components)
{
  SignPropagation propagation(fans, normals);
  if (components)
  {
    std::fill(components, components + fans.NumberOfPoints, Index(-1));
    propagation.Labels = components;
  }
  propagation.Run();
}

//------------------------------------------------------------------------------
void WindTrianglesLikeNormals(const double* points, const double* normals, Index* triangles,
  std::int64_t begin, std::int64_t end)
{
  for (std::int64_t t = begin; t < end; ++t)
  {
    Index* tri = triangles + 3 * t;
    const double* a = points + 3 * static_cast<std::size_t>(tri[0]);
    const double* b = points + 3 * static_cast<std::size_t>(tri[1]);
    const double* c = points + 3 * static_cast<std::size_t>(tri[2]);
    double ab[3], ac[3], g[3], s[3] = { 0.0, 0.0, 0.0 };
    Sub(b, a, ab);
    Sub(c, a, ac);
    Cross(ab, ac, g);
    for (int k = 0; k < 3; ++k)
    {
      const double* nk = normals + 3 * static_cast<std::size_t>(tri[k]);
      s[0] += nk[0];
      s[1] += nk[1];
      s[2] += nk[2];
    }
    if (Dot(g, s) < 0.0)
    {
      std::swap(tri[1], tri[2]);
    }
  }
}
} // namespace solt
