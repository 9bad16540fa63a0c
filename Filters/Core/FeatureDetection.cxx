// SPDX-License-Identifier: BSD-3-Clause
#include "FeatureDetection.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace solt
{
namespace
{
constexpr double RadToDeg = 57.29577951308232;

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
  , Offsets(static_cast<std::size_t>(n) + 1, 0)
  , TriangleNormals(3 * static_cast<std::size_t>(numTriangles), 0.0f)
  , Agreed(static_cast<std::size_t>(numTriangles), 1)
  , Scores(n, 0.0f)
  , IsFeature(n, 0)
{
  for (std::int64_t t = 0; t < numTriangles; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++this->Offsets[triangles[3 * t + k] + 1];
    }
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
  for (Index p = 0; p < n; ++p)
  {
    this->Offsets[p + 1] += this->Offsets[p];
  }
  this->Incident.resize(static_cast<std::size_t>(this->Offsets[n]));
  std::vector<std::int64_t> fill(this->Offsets.begin(), this->Offsets.end() - 1);
  for (std::int64_t t = 0; t < numTriangles; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Incident[fill[triangles[3 * t + k]]++] = t;
    }
  }
}

//------------------------------------------------------------------------------
void FeatureDetection::UsableNormals(Index p, std::vector<const float*>& out) const
{
  out.clear();
  const std::int64_t b = this->Offsets[p], e = this->Offsets[p + 1];
  // The agreed triangles; all of them when fewer than two are agreed (a point whose
  // neighbours' fans disagree everywhere, e.g. an isolated crease sample).
  for (int pass = 0; pass < 2 && out.size() < 2; ++pass)
  {
    out.clear();
    for (std::int64_t i = b; i < e; ++i)
    {
      const std::int64_t t = this->Incident[i];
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
  for (std::int64_t i = this->Offsets[a]; i < this->Offsets[a + 1]; ++i)
  {
    const Index* t = this->Triangles + 3 * this->Incident[i];
    if (t[0] == b || t[1] == b || t[2] == b)
    {
      return this->Incident[i];
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
void FeatureDetection::ChainPolylines(double angle, int minComponent)
{
  this->Polylines.clear();
  // Feature edges (a < b), found from a's incident triangles.
  std::vector<std::vector<Index>> adj(this->N);
  std::vector<std::pair<Index, Index>> edges;
  for (Index a = 0; a < this->N; ++a)
  {
    if (!this->IsFeature[a])
    {
      continue;
    }
    // b -> the normals of the triangles holding (a, b): agreed ones first, others after.
    std::map<Index, std::pair<std::vector<const float*>, std::vector<const float*>>> holders;
    for (std::int64_t i = this->Offsets[a]; i < this->Offsets[a + 1]; ++i)
    {
      const std::int64_t t = this->Incident[i];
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
  auto x = [this](Index i) { return this->Points + 3 * static_cast<std::size_t>(i); };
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
      double u[3], v[3];
      for (int k = 0; k < 3; ++k)
      {
        u[k] = x(a)[k] - x(c)[k];
        v[k] = x(b)[k] - x(c)[k];
      }
      const double lu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      const double lv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (lu > 0.0 && lv > 0.0 && (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (lu * lv) < cosStraight)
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

  // Chains between points of degree != 2, then the remaining loops.
  std::map<std::pair<Index, Index>, bool> used;
  auto key = [](Index a, Index b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  auto walk = [&](Index start, Index next) {
    std::vector<Index> line{ start };
    Index prev = start, cur = next;
    used[key(prev, cur)] = true;
    line.push_back(cur);
    while (adj[cur].size() == 2 && cur != start)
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
    if (!adj[a].empty() && adj[a].size() != 2)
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
