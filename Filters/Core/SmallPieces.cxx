// SPDX-License-Identifier: BSD-3-Clause
// LocalTriangulation's small pieces (outlier rejection, after the merge): the sparse
// pieces and the isolated ones (LocalTriangulation.h, RemoveSmallComponents).
#include "LocalTriangulation.h"

#include "DisjointSets.h"

#include <algorithm>
#include <functional>
#include <utility>
#include <vector>

namespace solt
{
//------------------------------------------------------------------------------
// Bit j of MutualEdges[p]: ring[j] of p has p in its own ring (for RemoveSmallComponents).
void LocalTriangulation::MarkMutualEdges(Index begin, Index end)
{
  if (this->MutualEdges.size() != static_cast<std::size_t>(this->N))
  {
    return;
  }
  for (Index p = begin; p < end; ++p)
  {
    const Index* ring = this->GetRing(p);
    std::uint64_t bits = 0;
    for (int j = 0; j < this->RingSize[p]; ++j)
    {
      const Index* back = this->GetRing(ring[j]);
      const Index* backEnd = back + this->RingSize[ring[j]];
      bits |= std::find(back, backEnd, p) != backEnd ? std::uint64_t(1) << j : 0;
    }
    this->MutualEdges[p] = bits;
  }
}

//------------------------------------------------------------------------------
namespace
{
// Per-point flags of RemoveSmallComponents: one byte per point is all that outlives each
// of its union-finds (the pieces are found, judged and reduced to these bits in turn, so
// that at most one union-find and no per-root array is held at a time).
enum PieceFlag : std::uint8_t
{
  Used = 1,          // a vertex of a triangle
  InLargerPiece = 2, // used, in a piece of mutual fan edges above the test's vertex limit
  Removed = 4        // used, in a removed piece
};

// Connected pieces of a graph on the points (union-find, roots at the smallest id), with
// the number of used vertices per root after CountUsed.
struct PointPieces : BasicDisjointSets<Index>
{
  std::vector<std::int32_t> Size;

  explicit PointPieces(std::size_t n)
    : BasicDisjointSets<Index>(static_cast<Index>(n))
    , Size(n, 0)
  {
  }

  void CountUsed(const std::vector<std::uint8_t>& flags)
  {
    for (std::size_t p = 0; p < flags.size(); ++p)
    {
      this->Size[this->Find(static_cast<Index>(p))] += flags[p] & Used;
    }
  }
};

// The pieces of the triangle set: flags the vertices of those with at most maxVertices
// vertices of which at least half are suspects (null: every point is) Removed. Returns
// the vertex count of the largest piece.
std::int32_t MarkSparsePieces(const LargeVector<Index>& triangles, const std::uint8_t* suspects,
  int maxVertices, std::vector<std::uint8_t>& flags)
{
  PointPieces pieces(flags.size());
  for (std::size_t t = 0; t < triangles.size(); t += 3)
  {
    pieces.Unite(triangles[t], triangles[t + 1]);
    pieces.Unite(triangles[t], triangles[t + 2]);
  }
  pieces.CountUsed(flags);
  std::vector<std::int32_t> suspect(flags.size(), 0);
  for (std::size_t v = 0; v < flags.size(); ++v)
  {
    suspect[pieces.Find(static_cast<Index>(v))] +=
      (flags[v] & Used) && (!suspects || suspects[v]) ? 1 : 0;
  }
  for (std::size_t v = 0; v < flags.size(); ++v)
  {
    const Index root = pieces.Find(static_cast<Index>(v));
    const std::int32_t size = pieces.Size[root];
    flags[v] |= (flags[v] & Used) && size <= maxVertices && 2 * suspect[root] >= size ? Removed : 0;
  }
  return flags.empty() ? 0 : *std::max_element(pieces.Size.begin(), pieces.Size.end());
}

// The pieces of the graph of mutual fan edges (bit j of mutual[p]: ring[j] of p has p in
// its own ring) between used points: the (root, vertex) pairs of those with at most
// maxTested used vertices, sorted; the used vertices of the others flagged InLargerPiece.
std::vector<std::pair<Index, Index>> CollectTestedPieces(const Neighborhoods& rings,
  const LargeVector<std::uint8_t>& ringSize, const LargeVector<std::uint64_t>& mutual,
  int maxTested, std::vector<std::uint8_t>& flags)
{
  PointPieces pieces(flags.size());
  for (std::size_t p = 0; p < flags.size(); ++p)
  {
    const Index* ring = rings.Ids.data() + rings.Offsets[p];
    for (int j = 0; (flags[p] & Used) && j < ringSize[p]; ++j)
    {
      if ((mutual[p] >> j) & 1 && (flags[ring[j]] & Used))
      {
        pieces.Unite(static_cast<Index>(p), ring[j]);
      }
    }
  }
  pieces.CountUsed(flags);
  std::vector<std::pair<Index, Index>> tested;
  for (std::size_t v = 0; v < flags.size(); ++v)
  {
    const Index root = pieces.Find(static_cast<Index>(v));
    if ((flags[v] & Used) && pieces.Size[root] <= maxTested)
    {
      tested.emplace_back(root, static_cast<Index>(v));
    }
    else if (flags[v] & Used)
    {
      flags[v] |= InLargerPiece;
    }
  }
  std::sort(tested.begin(), tested.end());
  return tested;
}
} // namespace

//------------------------------------------------------------------------------
// Outlier rejection, last part: a connected piece of the triangle set with no more
// vertices than one neighbourhood, mostly sparse, is no sampled surface at this k (a
// small group of stray points that triangulated among themselves); a small piece the
// caller's test finds isolated is none either (a scanner ghost). Sequential union-find;
// roots are the smallest id, so the result depends on nothing but the triangles. The
// test runs last, once the union-finds and the mutual edges are freed: it may build a
// search structure of its own (the caller's grid) on the first piece it is given.
std::int64_t LocalTriangulation::RemoveSmallComponents(int maxVertices,
  const std::uint8_t* suspects, std::uint8_t* dropped, int maxTested, const PieceTest& test)
{
  const std::size_t numTris = this->Triangles.size() / 3;
  std::vector<std::uint8_t> flags(static_cast<std::size_t>(this->N), 0);
  for (std::size_t i = 0; i < 3 * numTris; ++i)
  {
    flags[this->Triangles[i]] = Used;
  }
  const std::int32_t largest = MarkSparsePieces(this->Triangles, suspects, maxVertices, flags);
  // The tested pieces hold together by mutual fan edges, q in p's ring and p in q's (a
  // ghost patch hangs on the surface by edges of its own fans only); at most maxTested
  // vertices and a twentieth of the largest piece (a cloud of many small parts is not one
  // surface with debris).
  if (test)
  {
    if (this->MutualEdges.size() != static_cast<std::size_t>(this->N))
    {
      this->PrepareMutualEdges();
      this->MarkMutualEdges(0, this->N);
    }
    const std::vector<std::pair<Index, Index>> tested = CollectTestedPieces(
      this->Nbrs, this->RingSize, this->MutualEdges, std::min(maxTested, largest / 20), flags);
    LargeVector<std::uint64_t>().swap(this->MutualEdges);
    const std::function<bool(Index)> inLargerPiece = [&flags](Index q) {
      return (flags[q] & InLargerPiece) != 0;
    };
    std::vector<Index> members;
    for (std::size_t i = 0, j = 0; i < tested.size(); i = j)
    {
      members.clear();
      for (j = i; j < tested.size() && tested[j].first == tested[i].first; ++j)
      {
        members.push_back(tested[j].second);
      }
      if (test(members.data(), members.size(), inLargerPiece))
      {
        for (const Index v : members)
        {
          flags[v] |= Removed;
        }
      }
    }
  }
  for (Index p = 0; dropped && p < this->N; ++p)
  {
    dropped[p] |= (flags[p] & Removed) ? 1 : 0;
  }
  LargeVector<std::uint64_t>().swap(this->MutualEdges);
  return this->RemoveTrianglesOf(flags.data(), Removed);
}

//------------------------------------------------------------------------------
std::int64_t LocalTriangulation::RemoveTrianglesOf(
  const std::uint8_t* vertices, std::uint8_t mask)
{
  const std::size_t numTris = this->Triangles.size() / 3;
  std::size_t out = 0;
  for (std::size_t t = 0; t < numTris; ++t)
  {
    const Index* tri = this->Triangles.data() + 3 * t;
    if (!(vertices[tri[0]] & mask) && !(vertices[tri[1]] & mask) && !(vertices[tri[2]] & mask))
    {
      std::copy(tri, tri + 3, this->Triangles.data() + 3 * out);
      this->Multiplicity[out++] = this->Multiplicity[t];
    }
  }
  this->Triangles.resize(3 * out);
  this->Multiplicity.resize(out);
  return static_cast<std::int64_t>(numTris - out);
}

} // namespace solt
