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
