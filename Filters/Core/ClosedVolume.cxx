// SPDX-License-Identifier: BSD-3-Clause
#include "ClosedVolume.h"

#include "DisjointSets.h"
#include "LargeAllocator.h"

#include <algorithm>
#include <atomic>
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
// Vertices per block of the per-vertex passes: fixed, so that the blocks' outputs,
// concatenated in block order, do not depend on the thread count.
constexpr std::int64_t kVertexBlock = 4096;

// f(begin, end) over the vertex blocks of [0, n) through execution (sequential without).
template <typename F>
void ForVertexBlocks(const Execution* execution, std::int64_t n, const F& f)
{
  const std::int64_t blocks = (n + kVertexBlock - 1) / kVertexBlock;
  auto range = [&](std::int64_t b0, std::int64_t b1) {
    for (std::int64_t b = b0; b < b1; ++b)
    {
      f(b, b * kVertexBlock, std::min(n, (b + 1) * kVertexBlock));
    }
  };
  if (execution)
  {
    execution->For(0, blocks, range, 1);
  }
  else
  {
    range(0, blocks);
  }
}

// The 3t directed edges' entries grouped by a key vertex (a counting sort): start (n + 1
// offsets) and the entries to[start[a] .. start[a + 1]) of the group of a, make(t, k)
// giving the key and the entry of edge k of triangle t. Sequential: a scatter through
// atomic slots cost more CPU than it saved on two threads (the dragon's 871k triangles:
// 0.053 against 0.042 s, while the groups' passes split freely).
template <typename Entry, typename Make>
void GroupEdges(std::int64_t nTriangles, std::int32_t n, const Make& make,
  LargeVector<std::int64_t>* start, LargeVector<Entry>* to)
{
  start->assign(static_cast<std::size_t>(n) + 1, 0);
  for (std::int64_t t = 0; t < nTriangles; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++(*start)[make(t, k).first + 1];
    }
  }
  for (std::int32_t a = 0; a < n; ++a)
  {
    (*start)[a + 1] += (*start)[a];
  }
  to->resize(static_cast<std::size_t>(3 * nTriangles));
  LargeVector<std::int64_t> fill(start->begin(), start->end() - 1);
  for (std::int64_t t = 0; t < nTriangles; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const auto e = make(t, k);
      (*to)[fill[e.first]++] = e.second;
    }
  }
}

// Consistent orientation: no directed edge (a, b) occurs twice, none is degenerate (a ==
// b), no id is negative. The directed edges are grouped by their smaller vertex (a
// counting sort), each entry the other vertex and the direction, 2 max + (a > b); each
// group sorted: a duplicate is a repeat in its group, and an entry alone with its other
// vertex is an edge whose reverse no triangle has. When consistent, those edges go to
// *boundary in the order of (a, b), unless stopAtBoundary (then any makes it false: the
// closed test). Every undirected edge used by exactly two triangles, once in each
// direction, is consistent with no boundary. The per-vertex pass runs through execution
// (may be null); the output is the same for any thread count.
bool OrientedBoundary(const std::int32_t* triangles, std::int64_t nTriangles, bool stopAtBoundary,
  std::vector<std::pair<std::int32_t, std::int32_t>>* boundary, const Execution* execution)
{
  std::int32_t n = 0;
  for (std::int64_t t = 0; t < nTriangles; ++t)
  {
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
  LargeVector<std::int64_t> start;
  LargeVector<std::uint32_t> to;
  GroupEdges(nTriangles, n,
    [triangles](std::int64_t t, int k) {
      const std::int32_t a = triangles[3 * t + k], b = triangles[3 * t + (k + 1) % 3];
      return std::make_pair(std::min(a, b),
        (static_cast<std::uint32_t>(std::max(a, b)) << 1) | (a > b ? 1u : 0u));
    },
    &start, &to);
  const std::int64_t blocks = (n + kVertexBlock - 1) / kVertexBlock;
  std::vector<std::vector<std::pair<std::int32_t, std::int32_t>>> found(
    static_cast<std::size_t>(blocks));
  std::atomic<bool> inconsistent{ false };
  ForVertexBlocks(execution, n, [&](std::int64_t block, std::int64_t a0, std::int64_t a1) {
    for (std::int64_t a = a0; a < a1; ++a)
    {
      const auto first = to.begin() + start[a], last = to.begin() + start[a + 1];
      std::sort(first, last);
      if (std::adjacent_find(first, last) != last)
      {
        inconsistent.store(true, std::memory_order_relaxed);
        return;
      }
      for (auto i = first; i != last; ++i)
      {
        const std::uint32_t other = *i >> 1;
        if ((i + 1 != last && (i[1] >> 1) == other))
        {
          ++i; // both directions: an inner edge
          continue;
        }
        const auto v = static_cast<std::int32_t>(a), w = static_cast<std::int32_t>(other);
        found[block].push_back(*i & 1u ? std::make_pair(w, v) : std::make_pair(v, w));
      }
    }
  });
  if (inconsistent.load())
  {
    return false;
  }
  std::size_t open = 0;
  for (const auto& part : found)
  {
    open += part.size();
  }
  if (stopAtBoundary)
  {
    return open == 0;
  }
  boundary->reserve(boundary->size() + open);
  for (const auto& part : found)
  {
    boundary->insert(boundary->end(), part.begin(), part.end());
  }
  std::sort(boundary->begin(), boundary->end()); // by (a, b), whatever the grouping
  return true;
}

// Every undirected edge used by exactly two triangles, once in each direction.
bool ClosedAndOriented(const std::int32_t* triangles, std::int64_t nTriangles)
{
  return OrientedBoundary(triangles, nTriangles, true, nullptr, nullptr);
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
// grouped by their smaller vertex (a counting sort), each group sorted by the other; the
// per-vertex sums run through execution (may be null), with the same output for any
// thread count. False for a negative id or a degenerate edge.
bool WeightedBoundary(const std::int32_t* triangles, const double* weights,
  std::int64_t nTriangles, std::vector<BoundaryEdge>* boundary, const Execution* execution)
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
  LargeVector<std::int64_t> start;
  LargeVector<std::pair<std::int32_t, double>> to;
  GroupEdges(nTriangles, n,
    [triangles, weights](std::int64_t t, int k) {
      const double w = weights ? weights[t] : 1.0;
      const std::int32_t a = triangles[3 * t + k], b = triangles[3 * t + (k + 1) % 3];
      return std::make_pair(std::min(a, b), std::make_pair(std::max(a, b), a < b ? w : -w));
    },
    &start, &to);
  const double tolerance = 1e-9 * largest;
  const std::int64_t blocks = (n + kVertexBlock - 1) / kVertexBlock;
  std::vector<std::vector<BoundaryEdge>> found(static_cast<std::size_t>(blocks));
  ForVertexBlocks(execution, n, [&](std::int64_t block, std::int64_t a0, std::int64_t a1) {
    for (std::int64_t a = a0; a < a1; ++a)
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
          found[block].push_back({ static_cast<std::int32_t>(a), b, net });
        }
        else if (net < -tolerance)
        {
          found[block].push_back({ b, static_cast<std::int32_t>(a), -net });
        }
      }
    }
  });
  for (const auto& part : found)
  {
    boundary->insert(boundary->end(), part.begin(), part.end());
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
ClosedUpVolume ClosedUpMeshVolume(const double* points, const std::int32_t* triangles,
  std::int64_t nTriangles, const Execution* execution)
{
  ClosedUpVolume out;
  std::vector<std::pair<std::int32_t, std::int32_t>> boundary;
  if (nTriangles <= 0 || !OrientedBoundary(triangles, nTriangles, false, &boundary, execution))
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
  const double* weights, std::int64_t nTriangles, const Execution* execution)
{
  std::vector<BoundaryEdge> edges;
  if (nTriangles <= 0 || !WeightedBoundary(triangles, weights, nTriangles, &edges, execution))
  {
    return ClosedUpVolume();
  }
  return CloseUp(points, triangles, weights, nTriangles, edges);
}
} // namespace solt
