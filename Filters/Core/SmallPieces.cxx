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

  void CountUsed(const std::vector<std::uint8_t>& used)
  {
    for (std::size_t p = 0; p < used.size(); ++p)
    {
      this->Size[this->Find(static_cast<Index>(p))] += used[p];
    }
  }
};

// Flags (per root of `pieces`) the pieces `test` removes among those with at most
// maxTested used vertices, visited in root order with their vertices sorted.
std::vector<std::uint8_t> TestPieces(PointPieces& pieces, const std::vector<std::uint8_t>& used,
  int maxTested, const LocalTriangulation::PieceTest& test)
{
  std::vector<std::uint8_t> remove(used.size(), 0);
  std::vector<std::pair<Index, Index>> tested; // (root, vertex)
  for (std::size_t v = 0; test && v < used.size(); ++v)
  {
    const Index root = pieces.Find(static_cast<Index>(v));
    if (used[v] && pieces.Size[root] <= maxTested)
    {
      tested.emplace_back(root, static_cast<Index>(v));
    }
  }
  std::sort(tested.begin(), tested.end());
  const std::function<bool(Index)> inLargerPiece = [&](Index q) {
    return used[q] && pieces.Size[pieces.Find(q)] > maxTested;
  };
  std::vector<Index> members;
  for (std::size_t i = 0, j = 0; i < tested.size(); i = j)
  {
    members.clear();
    for (j = i; j < tested.size() && tested[j].first == tested[i].first; ++j)
    {
      members.push_back(tested[j].second);
    }
    remove[tested[i].first] = test(members.data(), members.size(), inLargerPiece) ? 1 : 0;
  }
  return remove;
}
// The pieces of the graph of mutual fan edges (bit j of mutual[p]: ring[j] of p has p in
// its own ring) between used points.
PointPieces MutualRingPieces(const Neighborhoods& rings, const LargeVector<std::uint8_t>& ringSize,
  const LargeVector<std::uint64_t>& mutual, const std::vector<std::uint8_t>& used)
{
  PointPieces pieces(used.size());
  for (std::size_t p = 0; p < used.size(); ++p)
  {
    const Index* ring = rings.Ids.data() + rings.Offsets[p];
    for (int j = 0; used[p] && j < ringSize[p]; ++j)
    {
      if ((mutual[p] >> j) & 1 && used[ring[j]])
      {
        pieces.Unite(static_cast<Index>(p), ring[j]);
      }
    }
  }
  pieces.CountUsed(used);
  return pieces;
}
} // namespace

//------------------------------------------------------------------------------
// Outlier rejection, last part: a connected piece of the triangle set with no more
// vertices than one neighbourhood, mostly sparse, is no sampled surface at this k (a
// small group of stray points that triangulated among themselves); a small piece the
// caller's test finds isolated is none either (a scanner ghost). Sequential union-find;
// roots are the smallest id, so the result depends on nothing but the triangles.
std::int64_t LocalTriangulation::RemoveSmallComponents(int maxVertices,
  const std::uint8_t* suspects, std::uint8_t* dropped, int maxTested, const PieceTest& test)
{
  const std::size_t numTris = this->Triangles.size() / 3;
  std::vector<std::uint8_t> used(static_cast<std::size_t>(this->N), 0);
  for (std::size_t i = 0; i < 3 * numTris; ++i)
  {
    used[this->Triangles[i]] = 1;
  }
  PointPieces pieces(used.size());
  for (std::size_t t = 0; t < 3 * numTris; t += 3)
  {
    pieces.Unite(this->Triangles[t], this->Triangles[t + 1]);
    pieces.Unite(this->Triangles[t], this->Triangles[t + 2]);
  }
  pieces.CountUsed(used);
  std::vector<std::int32_t> suspect(static_cast<std::size_t>(this->N), 0);
  for (Index v = 0; v < this->N; ++v)
  {
    suspect[pieces.Find(v)] += used[v] && (!suspects || suspects[v]) ? 1 : 0;
  }
  std::vector<std::uint8_t> remove(static_cast<std::size_t>(this->N), 0);
  for (Index p = 0; p < this->N; ++p)
  {
    const std::int32_t size = pieces.Size[p];
    remove[p] = size > 0 && size <= maxVertices && 2 * suspect[p] >= size ? 1 : 0;
  }
  // The tested pieces hold together by mutual fan edges, q in p's ring and p in q's (a
  // ghost patch hangs on the surface by edges of its own fans only); at most maxTested
  // vertices and a twentieth of the largest piece (a cloud of many small parts is not one
  // surface with debris).
  std::vector<std::uint8_t> removeVertex(static_cast<std::size_t>(this->N), 0);
  if (test)
  {
    if (this->MutualEdges.size() != static_cast<std::size_t>(this->N))
    {
      this->PrepareMutualEdges();
      this->MarkMutualEdges(0, this->N);
    }
    PointPieces strong = MutualRingPieces(this->Nbrs, this->RingSize, this->MutualEdges, used);
    const std::int32_t largest = *std::max_element(pieces.Size.begin(), pieces.Size.end());
    const std::vector<std::uint8_t> removeStrong =
      TestPieces(strong, used, std::min(maxTested, largest / 20), test);
    for (Index v = 0; v < this->N; ++v)
    {
      removeVertex[v] = removeStrong[strong.Find(v)];
    }
  }
  for (Index v = 0; v < this->N; ++v)
  {
    removeVertex[v] = used[v] && (removeVertex[v] || remove[pieces.Find(v)]) ? 1 : 0;
  }
  remove.swap(removeVertex);
  std::size_t out = 0;
  for (std::size_t t = 0; t < numTris; ++t)
  {
    const Index* tri = this->Triangles.data() + 3 * t;
    if (!remove[tri[0]] && !remove[tri[1]] && !remove[tri[2]])
    {
      std::copy(tri, tri + 3, this->Triangles.data() + 3 * out);
      this->Multiplicity[out++] = this->Multiplicity[t];
    }
  }
  for (Index p = 0; dropped && p < this->N; ++p)
  {
    dropped[p] |= remove[p];
  }
  this->Triangles.resize(3 * out);
  this->Multiplicity.resize(out);
  LargeVector<std::uint64_t>().swap(this->MutualEdges);
  return static_cast<std::int64_t>(numTris - out);
}

} // namespace solt
