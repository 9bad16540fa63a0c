// SPDX-License-Identifier: BSD-3-Clause
// FeatureDetection::LinkAlongCreases: the crease graph from plane-pair scores. The flagged
// points form a band about a spacing wide along each crease, with known crease directions:
// the polylines run through a cover of the band, linked along those directions.
#include "FeatureDetection.h"
#include "PointGrid.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace solt
{
namespace
{
constexpr double RadToDeg = 57.29577951308232;
// The cover's slab, in mean spacings along the crease and in cover radii across it
// (measured on the blade scan: a radius of 1 spacing left 2,037 polylines, 2 spacings
// 355; a slab 2 radii wide 4-6).
constexpr double CoverRadius = 2.0;
constexpr double CoverWidth = 2.0;
// Links of the chains reach 5 cover radii along the crease direction (3 across the
// band): a stretch of a crease the scores miss (the blade: 0.4 long, 7 spacings, at one
// place) does not break its polyline.
constexpr double LinkReach = 5.0;
constexpr double BandReach = 3.0;

/// A candidate link between two cover points.
struct Candidate
{
  double Length;
  FeatureDetection::Index A, B; // cover indices, A < B
};
} // namespace

//------------------------------------------------------------------------------
void FeatureDetection::SplitAlong(Index a, Index b, double& along, double& across) const
{
  const float* d = &this->CreaseDirections[3 * static_cast<std::size_t>(a)];
  double v[3];
  this->Sub(b, a, v);
  along = v[0] * d[0] + v[1] * d[1] + v[2] * d[2];
  across = std::sqrt(std::max(0.0, v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - along * along));
}

//------------------------------------------------------------------------------
void FeatureDetection::LinkAlongCreases(int minComponent, Edges& edges, CreaseGraph& adj)
{
  this->DropSmallPairComponents(minComponent);
  const std::vector<Index> coverIds = this->FindPairCover();
  if (coverIds.size() < 2)
  {
    return;
  }
  this->LinkCover(coverIds, edges, adj);
}

//------------------------------------------------------------------------------
void FeatureDetection::DropSmallPairComponents(int minComponent)
{
  // Components: each feature point linked to its nearest feature neighbours ahead and
  // behind along its crease direction (within 30 degrees of it); components of fewer
  // than minComponent points stop being features.
  const double cosAlong = std::cos(30.0 / RadToDeg);
  LargeVector<Index> parent(this->N);
  for (Index i = 0; i < this->N; ++i)
  {
    parent[i] = i;
  }
  auto root = [&parent](Index i) {
    while (parent[i] != i)
    {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  };
  for (Index a = 0; a < this->N; ++a)
  {
    if (!this->IsFeature[a])
    {
      continue;
    }
    bool ahead = false, behind = false;
    const Index* nb = this->PairNeighbours.data() + static_cast<std::size_t>(a) * this->PairK;
    for (int k = 0; k < this->PairK && nb[k] >= 0 && !(ahead && behind); ++k)
    {
      const Index b = nb[k];
      double along, across;
      this->SplitAlong(a, b, along, across);
      bool& side = along > 0.0 ? ahead : behind;
      if (!this->IsFeature[b] || side || std::abs(along) < cosAlong * std::hypot(along, across) ||
        along == 0.0)
      {
        continue;
      }
      side = true;
      const Index ra = root(a), rb = root(b);
      parent[std::max(ra, rb)] = std::min(ra, rb);
    }
  }
  LargeVector<Index> size(this->N, 0);
  for (Index i = 0; i < this->N; ++i)
  {
    size[root(i)] += this->IsFeature[i];
  }
  for (Index i = 0; i < this->N; ++i)
  {
    if (this->IsFeature[i] && size[root(i)] < minComponent)
    {
      this->IsFeature[i] = 0;
    }
  }
}

//------------------------------------------------------------------------------
std::vector<FeatureDetection::Index> FeatureDetection::FindPairCover() const
{
  // The polylines run through a cover of the feature points: in order of lead (the
  // points nearest the crease's apex first; ties by id), a point joins unless a cover
  // point's slab (less than rc along its crease direction, 2 rc across) holds it, so a
  // crease flagged as a band a few spacings wide gives one chain near its apex.
  const double rc = CoverRadius * this->PairSpacing;
  std::vector<Index> order;
  for (Index a = 0; a < this->N; ++a)
  {
    if (this->IsFeature[a])
    {
      order.push_back(a);
    }
  }
  std::sort(order.begin(), order.end(), [this](Index a, Index b) {
    return this->PairLeads[a] != this->PairLeads[b] ? this->PairLeads[a] < this->PairLeads[b]
                                                    : a < b;
  });
  LargeVector<std::uint8_t> isCover(this->N, 0);
  for (const Index a : order)
  {
    bool covered = false;
    const Index* nb = this->PairNeighbours.data() + static_cast<std::size_t>(a) * this->PairK;
    for (int k = 0; k < this->PairK && nb[k] >= 0 && !covered; ++k)
    {
      const Index b = nb[k];
      if (isCover[b])
      {
        double along, across;
        this->SplitAlong(b, a, along, across);
        covered = std::abs(along) < rc && across < CoverWidth * rc;
      }
    }
    isCover[a] = !covered;
  }
  std::vector<Index> coverIds;
  for (Index a = 0; a < this->N; ++a)
  {
    if (isCover[a])
    {
      coverIds.push_back(a);
    }
  }
  return coverIds;
}

//------------------------------------------------------------------------------
void FeatureDetection::LinkCover(
  const std::vector<Index>& coverIds, Edges& edges, CreaseGraph& adj) const
{
  // Chains through the cover: candidate links (i, j) within 5 rc running within 30
  // degrees of i's crease direction, or within 3 rc at least rc / 2 along it and at most
  // 2 rc across (the band's width), accepted shortest first while each end has a free
  // side (ahead or behind along its own direction). Every cover point gets at most one
  // link ahead and one behind: chains, not a mesh.
  const double cosAlong = std::cos(30.0 / RadToDeg);
  const double rc = CoverRadius * this->PairSpacing;
  const auto numCover = static_cast<Index>(coverIds.size());
  std::vector<double> coverXyz;
  for (const Index a : coverIds)
  {
    const double* x = this->Points + 3 * static_cast<std::size_t>(a);
    coverXyz.insert(coverXyz.end(), x, x + 3);
  }
  const PointGrid grid(coverXyz.data(), numCover, LinkReach * rc);
  std::vector<Candidate> candidates;
  std::vector<Index> found(64);
  std::vector<std::pair<double, Index>> scratch;
  for (Index i = 0; i < numCover; ++i)
  {
    bool truncated = false;
    const int m = grid.FindWithinRadius(
      i, LinkReach * rc, static_cast<int>(found.size()), found.data(), &truncated, scratch);
    for (int k = 0; k < m; ++k)
    {
      const Index j = found[k];
      double along, across;
      this->SplitAlong(coverIds[i], coverIds[j], along, across);
      along = std::abs(along);
      const double l = std::hypot(along, across);
      if (l > 0.0 &&
        (along >= cosAlong * l ||
          (l <= BandReach * rc && along >= 0.5 * rc && across <= CoverWidth * rc)))
      {
        candidates.push_back({ l, std::min(i, j), std::max(i, j) });
      }
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& p, const Candidate& q) {
    return p.Length != q.Length ? p.Length < q.Length : (p.A != q.A ? p.A < q.A : p.B < q.B);
  });
  // side[2 i + s]: the cover point linked on side s (0 ahead, 1 behind) of i, -1 if free.
  std::vector<Index> side(2 * static_cast<std::size_t>(numCover), -1);
  auto sideOf = [&](Index i, Index j) {
    double along, across;
    this->SplitAlong(coverIds[i], coverIds[j], along, across);
    return along >= 0.0 ? 0 : 1;
  };
  for (const auto& c : candidates)
  {
    const int sa = sideOf(c.A, c.B), sb = sideOf(c.B, c.A);
    if (side[2 * c.A + sa] >= 0 || side[2 * c.B + sb] >= 0) // taken (or this pair again)
    {
      continue;
    }
    side[2 * c.A + sa] = c.B;
    side[2 * c.B + sb] = c.A;
    const Index a = coverIds[c.A], b = coverIds[c.B];
    edges.emplace_back(a, b);
    adj[a].push_back(b);
    adj[b].push_back(a);
  }
}
} // namespace solt
