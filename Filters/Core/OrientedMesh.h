// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file OrientedMesh.h
 * @brief A triangle mesh being edited under one invariant: every directed edge belongs to
 * at most one triangle. Each edge then has at most two triangles, wound in opposite
 * directions (edge-manifold and consistently oriented); the Remesher's steps
 * (Remesher.h) add and remove triangles through it. VTK-free.
 *
 * Also: the fans of a vertex (its umbrella split into maximal runs of triangles that share
 * edges), the repair that keeps only the largest fan of every vertex, boundary loops, and
 * the topology counters of the final mesh.
 *
 * Memory: a hash map entry per directed edge and a per-vertex list of triangles.
 * Sequential; deterministic (no iteration over the hash map decides anything).
 */
#ifndef solt_OrientedMesh_h
#define solt_OrientedMesh_h

#include "LargeAllocator.h"
#include "Neighborhoods.h"

#include <cstdint>
#include <vector>

namespace solt
{
/// Directed edge -> triangle: open addressing with linear probing (Fibonacci hashing,
/// at most half full) and backward-shift deletion, so lookups touch one or two cache lines.
class HalfEdgeTable
{
public:
  HalfEdgeTable() { this->Resize(1024); }
  std::int64_t Find(std::uint64_t key) const
  {
    for (std::size_t i = this->Slot(key);; i = (i + 1) & this->Mask)
    {
      if (this->Slots[i].Key == key)
      {
        return this->Slots[i].Value;
      }
      if (this->Slots[i].Key == Empty)
      {
        return -1;
      }
    }
  }
  /// key must be absent.
  void Insert(std::uint64_t key, std::int64_t value);
  void Erase(std::uint64_t key);
  void Reserve(std::size_t count);

private:
  static constexpr std::uint64_t Empty = ~std::uint64_t(0);
  struct Entry
  {
    std::uint64_t Key;
    std::int64_t Value;
  };
  std::size_t Slot(std::uint64_t key) const
  {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> this->Shift);
  }
  void Resize(std::size_t capacity);
  LargeVector<Entry> Slots; // on huge pages: a few MB, filled at once
  std::size_t Mask = 0, Count = 0;
  int Shift = 64;
};

struct MeshTopology
{
  std::int64_t NonManifoldEdges = 0, NonManifoldVertices = 0, BoundaryLoops = 0,
               Components = 0, Edges = 0, UsedPoints = 0, Triangles = 0;
  double Genus = 0.0;
};

class OrientedMesh
{
public:
  /// expectedTriangles: a capacity hint.
  OrientedMesh(const double* points, Index n, std::int64_t expectedTriangles = 0);

  static std::uint64_t Key(Index a, Index b)
  {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
      static_cast<std::uint32_t>(b);
  }
  /// The triangle that holds the directed edge a -> b, or -1.
  std::int64_t EdgeOwner(Index a, Index b) const
  {
    return this->HalfEdges.Find(Key(a, b));
  }
  bool HasEdge(Index a, Index b) const
  {
    return this->EdgeOwner(a, b) >= 0 || this->EdgeOwner(b, a) >= 0;
  }
  /// a -> b is a boundary edge: it has a triangle, b -> a has none.
  bool IsBoundary(Index a, Index b) const
  {
    return this->EdgeOwner(a, b) >= 0 && this->EdgeOwner(b, a) < 0;
  }
  /// Whether (a, b, c) can be added: distinct vertices, no directed edge used.
  bool CanAdd(Index a, Index b, Index c) const;
  /// Adds (a, b, c) (CanAdd must hold); returns its id.
  std::int64_t Add(Index a, Index b, Index c);
  void Remove(std::int64_t t);
  bool IsAlive(std::int64_t t) const { return this->Alive[t] != 0; }
  const Index* Triangle(std::int64_t t) const { return this->Tris.data() + 3 * t; }
  std::int64_t GetNumberOfSlots() const { return static_cast<std::int64_t>(this->Alive.size()); }
  std::int64_t GetNumberOfTriangles() const { return this->Count; }
  const std::vector<std::int64_t>& TrianglesOf(Index v) const { return this->VertexTris[v]; }
  Index GetNumberOfPoints() const { return this->N; }
  const double* Point(Index v) const { return this->Points + 3 * static_cast<std::size_t>(v); }

  /// The fans of v: fan[i] for each triangle TrianglesOf(v)[i]; returns the fan count.
  int Fans(Index v, std::vector<int>& fan) const;
  /// Keeps only the largest fan (most triangles; ties: the fan of the lowest triangle id)
  /// of every vertex (onlyTouched: of the vertices of the triangles added or removed since
  /// the last repair), repeating on the vertices it touches. Returns the triangles removed.
  std::int64_t RepairVertices(bool onlyTouched = false);
  /// Boundary loops: each a list of vertices v0, v1, ... with boundary edges vi -> vi+1
  /// (after RepairVertices, so a vertex has at most one outgoing boundary edge).
  std::vector<std::vector<Index>> BoundaryLoops() const;
  /// The topology counters of the live triangles (ComputeMeshTopology's, found from the
  /// umbrellas without sorting; NonManifoldEdges is 0 by the invariant). Optional:
  /// boundaryVertices, n flags (1 for a vertex on a boundary edge); components, n ids
  /// (each vertex's component named by its smallest vertex; an unused vertex names itself).
  MeshTopology Topology(std::vector<std::uint8_t>* boundaryVertices = nullptr,
    std::vector<Index>* components = nullptr) const;
  /// The live triangles, compacted, in slot order.
  std::vector<Index> Compact() const;

private:
  const double* Points;
  Index N;
  std::vector<Index> Tris;
  std::vector<std::uint8_t> Alive;
  std::int64_t Count = 0;
  HalfEdgeTable HalfEdges;
  std::vector<std::vector<std::int64_t>> VertexTris;
  std::vector<Index> Touched; // vertices of the triangles added or removed since a repair
};

/// The smallest angle of triangle (a, b, c) in degrees (the angle opposite its shortest
/// edge; 0 for a degenerate triangle).
double MinimumAngleDegrees(const double* a, const double* b, const double* c);

/// Counts of any triangle list (3 ids per triangle, ids in [0, n)): edges with more than two
/// triangles or used twice in one direction, vertices whose umbrella is not one fan (or that
/// sit on a non-manifold edge), boundary loops (closed walks of boundary edges), connected
/// components, and the genus by Euler's formula (2C - B - (V - E + F)) / 2.
MeshTopology ComputeMeshTopology(const std::vector<Index>& triangles, Index n);
} // namespace solt

#endif
