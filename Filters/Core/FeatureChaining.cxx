// SPDX-License-Identifier: BSD-3-Clause
// FeatureDetection::ChainPolylines: the crease graph of the feature points (from the
// triangle scores or the plane-pair scores), cleaned of shortcuts, detours, spurs and
// small components, its gaps closed, then walked into polylines.
#include "FeatureDetection.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace solt
{
namespace
{
using Index = FeatureDetection::Index;
constexpr double RadToDeg = 57.29577951308232;

/// Spurs: a chain of at most two edges from a junction (degree >= 3) to an end (degree
/// 1) is a detour to a point next to the crease, not a crease: removed (twice, so a
/// junction left with two branches becomes a chain point).
void DropSpurs(LargeVector<std::vector<Index>>& adj)
{
  const auto n = static_cast<Index>(adj.size());
  for (int round = 0; round < 2; ++round)
  {
    for (Index e0 = 0; e0 < n; ++e0)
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
}

/// Adds the edge (a, b) to the sorted neighbour lists.
void Link(LargeVector<std::vector<Index>>& adj, Index a, Index b)
{
  adj[a].insert(std::lower_bound(adj[a].begin(), adj[a].end(), b), b);
  adj[b].insert(std::lower_bound(adj[b].begin(), adj[b].end(), a), a);
}

/// The polylines: chains between points of degree != 2 (and corners), then the
/// remaining loops, each started at its smallest id.
void WalkChains(const LargeVector<std::vector<Index>>& adj,
  const LargeVector<std::uint8_t>& corner, std::vector<std::vector<Index>>& polylines)
{
  const auto n = static_cast<Index>(adj.size());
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
    polylines.push_back(std::move(line));
  };
  for (Index a = 0; a < n; ++a)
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
  for (Index a = 0; a < n; ++a)
  {
    if (adj[a].size() == 2 && !used[key(a, adj[a][0])])
    {
      walk(a, adj[a][0]);
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
void FeatureDetection::ChainPolylines(double angle, int minComponent)
{
  this->Polylines.clear();
  this->TracedGaps = 0;
  CreaseGraph adj(this->N);
  Edges edges;
  if (!this->PairNeighbours.empty())
  {
    this->LinkAlongCreases(minComponent, edges, adj);
    minComponent = 1; // done on all the feature points, not only the chained ones
  }
  else
  {
    this->LinkCreaseEdges(angle, edges, adj);
  }
  for (auto& list : adj)
  {
    std::sort(list.begin(), list.end());
  }
  this->DropShortcuts(edges, adj);
  this->DropDetours(adj);
  DropSpurs(adj);
  if (minComponent > 1)
  {
    this->DropSmallComponents(minComponent, adj);
  }
  this->CloseGaps(adj);
  WalkChains(adj, this->FindChainCorners(adj), this->Polylines);
}

//------------------------------------------------------------------------------
double FeatureDetection::CosAt(Index c, Index a, Index b) const
{
  double u[3], v[3];
  const double lu = this->Sub(a, c, u), lv = this->Sub(b, c, v);
  return lu > 0.0 && lv > 0.0
    ? std::max(-1.0, std::min(1.0, (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (lu * lv)))
    : 1.0;
}

//------------------------------------------------------------------------------
void FeatureDetection::DropShortcuts(const Edges& edges, CreaseGraph& adj) const
{
  // Shortcuts: (a, b) with a path a-c-b nearly straight at c.
  Edges dropped;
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
      if (this->CosAt(c, a, b) < cosStraight)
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
}

//------------------------------------------------------------------------------
void FeatureDetection::DropDetours(CreaseGraph& adj) const
{
  // Detours: three feature points joined pairwise (a triangle of the crease graph) are a
  // crease a-b and a point c next to it that the score flagged, or two creases and a
  // chord across their corner. The edges that do not continue a crease go (FindDetour).
  // Fandisk: these made the small polylines beside its corners.
  Edges detour;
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
        this->FindDetour(adj, a, b, c, detour);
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

//------------------------------------------------------------------------------
void FeatureDetection::FindDetour(
  const CreaseGraph& adj, Index a, Index b, Index c, Edges& detour) const
{
  // An edge of a crease goes on straight at one of its ends (another edge there within 30
  // degrees of straight); the edges of a detour, or a chord across a corner, do not.
  // Unsupported edges go; when none is supported, the two edges of the vertex with the
  // largest angle.
  auto angleAt = [this](Index at, Index from, Index to) {
    return std::acos(this->CosAt(at, from, to));
  };
  const double straight = 150.0 / RadToDeg;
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
    return;
  }
  const double ta = angleAt(a, b, c), tb = angleAt(b, a, c), tc = angleAt(c, a, b);
  const Index v = (ta >= tb && ta >= tc) ? a : (tb >= tc ? b : c);
  const Index p = v == a ? b : a, q = v == c ? b : c;
  detour.emplace_back(std::min(v, p), std::max(v, p));
  detour.emplace_back(std::min(v, q), std::max(v, q));
}

//------------------------------------------------------------------------------
void FeatureDetection::DropSmallComponents(int minComponent, CreaseGraph& adj)
{
  // Small components of the crease graph (fewer than minComponent points, e.g. noise on
  // a scan or a coarse smooth surface) are not creases: their points stop being features.
  LargeVector<std::int32_t> comp(this->N, -1);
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

//------------------------------------------------------------------------------
double FeatureDetection::EndDirection(const CreaseGraph& adj, Index e0, double* t) const
{
  // Direction of the end e0 (unit, from its neighbour) and its edge length.
  const double l0 = this->Sub(e0, adj[e0][0], t);
  for (int k = 0; l0 > 0.0 && k < 3; ++k)
  {
    t[k] /= l0;
  }
  return l0;
}

//------------------------------------------------------------------------------
FeatureDetection::Index FeatureDetection::TraceStep(
  Index cur, const double* t, double l0, const std::vector<Index>& path, Index from) const
{
  // The soup neighbour of cur best aligned with t (within 15 degrees, at most 3 l0 away),
  // not in path nor `from`; -1 if none.
  const double cosTrace = std::cos(15.0 / RadToDeg);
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
      const double l = this->Sub(c, cur, v);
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
}

//------------------------------------------------------------------------------
void FeatureDetection::CloseGaps(CreaseGraph& adj)
{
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
  std::vector<Index> ends;
  for (Index e0 = 0; e0 < this->N; ++e0)
  {
    if (adj[e0].size() == 1)
    {
      ends.push_back(e0);
    }
  }
  // A missed corner: two or more dangling ends whose first step is the same unflagged
  // point meet there.
  std::map<Index, std::vector<Index>> firstSteps;
  for (const Index e0 : ends)
  {
    double t[3];
    const double l0 = this->EndDirection(adj, e0, t);
    const Index c = l0 > 0.0 ? this->TraceStep(e0, t, l0, { e0 }, adj[e0][0]) : -1;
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
        Link(adj, e0, corner.first);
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
    const double l0 = this->EndDirection(adj, e0, t);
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
      const Index best = this->TraceStep(cur, t, l0, path, from);
      if (best < 0)
      {
        break;
      }
      double v[3];
      const double l = this->Sub(best, cur, v);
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
        Link(adj, path[k], path[k + 1]);
        this->IsFeature[path[k + 1]] = 1;
      }
      ++this->TracedGaps;
    }
  }
}

//------------------------------------------------------------------------------
LargeVector<std::uint8_t> FeatureDetection::FindChainCorners(const CreaseGraph& adj) const
{
  // Corners of plane-pair chains: a chain point whose two links turn by more than 45
  // degrees between crease directions more than 45 degrees apart (both: a zigzag across a
  // band turns without changing direction) ends the polylines there.
  LargeVector<std::uint8_t> corner(this->N, 0);
  if (this->PairNeighbours.empty())
  {
    return corner;
  }
  const double cos45 = std::cos(45.0 / RadToDeg);
  for (Index c = 0; c < this->N; ++c)
  {
    if (adj[c].size() != 2)
    {
      continue;
    }
    const Index a = adj[c][0], b = adj[c][1];
    double u[3], v[3];
    const double lu = this->Sub(c, a, u), lv = this->Sub(b, c, v);
    const float* da = &this->CreaseDirections[3 * static_cast<std::size_t>(a)];
    const float* db = &this->CreaseDirections[3 * static_cast<std::size_t>(b)];
    const double turn =
      lu > 0.0 && lv > 0.0 ? (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (lu * lv) : 1.0;
    const double along = std::abs(static_cast<double>(da[0]) * db[0] +
      static_cast<double>(da[1]) * db[1] + static_cast<double>(da[2]) * db[2]);
    corner[c] = turn < cos45 && along < cos45;
  }
  return corner;
}
} // namespace solt
