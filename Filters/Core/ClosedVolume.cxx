// SPDX-License-Identifier: BSD-3-Clause
#include "ClosedVolume.h"

#include "DisjointSets.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace solt
{
namespace
{
inline const double* P(const double* points, std::int32_t i)
{
  return points + 3 * static_cast<std::int64_t>(i);
}

//------------------------------------------------------------------------------
// Consistent orientation: no directed edge (a, b) occurs twice, none is degenerate (a ==
// b), no id is negative. The directed edges are grouped by their first vertex (a counting
// sort), each group sorted: a duplicate is a repeat in its group. When consistent, the
// directed edges whose reverse (b, a) no triangle has (a failed search in the group of b)
// go to *boundary in the order of (a, b), unless stopAtBoundary (then the first one ends
// the search with false: the closed test). Every undirected edge used by exactly two
// triangles, once in each direction, is consistent with no boundary.
bool OrientedBoundary(const std::int32_t* triangles, std::int64_t nTriangles, bool stopAtBoundary,
  std::vector<std::pair<std::int32_t, std::int32_t>>* boundary)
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
      if (b == a)
      {
        return false;
      }
      if (!std::binary_search(to.begin() + start[b], to.begin() + start[b + 1], a))
      {
        if (stopAtBoundary)
        {
          return false;
        }
        boundary->emplace_back(a, b);
      }
    }
  }
  return true;
}

// Every undirected edge used by exactly two triangles, once in each direction.
bool ClosedAndOriented(const std::int32_t* triangles, std::int64_t nTriangles)
{
  return OrientedBoundary(triangles, nTriangles, true, nullptr);
}

double TriangleArea(const double* a, const double* b, const double* c)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double n[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
    u[0] * w[1] - u[1] * w[0] };
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

double SixTimesTetra(const double* a, const double* b, const double* c)
{
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
    a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// A boundary edge (A, B) of a weighted chain of triangles, with its net weight.
struct BoundaryEdge
{
  std::int32_t A, B;
  double Weight;
};

// The boundary of the weighted chain sum_t weight_t t: per undirected edge, the weights of
// the triangles traversing it one way minus those traversing it the other way; the edges
// whose net weight exceeds 1e-9 of the largest weight in size, in the order of their
// smaller vertex then the other, oriented to make the weight positive. The edges are
// grouped by their smaller vertex (a counting sort), each group sorted by the other.
// False for a negative id or a degenerate edge.
bool WeightedBoundary(const std::int32_t* triangles, const double* weights,
  std::int64_t nTriangles, std::vector<BoundaryEdge>* boundary)
{
  std::int32_t n = 0;
  double largest = 0.0;
  for (std::int64_t t = 0; t < nTriangles; ++t)
  {
    largest = std::max(largest, std::fabs(weights ? weights[t] : 1.0));
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = triangles[3 * t + k], b = triangles[3 * t + (k + 1) % 3];
      if (a < 0 || a == b)
      {
        return false;
      }
      n = std::max(n, a + 1);
    }
  }
  std::vector<std::int64_t> start(static_cast<std::size_t>(n) + 1, 0);
  for (std::int64_t i = 0; i < 3 * nTriangles; ++i)
  {
    const std::int32_t a = triangles[i], b = triangles[i - i % 3 + (i % 3 + 1) % 3];
    ++start[std::min(a, b) + 1];
  }
  for (std::int32_t a = 0; a < n; ++a)
  {
    start[a + 1] += start[a];
  }
  std::vector<std::pair<std::int32_t, double>> to(static_cast<std::size_t>(3 * nTriangles));
  std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
  for (std::int64_t t = 0; t < nTriangles; ++t)
  {
    const double w = weights ? weights[t] : 1.0;
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = triangles[3 * t + k], b = triangles[3 * t + (k + 1) % 3];
      to[fill[std::min(a, b)]++] = { std::max(a, b), a < b ? w : -w };
    }
  }
  const double tolerance = 1e-9 * largest;
  for (std::int32_t a = 0; a < n; ++a)
  {
    // Sorted by the other vertex, then weight: equal sums in any input order of a group.
    std::sort(to.begin() + start[a], to.begin() + start[a + 1]);
    for (std::int64_t i = start[a]; i < start[a + 1];)
    {
      const std::int32_t b = to[i].first;
      double net = 0.0;
      for (; i < start[a + 1] && to[i].first == b; ++i)
      {
        net += to[i].second;
      }
      if (net > tolerance)
      {
        boundary->push_back({ a, b, net });
      }
      else if (net < -tolerance)
      {
        boundary->push_back({ b, a, -net });
      }
    }
  }
  return true;
}

// The weighted chain's volume sum_t weight_t (a . (b x c)) / 6 once closed up: the
// boundary's components (edges sharing a vertex), each closed by the fans (B, A, c) of its
// edges (A, B), with the edge's weight, around the centroid c of its edges' first vertices.
// The boundary of a chain is a cycle (at every vertex the weights leaving and entering
// agree), so the closing spokes A-c cancel and the closed-up chain has no boundary: the
// sum is then the integral of its winding number, independent of the origin.
ClosedUpVolume CloseUp(const double* points, const std::int32_t* triangles,
  const double* weights, std::int64_t nTriangles, const std::vector<BoundaryEdge>& boundary)
{
  ClosedUpVolume out;
  out.Oriented = true;
  out.BoundaryEdges = static_cast<std::int64_t>(boundary.size());
  double sixV = 0.0, area = 0.0;
  for (std::int64_t t = 0; t < nTriangles; ++t)
  {
    const std::int32_t* v = triangles + 3 * t;
    const double *a = P(points, v[0]), *b = P(points, v[1]), *c = P(points, v[2]);
    const double w = weights ? weights[t] : 1.0;
    sixV += w * SixTimesTetra(a, b, c);
    area += std::fabs(w) * TriangleArea(a, b, c);
  }
  std::vector<std::int32_t> vertices;
  vertices.reserve(2 * boundary.size());
  for (const BoundaryEdge& e : boundary)
  {
    vertices.push_back(e.A);
    vertices.push_back(e.B);
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  auto slot = [&vertices](std::int32_t v) {
    return std::lower_bound(vertices.begin(), vertices.end(), v) - vertices.begin();
  };
  DisjointSets sets(static_cast<std::int64_t>(vertices.size()));
  for (const BoundaryEdge& e : boundary)
  {
    sets.Unite(slot(e.A), slot(e.B));
  }
  std::vector<double> centre(3 * vertices.size(), 0.0);
  std::vector<std::int64_t> count(vertices.size(), 0);
  for (const BoundaryEdge& e : boundary)
  {
    const std::int64_t root = sets.Find(slot(e.A));
    for (int j = 0; j < 3; ++j)
    {
      centre[3 * root + j] += P(points, e.A)[j];
    }
    ++count[root];
  }
  double addedArea = 0.0;
  for (const BoundaryEdge& e : boundary)
  {
    const std::int64_t root = sets.Find(slot(e.A));
    const double c[3] = { centre[3 * root] / count[root], centre[3 * root + 1] / count[root],
      centre[3 * root + 2] / count[root] };
    sixV += e.Weight * SixTimesTetra(P(points, e.B), P(points, e.A), c);
    addedArea += e.Weight * TriangleArea(P(points, e.B), P(points, e.A), c);
  }
  out.Volume = sixV / 6.0;
  out.AddedAreaPercent = area > 0.0 ? 100.0 * addedArea / area : 0.0;
  return out;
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
    sixV += SixTimesTetra(P(points, v[0]), P(points, v[1]), P(points, v[2]));
  }
  if (closedAndOriented)
  {
    *closedAndOriented = nTriangles > 0 && ClosedAndOriented(triangles, nTriangles);
  }
  return sixV / 6.0;
}

//------------------------------------------------------------------------------
ClosedUpVolume ClosedUpMeshVolume(
  const double* points, const std::int32_t* triangles, std::int64_t nTriangles)
{
  ClosedUpVolume out;
  std::vector<std::pair<std::int32_t, std::int32_t>> boundary;
  if (nTriangles <= 0 || !OrientedBoundary(triangles, nTriangles, false, &boundary))
  {
    return out;
  }
  std::vector<BoundaryEdge> edges;
  edges.reserve(boundary.size());
  for (const auto& e : boundary)
  {
    edges.push_back({ e.first, e.second, 1.0 });
  }
  return CloseUp(points, triangles, nullptr, nTriangles, edges);
}

//------------------------------------------------------------------------------
ClosedUpVolume ClosedUpSoupVolume(const double* points, const std::int32_t* triangles,
  const double* weights, std::int64_t nTriangles)
{
  std::vector<BoundaryEdge> edges;
  if (nTriangles <= 0 || !WeightedBoundary(triangles, weights, nTriangles, &edges))
  {
    return ClosedUpVolume();
  }
  return CloseUp(points, triangles, weights, nTriangles, edges);
}
} // namespace solt
