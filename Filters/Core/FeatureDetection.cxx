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
void FeatureDetection::ChainPolylines(double angle, int minComponent)
{
  this->Polylines.clear();
  this->TracedGaps = 0;
  // Feature edges (a < b), found from a's incident triangles.
  std::vector<std::vector<Index>> adj(this->N);
  std::vector<std::pair<Index, Index>> edges;
  if (!this->PairNeighbours.empty())
  {
    this->LinkAlongCreases(minComponent, edges, adj);
    minComponent = 1; // done on all the feature points, not only the chained ones
  }
  for (Index a = 0; a < this->N && this->PairNeighbours.empty(); ++a)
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
  for (auto& list : adj)
  {
    std::sort(list.begin(), list.end());
  }
  // Shortcuts: (a, b) with a path a-c-b nearly straight at c.
  auto sub = [this](Index a, Index b, double* v) { return this->Sub(a, b, v); };
  // Cosine of the angle a-c-b at c, in [-1, 1]; 1 when c coincides with a or b.
  auto cosAt = [&sub](Index c, Index a, Index b) {
    double u[3], v[3];
    const double lu = sub(a, c, u), lv = sub(b, c, v);
    return lu > 0.0 && lv > 0.0
      ? std::max(-1.0, std::min(1.0, (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (lu * lv)))
      : 1.0;
  };
  std::vector<std::pair<Index, Index>> dropped;
  const double cosStraight = std::cos(150.0 / RadToDeg);
  for (const auto& e : edges)
  {
    const Index a = e.first, b = e.second;
    bool shortcut = false;
    for (const Index c : adj[a])
    {
      if (c == b || !std::binary_search(adj[b].begin(), adj[b].end(), c))
      {
        continue;
      }
      if (cosAt(c, a, b) < cosStraight)
      {
        shortcut = true;
        break;
      }
    }
    if (shortcut)
    {
      dropped.push_back(e);
    }
  }
  for (const auto& e : dropped)
  {
    auto& la = adj[e.first];
    la.erase(std::lower_bound(la.begin(), la.end(), e.second));
    auto& lb = adj[e.second];
    lb.erase(std::lower_bound(lb.begin(), lb.end(), e.first));
  }

  // Detours: three feature points joined pairwise (a triangle of the crease graph) are a
  // crease a-b and a point c next to it that the score flagged, or two creases and a
  // chord across their corner. The edges that do not continue a crease go (below).
  // Fandisk: these made the small polylines beside its corners.
  {
    auto angleAt = [&](Index c, Index a, Index b) { return std::acos(cosAt(c, a, b)); };
    const double straight = 150.0 / RadToDeg;
    std::vector<std::pair<Index, Index>> detour;
    for (Index a = 0; a < this->N; ++a)
    {
      for (const Index b : adj[a])
      {
        if (b <= a)
        {
          continue;
        }
        for (const Index c : adj[b])
        {
          if (c <= b || !std::binary_search(adj[a].begin(), adj[a].end(), c))
          {
            continue;
          }
          // An edge of a crease goes on straight at one of its ends (another edge there
          // within 30 degrees of straight); the edges of a detour, or a chord across a
          // corner, do not. Unsupported edges go; when none is supported, the two edges
          // of the vertex with the largest angle.
          const Index tri[3] = { a, b, c };
          bool support[3];
          int supported = 0;
          for (int k = 0; k < 3; ++k)
          {
            const Index u = tri[k], v = tri[(k + 1) % 3];
            support[k] = false;
            for (int side = 0; side < 2 && !support[k]; ++side)
            {
              const Index from = side ? v : u, to = side ? u : v;
              for (const Index w : adj[from])
              {
                if (w != to && angleAt(from, to, w) > straight)
                {
                  support[k] = true;
                  break;
                }
              }
            }
            supported += support[k];
          }
          if (supported > 0)
          {
            for (int k = 0; k < 3; ++k)
            {
              if (!support[k])
              {
                const Index u = tri[k], v = tri[(k + 1) % 3];
                detour.emplace_back(std::min(u, v), std::max(u, v));
              }
            }
            continue;
          }
          const double ta = angleAt(a, b, c), tb = angleAt(b, a, c), tc = angleAt(c, a, b);
          const Index v = (ta >= tb && ta >= tc) ? a : (tb >= tc ? b : c);
          const Index p = v == a ? b : a, q = v == c ? b : c;
          detour.emplace_back(std::min(v, p), std::max(v, p));
          detour.emplace_back(std::min(v, q), std::max(v, q));
        }
      }
    }
    for (const auto& e : detour)
    {
      auto& la = adj[e.first];
      auto ia = std::lower_bound(la.begin(), la.end(), e.second);
      if (ia != la.end() && *ia == e.second)
      {
        la.erase(ia);
        auto& lb = adj[e.second];
        lb.erase(std::lower_bound(lb.begin(), lb.end(), e.first));
      }
    }
  }

  // Spurs: a chain of at most two edges from a junction (degree >= 3) to an end
  // (degree 1) is a detour to a point next to the crease, not a crease: removed (twice,
  // so a junction left with two branches becomes a chain point).
  for (int round = 0; round < 2; ++round)
  {
    for (Index e0 = 0; e0 < this->N; ++e0)
    {
      if (adj[e0].size() != 1)
      {
        continue;
      }
      std::vector<Index> path{ e0 };
      Index prev = e0, cur = adj[e0][0];
      while (adj[cur].size() == 2 && path.size() < 3)
      {
        path.push_back(cur);
        const Index nxt = adj[cur][0] == prev ? adj[cur][1] : adj[cur][0];
        prev = cur;
        cur = nxt;
      }
      if (adj[cur].size() >= 3 && path.size() <= 1)
      {
        path.push_back(cur);
        for (std::size_t k = 0; k + 1 < path.size(); ++k)
        {
          auto& la = adj[path[k]];
          la.erase(std::find(la.begin(), la.end(), path[k + 1]));
          auto& lb = adj[path[k + 1]];
          lb.erase(std::find(lb.begin(), lb.end(), path[k]));
        }
      }
    }
  }

  // Small components of the crease graph (fewer than minComponent points, e.g. noise on
  // a scan or a coarse smooth surface) are not creases: their points stop being features.
  if (minComponent > 1)
  {
    std::vector<std::int32_t> comp(this->N, -1);
    std::vector<Index> stack, members;
    for (Index s0 = 0; s0 < this->N; ++s0)
    {
      if (!this->IsFeature[s0] || comp[s0] >= 0)
      {
        continue;
      }
      members.clear();
      stack.assign(1, s0);
      comp[s0] = s0;
      while (!stack.empty())
      {
        const Index v = stack.back();
        stack.pop_back();
        members.push_back(v);
        for (const Index w : adj[v])
        {
          if (comp[w] < 0)
          {
            comp[w] = s0;
            stack.push_back(w);
          }
        }
      }
      if (static_cast<int>(members.size()) < minComponent)
      {
        for (const Index v : members)
        {
          this->IsFeature[v] = 0;
          adj[v].clear();
        }
      }
    }
  }

  // Gaps (after the small components are gone, so noise clusters are not joined into
  // creases): a crease whose samples have no usable fan (slivers only: score 0) breaks
  // its polyline. From each dangling end, trace on along the end's direction through soup
  // neighbours (each step within 15 degrees of the direction so far, at most 3 times the
  // end's edge length, at most 5 steps); when the trace reaches a point of another
  // polyline, the traced points become feature points and the gap is closed. A trace that
  // reaches nothing is dropped (a crease that really ends there). Fandisk: 5 gaps closed,
  // of 1 to 4 missed points; the one false trace of 8 steps allowed (across a face to
  // another crease) is ruled out by the 5-step bound. Gating the traced points by their
  // score failed: a crease point next to slivers can score 2.6 degrees.
  {
    const double cosTrace = std::cos(15.0 / RadToDeg);
    std::vector<Index> ends;
    for (Index e0 = 0; e0 < this->N; ++e0)
    {
      if (adj[e0].size() == 1)
      {
        ends.push_back(e0);
      }
    }
    // Direction of the end e0 (unit, from its neighbour) and its edge length.
    auto direction = [&](Index e0, double* t) {
      const double l0 = sub(e0, adj[e0][0], t);
      for (int k = 0; l0 > 0.0 && k < 3; ++k)
      {
        t[k] /= l0;
      }
      return l0;
    };
    // The soup neighbour of cur best aligned with t (within 15 degrees, at most 3 l0
    // away), not in path nor `from`; -1 if none.
    auto step = [&](Index cur, const double* t, double l0, const std::vector<Index>& path, Index from) {
      Index best = -1;
      double bestCos = cosTrace;
      for (std::int64_t i = this->Rows.Offsets[cur]; i < this->Rows.Offsets[cur + 1]; ++i)
      {
        const Index* tri = this->Triangles + 3 * this->Rows.Incident[i];
        for (int k = 0; k < 3; ++k)
        {
          const Index c = tri[k];
          if (c == cur || c == from || std::find(path.begin(), path.end(), c) != path.end())
          {
            continue;
          }
          double v[3];
          const double l = sub(c, cur, v);
          if (!(l > 0.0) || l > 3.0 * l0)
          {
            continue;
          }
          const double cs = (v[0] * t[0] + v[1] * t[1] + v[2] * t[2]) / l;
          if (cs > bestCos || (cs == bestCos && best >= 0 && c < best))
          {
            bestCos = cs;
            best = c;
          }
        }
      }
      return best;
    };
    auto link = [&](Index a, Index b) {
      adj[a].insert(std::lower_bound(adj[a].begin(), adj[a].end(), b), b);
      adj[b].insert(std::lower_bound(adj[b].begin(), adj[b].end(), a), a);
    };
    // A missed corner: two or more dangling ends whose first step is the same unflagged
    // point meet there.
    std::map<Index, std::vector<Index>> firstSteps;
    for (const Index e0 : ends)
    {
      double t[3];
      const double l0 = direction(e0, t);
      const Index c = l0 > 0.0 ? step(e0, t, l0, { e0 }, adj[e0][0]) : -1;
      if (c >= 0 && adj[c].empty())
      {
        firstSteps[c].push_back(e0);
      }
    }
    for (const auto& corner : firstSteps)
    {
      if (corner.second.size() >= 2)
      {
        for (const Index e0 : corner.second)
        {
          link(e0, corner.first);
        }
        this->IsFeature[corner.first] = 1;
        ++this->TracedGaps;
      }
    }
    for (const Index e0 : ends)
    {
      if (adj[e0].size() != 1)
      {
        continue; // closed by an earlier trace or a corner
      }
      double t[3];
      const double l0 = direction(e0, t);
      if (!(l0 > 0.0))
      {
        continue;
      }
      const Index from = adj[e0][0];
      std::vector<Index> path{ e0 };
      bool joined = false;
      for (int k = 0; k < 5 && !joined; ++k)
      {
        const Index cur = path.back();
        const Index best = step(cur, t, l0, path, from);
        if (best < 0)
        {
          break;
        }
        double v[3];
        const double l = sub(best, cur, v);
        for (int c = 0; c < 3; ++c)
        {
          t[c] = v[c] / l;
        }
        path.push_back(best);
        joined = !adj[best].empty();
      }
      if (joined)
      {
        for (std::size_t k = 0; k + 1 < path.size(); ++k)
        {
          link(path[k], path[k + 1]);
          this->IsFeature[path[k + 1]] = 1;
        }
        ++this->TracedGaps;
      }
    }
  }

  // Corners of plane-pair chains: a chain point whose two links turn by more than 45
  // degrees between crease directions more than 45 degrees apart (both: a zigzag across a
  // band turns without changing direction) ends the polylines there.
  std::vector<std::uint8_t> corner(this->N, 0);
  if (!this->PairNeighbours.empty())
  {
    const double cos45 = std::cos(45.0 / RadToDeg);
    for (Index c = 0; c < this->N; ++c)
    {
      if (adj[c].size() != 2)
      {
        continue;
      }
      const Index a = adj[c][0], b = adj[c][1];
      double u[3], v[3];
      const double lu = sub(c, a, u), lv = sub(b, c, v);
      const float* da = &this->CreaseDirections[3 * static_cast<std::size_t>(a)];
      const float* db = &this->CreaseDirections[3 * static_cast<std::size_t>(b)];
      const double turn = lu > 0.0 && lv > 0.0 ? (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (lu * lv) : 1.0;
      const double along = std::abs(static_cast<double>(da[0]) * db[0] +
        static_cast<double>(da[1]) * db[1] + static_cast<double>(da[2]) * db[2]);
      corner[c] = turn < cos45 && along < cos45;
    }
  }

  // Chains between points of degree != 2 (and corners), then the remaining loops.
  std::map<std::pair<Index, Index>, bool> used;
  auto key = [](Index a, Index b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  auto walk = [&](Index start, Index next) {
    std::vector<Index> line{ start };
    Index prev = start, cur = next;
    used[key(prev, cur)] = true;
    line.push_back(cur);
    while (adj[cur].size() == 2 && !corner[cur] && cur != start)
    {
      const Index nxt = adj[cur][0] == prev ? adj[cur][1] : adj[cur][0];
      if (used[key(cur, nxt)])
      {
        break;
      }
      used[key(cur, nxt)] = true;
      prev = cur;
      cur = nxt;
      line.push_back(cur);
    }
    this->Polylines.push_back(std::move(line));
  };
  for (Index a = 0; a < this->N; ++a)
  {
    if (!adj[a].empty() && (adj[a].size() != 2 || corner[a]))
    {
      for (const Index b : adj[a])
      {
        if (!used[key(a, b)])
        {
          walk(a, b);
        }
      }
    }
  }
  for (Index a = 0; a < this->N; ++a)
  {
    if (adj[a].size() == 2 && !used[key(a, adj[a][0])])
    {
      walk(a, adj[a][0]);
    }
  }
}
} // namespace solt
