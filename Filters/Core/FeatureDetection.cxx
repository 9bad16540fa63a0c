// SPDX-License-Identifier: BSD-3-Clause
#include "FeatureDetection.h"
#include "PointGrid.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace solt
{
namespace
{
constexpr double RadToDeg = 57.29577951308232;
// Plane-pair chaining: the cover's slab, in mean spacings along the crease and in cover
// radii across it (measured on the blade scan: a radius of 1 spacing left 2,037
// polylines, 2 spacings 355; a slab 2 radii wide 4-6).
constexpr double CoverRadius = 2.0;
constexpr double CoverWidth = 2.0;
// Links of the plane-pair chains reach 5 cover radii along the crease direction (3 across
// the band): a stretch of a crease the scores miss (the blade: 0.4 long, 7 spacings, at
// one place) does not break its polyline.
constexpr double LinkReach = 5.0;
constexpr double BandReach = 3.0;

double AngleDeg(const float* a, const float* b)
{
  const double d = static_cast<double>(a[0]) * b[0] + static_cast<double>(a[1]) * b[1] +
    static_cast<double>(a[2]) * b[2];
  return std::acos(std::max(-1.0, std::min(1.0, d))) * RadToDeg;
}

bool HasNormal(const float* n)
{
  return n[0] != 0.0f || n[1] != 0.0f || n[2] != 0.0f;
}
} // namespace

//------------------------------------------------------------------------------
FeatureDetection::FeatureDetection(const double* points, Index n, const Index* triangles,
  std::int64_t numTriangles, const std::uint8_t* multiplicity, int minMultiplicity)
  : Points(points)
  , N(n)
  , Triangles(triangles)
  , NumTriangles(numTriangles)
  , Rows(n, triangles, numTriangles)
  , TriangleNormals(3 * static_cast<std::size_t>(numTriangles), 0.0f)
  , Agreed(static_cast<std::size_t>(numTriangles), 1)
  , Scores(n, 0.0f)
  , IsFeature(n, 0)
{
  for (std::int64_t t = 0; t < numTriangles; ++t)
  {
    const double* a = points + 3 * static_cast<std::size_t>(triangles[3 * t]);
    const double* b = points + 3 * static_cast<std::size_t>(triangles[3 * t + 1]);
    const double* c = points + 3 * static_cast<std::size_t>(triangles[3 * t + 2]);
    double u[3], v[3], w[3];
    for (int k = 0; k < 3; ++k)
    {
      u[k] = b[k] - a[k];
      v[k] = c[k] - a[k];
      w[k] = c[k] - b[k];
    }
    const double nx = u[1] * v[2] - u[2] * v[1];
    const double ny = u[2] * v[0] - u[0] * v[2];
    const double nz = u[0] * v[1] - u[1] * v[0];
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    const double longest = std::max({ u[0] * u[0] + u[1] * u[1] + u[2] * u[2],
      v[0] * v[0] + v[1] * v[1] + v[2] * v[2], w[0] * w[0] + w[1] * w[1] + w[2] * w[2] });
    // len = 2 area: quality 2 area / longest^2 (0.87 equilateral, 0.5 right isosceles).
    this->Agreed[t] = !multiplicity || multiplicity[t] >= minMultiplicity;
    if (len > 0.0 && std::isfinite(len) && len >= SliverQuality * longest)
    {
      float* out = &this->TriangleNormals[3 * t];
      out[0] = static_cast<float>(nx / len);
      out[1] = static_cast<float>(ny / len);
      out[2] = static_cast<float>(nz / len);
    }
  }
}

//------------------------------------------------------------------------------
void FeatureDetection::UsableNormals(Index p, std::vector<const float*>& out) const
{
  out.clear();
  const std::int64_t b = this->Rows.Offsets[p], e = this->Rows.Offsets[p + 1];
  // The agreed triangles; all of them when fewer than two are agreed (a point whose
  // neighbours' fans disagree everywhere, e.g. an isolated crease sample).
  for (int pass = 0; pass < 2 && out.size() < 2; ++pass)
  {
    out.clear();
    for (std::int64_t i = b; i < e; ++i)
    {
      const std::int64_t t = this->Rows.Incident[i];
      const float* n = &this->TriangleNormals[3 * t];
      if (HasNormal(n) && (pass == 1 || this->Agreed[t]))
      {
        out.push_back(n);
      }
    }
  }
}

//------------------------------------------------------------------------------
void FeatureDetection::ComputeScores(Index begin, Index end)
{
  std::vector<const float*> normals;
  for (Index p = begin; p < end; ++p)
  {
    this->UsableNormals(p, normals);
    double best = 0.0;
    for (std::size_t i = 0; i < normals.size(); ++i)
    {
      for (std::size_t j = i + 1; j < normals.size(); ++j)
      {
        best = std::max(best, AngleDeg(normals[i], normals[j]));
      }
    }
    this->Scores[p] = static_cast<float>(best);
  }
}

//------------------------------------------------------------------------------
double FeatureDetection::Sub(Index a, Index b, double* v) const
{
  const double* xa = this->Points + 3 * static_cast<std::size_t>(a);
  const double* xb = this->Points + 3 * static_cast<std::size_t>(b);
  double l2 = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    v[k] = xa[k] - xb[k];
    l2 += v[k] * v[k];
  }
  return std::sqrt(l2);
}

//------------------------------------------------------------------------------
void FeatureDetection::SetPlanePairScores(std::vector<float> scores, std::vector<float> directions,
  std::vector<float> leads, std::vector<Index> neighbours, int k, double spacing)
{
  if (scores.size() == static_cast<std::size_t>(this->N) &&
    directions.size() == 3 * static_cast<std::size_t>(this->N) &&
    leads.size() == static_cast<std::size_t>(this->N) &&
    neighbours.size() == static_cast<std::size_t>(this->N) * k)
  {
    this->Scores = std::move(scores);
    this->CreaseDirections = std::move(directions);
    this->PairNeighbours = std::move(neighbours);
    this->PairLeads = std::move(leads);
    this->PairK = k;
    this->PairSpacing = spacing;
  }
}

//------------------------------------------------------------------------------
FeatureDetection::Index FeatureDetection::Classify(double angle)
{
  Index count = 0;
  for (Index p = 0; p < this->N; ++p)
  {
    this->IsFeature[p] = this->Scores[p] >= angle ? 1 : 0;
    count += this->IsFeature[p];
  }
  return count;
}

//------------------------------------------------------------------------------
std::int64_t FeatureDetection::TriangleOfEdge(Index a, Index b) const
{
  for (std::int64_t i = this->Rows.Offsets[a]; i < this->Rows.Offsets[a + 1]; ++i)
  {
    const Index* t = this->Triangles + 3 * this->Rows.Incident[i];
    if (t[0] == b || t[1] == b || t[2] == b)
    {
      return this->Rows.Incident[i];
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
void FeatureDetection::LinkAlongCreases(
  int minComponent, std::vector<std::pair<Index, Index>>& edges, std::vector<std::vector<Index>>& adj)
{
  const double cosAlong = std::cos(30.0 / RadToDeg);
  const double rc = CoverRadius * this->PairSpacing;
  auto x = [this](Index i) { return this->Points + 3 * static_cast<std::size_t>(i); };
  auto direction = [this](Index i) { return &this->CreaseDirections[3 * static_cast<std::size_t>(i)]; };
  // v = x(b) - x(a) split along the crease direction d and across it.
  auto split = [this](Index a, Index b, const float* d, double& along, double& across) {
    double v[3];
    this->Sub(b, a, v);
    along = v[0] * d[0] + v[1] * d[1] + v[2] * d[2];
    across = std::sqrt(std::max(0.0, v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - along * along));
  };

  // 1. Components: each feature point linked to its nearest feature neighbours ahead and
  // behind along its crease direction (within 30 degrees of it); components of fewer
  // than minComponent points stop being features.
  {
    std::vector<Index> parent(this->N);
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
        split(a, b, direction(a), along, across);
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
    std::vector<Index> size(this->N, 0);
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

  // 2. The polylines run through a cover of the feature points: in order of lead (the
  // points nearest the crease's apex first; ties by id), a point joins unless a cover
  // point's slab (less than rc along its crease direction, 2 rc across) holds it, so a
  // crease flagged as a band a few spacings wide gives one chain near its apex.
  std::vector<Index> order;
  for (Index a = 0; a < this->N; ++a)
  {
    if (this->IsFeature[a])
    {
      order.push_back(a);
    }
  }
  std::sort(order.begin(), order.end(), [this](Index a, Index b) {
    return this->PairLeads[a] != this->PairLeads[b] ? this->PairLeads[a] < this->PairLeads[b] : a < b;
  });
  std::vector<std::uint8_t> isCover(this->N, 0);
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
        split(b, a, direction(b), along, across);
        covered = std::abs(along) < rc && across < CoverWidth * rc;
      }
    }
    isCover[a] = !covered;
  }
  std::vector<Index> coverIds;
  std::vector<double> coverXyz;
  for (Index a = 0; a < this->N; ++a)
  {
    if (isCover[a])
    {
      coverIds.push_back(a);
      coverXyz.insert(coverXyz.end(), x(a), x(a) + 3);
    }
  }
  if (coverIds.size() < 2)
  {
    return;
  }

  // 3. Chains through the cover: candidate links (i, j) within 5 rc running within 30
  // degrees of i's crease direction, or within 3 rc at least rc / 2 along it and at most
  // 2 rc across (the band's width), accepted shortest first while each end has a free
  // side (ahead or behind along its own direction). Every cover point gets at most one
  // link ahead and one behind: chains, not a mesh.
  const auto numCover = static_cast<Index>(coverIds.size());
  const PointGrid grid(coverXyz.data(), numCover, LinkReach * rc);
  struct Candidate
  {
    double Length;
    Index A, B; // cover indices, A < B
  };
  std::vector<Candidate> candidates;
  std::vector<Index> found(64);
  std::vector<std::pair<double, Index>> scratch;
  for (Index i = 0; i < numCover; ++i)
  {
    bool truncated = false;
    const int m =
      grid.FindWithinRadius(i, LinkReach * rc, static_cast<int>(found.size()), found.data(), &truncated, scratch);
    for (int k = 0; k < m; ++k)
    {
      const Index j = found[k];
      double along, across;
      split(coverIds[i], coverIds[j], direction(coverIds[i]), along, across);
      along = std::abs(along);
      const double l = std::hypot(along, across);
      if (l > 0.0 &&
        (along >= cosAlong * l || (l <= BandReach * rc && along >= 0.5 * rc && across <= CoverWidth * rc)))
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
    split(coverIds[i], coverIds[j], direction(coverIds[i]), along, across);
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

//------------------------------------------------------------------------------
void FeatureDetection::LinkCreaseEdges(double angle, Edges& edges, CreaseGraph& adj) const
{
  // Feature edges (a < b), found from a's incident triangles.
  for (Index a = 0; a < this->N; ++a)
  {
    if (!this->IsFeature[a])
    {
      continue;
    }
    // b -> the normals of the triangles holding (a, b): agreed ones first, others after.
    std::map<Index, std::pair<std::vector<const float*>, std::vector<const float*>>> holders;
    for (std::int64_t i = this->Rows.Offsets[a]; i < this->Rows.Offsets[a + 1]; ++i)
    {
      const std::int64_t t = this->Rows.Incident[i];
      const float* nt = &this->TriangleNormals[3 * t];
      for (int k = 0; k < 3; ++k)
      {
        const Index b = this->Triangles[3 * t + k];
        if (b > a && this->IsFeature[b])
        {
          auto& lists = holders[b];
          if (HasNormal(nt))
          {
            (this->Agreed[t] ? lists.first : lists.second).push_back(nt);
          }
        }
      }
    }
    for (auto& h : holders)
    {
      std::vector<const float*>& list = h.second.first;
      if (list.size() < 2)
      {
        list.insert(list.end(), h.second.second.begin(), h.second.second.end());
      }
      double best = 0.0;
      for (std::size_t i = 0; i < list.size(); ++i)
      {
        for (std::size_t j = i + 1; j < list.size(); ++j)
        {
          best = std::max(best, AngleDeg(list[i], list[j]));
        }
      }
      if (best >= angle)
      {
        edges.emplace_back(a, h.first);
        adj[a].push_back(h.first);
        adj[h.first].push_back(a);
      }
    }
  }
}
} // namespace solt
