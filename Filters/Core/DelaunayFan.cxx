// SPDX-License-Identifier: BSD-3-Clause
#include "DelaunayFan.h"

#include "Vector3.h"

#include <algorithm>
#include <cmath>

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

// Decisions on approximate angles closer than this to their threshold use atan2's.
constexpr double AngleMargin = 1e-6;

// atan2(y, x) within 4e-8 rad (an odd polynomial for atan on [0, 1], fitted on its
// Chebyshev nodes and checked on 2e6 points), with atan2's signs and quadrants.
inline double ApproxAngle(double y, double x)
{
  // Branch-free (the octant is random from one neighbour to the next): selections by
  // table look-up, exact (r * -1 + c is c - r).
  static constexpr double Sign[2] = { 1.0, -1.0 };
  static constexpr double Steep[2] = { 0.0, 0.5 * Pi };
  static constexpr double Left[2] = { 0.0, Pi };
  const double ax = std::fabs(x), ay = std::fabs(y);
  const int steep = ay > ax;
  const int left = x < 0.0;
  const double t = std::min(ax, ay) / std::max(ax, ay);
  const double s = t * t;
  double r = -0.004068771415771902;
  r = r * s + 0.021926782409416645;
  r = r * s - 0.05602809662577847;
  r = r * s + 0.09653043340306602;
  r = r * s - 0.13914189271917562;
  r = r * s + 0.1994807879365729;
  r = r * s - 0.33330053156621564;
  r = r * s + 0.9999994152967538;
  r *= t;
  r = r * Sign[steep] + Steep[steep];
  r = r * Sign[left] + Left[left];
  return std::copysign(r, y);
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
// By approximate angle, then by index (what SortSorted gives unless two angles and
// distances are equal, which the runs then sort): each entry's rank counted branch-free.
void DelaunayFan::RankByAngle(Sorted* a, std::size_t count, Sorted* scratch)
{
  double angle[16];
  for (std::size_t i = 0; i < count; ++i)
  {
    angle[i] = a[i].Angle;
    scratch[i] = a[i];
  }
  for (std::size_t i = 0; i < count; ++i)
  {
    const double ai = angle[i];
    std::size_t rank = 0;
    for (std::size_t j = 0; j < i; ++j)
    {
      rank += angle[j] <= ai;
    }
    for (std::size_t j = i + 1; j < count; ++j)
    {
      rank += angle[j] < ai;
    }
    a[rank] = scratch[i];
  }
}

//------------------------------------------------------------------------------
// By (angle, distance, index): std::sort's order for distinct keys; an insertion sort
// for the usual few.
void DelaunayFan::SortSorted(Sorted* a, std::size_t count)
{
  const auto before = [](const Sorted& u, const Sorted& v) {
    return u.Angle < v.Angle ||
      (u.Angle == v.Angle && (u.Dist < v.Dist || (u.Dist == v.Dist && u.Candidate < v.Candidate)));
  };
  if (count > 16)
  {
    std::sort(a, a + count, before);
    return;
  }
  for (std::size_t i = 1; i < count; ++i)
  {
    const Sorted v = a[i];
    std::size_t j = i;
    for (; j > 0 && before(v, a[j - 1]); --j)
    {
      a[j] = a[j - 1];
    }
    a[j] = v;
  }
}

//------------------------------------------------------------------------------
void DelaunayFan::Reserve(int k)
{
  this->C.reserve(k);
  const std::size_t n = static_cast<std::size_t>(std::max(k, 1));
  if (this->RX.size() >= n)
  {
    return;
  }
  this->Order.resize(n);
  this->Scratch.resize(n);
  this->RX.resize(n);
  this->RY.resize(n);
  this->RAngle.resize(n);
  this->RExact.resize(n);
  this->RId.resize(n);
  this->Prev.resize(n);
  this->Next.resize(n);
  this->Alive.resize(n);
  this->Closed.resize(n);
  this->Stack.resize(3 * n);
}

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
// Whether two candidates not dropped may be closer than tol in projection (NaN counts as
// close): a branch-free scan of all pairs, so that the jitter loop below only runs for
// the few fans that need it (it does nothing when no pair is that close).
bool DelaunayFan::AnyCoincidentPair(double tol)
{
  const std::size_t m = this->C.size();
  double* x = this->RX.data();
  double* y = this->RY.data();
  for (std::size_t i = 0; i < m; ++i)
  {
    // A dropped candidate is moved far from all others (projections lie within ~1).
    x[i] = this->C[i].Drop ? 1e6 * static_cast<double>(i + 1) : this->C[i].X;
    y[i] = this->C[i].Drop ? 0.0 : this->C[i].Y;
  }
  const double tt = tol * tol;
  bool close = false;
  for (std::size_t i = 0; i + 1 < m; ++i)
  {
    const double xi = x[i], yi = y[i];
    for (std::size_t j = i + 1; j < m; ++j)
    {
      const double dx = xi - x[j], dy = yi - y[j];
      close |= !(dx * dx + dy * dy > tt);
    }
  }
  return close;
}

//------------------------------------------------------------------------------
void DelaunayFan::SeparateCoincident(
  const double* points, double h, double tol, const std::int64_t* hashIds)
{
  const std::size_t m0 = this->C.size();
  this->Reserve(static_cast<int>(m0));
  if (!this->AnyCoincidentPair(tol))
  {
    return;
  }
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
// The angles of step 4 are those of std::atan2. Most decisions are far from their
// thresholds, so they are taken on a cheaper angle (ApproxAngle, within 4e-8 rad of
// atan2) and atan2 is only evaluated where an approximate angle is within AngleMargin of
// a decision: neighbours whose approximate angles are that close to each other (their
// order, the same-ray test), and wedges that close to a threshold (the gap, convexity)
// or to 0 or 2 pi. Every decision is therefore the one the atan2 angles give.
int DelaunayFan::SortCounterClockwise()
{
  const std::size_t m0 = this->C.size();
  this->Reserve(static_cast<int>(m0));
  Sorted* order = this->Order.data();
  std::size_t count = 0;
  bool finite = true;
  for (std::size_t i = 0; i < m0; ++i)
  {
    const Candidate& c = this->C[i];
    if (!c.Drop)
    {
      const double a = ApproxAngle(c.Y, c.X);
      finite = finite && std::isfinite(c.X) && std::isfinite(c.Y);
      order[count++] = { a, c.Dist, static_cast<int>(i), false };
    }
  }
  if (!finite)
  {
    for (std::size_t i = 0; i < count; ++i)
    {
      this->MakeExact(order[i]);
    }
  }
  // Counter-clockwise order (ties by distance, then by index).
  if (finite && count <= 16)
  {
    RankByAngle(order, count, this->Scratch.data());
  }
  else
  {
    SortSorted(order, count);
  }
  // Runs of neighbours closer than the margin in approximate angle: their atan2 order.
  for (std::size_t i = 0; i < count;)
  {
    std::size_t r = i + 1;
    while (r < count && order[r].Angle - order[r - 1].Angle <= AngleMargin)
    {
      ++r;
    }
    if (r - i > 1)
    {
      for (std::size_t k = i; k < r; ++k)
      {
        this->MakeExact(order[k]);
      }
      SortSorted(order + i, r - i);
    }
    i = r;
  }
  // A neighbour straight behind a nearer one (same angle, e.g. two grid points on one
  // ray) cannot be a Delaunay neighbour of p: the nearer one hides it. Drop it. (Two
  // neighbours within SameAngle are in one run above: their angles are atan2's.)
  std::size_t kept = 0;
  for (std::size_t i = 0; i < count; ++i)
  {
    if (kept > 0 && order[i].Angle - order[kept - 1].Angle <= SameAngle)
    {
      // atan2 may order two points of one ray either way by an ulp: keep the nearer.
      if (order[i].Dist < order[kept - 1].Dist)
      {
        order[kept - 1] = order[i];
      }
      continue;
    }
    order[kept++] = order[i];
  }
  std::size_t first = 0;
  if (kept > 1 && order[0].Angle + TwoPi - order[kept - 1].Angle <= AngleMargin)
  {
    this->MakeExact(order[0]);
    this->MakeExact(order[kept - 1]);
  }
  if (kept > 1 && order[0].Angle + TwoPi - order[kept - 1].Angle <= SameAngle)
  {
    // The same ray across the -pi/pi cut: drop the farther of the two.
    if (order[0].Dist < order[kept - 1].Dist)
    {
      --kept;
    }
    else
    {
      first = 1;
    }
  }
  const int m = static_cast<int>(kept - first);
  for (int i = 0; i < m; ++i)
  {
    const Sorted& o = order[first + i];
    const Candidate& c = this->C[o.Candidate];
    this->RX[i] = c.X;
    this->RY[i] = c.Y;
    this->RAngle[i] = o.Angle;
    this->RExact[i] = o.Exact;
    this->RId[i] = c.Id;
  }
  this->M = m;
  return m;
}

//------------------------------------------------------------------------------
void DelaunayFan::MakeExact(Sorted& s) const
{
  if (!s.Exact)
  {
    const Candidate& c = this->C[s.Candidate];
    s.Angle = std::atan2(c.Y, c.X);
    s.Exact = true;
  }
}

//------------------------------------------------------------------------------
// WedgeAngle(angle a, angle b) < limit for ring points a, b, as with their atan2 angles.
inline bool DelaunayFan::WedgeBelow(int a, int b, double limit)
{
  const double w = WedgeAngle(this->RAngle[a], this->RAngle[b]);
  if (w > AngleMargin && w < TwoPi - AngleMargin && std::fabs(w - limit) > AngleMargin)
  {
    return w < limit;
  }
  return this->ExactWedgeBelow(a, b, limit);
}

bool DelaunayFan::ExactWedgeBelow(int a, int b, double limit)
{
  for (int i : { a, b })
  {
    if (!this->RExact[i])
    {
      this->RAngle[i] = std::atan2(this->RY[i], this->RX[i]);
      this->RExact[i] = 1;
    }
  }
  return WedgeAngle(this->RAngle[a], this->RAngle[b]) < limit;
}

//------------------------------------------------------------------------------
void DelaunayFan::LinkRing(double maxWedgeAngle)
{
  const int m = this->M;
  int* prev = this->Prev.data();
  int* next = this->Next.data();
  for (int i = 0; i < m; ++i)
  {
    prev[i] = i - 1;
    next[i] = i + 1;
    this->Alive[i] = 1;
  }
  prev[0] = m - 1;
  next[m - 1] = 0;
  for (int i = 0; i < m; ++i)
  {
    this->Closed[i] = this->WedgeBelow(i, next[i], maxWedgeAngle);
  }
  // With two ring points at most one wedge is closed (both together span 2 pi).
}

//------------------------------------------------------------------------------
// Spoke p-j is a candidate when both wedges beside it are closed; it is flipped (j
// leaves the star) when the quad (p, a, j, c) is convex and c lies inside the
// circumcircle of (p, a, j).
void DelaunayFan::FlipToDelaunay(Index center)
{
  const int m = this->M;
  int alive = m;
  const double* x = this->RX.data();
  const double* y = this->RY.data();
  const Index* id = this->RId.data();
  int* prev = this->Prev.data();
  int* next = this->Next.data();
  std::uint8_t* live = this->Alive.data();
  std::uint8_t* closed = this->Closed.data();
  // Each flip pops one entry and pushes two, and there are fewer than m flips.
  int* stack = this->Stack.data();
  int top = m;
  for (int i = 0; i < m; ++i)
  {
    stack[i] = i;
  }
  while (top > 0 && alive > 2)
  {
    // The tests below are combined into one branch (their outcomes are as good as
    // random): every quantity is computed, also for a spoke that is no candidate (its
    // links are stale but in range), and only the rare wedge near a threshold branches.
    const int j = stack[--top];
    const int ia = prev[j], ic = next[j];
    // Spoke p-j is a candidate when it is alive and both wedges beside it are closed.
    const bool candidate = live[j] & closed[ia] & closed[j] & (ia != ic);
    // Convex at p: the merged wedge a -> c is below pi.
    const double w = WedgeAngle(this->RAngle[ia], this->RAngle[ic]);
    const bool sure = w > AngleMargin && w < TwoPi - AngleMargin && std::fabs(w - Pi) > AngleMargin;
    bool convex = w < Pi;
    if (candidate && !sure)
    {
      convex = this->ExactWedgeBelow(ia, ic, Pi);
    }
    const double ax = x[ia], ay = y[ia], bx = x[j], by = y[j], cx = x[ic], cy = y[ic];
    // Convex at j: j lies beyond the chord a-c (orient(a, j, c) > 0).
    const double orient = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    // incircle(a, j, c; p) with p at the origin: > 0 when p is inside circle(a, j, c),
    // i.e. the diagonal a-c is illegal and the spoke p-j is Delaunay. When p is outside,
    // c lies inside circle(p, a, j): the spoke p-j is not locally Delaunay, flip it.
    const double la = ax * ax + ay * ay;
    const double lb = bx * bx + by * by;
    const double lc = cx * cx + cy * cy;
    const double det =
      ax * (by * lc - lb * cy) - ay * (bx * lc - lb * cx) + la * (bx * cy - by * cx);
    const double l = std::max(la, std::max(lb, lc));
    // Co-circular: keep the diagonal holding the smallest of the four ids.
    const bool cocircular = std::fabs(det) <= CocircularTolerance * l * l;
    const bool byIds = std::min(id[ia], id[ic]) < std::min(center, id[j]);
    const bool flip = candidate & convex & (orient > 0.0) &
      ((cocircular & byIds) | (!cocircular & (det < 0.0)));
    if (!flip)
    {
      continue;
    }
    live[j] = 0;
    --alive;
    next[ia] = ic;
    prev[ic] = ia;
    closed[ia] = 1; // the merged wedge is the Delaunay triangle (p, a, c)
    stack[top++] = ia;
    stack[top++] = ic;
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
    ring[count] = this->RId[i];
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
