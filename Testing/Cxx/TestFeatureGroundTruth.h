// SPDX-License-Identifier: BSD-3-Clause
// Ground truth for the feature tests: CAD-like clouds with known sharp edges (a cube and a
// closed cylinder, sampled with points exactly on their edges as scans of CAD parts have),
// the sharp edges of a mesh (dihedral > 30 degrees), and distances to those edges.
#ifndef solt_TestFeatureGroundTruth_h
#define solt_TestFeatureGroundTruth_h

#include "TestData.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace solt_test
{
using Segment = std::array<double, 6>;

struct FeatureShape
{
  std::vector<double> Points; // 3n
  std::vector<Segment> Edges; // the true sharp edges
};

inline double SegmentDistance(const double* p, const Segment& s)
{
  double d[3], w[3];
  for (int k = 0; k < 3; ++k)
  {
    d[k] = s[3 + k] - s[k];
    w[k] = p[k] - s[k];
  }
  const double l2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  double t = l2 > 0.0 ? (w[0] * d[0] + w[1] * d[1] + w[2] * d[2]) / l2 : 0.0;
  t = std::max(0.0, std::min(1.0, t));
  double r = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const double e = p[k] - (s[k] + t * d[k]);
    r += e * e;
  }
  return std::sqrt(r);
}

inline double EdgeDistance(const double* p, const std::vector<Segment>& edges)
{
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : edges)
  {
    best = std::min(best, SegmentDistance(p, s));
  }
  return best;
}

/// Cube [-1, 1]^3: a jittered grid of about g x g points inside each face, points at
/// spacing 2 / (g - 1) (slightly jittered along the edge) on each of the 12 edges, and the
/// 8 corners.
inline FeatureShape JitteredCube(int g, unsigned seed)
{
  FeatureShape s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jit(-0.3, 0.3);
  const double h = 2.0 / (g - 1);
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = -1; side <= 1; side += 2)
    {
      for (int i = 1; i < g - 1; ++i)
      {
        for (int j = 1; j < g - 1; ++j)
        {
          double x[3];
          x[axis] = side;
          x[(axis + 1) % 3] = -1.0 + h * (i + (i > 1 && i < g - 2 ? jit(rng) : 0.0));
          x[(axis + 2) % 3] = -1.0 + h * (j + (j > 1 && j < g - 2 ? jit(rng) : 0.0));
          s.Points.insert(s.Points.end(), x, x + 3);
        }
      }
    }
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int a = -1; a <= 1; a += 2)
    {
      for (int b = -1; b <= 1; b += 2)
      {
        Segment e;
        e[axis] = -1.0;
        e[3 + axis] = 1.0;
        e[(axis + 1) % 3] = e[3 + (axis + 1) % 3] = a;
        e[(axis + 2) % 3] = e[3 + (axis + 2) % 3] = b;
        s.Edges.push_back(e);
        for (int i = 1; i < g - 1; ++i)
        {
          double x[3];
          x[axis] = -1.0 + h * (i + 0.2 * jit(rng));
          x[(axis + 1) % 3] = a;
          x[(axis + 2) % 3] = b;
          s.Points.insert(s.Points.end(), x, x + 3);
        }
      }
    }
  }
  for (int c = 0; c < 8; ++c)
  {
    const double x[3] = { c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0 };
    s.Points.insert(s.Points.end(), x, x + 3);
  }
  return s;
}

/// Closed cylinder of radius 1, z in [-1, 1], spacing about h: jittered rings on the side,
/// rings on the caps, points exactly on the two rim circles (the true edges, given as 720
/// chords each).
inline FeatureShape ClosedCylinder(double h, unsigned seed)
{
  FeatureShape s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jit(-0.25, 0.25);
  const double pi = 3.14159265358979323846;
  const int na = static_cast<int>(std::round(2.0 * pi / h));
  const int nz = static_cast<int>(std::round(2.0 / h));
  for (int k = 0; k <= nz; ++k)
  {
    const bool rim = k == 0 || k == nz;
    const double z = -1.0 + 2.0 * (k + (rim || k == 1 || k == nz - 1 ? 0.0 : jit(rng))) / nz;
    for (int i = 0; i < na; ++i)
    {
      const double a = 2.0 * pi * (i + 0.5 * (k % 2) + (rim ? 0.0 : jit(rng))) / na;
      s.Points.insert(s.Points.end(), { std::cos(a), std::sin(a), z });
    }
  }
  for (int side = -1; side <= 1; side += 2)
  {
    const int rings = static_cast<int>(std::round(1.0 / h));
    for (int r = 1; r < rings; ++r)
    {
      const double rad = static_cast<double>(r) / rings;
      const int count = std::max(1, static_cast<int>(std::round(2.0 * pi * rad / h)));
      for (int i = 0; i < count; ++i)
      {
        const double a = 2.0 * pi * (i + 0.5 * r) / count;
        s.Points.insert(s.Points.end(), { rad * std::cos(a), rad * std::sin(a), double(side) });
      }
    }
    s.Points.insert(s.Points.end(), { 0.0, 0.0, double(side) });
    for (int i = 0; i < 720; ++i)
    {
      const double a0 = 2.0 * pi * i / 720, a1 = 2.0 * pi * (i + 1) / 720;
      s.Edges.push_back(
        { std::cos(a0), std::sin(a0), double(side), std::cos(a1), std::sin(a1), double(side) });
    }
  }
  return s;
}

/// (b - a) x (c - a) for the triangle (a, b, c) of mesh points pts[0..2]: twice its area
/// along its normal.
inline std::array<double, 3> TriangleCross(vtkPolyData* mesh, const vtkIdType* pts)
{
  double a[3], b[3], c[3];
  mesh->GetPoint(pts[0], a);
  mesh->GetPoint(pts[1], b);
  mesh->GetPoint(pts[2], c);
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  return { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
}

/// The triangles of a mesh and their running area total (Cumulative[i]: triangles 0..i).
struct MeshTriangleAreas
{
  std::vector<std::array<vtkIdType, 3>> Ids;
  std::vector<double> Cumulative;
};

inline MeshTriangleAreas MeshTriangles(vtkPolyData* mesh)
{
  MeshTriangleAreas out;
  double total = 0.0;
  vtkIdType npts;
  const vtkIdType* pts;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    if (npts != 3)
    {
      continue;
    }
    const auto w = TriangleCross(mesh, pts);
    total += 0.5 * std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    out.Ids.push_back({ pts[0], pts[1], pts[2] });
    out.Cumulative.push_back(total);
  }
  return out;
}

/// A scan-like cloud of a triangle mesh: its vertices (a CAD tessellation's points, which
/// include the points on its sharp edges) unless `vertices` is false, plus n points
/// uniform by area on its triangles.
inline std::vector<double> MeshSurfaceCloud(vtkPolyData* mesh, int n, unsigned seed, bool vertices = true)
{
  std::vector<double> xyz;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints() && vertices; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    xyz.insert(xyz.end(), p, p + 3);
  }
  const auto triangles = MeshTriangles(mesh);
  const auto& tris = triangles.Ids;
  const auto& cumulative = triangles.Cumulative;
  const double total = cumulative.empty() ? 0.0 : cumulative.back();
  std::mt19937_64 rng(seed);
  auto unit = [&rng]() { return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0); };
  for (int i = 0; i < n && total > 0.0; ++i)
  {
    const auto at = std::upper_bound(cumulative.begin(), cumulative.end(), unit() * total);
    const auto& t = tris[std::min<std::size_t>(at - cumulative.begin(), tris.size() - 1)];
    double r1 = unit(), r2 = unit();
    if (r1 + r2 > 1.0)
    {
      r1 = 1.0 - r1;
      r2 = 1.0 - r2;
    }
    double a[3], b[3], c[3];
    mesh->GetPoint(t[0], a);
    mesh->GetPoint(t[1], b);
    mesh->GetPoint(t[2], c);
    for (int k = 0; k < 3; ++k)
    {
      xyz.push_back(a[k] + r1 * (b[k] - a[k]) + r2 * (c[k] - a[k]));
    }
  }
  return xyz;
}

/// The edges of a triangle mesh whose two triangles' normals differ by more than
/// `angle` degrees (boundary and non-manifold edges excluded).
inline std::vector<Segment> SharpMeshEdges(vtkPolyData* mesh, double angle)
{
  std::map<std::pair<vtkIdType, vtkIdType>, std::vector<std::array<double, 3>>> edges;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts;
  const vtkIdType* pts;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    if (npts != 3)
    {
      continue;
    }
    auto n = TriangleCross(mesh, pts);
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(l > 0.0))
    {
      continue;
    }
    for (auto& x : n)
    {
      x /= l;
    }
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType p = pts[k], q = pts[(k + 1) % 3];
      edges[{ std::min(p, q), std::max(p, q) }].push_back(n);
    }
  }
  std::vector<Segment> sharp;
  const double c = std::cos(angle * 3.14159265358979323846 / 180.0);
  for (const auto& e : edges)
  {
    if (e.second.size() != 2)
    {
      continue;
    }
    const auto& n0 = e.second[0];
    const auto& n1 = e.second[1];
    if (n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2] < c)
    {
      double a[3], b[3];
      mesh->GetPoint(e.first.first, a);
      mesh->GetPoint(e.first.second, b);
      sharp.push_back({ a[0], a[1], a[2], b[0], b[1], b[2] });
    }
  }
  return sharp;
}

/// Points along the segments, at most `spacing` apart: each segment from its first end
/// on, and each segment's second end; points repeated exactly (shared ends) once.
inline std::vector<double> EdgeSamples(const std::vector<Segment>& edges, double spacing)
{
  std::vector<std::array<double, 3>> pts;
  for (const auto& e : edges)
  {
    const double l = std::sqrt((e[3] - e[0]) * (e[3] - e[0]) + (e[4] - e[1]) * (e[4] - e[1]) +
      (e[5] - e[2]) * (e[5] - e[2]));
    const int k = std::max(1, static_cast<int>(std::ceil(l / spacing)));
    for (int i = 0; i <= k; ++i)
    {
      const double t = static_cast<double>(i) / k;
      pts.push_back({ e[0] + t * (e[3] - e[0]), e[1] + t * (e[4] - e[1]), e[2] + t * (e[5] - e[2]) });
    }
  }
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  std::vector<double> xyz;
  for (const auto& p : pts)
  {
    xyz.insert(xyz.end(), p.begin(), p.end());
  }
  return xyz;
}

/// The area of a mesh's triangles.
inline double MeshArea(vtkPolyData* mesh)
{
  const auto triangles = MeshTriangles(mesh);
  return triangles.Cumulative.empty() ? 0.0 : triangles.Cumulative.back();
}

/// The blade as scanned (TestFeatureDetection's Blade test): 200,000 points uniform on
/// the mesh and points along its sharp edges at the same spacing (sqrt(area / 200,000)).
inline std::vector<double> BladeScan(vtkPolyData* mesh, const std::vector<Segment>& edges)
{
  auto xyz = MeshSurfaceCloud(mesh, 200000, 11, false);
  const auto onEdges = EdgeSamples(edges, std::sqrt(MeshArea(mesh) / 200000));
  xyz.insert(xyz.end(), onEdges.begin(), onEdges.end());
  return xyz;
}

inline double Diagonal(vtkPolyData* pd)
{
  double b[6];
  pd->GetBounds(b);
  return std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
    (b[5] - b[4]) * (b[5] - b[4]));
}
}

#endif
