// SPDX-License-Identifier: BSD-3-Clause
#include "LocalTriangulation.h"

#include "DelaunayFan.h"
#include "NormalOrientation.h"
#include "Vector3.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace solt
{
namespace
{
using vector3::Dot;
using vector3::Sub;
} // namespace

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
  , GuardLengths(options.TriangleGuard > 0.0 ? n : 0, 0.0)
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
    count += (!this->Valid || this->Valid[p]) && !this->IsExcluded(p) && !this->HasPlane[p];
  }
  return count;
}

//------------------------------------------------------------------------------
// Step 1: PCA tangent plane of {p} u N(p).
void LocalTriangulation::ComputeTangentPlanes(Index begin, Index end)
{
  for (Index p = begin; p < end; ++p)
  {
    this->FitTangentPlane(p);
  }
}

//------------------------------------------------------------------------------
// The PCA plane of one point, from its neighbours that are not excluded.
void LocalTriangulation::FitTangentPlane(Index p)
{
  double* normal = this->Normals.data() + 3 * static_cast<std::size_t>(p);
  normal[0] = normal[1] = normal[2] = 0.0;
  this->HasPlane[p] = 0;
  if ((this->Valid && !this->Valid[p]) || this->IsExcluded(p))
  {
    return;
  }
  const std::int64_t b = this->Nbrs.Offsets[p], e = this->Nbrs.Offsets[p + 1];
  const double* x0 = this->Points + 3 * static_cast<std::size_t>(p);
  // Accumulate about p (not the origin) to keep precision for far-off clouds.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sq = Eigen::Matrix3d::Zero();
  std::int64_t used = 0;
  for (std::int64_t i = b; i < e; ++i)
  {
    const Index q = this->Nbrs.Ids[i];
    if (this->IsExcluded(q))
    {
      continue;
    }
    const double* x = this->Points + 3 * static_cast<std::size_t>(q);
    const Eigen::Vector3d d(x[0] - x0[0], x[1] - x0[1], x[2] - x0[2]);
    sum += d;
    sq += d * d.transpose();
    ++used;
  }
  if (used < 2)
  {
    return;
  }
  const double count = static_cast<double>(used + 1);
  const Eigen::Vector3d mean = sum / count;
  const Eigen::Matrix3d cov = sq / count - mean * mean.transpose();
  const double scale = cov.trace();
  if (!(scale > 0.0) || !std::isfinite(scale))
  {
    return; // all neighbours coincide with p
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(cov / scale);
  const Eigen::Vector3d lambda = solver.eigenvalues(); // increasing
  if (!(lambda(1) > 1e-6 * lambda(2)))
  {
    return; // collinear: no tangent plane
  }
  Eigen::Vector3d nrm = solver.eigenvectors().col(0);
  const double len = nrm.norm();
  if (!(len > 0.0) || !std::isfinite(len))
  {
    return;
  }
  nrm /= len;
  normal[0] = nrm(0);
  normal[1] = nrm(1);
  normal[2] = nrm(2);
  this->HasPlane[p] = 1;
}

//------------------------------------------------------------------------------
// Outlier exclusion: excluded points lose their plane; the points that had an excluded
// neighbour refit theirs without it.
void LocalTriangulation::ExcludePoints(const std::uint8_t* excluded)
{
  this->Excluded = excluded;
}

void LocalTriangulation::RefitTangentPlanes(Index begin, Index end)
{
  if (!this->Excluded)
  {
    return;
  }
  for (Index p = begin; p < end; ++p)
  {
    bool refit = this->Excluded[p] != 0;
    for (std::int64_t i = this->Nbrs.Offsets[p]; !refit && i < this->Nbrs.Offsets[p + 1]; ++i)
    {
      refit = this->Excluded[this->Nbrs.Ids[i]] != 0;
    }
    if (refit)
    {
      this->FitTangentPlane(p);
    }
  }
}

//------------------------------------------------------------------------------
void LocalTriangulation::BuildFans(Index begin, Index end)
{
  DelaunayFan fan;
  fan.Reserve(MaxNeighbors);
  for (Index p = begin; p < end; ++p)
  {
    this->BuildFan(p, fan);
  }
}

//------------------------------------------------------------------------------
// Step 2 (tangent similarity) for one point: adds to the fan the neighbours whose plane
// is similar to p's, and returns h(p), the distance to the farthest of them.
double LocalTriangulation::GatherSimilarNeighbors(Index p, DelaunayFan& fan) const
{
  const std::int64_t b = this->Nbrs.Offsets[p], e = this->Nbrs.Offsets[p + 1];
  const double* np = this->Normals.data() + 3 * static_cast<std::size_t>(p);
  const double* xp = this->Points + 3 * static_cast<std::size_t>(p);
  fan.Clear();
  double h = 0.0;
  for (std::int64_t i = b; i < e; ++i)
  {
    const Index q = this->Nbrs.Ids[i];
    if (this->IsExcluded(q))
    {
      continue; // an outlier is no vertex of any fan
    }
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
    fan.Add(q, dist);
    h = std::max(h, dist);
  }
  return h;
}

//------------------------------------------------------------------------------
// Steps 2, 3 and 4 for one point; the ring replaces p's neighbour ids.
void LocalTriangulation::BuildFan(Index p, DelaunayFan& fan)
{
  this->RingSize[p] = 0;
  this->ClosedWedges[p] = 0;
  this->LengthScales[p] = 0.0;
  if (!this->HasPlane[p])
  {
    return;
  }
  const double h = this->GatherSimilarNeighbors(p, fan);
  this->LengthScales[p] = h;
  if (!(h > 0.0) || fan.GetNumberOfNeighbors() < 2)
  {
    return;
  }
  const double* np = this->Normals.data() + 3 * static_cast<std::size_t>(p);
  const double* xp = this->Points + 3 * static_cast<std::size_t>(p);
  const double tol = this->Options.DegeneracyTolerance;
  fan.Project(this->Points, xp, np, h, tol);
  fan.SeparateCoincident(this->Points, h, tol);
  if (fan.SortCounterClockwise() < 2)
  {
    return;
  }
  fan.LinkRing(MaxWedgeAngle);
  fan.FlipToDelaunay(p);
  Index* ring = this->Nbrs.Ids.data() + this->Nbrs.Offsets[p];
  this->RingSize[p] = static_cast<std::uint8_t>(fan.WriteRing(ring, &this->ClosedWedges[p]));
}

//------------------------------------------------------------------------------
// Triangle guard, first pass: the guard length g(p), the median distance from p to its
// ring (at least h(p) / 2). Not h(p) alone: a stray point in p's neighbourhood is also its farthest kept
// neighbour, so it inflates h(p) of the very surface points it would be joined to,
// while it is one ring vertex of several and leaves the median alone.
void LocalTriangulation::ComputeGuardLengths(Index begin, Index end)
{
  if (!(this->Options.TriangleGuard > 0.0))
  {
    return;
  }
  double dist[MaxNeighbors];
  for (Index p = begin; p < end; ++p)
  {
    const int m = this->RingSize[p];
    const Index* ring = this->GetRing(p);
    for (int j = 0; j < m; ++j)
    {
      double d[3];
      Sub(this->Points + 3 * static_cast<std::size_t>(ring[j]),
        this->Points + 3 * static_cast<std::size_t>(p), d);
      dist[j] = std::sqrt(Dot(d, d));
    }
    std::nth_element(dist, dist + m / 2, dist + m);
    // Half of h as a floor: where the sampling is clumpy, a point with close neighbours
    // has a short ring median although its fan's gaps are real.
    this->GuardLengths[p] = m > 0 ? std::max(dist[m / 2], 0.5 * this->LengthScales[p]) : 0.0;
  }
}

//------------------------------------------------------------------------------
// Triangle guard, second pass, after every g is known: a fan triangle whose longest
// edge exceeds TriangleGuard x the smallest positive g of its vertices spans empty
// space (a stray point joined to far neighbours); its wedge is opened, so it is neither
// proposed nor used by the orientation.
void LocalTriangulation::GuardFans(Index begin, Index end)
{
  const double guard = this->Options.TriangleGuard;
  if (!(guard > 0.0))
  {
    return;
  }
  std::int64_t rejected = 0;
  for (Index p = begin; p < end; ++p)
  {
    const int m = this->RingSize[p];
    const Index* ring = this->GetRing(p);
    for (int j = 0; j < m; ++j)
    {
      const std::uint64_t bit = std::uint64_t(1) << j;
      if (!(this->ClosedWedges[p] & bit))
      {
        continue;
      }
      const Index t[3] = { p, ring[j], ring[(j + 1) % m] };
      double hMin = std::numeric_limits<double>::infinity();
      double longest = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        const double h = this->GuardLengths[t[c]];
        hMin = h > 0.0 ? std::min(hMin, h) : hMin;
        double d[3];
        Sub(this->Points + 3 * static_cast<std::size_t>(t[c]),
          this->Points + 3 * static_cast<std::size_t>(t[(c + 1) % 3]), d);
        longest = std::max(longest, Dot(d, d));
      }
      if (std::isfinite(hMin) && longest > guard * guard * hMin * hMin)
      {
        this->ClosedWedges[p] &= ~bit;
        ++rejected;
      }
    }
  }
  this->RejectedTriangles.fetch_add(rejected, std::memory_order_relaxed);
}

//------------------------------------------------------------------------------
// Step 5: merge. Proposals are bucketed by their smallest vertex id.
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
void LocalTriangulation::ReleaseProposals()
{
  LargeVector<Proposal>().swap(this->Proposals);
  LargeVector<std::int64_t>().swap(this->BucketOffsets);
  LargeVector<std::int64_t>().swap(this->TriangleOffsets);
}

//------------------------------------------------------------------------------
// Outlier rejection, last part: a connected piece of the triangle set with no more
// vertices than one neighbourhood is no sampled surface at this k (it is a small group
// of stray points that triangulated among themselves). Sequential union-find; roots
// are the smallest id, so the result does not depend on anything but the triangles.
std::int64_t LocalTriangulation::RemoveSmallComponents(
  int maxVertices, const std::uint8_t* suspects, std::uint8_t* dropped)
{
  const std::size_t numTris = this->Triangles.size() / 3;
  std::vector<Index> parent(static_cast<std::size_t>(this->N));
  for (Index p = 0; p < this->N; ++p)
  {
    parent[p] = p;
  }
  auto find = [&parent](Index a) {
    while (parent[a] != a)
    {
      parent[a] = parent[parent[a]];
      a = parent[a];
    }
    return a;
  };
  for (std::size_t t = 0; t < 3 * numTris; t += 3)
  {
    for (int c = 1; c < 3; ++c)
    {
      const Index a = find(this->Triangles[t]), b = find(this->Triangles[t + c]);
      parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<std::int32_t> size(static_cast<std::size_t>(this->N), 0);
  std::vector<std::int32_t> suspect(static_cast<std::size_t>(this->N), 0);
  std::vector<std::uint8_t> used(static_cast<std::size_t>(this->N), 0);
  for (std::size_t i = 0; i < 3 * numTris; ++i)
  {
    const Index v = this->Triangles[i];
    if (!used[v])
    {
      const Index root = find(v);
      size[root] += 1;
      suspect[root] += (!suspects || suspects[v]) ? 1 : 0;
      used[v] = 1;
    }
  }
  // A piece is removed when it is small and at least half its vertices are suspects.
  for (Index p = 0; p < this->N; ++p)
  {
    size[p] = (size[p] > maxVertices || 2 * suspect[p] < size[p]) ? maxVertices + 1 : size[p];
  }
  std::size_t out = 0;
  for (std::size_t t = 0; t < numTris; ++t)
  {
    const Index* tri = this->Triangles.data() + 3 * t;
    if (size[find(tri[0])] > maxVertices)
    {
      std::copy(tri, tri + 3, this->Triangles.data() + 3 * out);
      this->Multiplicity[out++] = this->Multiplicity[t];
    }
  }
  for (Index p = 0; dropped && p < this->N; ++p)
  {
    dropped[p] |= (used[p] && size[find(p)] <= maxVertices) ? 1 : 0;
  }
  this->Triangles.resize(3 * out);
  this->Multiplicity.resize(out);
  return static_cast<std::int64_t>(numTris - out);
}

//------------------------------------------------------------------------------
// Step 6: consistent normal orientation per connected component of the fan graph.
void LocalTriangulation::OrientNormals()
{
  FanRings fans;
  fans.NumberOfPoints = this->N;
  fans.Points = this->Points;
  fans.Rings = &this->Nbrs;
  fans.RingSize = this->RingSize.data();
  fans.ClosedWedges = this->ClosedWedges.data();
  fans.HasPlane = this->HasPlane.data();
  fans.LengthScales = this->LengthScales.data();
  OrientNormalsPerComponent(fans, this->Normals.data());
}

//------------------------------------------------------------------------------
void LocalTriangulation::OrientTriangles(std::int64_t begin, std::int64_t end)
{
  WindTrianglesLikeNormals(
    this->Points, this->Normals.data(), this->Triangles.data(), begin, end);
}

//------------------------------------------------------------------------------
void LocalTriangulation::Run(bool orientNormals)
{
  this->ComputeTangentPlanes(0, this->N);
  this->RefitTangentPlanes(0, this->N);
  this->BuildFans(0, this->N);
  this->ComputeGuardLengths(0, this->N);
  this->GuardFans(0, this->N);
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
