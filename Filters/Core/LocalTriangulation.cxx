// SPDX-License-Identifier: BSD-3-Clause
#include "LocalTriangulation.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace solt
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double TwoPi = 2.0 * Pi;
// Relative size of |incircle| under which a quad counts as exactly co-circular.
constexpr double CocircularTolerance = 1e-10;
// Angular difference (radians) under which two projected neighbours lie on one ray.
constexpr double SameAngle = 1e-9;

inline void Sub(const double* a, const double* b, double* r)
{
  r[0] = a[0] - b[0];
  r[1] = a[1] - b[1];
  r[2] = a[2] - b[2];
}
inline double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline void Cross(const double* a, const double* b, double* r)
{
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}

// A deterministic direction from an id (splitmix64), for the jitter of stage 3.
inline double HashAngle(Index id)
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

// Orthonormal tangent basis (u, v) of a unit normal n.
inline void TangentBasis(const double* n, double* u, double* v)
{
  const double ax = std::fabs(n[0]), ay = std::fabs(n[1]), az = std::fabs(n[2]);
  double e[3] = { 0.0, 0.0, 0.0 };
  if (ax <= ay && ax <= az)
  {
    e[0] = 1.0;
  }
  else if (ay <= az)
  {
    e[1] = 1.0;
  }
  else
  {
    e[2] = 1.0;
  }
  Cross(n, e, u);
  const double l = std::sqrt(Dot(u, u));
  u[0] /= l;
  u[1] /= l;
  u[2] /= l;
  Cross(n, u, v);
}
} // namespace

//------------------------------------------------------------------------------
struct LocalTriangulation::FanScratch
{
  struct Candidate
  {
    double X, Y, Angle, Dist;
    Index Id;
    bool Drop;
  };
  std::vector<Candidate> C;
  std::vector<int> Order, Prev, Next, Stack;
  std::vector<std::uint8_t> Alive, Closed;
};

//------------------------------------------------------------------------------
LocalTriangulation::LocalTriangulation(const double* points, const std::uint8_t* valid, Index n,
  Neighborhoods& neighborhoods, const LocalTriangulationOptions& options)
  : Points(points)
  , Valid(valid)
  , N(n)
  , Nbrs(neighborhoods)
  , Options(options)
  , Normals(3 * static_cast<std::size_t>(n), 0.0)
  , HasPlane(n, 0)
  , LengthScales(n, 0.0)
  , RingSize(n, 0)
  , ClosedWedges(n, 0)
  , Counters(new std::atomic<std::int32_t>[static_cast<std::size_t>(n) + 1])
{
  this->Options.MinimumMultiplicity = std::max(1, std::min(3, this->Options.MinimumMultiplicity));
  for (Index i = 0; i <= n; ++i)
  {
    this->Counters[i].store(0, std::memory_order_relaxed);
  }
}

LocalTriangulation::~LocalTriangulation() = default;

//------------------------------------------------------------------------------
Index LocalTriangulation::GetNumberOfDegeneratePoints() const
{
  Index count = 0;
  for (Index p = 0; p < this->N; ++p)
  {
    count += (!this->Valid || this->Valid[p]) && !this->HasPlane[p];
  }
  return count;
}

//------------------------------------------------------------------------------
// Stage 2: PCA tangent plane of {p} u N(p).
void LocalTriangulation::ComputeTangentPlanes(Index begin, Index end)
{
  for (Index p = begin; p < end; ++p)
  {
    double* normal = this->Normals.data() + 3 * static_cast<std::size_t>(p);
    normal[0] = normal[1] = normal[2] = 0.0;
    if (this->Valid && !this->Valid[p])
    {
      continue;
    }
    const std::int64_t b = this->Nbrs.Offsets[p], e = this->Nbrs.Offsets[p + 1];
    if (e - b < 2)
    {
      continue;
    }
    const double* x0 = this->Points + 3 * static_cast<std::size_t>(p);
    // Accumulate about p (not the origin) to keep precision for far-off clouds.
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d sq = Eigen::Matrix3d::Zero();
    const double count = static_cast<double>(e - b + 1);
    for (std::int64_t i = b; i < e; ++i)
    {
      const double* x = this->Points + 3 * static_cast<std::size_t>(this->Nbrs.Ids[i]);
      const Eigen::Vector3d d(x[0] - x0[0], x[1] - x0[1], x[2] - x0[2]);
      sum += d;
      sq += d * d.transpose();
    }
    const Eigen::Vector3d mean = sum / count;
    const Eigen::Matrix3d cov = sq / count - mean * mean.transpose();
    const double scale = cov.trace();
    if (!(scale > 0.0) || !std::isfinite(scale))
    {
      continue; // all neighbours coincide with p
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(cov / scale);
    const Eigen::Vector3d lambda = solver.eigenvalues(); // increasing
    if (!(lambda(1) > 1e-6 * lambda(2)))
    {
      continue; // collinear: no tangent plane
    }
    Eigen::Vector3d nrm = solver.eigenvectors().col(0);
    const double len = nrm.norm();
    if (!(len > 0.0) || !std::isfinite(len))
    {
      continue;
    }
    nrm /= len;
    normal[0] = nrm(0);
    normal[1] = nrm(1);
    normal[2] = nrm(2);
    this->HasPlane[p] = 1;
  }
}

//------------------------------------------------------------------------------
void LocalTriangulation::BuildFans(Index begin, Index end)
{
  FanScratch scratch;
  scratch.C.reserve(MaxNeighbors);
  for (Index p = begin; p < end; ++p)
  {
    this->BuildFan(p, scratch);
  }
}

//------------------------------------------------------------------------------
// Stages 1b, 3 and 4 for one point.
void LocalTriangulation::BuildFan(Index p, FanScratch& s)
{
  this->RingSize[p] = 0;
  this->ClosedWedges[p] = 0;
  this->LengthScales[p] = 0.0;
  if (!this->HasPlane[p])
  {
    return;
  }
  const std::int64_t b = this->Nbrs.Offsets[p], e = this->Nbrs.Offsets[p + 1];
  const double* np = this->Normals.data() + 3 * static_cast<std::size_t>(p);
  const double* xp = this->Points + 3 * static_cast<std::size_t>(p);
  const double tol = this->Options.DegeneracyTolerance;

  // 1b: tangent-plane similarity, and h = distance to the farthest kept neighbour.
  s.C.clear();
  double h = 0.0;
  for (std::int64_t i = b; i < e; ++i)
  {
    const Index q = this->Nbrs.Ids[i];
    if (!this->HasPlane[q])
    {
      // A neighbour without its own plane (e.g. an isolated or degenerate point) is
      // still a valid vertex of p's fan.
    }
    else if (std::fabs(Dot(np, this->Normals.data() + 3 * static_cast<std::size_t>(q))) <
      this->Options.TangentThreshold)
    {
      continue;
    }
    double d[3];
    Sub(this->Points + 3 * static_cast<std::size_t>(q), xp, d);
    const double dist = std::sqrt(Dot(d, d));
    s.C.push_back({ 0.0, 0.0, 0.0, dist, q, false });
    h = std::max(h, dist);
  }
  this->LengthScales[p] = h;
  if (!(h > 0.0) || s.C.size() < 2)
  {
    return;
  }

  // 3: projection to the tangent plane, scaled by 1/h; duplicates and jitter.
  double u[3], v[3];
  TangentBasis(np, u, v);
  for (auto& c : s.C)
  {
    if (c.Dist <= tol * h)
    {
      c.Drop = true; // a duplicate of p
      continue;
    }
    double d[3];
    Sub(this->Points + 3 * static_cast<std::size_t>(c.Id), xp, d);
    c.X = Dot(d, u) / h;
    c.Y = Dot(d, v) / h;
    if (c.X * c.X + c.Y * c.Y <= tol * tol)
    {
      c.Drop = true; // projects onto p: it lies on another layer above or below p
    }
  }
  const std::size_t m0 = s.C.size();
  for (std::size_t i = 0; i < m0; ++i)
  {
    if (s.C[i].Drop)
    {
      continue;
    }
    for (std::size_t j = i + 1; j < m0; ++j)
    {
      auto& ci = s.C[i];
      auto& cj = s.C[j];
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
      Sub(this->Points + 3 * static_cast<std::size_t>(ci.Id),
        this->Points + 3 * static_cast<std::size_t>(cj.Id), d);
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
        const double a = HashAngle(moved.Id);
        moved.X += 2.0 * tol * std::cos(a);
        moved.Y += 2.0 * tol * std::sin(a);
      }
    }
  }

  // 4: counter-clockwise order (ties by id), wedges, Lawson flips.
  s.Order.clear();
  for (std::size_t i = 0; i < m0; ++i)
  {
    if (!s.C[i].Drop)
    {
      s.C[i].Angle = std::atan2(s.C[i].Y, s.C[i].X);
      s.Order.push_back(static_cast<int>(i));
    }
  }
  std::sort(s.Order.begin(), s.Order.end(), [&s](int a, int c) {
    return s.C[a].Angle < s.C[c].Angle || (s.C[a].Angle == s.C[c].Angle && s.C[a].Dist < s.C[c].Dist);
  });
  // A neighbour straight behind a nearer one (same angle, e.g. two grid points on one
  // ray) cannot be a Delaunay neighbour of p: the nearer one hides it. Drop it.
  {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < s.Order.size(); ++i)
    {
      if (kept > 0 && s.C[s.Order[i]].Angle - s.C[s.Order[kept - 1]].Angle <= SameAngle)
      {
        // atan2 may order two points of one ray either way by an ulp: keep the nearer.
        if (s.C[s.Order[i]].Dist < s.C[s.Order[kept - 1]].Dist)
        {
          s.Order[kept - 1] = s.Order[i];
        }
        continue;
      }
      s.Order[kept++] = s.Order[i];
    }
    s.Order.resize(kept);
    if (kept > 1 && s.C[s.Order[0]].Angle + TwoPi - s.C[s.Order[kept - 1]].Angle <= SameAngle)
    {
      // The same ray across the -pi/pi cut: drop the farther of the two.
      if (s.C[s.Order[0]].Dist < s.C[s.Order[kept - 1]].Dist)
      {
        s.Order.pop_back();
      }
      else
      {
        s.Order.erase(s.Order.begin());
      }
    }
  }
  const int m = static_cast<int>(s.Order.size());
  if (m < 2)
  {
    return;
  }
  s.Prev.resize(m);
  s.Next.resize(m);
  s.Alive.assign(m, 1);
  s.Closed.resize(m);
  for (int i = 0; i < m; ++i)
  {
    s.Prev[i] = (i + m - 1) % m;
    s.Next[i] = (i + 1) % m;
    const auto& a = s.C[s.Order[i]];
    const auto& c = s.C[s.Order[s.Next[i]]];
    s.Closed[i] = WedgeAngle(a.Angle, c.Angle) < MaxWedgeAngle;
  }
  // With two ring points at most one wedge is closed (both together span 2 pi).

  // Spoke p-j is a candidate when both wedges beside it are closed; it is flipped (j
  // leaves the star) when the quad (p, a, j, c) is convex and c lies inside the
  // circumcircle of (p, a, j).
  int alive = m;
  s.Stack.resize(m);
  std::iota(s.Stack.begin(), s.Stack.end(), 0);
  const Index gp = p;
  while (!s.Stack.empty() && alive > 2)
  {
    const int j = s.Stack.back();
    s.Stack.pop_back();
    if (!s.Alive[j])
    {
      continue;
    }
    const int ia = s.Prev[j], ic = s.Next[j];
    if (!s.Closed[ia] || !s.Closed[j] || ia == ic)
    {
      continue;
    }
    const auto& A = s.C[s.Order[ia]];
    const auto& B = s.C[s.Order[j]];
    const auto& Cc = s.C[s.Order[ic]];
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
      flip = std::min(A.Id, Cc.Id) < std::min(gp, B.Id);
    }
    else
    {
      flip = det < 0.0;
    }
    if (!flip)
    {
      continue;
    }
    s.Alive[j] = 0;
    --alive;
    s.Next[ia] = ic;
    s.Prev[ic] = ia;
    s.Closed[ia] = 1; // the merged wedge is the Delaunay triangle (p, a, c)
    s.Stack.push_back(ia);
    s.Stack.push_back(ic);
  }

  // Write the ring back in place of the neighbour ids, starting from the lowest angle.
  int first = 0;
  while (!s.Alive[first])
  {
    ++first;
  }
  Index* ring = this->Nbrs.Ids.data() + b;
  std::uint64_t closed = 0;
  int count = 0;
  int i = first;
  do
  {
    ring[count] = s.C[s.Order[i]].Id;
    if (s.Closed[i])
    {
      closed |= (std::uint64_t(1) << count);
    }
    ++count;
    i = s.Next[i];
  } while (i != first);
  this->RingSize[p] = static_cast<std::uint8_t>(count);
  this->ClosedWedges[p] = closed;
}

//------------------------------------------------------------------------------
// Stage 5: merge. Proposals are bucketed by their smallest vertex id.
void LocalTriangulation::CountProposals(Index begin, Index end)
{
  for (Index p = begin; p < end; ++p)
  {
    const int m = this->RingSize[p];
    const Index* ring = this->GetRing(p);
    const std::uint64_t closed = this->ClosedWedges[p];
    for (int j = 0; j < m; ++j)
    {
      if (closed & (std::uint64_t(1) << j))
      {
        const Index a = std::min(p, std::min(ring[j], ring[(j + 1) % m]));
        this->Counters[a].fetch_add(1, std::memory_order_relaxed);
      }
    }
  }
}

void LocalTriangulation::PrepareProposalBuckets()
{
  this->BucketOffsets.assign(static_cast<std::size_t>(this->N) + 1, 0);
  for (Index p = 0; p < this->N; ++p)
  {
    this->BucketOffsets[p + 1] =
      this->BucketOffsets[p] + this->Counters[p].load(std::memory_order_relaxed);
    this->Counters[p].store(0, std::memory_order_relaxed);
  }
  this->NumberOfProposals = this->BucketOffsets[this->N];
  this->Proposals.resize(static_cast<std::size_t>(this->NumberOfProposals));
}

void LocalTriangulation::FillProposals(Index begin, Index end)
{
  for (Index p = begin; p < end; ++p)
  {
    const int m = this->RingSize[p];
    const Index* ring = this->GetRing(p);
    const std::uint64_t closed = this->ClosedWedges[p];
    for (int j = 0; j < m; ++j)
    {
      if (!(closed & (std::uint64_t(1) << j)))
      {
        continue;
      }
      // Fan triangle (p, q1, q2) is counter-clockwise about n_p. Rotate it so that its
      // smallest id comes first; the rotation keeps the winding, then compare the
      // remaining two with the sorted order.
      std::array<Index, 3> t = { p, ring[j], ring[(j + 1) % m] };
      const int k = (t[0] < t[1]) ? (t[0] < t[2] ? 0 : 2) : (t[1] < t[2] ? 1 : 2);
      std::rotate(t.begin(), t.begin() + k, t.end());
      const bool same = t[1] < t[2];
      Proposal prop;
      prop.B = same ? t[1] : t[2];
      prop.C = same ? t[2] : t[1];
      prop.Center = p;
      prop.SameWinding = same ? 1 : 0;
      const std::int64_t slot =
        this->BucketOffsets[t[0]] + this->Counters[t[0]].fetch_add(1, std::memory_order_relaxed);
      this->Proposals[slot] = prop;
    }
  }
}

void LocalTriangulation::SortProposalBuckets(Index begin, Index end)
{
  const int minMult = this->Options.MinimumMultiplicity;
  for (Index a = begin; a < end; ++a)
  {
    Proposal* first = this->Proposals.data() + this->BucketOffsets[a];
    Proposal* last = this->Proposals.data() + this->BucketOffsets[a + 1];
    std::sort(first, last, [](const Proposal& x, const Proposal& y) {
      return x.B < y.B || (x.B == y.B && (x.C < y.C || (x.C == y.C && x.Center < y.Center)));
    });
    std::int32_t unique = 0;
    for (Proposal* it = first; it != last;)
    {
      Proposal* run = it;
      while (run != last && run->B == it->B && run->C == it->C)
      {
        ++run;
      }
      unique += (run - it) >= minMult;
      it = run;
    }
    this->Counters[a].store(unique, std::memory_order_relaxed);
  }
}

void LocalTriangulation::PrepareTriangles()
{
  this->TriangleOffsets.assign(static_cast<std::size_t>(this->N) + 1, 0);
  for (Index p = 0; p < this->N; ++p)
  {
    this->TriangleOffsets[p + 1] =
      this->TriangleOffsets[p] + this->Counters[p].load(std::memory_order_relaxed);
  }
  const std::int64_t t = this->TriangleOffsets[this->N];
  this->Triangles.resize(3 * static_cast<std::size_t>(t));
  this->Multiplicity.resize(static_cast<std::size_t>(t));
}

void LocalTriangulation::EmitTriangles(Index begin, Index end)
{
  const int minMult = this->Options.MinimumMultiplicity;
  for (Index a = begin; a < end; ++a)
  {
    const Proposal* first = this->Proposals.data() + this->BucketOffsets[a];
    const Proposal* last = this->Proposals.data() + this->BucketOffsets[a + 1];
    std::int64_t out = this->TriangleOffsets[a];
    for (const Proposal* it = first; it != last;)
    {
      const Proposal* run = it;
      while (run != last && run->B == it->B && run->C == it->C)
      {
        ++run;
      }
      const std::int64_t mult = run - it;
      if (mult >= minMult)
      {
        Index* tri = this->Triangles.data() + 3 * out;
        tri[0] = a;
        tri[1] = it->SameWinding ? it->B : it->C;
        tri[2] = it->SameWinding ? it->C : it->B;
        this->Multiplicity[out] = static_cast<std::uint8_t>(std::min<std::int64_t>(mult, 255));
        ++out;
      }
      it = run;
    }
  }
}

//------------------------------------------------------------------------------
// Stage 6: consistent normal orientation per connected component of the fan graph.
void LocalTriangulation::OrientNormals()
{
  const Index n = this->N;
  double* normals = this->Normals.data();
  auto dot = [normals](Index a, Index c) {
    return Dot(normals + 3 * static_cast<std::size_t>(a), normals + 3 * static_cast<std::size_t>(c));
  };
  auto closed = [this](Index p, int j) {
    return (this->ClosedWedges[p] >> j) & std::uint64_t(1);
  };
  // Relation between the PCA signs of n_p and n_q, q in p's ring, read from the two fans
  // (no extra storage: the rings are the adjacency):
  //  - winding relation: when both fans hold a common triangle, each winds it
  //    counter-clockwise about its own normal, so the two normals lie on the same side of
  //    the surface iff the windings agree. This holds across sharp creases, where
  //    n_p . n_q is small or negative, so such relations are trusted first;
  //  - otherwise the sign of n_p . n_q.
  // Returns 1 (agree), -1 (differ) or 0 (no common triangle).
  auto winding = [this, &closed](Index p, int j) -> int {
    const int mp = this->RingSize[p];
    const Index* rp = this->GetRing(p);
    const Index q = rp[j];
    const int mq = this->RingSize[q];
    const Index* rq = this->GetRing(q);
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
    const bool qNextClosed = closed(q, i), qPrevClosed = closed(q, (i + mq - 1) % mq);
    if (closed(p, j))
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
    if (closed(p, jp))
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
  };

  constexpr int Levels = 64;
  struct Item
  {
    Index From, To;
    std::int32_t Agree; // relation of the PCA signs: 1 agree, -1 differ, 0 by dot product
  };
  std::array<std::vector<Item>, Levels> queue;
  std::vector<std::uint8_t> oriented(n, 0);
  std::vector<std::uint8_t> flipped(n, 0);
  std::vector<Index> component;
  auto flip = [normals, &flipped](Index p) {
    double* np = normals + 3 * static_cast<std::size_t>(p);
    np[0] = -np[0];
    np[1] = -np[1];
    np[2] = -np[2];
    flipped[p] ^= 1;
  };
  int top = -1;
  auto push = [&](Index from) {
    const Index* ring = this->GetRing(from);
    for (int j = 0; j < this->RingSize[from]; ++j)
    {
      const Index q = ring[j];
      if (oriented[q] || !this->HasPlane[q])
      {
        continue;
      }
      const int agree = winding(from, j);
      const int w =
        std::min(Levels / 2 - 1, static_cast<int>(std::fabs(dot(from, q)) * (Levels / 2)));
      const int level = agree ? Levels / 2 + w : w;
      queue[level].push_back({ from, q, agree });
      top = std::max(top, level);
    }
  };
  for (Index seed = 0; seed < n; ++seed)
  {
    if (oriented[seed] || !this->HasPlane[seed])
    {
      continue;
    }
    // Propagate from the seed, most trusted relation first (Hoppe et al. 1992 with a
    // bucketed priority queue), collecting the component.
    component.clear();
    component.push_back(seed);
    oriented[seed] = 1;
    push(seed);
    while (top >= 0)
    {
      if (queue[top].empty())
      {
        --top;
        continue;
      }
      const Item item = queue[top].back();
      queue[top].pop_back();
      if (oriented[item.To])
      {
        continue;
      }
      oriented[item.To] = 1;
      component.push_back(item.To);
      // A winding relation refers to the PCA signs: flip q when they differ, unless
      // 'from' was itself flipped (and vice versa).
      const bool mustFlip = item.Agree != 0 ? ((item.Agree < 0) != (flipped[item.From] != 0))
                                            : dot(item.From, item.To) < 0.0;
      if (mustFlip)
      {
        flip(item.To);
      }
      push(item.To);
    }
    // Global sign, by the divergence theorem: for outward normals the flux of (x - c)
    // through the surface, sum_p n_p . (x_p - c) h_p^2, is 3x the enclosed volume > 0.
    // (A farthest-point rule fails on thin parts, such as a blade's sharp edge.)
    double centroid[3] = { 0.0, 0.0, 0.0 };
    for (Index p : component)
    {
      for (int c = 0; c < 3; ++c)
      {
        centroid[c] += this->Points[3 * static_cast<std::size_t>(p) + c];
      }
    }
    for (double& c : centroid)
    {
      c /= static_cast<double>(component.size());
    }
    double flux = 0.0;
    for (Index p : component)
    {
      double d[3];
      Sub(this->Points + 3 * static_cast<std::size_t>(p), centroid, d);
      const double h = this->LengthScales[p];
      flux += Dot(normals + 3 * static_cast<std::size_t>(p), d) * h * h;
    }
    if (flux < 0.0)
    {
      for (Index p : component)
      {
        flip(p);
      }
    }
  }
}

//------------------------------------------------------------------------------
void LocalTriangulation::ReleaseProposals()
{
  LargeVector<Proposal>().swap(this->Proposals);
  LargeVector<std::int64_t>().swap(this->BucketOffsets);
  LargeVector<std::int64_t>().swap(this->TriangleOffsets);
}

void LocalTriangulation::OrientTriangles(std::int64_t begin, std::int64_t end)
{
  for (std::int64_t t = begin; t < end; ++t)
  {
    Index* tri = this->Triangles.data() + 3 * t;
    const double* a = this->Points + 3 * static_cast<std::size_t>(tri[0]);
    const double* b = this->Points + 3 * static_cast<std::size_t>(tri[1]);
    const double* c = this->Points + 3 * static_cast<std::size_t>(tri[2]);
    double ab[3], ac[3], g[3], s[3] = { 0.0, 0.0, 0.0 };
    Sub(b, a, ab);
    Sub(c, a, ac);
    Cross(ab, ac, g);
    for (int k = 0; k < 3; ++k)
    {
      const double* nk = this->Normals.data() + 3 * static_cast<std::size_t>(tri[k]);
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

//------------------------------------------------------------------------------
void LocalTriangulation::Run(bool orientNormals)
{
  this->ComputeTangentPlanes(0, this->N);
  this->BuildFans(0, this->N);
  this->CountProposals(0, this->N);
  this->PrepareProposalBuckets();
  this->FillProposals(0, this->N);
  this->SortProposalBuckets(0, this->N);
  this->PrepareTriangles();
  this->EmitTriangles(0, this->N);
  this->ReleaseProposals();
  if (orientNormals)
  {
    this->OrientNormals();
    this->OrientTriangles(0, this->GetNumberOfTriangles());
  }
}
} // namespace solt
