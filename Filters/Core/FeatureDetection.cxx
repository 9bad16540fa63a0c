// SPDX-License-Identifier: BSD-3-Clause
#include "FeatureDetection.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace solt
{
namespace
{
constexpr double RadToDeg = 57.29577951308232;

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
  , Multiplicity(multiplicity)
  , MinMultiplicity(minMultiplicity)
  , Rows(n, triangles, numTriangles)
  , TriangleNormals(3 * static_cast<std::size_t>(numTriangles), 0.0f)
  , Agreed(static_cast<std::size_t>(numTriangles), 1)
  , Scores(n, 0.0f)
  , IsFeature(n, 0)
{
}

//------------------------------------------------------------------------------
void FeatureDetection::ComputeTriangleNormals(std::int64_t begin, std::int64_t end)
{
  const double* points = this->Points;
  for (std::int64_t t = begin; t < end; ++t)
  {
    const Index* v = this->Triangles + 3 * t;
    const double* a = points + 3 * static_cast<std::size_t>(v[0]);
    const double* b = points + 3 * static_cast<std::size_t>(v[1]);
    const double* c = points + 3 * static_cast<std::size_t>(v[2]);
    double u[3], w[3], e[3];
    for (int k = 0; k < 3; ++k)
    {
      u[k] = b[k] - a[k];
      w[k] = c[k] - a[k];
      e[k] = c[k] - b[k];
    }
    const double nx = u[1] * w[2] - u[2] * w[1];
    const double ny = u[2] * w[0] - u[0] * w[2];
    const double nz = u[0] * w[1] - u[1] * w[0];
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    const double longest = std::max({ u[0] * u[0] + u[1] * u[1] + u[2] * u[2],
      w[0] * w[0] + w[1] * w[1] + w[2] * w[2], e[0] * e[0] + e[1] * e[1] + e[2] * e[2] });
    // len = 2 area: quality 2 area / longest^2 (0.87 equilateral, 0.5 right isosceles).
    this->Agreed[t] = !this->Multiplicity || this->Multiplicity[t] >= this->MinMultiplicity;
    float* out = &this->TriangleNormals[3 * t];
    const bool ok = len > 0.0 && std::isfinite(len) && len >= SliverQuality * longest;
    out[0] = ok ? static_cast<float>(nx / len) : 0.0f;
    out[1] = ok ? static_cast<float>(ny / len) : 0.0f;
    out[2] = ok ? static_cast<float>(nz / len) : 0.0f;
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
double FeatureDetection::LargestAngle(const std::vector<const float*>& normals)
{
  // acos is decreasing: the largest angle is that of the smallest cosine, one acos per
  // list instead of one per pair (the same value).
  if (normals.size() < 2)
  {
    return 0.0;
  }
  double smallest = 2.0;
  for (std::size_t i = 0; i < normals.size(); ++i)
  {
    const float* a = normals[i];
    for (std::size_t j = i + 1; j < normals.size(); ++j)
    {
      const float* b = normals[j];
      const double d = static_cast<double>(a[0]) * b[0] + static_cast<double>(a[1]) * b[1] +
        static_cast<double>(a[2]) * b[2];
      smallest = std::min(smallest, d);
    }
  }
  return std::acos(std::max(-1.0, std::min(1.0, smallest))) * RadToDeg;
}

//------------------------------------------------------------------------------
void FeatureDetection::ComputeScores(Index begin, Index end)
{
  std::vector<const float*> normals;
  for (Index p = begin; p < end; ++p)
  {
    this->UsableNormals(p, normals);
    this->Scores[p] = static_cast<float>(LargestAngle(normals));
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
  std::vector<float> leads, LargeVector<Index> neighbours, int k, double spacing)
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
  // Feature edges (a < b), found from a's incident triangles: (b, triangle) pairs sorted
  // by b (then by triangle, the row's order), one group per soup edge (a, b).
  std::vector<std::pair<Index, std::int64_t>> holders;
  std::vector<const float*> list, others;
  for (Index a = 0; a < this->N; ++a)
  {
    if (!this->IsFeature[a])
    {
      continue;
    }
    holders.clear();
    for (std::int64_t i = this->Rows.Offsets[a]; i < this->Rows.Offsets[a + 1]; ++i)
    {
      const std::int64_t t = this->Rows.Incident[i];
      for (int k = 0; k < 3; ++k)
      {
        const Index b = this->Triangles[3 * t + k];
        if (b > a && this->IsFeature[b])
        {
          holders.emplace_back(b, t);
        }
      }
    }
    std::sort(holders.begin(), holders.end());
    for (std::size_t g = 0; g < holders.size();)
    {
      const Index b = holders[g].first;
      // The normals of the triangles holding (a, b): agreed ones, others when fewer than 2.
      list.clear();
      others.clear();
      for (; g < holders.size() && holders[g].first == b; ++g)
      {
        const std::int64_t t = holders[g].second;
        const float* nt = &this->TriangleNormals[3 * t];
        if (HasNormal(nt))
        {
          (this->Agreed[t] ? list : others).push_back(nt);
        }
      }
      if (list.size() < 2)
      {
        list.insert(list.end(), others.begin(), others.end());
      }
      if (LargestAngle(list) >= angle)
      {
        edges.emplace_back(a, b);
        adj[a].push_back(b);
        adj[b].push_back(a);
      }
    }
  }
}
} // namespace solt
