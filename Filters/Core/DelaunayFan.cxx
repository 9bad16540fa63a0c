// SPDX-License-Identifier: BSD-3-Clause
#include "DelaunayFan.h"

#include "Vector3.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace solt
{
namespace
{
using vector3::Dot;
using vector3::Sub;
using vector3::TangentBasis;

constexpr double Pi = 3.14159265358979323846;
constexpr double TwoPi = 2.0 * Pi;
// Relative size of |incircle| under which a quad counts as exactly co-circular.
constexpr double CocircularTolerance = 1e-10;
// Angular difference (radians) under which two projected neighbours lie on one ray.
constexpr double SameAngle = 1e-9;

// A deterministic direction from an id (splitmix64), for the jitter of step 3.
inline double HashAngle(std::int64_t id)
{
  std::uint64_t z = static_cast<std::uint64_t>(id) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return TwoPi * static_cast<double>(z >> 11) / static_cast<double>(1ull << 53);
}

// Counter-clockwise angle from a to b in (0, 2pi].
inline double WedgeAngle(double a, double b)
{
  double w = b - a;
  while (w <= 0.0)
  {
    w += TwoPi;
  }
  return w;
}
} // namespace

//------------------------------------------------------------------------------
void DelaunayFan::Project(
  const double* points, const double* center, const double* normal, double h, double tol)
{
  double u[3], v[3];
  TangentBasis(normal, u, v);
  for (auto& c : this->C)
  {
    if (c.Dist <= tol * h)
    {
      c.Drop = true; // a duplicate of p
      continue;
    }
    double d[3];
    Sub(points + 3 * static_cast<std::size_t>(c.Id), center, d);
    c.X = Dot(d, u) / h;
    c.Y = Dot(d, v) / h;
    if (c.X * c.X + c.Y * c.Y <= tol * tol)
    {
      c.Drop = true; // projects onto p: it lies on another layer above or below p
    }
  }
}

//------------------------------------------------------------------------------
void DelaunayFan::SeparateCoincident(
  const double* points, double h, double tol, const std::int64_t* hashIds)
{
  const std::size_t m0 = this->C.size();
  for (std::size_t i = 0; i < m0; ++i)
  {
    if (this->C[i].Drop)
    {
      continue;
    }
    for (std::size_t j = i + 1; j < m0; ++j)
    {
      auto& ci = this->C[i];
      auto& cj = this->C[j];
      if (cj.Drop)
      {
        continue;
      }
      const double dx = ci.X - cj.X, dy = ci.Y - cj.Y;
      if (dx * dx + dy * dy > tol * tol)
      {
        continue;
      }
      double d[3];
      Sub(points + 3 * static_cast<std::size_t>(ci.Id),
        points + 3 * static_cast<std::size_t>(cj.Id), d);
      if (std::sqrt(Dot(d, d)) <= tol * h)
      {
        // Coincident in 3D: keep the smaller id, in every fan alike.
        (ci.Id < cj.Id ? cj : ci).Drop = true;
        if (ci.Drop)
        {
          break;
        }
      }
      else
      {
        auto& moved = ci.Id < cj.Id ? cj : ci;
        const double a = HashAngle(hashIds ? hashIds[moved.Id] : moved.Id);
        moved.X += 2.0 * tol * std::cos(a);
        moved.Y += 2.0 * tol * std::sin(a);
      }
    }
  }
}

//------------------------------------------------------------------------------
int DelaunayFan::SortCounterClockwise()
{
  // Counter-clockwise order, ties by distance.
  const std::size_t m0 = this->C.size();
  auto& order = this->Order;
  order.clear();
  for (std::size_t i = 0; i < m0; ++i)
  {
    if (!this->C[i].Drop)
    {
      this->C[i].Angle = std::atan2(this->C[i].Y, this->C[i].X);
      order.push_back(static_cast<int>(i));
    }
  }
  const auto& c = this->C;
  std::sort(order.begin(), order.end(), [&c](int a, int b) {
    return c[a].Angle < c[b].Angle || (c[a].Angle == c[b].Angle && c[a].Dist < c[b].Dist);
  });
  // A neighbour straight behind a nearer one (same angle, e.g. two grid points on one
  // ray) cannot be a Delaunay neighbour of p: the nearer one hides it. Drop it.
  std::size_t kept = 0;
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    if (kept > 0 && c[order[i]].Angle - c[order[kept - 1]].Angle <= SameAngle)
    {
      // atan2 may order two points of one ray either way by an ulp: keep the nearer.
      if (c[order[i]].Dist < c[order[kept - 1]].Dist)
      {
        order[kept - 1] = order[i];
      }
      continue;
    }
    order[kept++] = order[i];
  }
  order.resize(kept);
  if (kept > 1 && c[order[0]].Angle + TwoPi - c[order[kept - 1]].Angle <= SameAngle)
  {
    // The same ray across the -pi/pi cut: drop the farther of the two.
    if (c[order[0]].Dist < c[order[kept - 1]].Dist)
    {
      order.pop_back();
    }
    else
    {
      order.erase(order.begin());
    }
  }
  return static_cast<int>(order.size());
}

//------------------------------------------------------------------------------
void DelaunayFan::LinkRing(double maxWedgeAngle)
{
  const int m = static_cast<int>(this->Order.size());
  this->Prev.resize(m);
  this->Next.resize(m);
  this->Alive.assign(m, 1);
  this->Closed.resize(m);
  for (int i = 0; i < m; ++i)
  {
    this->Prev[i] = (i + m - 1) % m;
    this->Next[i] = (i + 1) % m;
    const auto& a = this->C[this->Order[i]];
    const auto& c = this->C[this->Order[this->Next[i]]];
    this->Closed[i] = WedgeAngle(a.Angle, c.Angle) < maxWedgeAngle;
  }
  // With two ring points at most one wedge is closed (both together span 2 pi).
}

//------------------------------------------------------------------------------
// Spoke p-j is a candidate when both wedges beside it are closed; it is flipped (j
// leaves the star) when the quad (p, a, j, c) is convex and c lies inside the
// circumcircle of (p, a, j).
void DelaunayFan::FlipToDelaunay(Index center)
{
  const int m = static_cast<int>(this->Order.size());
  int alive = m;
  this->Stack.resize(m);
  std::iota(this->Stack.begin(), this->Stack.end(), 0);
  while (!this->Stack.empty() && alive > 2)
  {
    const int j = this->Stack.back();
    this->Stack.pop_back();
    if (!this->Alive[j])
    {
      continue;
    }
    const int ia = this->Prev[j], ic = this->Next[j];
    if (!this->Closed[ia] || !this->Closed[j] || ia == ic)
    {
      continue;
    }
    const auto& A = this->C[this->Order[ia]];
    const auto& B = this->C[this->Order[j]];
    const auto& Cc = this->C[this->Order[ic]];
    // Convex at p: the merged wedge a -> c is below pi.
    if (WedgeAngle(A.Angle, Cc.Angle) >= Pi)
    {
      continue;
    }
    // Convex at j: j lies beyond the chord a-c (orient(a, j, c) > 0).
    const double orient = (B.X - A.X) * (Cc.Y - A.Y) - (B.Y - A.Y) * (Cc.X - A.X);
    if (!(orient > 0.0))
    {
      continue;
    }
    // incircle(a, j, c; p) with p at the origin: > 0 when p is inside circle(a, j, c),
    // i.e. the diagonal a-c is illegal and the spoke p-j is Delaunay. When p is outside,
    // c lies inside circle(p, a, j): the spoke p-j is not locally Delaunay, flip it.
    const double la = A.X * A.X + A.Y * A.Y;
    const double lb = B.X * B.X + B.Y * B.Y;
    const double lc = Cc.X * Cc.X + Cc.Y * Cc.Y;
    const double det = A.X * (B.Y * lc - lb * Cc.Y) - A.Y * (B.X * lc - lb * Cc.X) +
      la * (B.X * Cc.Y - B.Y * Cc.X);
    const double l = std::max(la, std::max(lb, lc));
    bool flip;
    if (std::fabs(det) <= CocircularTolerance * l * l)
    {
      // Co-circular: keep the diagonal holding the smallest of the four ids.
      flip = std::min(A.Id, Cc.Id) < std::min(center, B.Id);
    }
    else
    {
      flip = det < 0.0;
    }
    if (!flip)
    {
      continue;
    }
    this->Alive[j] = 0;
    --alive;
    this->Next[ia] = ic;
    this->Prev[ic] = ia;
    this->Closed[ia] = 1; // the merged wedge is the Delaunay triangle (p, a, c)
    this->Stack.push_back(ia);
    this->Stack.push_back(ic);
  }
}

//------------------------------------------------------------------------------
int DelaunayFan::WriteRing(Index* ring, std::uint64_t* closedWedges) const
{
  int first = 0;
  while (!this->Alive[first])
  {
    ++first;
  }
  std::uint64_t closed = 0;
  int count = 0;
  int i = first;
  do
  {
    ring[count] = this->C[this->Order[i]].Id;
    if (this->Closed[i])
    {
      closed |= (std::uint64_t(1) << count);
    }
    ++count;
    i = this->Next[i];
  } while (i != first);
  *closedWedges = closed;
  return count;
}
} // namespace solt
