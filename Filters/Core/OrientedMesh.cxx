// SPDX-License-Identifier: BSD-3-Clause
#include "OrientedMesh.h"

#include "DisjointSets.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace solt
{
namespace
{
//------------------------------------------------------------------------------
// The other two vertices of triangle t seen from v, in winding order (v, *b, *c).
void Opposite(const Index* t, Index v, Index* b, Index* c)
{
  const int i = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
  *b = t[(i + 1) % 3];
  *c = t[(i + 2) % 3];
}
//------------------------------------------------------------------------------
// The umbrella of one vertex v: triangle i = (v, B[i], C[i]) in winding order. Directed
// edges are unique, so triangle i is followed around v by the triangle that holds v -> C[i],
// the one j with B[j] = C[i], and preceded by the one that holds B[i] -> v (C[j] = B[i]):
// the umbrella splits into chains and at most one cycle per fan. The ids are matched in
// these few entries rather than looked up in the edge table.
struct Umbrella
{
  static constexpr int Local = 32;
  int M;
  Index LocalIds[2 * Local];
  int LocalLinks[2 * Local];
  std::vector<Index> WideIds;
  std::vector<int> WideLinks;
  Index* B;
  Index* C;
  int* Prev; // the triangle before i around v, or -1
  int* Next; // the triangle after i, or -1
  // The umbrella of v in mesh: its triangles' other vertices, then their links.
  Umbrella(const OrientedMesh& mesh, Index v)
    : M(static_cast<int>(mesh.TrianglesOf(v).size()))
  {
    const int m = this->M;
    B = this->LocalIds;
    Prev = this->LocalLinks;
    if (m > Local)
    {
      this->WideIds.resize(2 * static_cast<std::size_t>(m));
      this->WideLinks.resize(2 * static_cast<std::size_t>(m));
      B = this->WideIds.data();
      Prev = this->WideLinks.data();
    }
    C = B + std::max(m, static_cast<int>(Local));
    Next = Prev + std::max(m, static_cast<int>(Local));
    const auto& tris = mesh.TrianglesOf(v);
    for (int i = 0; i < m; ++i)
    {
      Opposite(mesh.Triangle(tris[i]), v, B + i, C + i);
      Prev[i] = Next[i] = -1;
    }
    for (int i = 0; i < m; ++i)
    {
      for (int j = 0; j < m; ++j)
      {
        if (C[j] == B[i])
        {
          Prev[i] = j;
          Next[j] = i;
          break;
        }
      }
    }
  }
  Umbrella(const Umbrella&) = delete;
  Umbrella& operator=(const Umbrella&) = delete;
  // fan[i] (M entries) for each triangle: the connected runs, numbered in the order of
  // their lowest position. Returns the fan count.
  int LabelFans(int* fan) const
  {
    std::fill(fan, fan + this->M, -1);
    int fans = 0;
    for (int i = 0; i < this->M; ++i)
    {
      if (fan[i] >= 0)
      {
        continue;
      }
      // Walk backwards to the start of the chain (or around the cycle), then forwards.
      int start = i;
      for (int steps = 0; steps < this->M; ++steps)
      {
        const int j = this->Prev[start];
        if (j < 0 || j == i)
        {
          break;
        }
        start = j;
      }
      for (int cur = start; cur >= 0 && fan[cur] < 0; cur = this->Next[cur])
      {
        fan[cur] = fans;
      }
      ++fans;
    }
    return fans;
  }
};

//------------------------------------------------------------------------------
// The fans of one vertex v: [first, last) holds (x, t) for each edge v - x of each
// triangle t around v, sorted; triangles sharing an x are in one fan. tris and parent are
// scratch storage.
std::int64_t CountFans(const std::pair<Index, std::int64_t>* first,
  const std::pair<Index, std::int64_t>* last, std::vector<std::int64_t>& tris,
  DisjointSets& parent)
{
  tris.clear();
  for (auto it = first; it != last; ++it)
  {
    tris.push_back(it->second);
  }
  std::sort(tris.begin(), tris.end());
  tris.erase(std::unique(tris.begin(), tris.end()), tris.end());
  parent.Reset(static_cast<std::int64_t>(tris.size()));
  auto local = [&tris](std::int64_t t) {
    return std::lower_bound(tris.begin(), tris.end(), t) - tris.begin();
  };
  std::int64_t groups = static_cast<std::int64_t>(tris.size());
  for (auto it = first + 1; it < last; ++it)
  {
    if (it->first == (it - 1)->first)
    {
      if (parent.Unite(local(it->second), local((it - 1)->second)))
      {
        --groups;
      }
    }
  }
  return groups;
}
} // namespace

//------------------------------------------------------------------------------
void HalfEdgeTable::Resize(std::size_t capacity)
{
  LargeVector<Entry> old;
  old.swap(this->Slots);
  this->Slots.assign(capacity, Entry{ Empty, -1 });
  this->Mask = capacity - 1;
  this->Shift = 64;
  for (std::size_t c = capacity; c > 1; c >>= 1)
  {
    --this->Shift;
  }
  this->Count = 0;
  for (const Entry& e : old)
  {
    if (e.Key != Empty)
    {
      this->Insert(e.Key, e.Value);
    }
  }
}

//------------------------------------------------------------------------------
void HalfEdgeTable::Reserve(std::size_t count)
{
  std::size_t capacity = this->Slots.size();
  while (capacity < 2 * count)
  {
    capacity *= 2;
  }
  if (capacity != this->Slots.size())
  {
    this->Resize(capacity);
  }
}

//------------------------------------------------------------------------------
void HalfEdgeTable::Insert(std::uint64_t key, std::int64_t value)
{
  if (2 * (this->Count + 1) > this->Slots.size())
  {
    this->Resize(2 * this->Slots.size());
  }
  std::size_t i = this->Slot(key);
  while (this->Slots[i].Key != Empty)
  {
    i = (i + 1) & this->Mask;
  }
  this->Slots[i] = Entry{ key, value };
  ++this->Count;
}

//------------------------------------------------------------------------------
void HalfEdgeTable::Erase(std::uint64_t key)
{
  std::size_t i = this->Slot(key);
  while (this->Slots[i].Key != key)
  {
    if (this->Slots[i].Key == Empty)
    {
      return;
    }
    i = (i + 1) & this->Mask;
  }
  // Backward shift: move later entries of the probe run into the hole when their home
  // slot does not lie cyclically in (hole, position].
  for (std::size_t j = (i + 1) & this->Mask; this->Slots[j].Key != Empty; j = (j + 1) & this->Mask)
  {
    const std::size_t home = this->Slot(this->Slots[j].Key);
    const bool stays = i <= j ? (home > i && home <= j) : (home > i || home <= j);
    if (!stays)
    {
      this->Slots[i] = this->Slots[j];
      i = j;
    }
  }
  this->Slots[i] = Entry{ Empty, -1 };
  --this->Count;
}

//------------------------------------------------------------------------------
OrientedMesh::OrientedMesh(const double* points, Index n, std::int64_t expectedTriangles)
  : Points(points)
  , N(n)
  , VertexTris(static_cast<std::size_t>(n))
{
  const std::size_t expected =
    3 * static_cast<std::size_t>(std::max<std::int64_t>(0, expectedTriangles));
  this->HalfEdges.Reserve(expected);
  this->Tris.reserve(expected);
  if (expectedTriangles > 0)
  {
    // A vertex of a closed mesh has 6 triangles on average, some more: one allocation
    // each instead of four reallocations as its list grows.
    for (auto& list : this->VertexTris)
    {
      list.reserve(8);
    }
  }
}

//------------------------------------------------------------------------------
bool OrientedMesh::CanAdd(Index a, Index b, Index c) const
{
  return a != b && b != c && c != a && this->EdgeOwner(a, b) < 0 && this->EdgeOwner(b, c) < 0 &&
    this->EdgeOwner(c, a) < 0;
}

//------------------------------------------------------------------------------
std::int64_t OrientedMesh::Add(Index a, Index b, Index c)
{
  const std::int64_t t = static_cast<std::int64_t>(this->Alive.size());
  this->Tris.insert(this->Tris.end(), { a, b, c });
  this->Alive.push_back(1);
  this->HalfEdges.Insert(Key(a, b), t);
  this->HalfEdges.Insert(Key(b, c), t);
  this->HalfEdges.Insert(Key(c, a), t);
  for (const Index v : { a, b, c })
  {
    this->VertexTris[v].push_back(t);
    this->Touched.push_back(v);
  }
  ++this->Count;
  return t;
}

//------------------------------------------------------------------------------
void OrientedMesh::Remove(std::int64_t t)
{
  if (!this->Alive[t])
  {
    return;
  }
  this->Alive[t] = 0;
  --this->Count;
  const Index* v = this->Triangle(t);
  for (int k = 0; k < 3; ++k)
  {
    this->HalfEdges.Erase(Key(v[k], v[(k + 1) % 3]));
    auto& list = this->VertexTris[v[k]];
    list.erase(std::find(list.begin(), list.end(), t));
    this->Touched.push_back(v[k]);
  }
}

//------------------------------------------------------------------------------
int OrientedMesh::Fans(Index v, std::vector<int>& fan) const
{
  const Umbrella u(*this, v);
  fan.assign(u.M, -1);
  return u.LabelFans(fan.data());
}

//------------------------------------------------------------------------------
MeshTopology OrientedMesh::Topology(
  std::vector<std::uint8_t>* boundaryVertices, std::vector<Index>* components) const
{
  // Per vertex v, from its umbrella alone: the edge v - b_i has a second triangle when
  // triangle i has a predecessor, the edge v - c_i when it has a successor (then it is the
  // successor's v - b_j); each edge is counted at its lower end.
  MeshTopology topo;
  topo.Triangles = this->Count;
  const Index n = this->N;
  BasicDisjointSets<Index> vertices(n), boundary(n);
  std::vector<std::uint8_t> onBoundary(static_cast<std::size_t>(n), 0);
  std::vector<int> fan;
  for (Index v = 0; v < n; ++v)
  {
    const int m = static_cast<int>(this->VertexTris[v].size());
    if (m == 0)
    {
      continue;
    }
    ++topo.UsedPoints;
    const Umbrella u(*this, v);
    for (int i = 0; i < m; ++i)
    {
      const Index b = u.B[i], c = u.C[i];
      vertices.Unite(v, b);
      const bool openB = u.Prev[i] < 0, openC = u.Next[i] < 0;
      onBoundary[v] |= openB || openC ? 1 : 0;
      if (v < b)
      {
        ++topo.Edges;
      }
      if (v < c && openC)
      {
        ++topo.Edges;
      }
      if (openB)
      {
        boundary.Unite(v, b);
      }
      if (openC)
      {
        boundary.Unite(v, c);
      }
    }
    fan.resize(static_cast<std::size_t>(m));
    topo.NonManifoldVertices += u.LabelFans(fan.data()) > 1 ? 1 : 0;
  }
  for (Index v = 0; v < n; ++v)
  {
    if (!this->VertexTris[v].empty())
    {
      topo.Components += vertices.Find(v) == v ? 1 : 0;
      topo.BoundaryLoops += onBoundary[v] && boundary.Find(v) == v ? 1 : 0;
    }
  }
  const double chi = static_cast<double>(topo.UsedPoints - topo.Edges + topo.Triangles);
  topo.Genus = (2.0 * topo.Components - topo.BoundaryLoops - chi) / 2.0;
  if (boundaryVertices)
  {
    boundaryVertices->swap(onBoundary);
  }
  if (components)
  {
    components->resize(static_cast<std::size_t>(n));
    for (Index v = 0; v < n; ++v)
    {
      (*components)[v] = vertices.Find(v);
    }
  }
  return topo;
}

//------------------------------------------------------------------------------
std::int64_t OrientedMesh::RepairVertices(bool onlyTouched)
{
  std::int64_t removed = 0;
  std::vector<Index> work;
  std::vector<std::uint8_t> queued(static_cast<std::size_t>(this->N), 0);
  if (onlyTouched)
  {
    for (const Index v : this->Touched)
    {
      if (!queued[v])
      {
        queued[v] = 1;
        work.push_back(v);
      }
    }
    std::sort(work.begin(), work.end());
  }
  else
  {
    work.resize(static_cast<std::size_t>(this->N));
    std::iota(work.begin(), work.end(), 0);
    std::fill(queued.begin(), queued.end(), 1);
  }
  this->Touched.clear();
  std::vector<int> fan, size;
  for (std::size_t w = 0; w < work.size(); ++w)
  {
    const Index v = work[w];
    queued[v] = 0;
    const int fans = this->Fans(v, fan);
    if (fans <= 1)
    {
      continue;
    }
    size.assign(fans, 0);
    for (const int f : fan)
    {
      ++size[f];
    }
    // Fans are numbered from the lowest slot position, so the first maximum is the tie rule.
    const int keep = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
    std::vector<std::int64_t> drop;
    const auto& tris = this->VertexTris[v];
    for (std::size_t i = 0; i < tris.size(); ++i)
    {
      if (fan[i] != keep)
      {
        drop.push_back(tris[i]);
      }
    }
    for (const std::int64_t t : drop)
    {
      const Index* tv = this->Triangle(t);
      for (int k = 0; k < 3; ++k)
      {
        if (tv[k] != v && !queued[tv[k]])
        {
          queued[tv[k]] = 1;
          work.push_back(tv[k]);
        }
      }
      this->Remove(t);
      ++removed;
    }
  }
  this->Touched.clear();
  return removed;
}

//------------------------------------------------------------------------------
std::vector<std::vector<Index>> OrientedMesh::BoundaryLoops() const
{
  // next[a] = b for the boundary edge a -> b (one per vertex after RepairVertices; else
  // that of the latest triangle): triangle i of a's umbrella holds a -> B[i], whose twin
  // B[i] -> a is its predecessor's.
  std::vector<Index> next(static_cast<std::size_t>(this->N), -1);
  for (Index a = 0; a < this->N; ++a)
  {
    if (this->VertexTris[a].empty())
    {
      continue;
    }
    const Umbrella u(*this, a);
    for (int i = u.M - 1; i >= 0; --i)
    {
      if (u.Prev[i] < 0)
      {
        next[a] = u.B[i];
        break;
      }
    }
  }
  std::vector<std::vector<Index>> loops;
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(this->N), 0);
  for (Index s = 0; s < this->N; ++s)
  {
    if (next[s] < 0 || seen[s])
    {
      continue;
    }
    std::vector<Index> loop;
    Index v = s;
    while (v >= 0 && !seen[v])
    {
      seen[v] = 1;
      loop.push_back(v);
      v = next[v];
    }
    if (v == s)
    {
      loops.push_back(std::move(loop));
    }
  }
  return loops;
}

//------------------------------------------------------------------------------
std::vector<Index> OrientedMesh::Compact() const
{
  std::vector<Index> out;
  out.reserve(3 * static_cast<std::size_t>(this->Count));
  for (std::int64_t t = 0; t < this->GetNumberOfSlots(); ++t)
  {
    if (this->Alive[t])
    {
      out.insert(out.end(), this->Tris.begin() + 3 * t, this->Tris.begin() + 3 * t + 3);
    }
  }
  return out;
}

//------------------------------------------------------------------------------
double MinimumAngleDegrees(const double* a, const double* b, const double* c)
{
  const double* v[3] = { a, b, c };
  double len2[3];
  for (int k = 0; k < 3; ++k)
  {
    const double* p = v[(k + 1) % 3];
    const double* q = v[(k + 2) % 3];
    len2[k] = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
      (p[2] - q[2]) * (p[2] - q[2]);
  }
  // The vertex opposite the shortest edge holds the smallest angle.
  const int k = static_cast<int>(std::min_element(len2, len2 + 3) - len2);
  const double* p = v[k];
  double u[3], w[3];
  for (int c2 = 0; c2 < 3; ++c2)
  {
    u[c2] = v[(k + 1) % 3][c2] - p[c2];
    w[c2] = v[(k + 2) % 3][c2] - p[c2];
  }
  const double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2],
               cz = u[0] * w[1] - u[1] * w[0];
  const double angle =
    std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), u[0] * w[0] + u[1] * w[1] + u[2] * w[2]);
  return angle * 180.0 / 3.14159265358979323846;
}

//------------------------------------------------------------------------------
MeshTopology ComputeMeshTopology(const std::vector<Index>& triangles, Index n)
{
  MeshTopology topo;
  const std::int64_t numTris = static_cast<std::int64_t>(triangles.size() / 3);
  topo.Triangles = numTris;
  // Vertex umbrellas, in compressed rows: (x, t) twice per corner of v (its two edges
  // v - x), sorted. A run of one x in v's row counts the triangles on the edge v - x (a
  // degenerate edge v - v appears twice per use); each edge is counted at its lower end.
  std::vector<std::int64_t> offsets(static_cast<std::size_t>(n) + 1, 0);
  for (std::int64_t c = 0; c < 3 * numTris; ++c)
  {
    offsets[triangles[c] + 1] += 2;
  }
  for (Index v = 0; v < n; ++v)
  {
    offsets[v + 1] += offsets[v];
  }
  std::vector<std::pair<Index, std::int64_t>> around(static_cast<std::size_t>(offsets[n]));
  std::vector<std::int64_t> fill(offsets.begin(), offsets.end() - 1);
  for (std::int64_t t = 0; t < numTris; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Index v = triangles[3 * t + k];
      around[fill[v]++] = { triangles[3 * t + (k + 1) % 3], t };
      around[fill[v]++] = { triangles[3 * t + (k + 2) % 3], t };
    }
  }
  DisjointSets vertices(n), boundary(n);
  std::vector<std::uint8_t> onBoundary(static_cast<std::size_t>(n), 0), onBadEdge(n, 0);
  for (Index v = 0; v < n; ++v)
  {
    const auto first = around.begin() + offsets[v], last = around.begin() + offsets[v + 1];
    std::sort(first, last);
    for (auto it = first; it != last;)
    {
      auto end = it;
      while (end != last && end->first == it->first)
      {
        ++end;
      }
      const Index x = it->first;
      const std::int64_t count = x == v ? (end - it) / 2 : end - it;
      it = end;
      if (x < v)
      {
        continue;
      }
      ++topo.Edges;
      vertices.Unite(v, x);
      if (count == 1)
      {
        boundary.Unite(v, x);
        onBoundary[v] = onBoundary[x] = 1;
      }
      else if (count > 2)
      {
        ++topo.NonManifoldEdges;
        onBadEdge[v] = onBadEdge[x] = 1;
      }
    }
  }
  std::vector<std::int64_t> tris;
  DisjointSets parent;
  for (Index v = 0; v < n; ++v)
  {
    if (offsets[v] == offsets[v + 1])
    {
      continue;
    }
    ++topo.UsedPoints;
    topo.Components += vertices.Find(v) == v ? 1 : 0;
    topo.BoundaryLoops += onBoundary[v] && boundary.Find(v) == v ? 1 : 0;
    const auto* first = around.data() + offsets[v];
    const std::int64_t groups = CountFans(first, around.data() + offsets[v + 1], tris, parent);
    topo.NonManifoldVertices += groups > 1 || onBadEdge[v] ? 1 : 0;
  }
  const double chi = static_cast<double>(topo.UsedPoints - topo.Edges + numTris);
  topo.Genus = (2.0 * topo.Components - topo.BoundaryLoops - chi) / 2.0;
  return topo;
}
} // namespace solt
