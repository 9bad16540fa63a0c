// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshSteps.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace solt
{
namespace
{
//------------------------------------------------------------------------------
// Small vector helpers on double[3].
void Sub(const double* a, const double* b, double* out)
{
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
}
void Cross(const double* u, const double* v, double* out)
{
  out[0] = u[1] * v[2] - u[2] * v[1];
  out[1] = u[2] * v[0] - u[0] * v[2];
  out[2] = u[0] * v[1] - u[1] * v[0];
}
double Dot(const double* u, const double* v)
{
  return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}
// (b - a) x (c - a): twice the area times the unit normal of (a, b, c).
void TriangleNormal(const double* a, const double* b, const double* c, double* out)
{
  double u[3], w[3];
  Sub(b, a, u);
  Sub(c, a, w);
  Cross(u, w, out);
}

//------------------------------------------------------------------------------
// Ear cutting of one loop polygon P (counter-clockwise about normal `nrm`, fill winding):
// adds the ears to the mesh; returns false (after removing what it added) when it gets
// stuck. `added` receives the triangles.
bool CutEars(OrientedMesh& mesh, std::vector<Index> poly, const double* nrm,
  std::vector<std::int64_t>& added)
{
  // A basis of the loop's plane for the point-in-triangle tests.
  double e1[3] = { 1.0, 0.0, 0.0 }, e2[3];
  if (std::fabs(nrm[0]) > 0.9)
  {
    e1[0] = 0.0;
    e1[1] = 1.0;
  }
  Cross(nrm, e1, e2);
  Cross(e2, nrm, e1);
  auto uv = [&](Index v, double* out) {
    const double* x = mesh.Point(v);
    out[0] = Dot(x, e1);
    out[1] = Dot(x, e2);
  };
  auto orient2 = [](const double* a, const double* b, const double* c) {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  };
  while (poly.size() >= 3)
  {
    const std::size_t m = poly.size();
    int best = -1;
    double bestScore = -1.0;
    for (std::size_t j = 0; j < m; ++j)
    {
      const Index a = poly[(j + m - 1) % m], b = poly[j], c = poly[(j + 1) % m];
      double tn[3];
      TriangleNormal(mesh.Point(a), mesh.Point(b), mesh.Point(c), tn);
      if (Dot(tn, nrm) <= 0.0 || !mesh.CanAdd(a, b, c) || (m > 3 && mesh.HasEdge(a, c)))
      {
        continue;
      }
      double pa[2], pb[2], pc[2], px[2];
      uv(a, pa);
      uv(b, pb);
      uv(c, pc);
      bool empty = true;
      for (std::size_t i = 0; i < m && empty && m > 3; ++i)
      {
        const Index x = poly[i];
        if (x == a || x == b || x == c)
        {
          continue;
        }
        uv(x, px);
        empty = !(orient2(pa, pb, px) >= 0.0 && orient2(pb, pc, px) >= 0.0 &&
          orient2(pc, pa, px) >= 0.0);
      }
      const double score = MinimumAngleDegrees(mesh.Point(a), mesh.Point(b), mesh.Point(c));
      if (empty && score > bestScore)
      {
        bestScore = score;
        best = static_cast<int>(j);
      }
    }
    if (best < 0)
    {
      for (const std::int64_t t : added)
      {
        mesh.Remove(t);
      }
      added.clear();
      return false;
    }
    added.push_back(
      mesh.Add(poly[(best + m - 1) % m], poly[best], poly[(best + 1) % m]));
    poly.erase(poly.begin() + best);
    if (poly.size() < 3)
    {
      break;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// Barycentric coordinates of x's projection on the plane of (a, b, c), and the distance
// from x to that plane. Returns false for a degenerate triangle.
bool Project(const double* x, const double* a, const double* b, const double* c, double* bary,
  double* planeDistance)
{
  double n[3];
  TriangleNormal(a, b, c, n);
  const double area2 = Dot(n, n);
  if (!(area2 > 0.0))
  {
    return false;
  }
  double xa[3], xb[3], xc[3], t[3];
  Sub(a, x, xa);
  Sub(b, x, xb);
  Sub(c, x, xc);
  Cross(xb, xc, t);
  bary[0] = Dot(t, n) / area2;
  Cross(xc, xa, t);
  bary[1] = Dot(t, n) / area2;
  bary[2] = 1.0 - bary[0] - bary[1];
  *planeDistance = std::fabs(Dot(xa, n)) / std::sqrt(area2);
  return true;
}

//------------------------------------------------------------------------------
// Splits triangle t at point p: on its edge opposite the vertex of smallest barycentric
// coordinate when that is below 0.15 (and the edge's other triangle too), else 1-to-3.
// Returns false (and changes nothing) when a new triangle would be flatter than 1 degree.
bool SplitAt(OrientedMesh& mesh, std::int64_t t, Index p, const double* bary)
{
  const Index v[3] = { mesh.Triangle(t)[0], mesh.Triangle(t)[1], mesh.Triangle(t)[2] };
  const int low = static_cast<int>(std::min_element(bary, bary + 3) - bary);
  // No new triangle flatter than 1 degree (p next to a corner): p then stays unused.
  auto fine = [&mesh, p](Index x, Index y) {
    return MinimumAngleDegrees(mesh.Point(x), mesh.Point(y), mesh.Point(p)) >= 1.0;
  };
  if (bary[low] < 0.15)
  {
    // Edge a -> b opposite v[low] = c; its twin (b, a, d) when there is one.
    const Index c = v[low], a = v[(low + 1) % 3], b = v[(low + 2) % 3];
    const std::int64_t twin = mesh.EdgeOwner(b, a);
    Index d = -1;
    if (twin >= 0)
    {
      const Index* w = mesh.Triangle(twin);
      d = w[0] != a && w[0] != b ? w[0] : (w[1] != a && w[1] != b ? w[1] : w[2]);
    }
    if (!fine(a, c) || !fine(c, b) || (d >= 0 && (!fine(b, d) || !fine(d, a))))
    {
      return false;
    }
    mesh.Remove(t);
    mesh.Add(a, p, c);
    mesh.Add(p, b, c);
    if (twin >= 0)
    {
      mesh.Remove(twin);
      mesh.Add(b, p, d);
      mesh.Add(p, a, d);
    }
    return true;
  }
  if (!fine(v[0], v[1]) || !fine(v[1], v[2]) || !fine(v[2], v[0]))
  {
    return false;
  }
  mesh.Remove(t);
  mesh.Add(v[0], v[1], p);
  mesh.Add(v[1], v[2], p);
  mesh.Add(v[2], v[0], p);
  return true;
}

//------------------------------------------------------------------------------
// Joins p to the boundary edge a -> b of triangle t = (a, b, c) when p lies beyond the
// edge (opposite c in t's plane). Returns whether it did.
bool JoinBoundary(OrientedMesh& mesh, Index a, Index b, Index c, Index p)
{
  double n[3], ab[3], ap[3], ac[3], s[3];
  TriangleNormal(mesh.Point(a), mesh.Point(b), mesh.Point(c), n);
  Sub(mesh.Point(b), mesh.Point(a), ab);
  Sub(mesh.Point(p), mesh.Point(a), ap);
  Sub(mesh.Point(c), mesh.Point(a), ac);
  Cross(ab, ap, s);
  if (Dot(s, n) >= 0.0 || !mesh.CanAdd(b, a, p) ||
    MinimumAngleDegrees(mesh.Point(b), mesh.Point(a), mesh.Point(p)) < 1.0)
  {
    return false;
  }
  mesh.Add(b, a, p);
  return true;
}

//------------------------------------------------------------------------------
// Whether the loop encloses an empty disc wider than the sampling leaves: the distance
// from the loop's centroid to the nearest point of the cloud exceeds emptyRadius x the
// loop vertices' mean nearest-neighbour distance. Blue noise of spacing h leaves no
// point of the surface farther than about 0.6-0.8 h from every sample, so a loop around
// such a disc lies around a part of the surface that was not sampled: a true hole (or the
// rest of one the candidates bridged), not a gap where the fans disagreed.
bool EnclosesEmptyDisc(const OrientedMesh& mesh, const std::vector<Index>& loop,
  const PointGrid& grid, double emptyRadius)
{
  double centre[3] = { 0.0, 0.0, 0.0 }, spacing = 0.0;
  Index id;
  double d2;
  for (const Index v : loop)
  {
    for (int c = 0; c < 3; ++c)
    {
      centre[c] += mesh.Point(v)[c] / static_cast<double>(loop.size());
    }
    spacing += grid.FindKNearest(v, 1, &id, &d2) == 1 ? std::sqrt(d2) : 0.0;
  }
  spacing /= static_cast<double>(loop.size());
  if (grid.FindKNearest(centre, -1, 1, &id, &d2) != 1)
  {
    return false;
  }
  return std::sqrt(d2) > emptyRadius * spacing;
}

//------------------------------------------------------------------------------
// The rest of a true hole (a short loop around an empty disc) next to another boundary
// loop is one part of a hole that the candidates split with a strip of triangles across
// a waist narrower than the guard: the triangles with a vertex on the rest and one on
// another loop are that strip (when there are none, the triangles on the shortest path
// of two mesh edges to another loop: a strip two triangles wide); they are removed (then
// the vertex repair), so the two parts become one loop again. Returns the triangles
// removed.
std::int64_t RemoveBridges(OrientedMesh& mesh, const std::vector<std::vector<Index>>& rests)
{
  std::vector<std::int64_t> loopOf(static_cast<std::size_t>(mesh.GetNumberOfPoints()), -1);
  const std::vector<std::vector<Index>> loops = mesh.BoundaryLoops();
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    for (const Index v : loops[l])
    {
      loopOf[v] = static_cast<std::int64_t>(l);
    }
  }
  std::int64_t removed = 0;
  for (const auto& rest : rests)
  {
    const std::int64_t own = loopOf[rest[0]];
    std::vector<std::int64_t> strip;
    for (const Index v : rest)
    {
      for (const std::int64_t t : mesh.TrianglesOf(v))
      {
        const Index* w = mesh.Triangle(t);
        for (int k = 0; k < 3; ++k)
        {
          if (loopOf[w[k]] >= 0 && loopOf[w[k]] != own)
          {
            strip.push_back(t);
            break;
          }
        }
      }
    }
    if (strip.empty())
    {
      // A strip two triangles wide: the shortest path rest vertex - v - other loop's
      // vertex over two mesh edges; the triangles on its two edges go.
      double best = std::numeric_limits<double>::infinity();
      Index path[3] = { -1, -1, -1 };
      auto length = [&mesh](Index a, Index b) {
        double d[3];
        Sub(mesh.Point(a), mesh.Point(b), d);
        return std::sqrt(Dot(d, d));
      };
      for (const Index v0 : rest)
      {
        for (const std::int64_t t0 : mesh.TrianglesOf(v0))
        {
          for (int k0 = 0; k0 < 3; ++k0)
          {
            const Index v1 = mesh.Triangle(t0)[k0];
            if (v1 == v0 || loopOf[v1] == own)
            {
              continue;
            }
            for (const std::int64_t t1 : mesh.TrianglesOf(v1))
            {
              for (int k1 = 0; k1 < 3; ++k1)
              {
                const Index u = mesh.Triangle(t1)[k1];
                const double len = length(v0, v1) + length(v1, u);
                if (loopOf[u] >= 0 && loopOf[u] != own && len < best)
                {
                  best = len;
                  path[0] = v0;
                  path[1] = v1;
                  path[2] = u;
                }
              }
            }
          }
        }
      }
      for (int e = 0; e < 2 && path[0] >= 0; ++e)
      {
        for (const std::int64_t t : mesh.TrianglesOf(path[e]))
        {
          const Index* w = mesh.Triangle(t);
          if (w[0] == path[e + 1] || w[1] == path[e + 1] || w[2] == path[e + 1])
          {
            strip.push_back(t);
          }
        }
      }
    }
    std::sort(strip.begin(), strip.end());
    strip.erase(std::unique(strip.begin(), strip.end()), strip.end());
    for (const std::int64_t t : strip)
    {
      mesh.Remove(t);
      ++removed;
    }
  }
  if (removed > 0)
  {
    removed += mesh.RepairVertices(true);
  }
  return removed;
}
} // namespace

//------------------------------------------------------------------------------
HoleFillingCounts FillHoles(
  OrientedMesh& mesh, int maxEdges, const PointGrid& grid, double emptyRadius)
{
  HoleFillingCounts counts;
  std::vector<std::vector<Index>> holeRests;
  for (const auto& loop : mesh.BoundaryLoops())
  {
    const std::size_t m = loop.size();
    if (m >= 3 && static_cast<int>(m) <= maxEdges && emptyRadius > 0.0 &&
      EnclosesEmptyDisc(mesh, loop, grid, emptyRadius))
    {
      holeRests.push_back(loop);
      ++counts.LeftOpen;
      continue;
    }
    if (m < 3 || static_cast<int>(m) > maxEdges)
    {
      ++counts.LeftOpen;
      continue;
    }
    // The fill winding is the loop reversed; its Newell normal must agree with the normals
    // of the triangles along the loop (otherwise the loop bounds the surface from outside).
    std::vector<Index> poly(loop.rbegin(), loop.rend());
    double fill[3] = { 0.0, 0.0, 0.0 }, around[3] = { 0.0, 0.0, 0.0 };
    std::set<std::int64_t> owners;
    for (std::size_t i = 0; i < m; ++i)
    {
      const double* p = mesh.Point(poly[i]);
      const double* q = mesh.Point(poly[(i + 1) % m]);
      fill[0] += (p[1] - q[1]) * (p[2] + q[2]);
      fill[1] += (p[2] - q[2]) * (p[0] + q[0]);
      fill[2] += (p[0] - q[0]) * (p[1] + q[1]);
      const std::int64_t owner = mesh.EdgeOwner(loop[i], loop[(i + 1) % m]);
      owners.insert(owner);
      const Index* t = mesh.Triangle(owner);
      double tn[3];
      TriangleNormal(mesh.Point(t[0]), mesh.Point(t[1]), mesh.Point(t[2]), tn);
      const double len = std::sqrt(Dot(tn, tn));
      for (int c = 0; c < 3 && len > 0.0; ++c)
      {
        around[c] += tn[c] / len;
      }
    }
    const double fillLength = std::sqrt(Dot(fill, fill));
    // A loop of 3 or 4 edges is a hole unless it bounds a piece of 1 or 2 triangles; its
    // neighbours' normals are no guide there (at a sharp corner they sum against it).
    if (!(fillLength > 0.0) ||
      (m <= 4 ? owners.size() < m - 1 : Dot(fill, around) <= 0.0))
    {
      ++counts.LeftOpen;
      continue;
    }
    for (double& c : fill)
    {
      c /= fillLength;
    }
    std::vector<std::int64_t> added;
    if (CutEars(mesh, poly, fill, added))
    {
      ++counts.Filled;
      counts.Triangles += static_cast<std::int64_t>(added.size());
    }
    else
    {
      ++counts.LeftOpen;
    }
  }
  if (!holeRests.empty())
  {
    counts.BridgeTriangles = RemoveBridges(mesh, holeRests);
  }
  return counts;
}

//------------------------------------------------------------------------------
std::int64_t InsertUnusedPoints(OrientedMesh& mesh, const PointGrid& grid, double tol)
{
  constexpr int K = 12;
  Index ids[K];
  double d2[K];
  std::int64_t inserted = 0;
  for (Index p = 0; p < mesh.GetNumberOfPoints(); ++p)
  {
    if (!mesh.TrianglesOf(p).empty())
    {
      continue;
    }
    const int found = grid.FindKNearest(p, K, ids, d2);
    if (found == 0)
    {
      continue;
    }
    const double scale = std::sqrt(d2[found - 1]);
    bool duplicate = false;
    std::int64_t bestTri = -1;
    double bestDist = std::numeric_limits<double>::infinity(), bestBary[3] = { 0, 0, 0 };
    for (int j = 0; j < found && !duplicate; ++j)
    {
      const auto& tris = mesh.TrianglesOf(ids[j]);
      duplicate = !tris.empty() && std::sqrt(d2[j]) <= tol * scale;
      for (const std::int64_t t : tris)
      {
        const Index* v = mesh.Triangle(t);
        double bary[3], dist;
        if (Project(mesh.Point(p), mesh.Point(v[0]), mesh.Point(v[1]), mesh.Point(v[2]), bary,
              &dist) &&
          *std::min_element(bary, bary + 3) >= -1e-9 && dist < bestDist)
        {
          bestDist = dist;
          bestTri = t;
          std::copy_n(bary, 3, bestBary);
        }
      }
    }
    if (duplicate)
    {
      continue;
    }
    if (bestTri >= 0 && bestDist < scale)
    {
      inserted += SplitAt(mesh, bestTri, p, bestBary) ? 1 : 0;
      continue;
    }
    // Not over any triangle: the nearest used point's boundary edges.
    bool joined = false;
    for (int j = 0; j < found && !joined; ++j)
    {
      const auto tris = mesh.TrianglesOf(ids[j]);
      for (std::size_t i = 0; i < tris.size() && !joined; ++i)
      {
        const Index* v = mesh.Triangle(tris[i]);
        for (int k = 0; k < 3 && !joined; ++k)
        {
          const Index a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
          joined = mesh.IsBoundary(a, b) && JoinBoundary(mesh, a, b, c, p);
        }
      }
    }
    inserted += joined ? 1 : 0;
  }
  return inserted;
}
} // namespace solt
