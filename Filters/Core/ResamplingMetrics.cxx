// SPDX-License-Identifier: BSD-3-Clause
#include "ResamplingMetrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace solt
{
namespace
{
double Percentile(LargeVector<double> v, double q)
{
  if (v.empty())
  {
    return 0.0;
  }
  // Nearest rank: the smallest value with at least q of the data at or below it.
  const std::size_t rank = static_cast<std::size_t>(std::ceil(q * v.size()));
  const std::size_t k = std::min(v.size() - 1, rank > 0 ? rank - 1 : 0);
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// Exact sums (ExactSum.h): the same bits in any order and on any split over ranks.
double Mean(const LargeVector<double>& v)
{
  ExactSum s;
  for (double x : v)
  {
    s.Add(x);
  }
  return v.empty() ? 0.0 : s.Value() / static_cast<double>(v.size());
}

double MeanSquare(const LargeVector<double>& v)
{
  ExactSum s;
  for (double x : v)
  {
    s.Add(x * x);
  }
  return v.empty() ? 0.0 : s.Value() / static_cast<double>(v.size());
}

// The smallest angle of triangle (a, b, c) in degrees: the one opposite the shortest edge,
// by atan2 of the cross and dot products of the two edges around it (accurate for slivers).
double SmallestAngle(const double* a, const double* b, const double* c)
{
  const double* corner[3] = { a, b, c };
  double len2[3]; // squared length of the edge opposite corner k
  for (int k = 0; k < 3; ++k)
  {
    const double* p = corner[(k + 1) % 3];
    const double* q = corner[(k + 2) % 3];
    len2[k] = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
      (p[2] - q[2]) * (p[2] - q[2]);
  }
  const int k = static_cast<int>(std::min_element(len2, len2 + 3) - len2);
  const double* o = corner[k];
  const double* p = corner[(k + 1) % 3];
  const double* q = corner[(k + 2) % 3];
  const double u[3] = { p[0] - o[0], p[1] - o[1], p[2] - o[2] };
  const double v[3] = { q[0] - o[0], q[1] - o[1], q[2] - o[2] };
  const double cross[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  const double sine = std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
  const double cosine = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  return sine > 0.0 ? std::atan2(sine, cosine) * 180.0 / 3.14159265358979323846 : 0.0;
}

double TriangleArea(const double* a, const double* b, const double* c)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2],
               z = u[0] * v[1] - u[1] * v[0];
  return 0.5 * std::sqrt(x * x + y * y + z * z);
}

double Max(const LargeVector<double>& v)
{
  double m = 0.0;
  for (double x : v)
  {
    m = std::max(m, x);
  }
  return m;
}
} // namespace

//------------------------------------------------------------------------------
ResamplingMetrics::ResamplingMetrics(const double* refPoints, Index nRef,
  const Index* refTriangles, std::int64_t nRefTriangles, const double* resPoints, Index nRes,
  std::int64_t coverageSamples, std::uint64_t seed)
  : RefPoints(refPoints)
  , NRef(nRef)
  , RefTriangles(refTriangles)
  , NTriangles(nRefTriangles)
  , ResPoints(resPoints)
  , NRes(nRes)
  , NSamples(nRefTriangles > 0 ? std::max<std::int64_t>(coverageSamples, 1) : nRef)
  , Seed(seed)
{
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k)
  {
    lo[k] = std::numeric_limits<double>::infinity();
    hi[k] = -lo[k];
  }
  for (Index i = 0; i < nRef; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], refPoints[3 * static_cast<std::size_t>(i) + k]);
      hi[k] = std::max(hi[k], refPoints[3 * static_cast<std::size_t>(i) + k]);
    }
  }
  this->Diagonal = nRef > 0 ? std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) +
                                (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]))
                            : 0.0;
  this->RefGrid.reset(new PointGrid(refPoints, nRef));
  this->ResGrid.reset(new PointGrid(resPoints, nRes));
  if (nRefTriangles > 0)
  {
    this->Surface.reset(new TriangleGrid(refPoints, refTriangles, nRefTriangles));
    this->Sampler.reset(new SurfaceSampler(refPoints, refTriangles, nRefTriangles));
    this->Area = this->Sampler->GetArea();
    if (this->Sampler->GetNumberOfUsableTriangles() == 0)
    {
      this->NSamples = nRef; // only degenerate triangles: sample the reference points
    }
  }
  this->ResToRef.resize(nRes);
  this->NNRes.resize(nRes);
  this->P2S.resize(nRefTriangles > 0 ? nRes : 0);
  this->RefToRes.resize(nRef);
  this->SampleToRes.resize(static_cast<std::size_t>(this->NSamples));
}

ResamplingMetrics::~ResamplingMetrics() = default;

//------------------------------------------------------------------------------
void ResamplingMetrics::ResultDistances(Index begin, Index end)
{
  for (Index i = begin; i < end; ++i)
  {
    const double* x = this->ResPoints + 3 * static_cast<std::size_t>(i);
    Index id;
    double d2 = 0.0;
    this->ResToRef[i] = this->RefGrid->FindKNearest(x, -1, 1, &id, &d2) ? std::sqrt(d2) : 0.0;
    this->NNRes[i] = this->ResGrid->FindKNearest(i, 1, &id, &d2) ? std::sqrt(d2) : 0.0;
    if (this->Surface)
    {
      this->P2S[i] = std::sqrt(this->Surface->Closest(x));
    }
  }
}

void ResamplingMetrics::ReferenceDistances(Index begin, Index end)
{
  for (Index i = begin; i < end; ++i)
  {
    Index id;
    double d2 = 0.0;
    this->RefToRes[i] =
      this->ResGrid->FindKNearest(this->RefPoints + 3 * static_cast<std::size_t>(i), -1, 1, &id, &d2)
      ? std::sqrt(d2)
      : 0.0;
  }
}

void ResamplingMetrics::CoverageSample(std::int64_t i, double* x) const
{
  if (!this->Sampler || this->Sampler->GetNumberOfUsableTriangles() == 0)
  {
    for (int k = 0; k < 3; ++k)
    {
      x[k] = this->RefPoints[3 * static_cast<std::size_t>(i) + k];
    }
    return;
  }
  std::int64_t t;
  double bary[3];
  this->Sampler->Sample(this->Seed, i, &t, bary, x);
}

void ResamplingMetrics::CoverageDistances(std::int64_t begin, std::int64_t end)
{
  for (std::int64_t i = begin; i < end; ++i)
  {
    double x[3];
    this->CoverageSample(i, x);
    Index id;
    double d2 = 0.0;
    this->SampleToRes[i] = this->ResGrid->FindKNearest(x, -1, 1, &id, &d2) ? std::sqrt(d2) : 0.0;
  }
}

//------------------------------------------------------------------------------
bool ResamplingMetrics::Compute(const Execution& execution, const double progress[4])
{
  return execution.BatchedFor(this->NRes, progress[0], progress[1],
           [this](std::int64_t b, std::int64_t e) {
             this->ResultDistances(static_cast<Index>(b), static_cast<Index>(e));
           }) &&
    execution.BatchedFor(this->NRef, progress[1], progress[2],
      [this](std::int64_t b, std::int64_t e) {
        this->ReferenceDistances(static_cast<Index>(b), static_cast<Index>(e));
      }) &&
    execution.BatchedFor(this->NSamples, progress[2], progress[3],
      [this](std::int64_t b, std::int64_t e) { this->CoverageDistances(b, e); });
}

//------------------------------------------------------------------------------
DistanceHistogram ResamplingMetrics::GetNearestNeighborHistogram(int bins) const
{
  double top = 0.0;
  for (double d : this->NNRes)
  {
    top = std::max(top, d);
  }
  DistanceHistogram h;
  h.Width = top > 0.0 ? top / bins : 1.0;
  h.Counts.assign(static_cast<std::size_t>(bins), 0.0);
  for (double d : this->NNRes)
  {
    // Compared in double before the int conversion; an infinite distance (points beyond
    // the double range apart) makes top and the width infinite, and inf / inf (NaN) is
    // also the last bin.
    const double u = d / h.Width;
    h.Counts[u < bins - 1 ? static_cast<int>(u) : bins - 1] += 1.0;
  }
  return h;
}

//------------------------------------------------------------------------------
ResamplingMetricsValues ResamplingMetrics::Finish() const
{
  ResamplingMetricsValues m;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.Diagonal = this->Diagonal;
  m.ChamferDistance = 0.5 * (Mean(this->ResToRef) + Mean(this->RefToRes));
  const double D2 = this->Diagonal > 0.0 ? this->Diagonal * this->Diagonal : 1.0;
  m.ChamferSquaredPaper = 100.0 * (MeanSquare(this->ResToRef) + MeanSquare(this->RefToRes)) / D2;
  m.HausdorffDistance = std::max(Max(this->ResToRef), Max(this->RefToRes));
  m.Hausdorff99Distance =
    std::max(Percentile(this->ResToRef, 0.99), Percentile(this->RefToRes, 0.99));
  m.PointToSurfaceMean = this->Surface ? Mean(this->P2S) : nan;
  m.PointToSurfaceMax = this->Surface ? Max(this->P2S) : nan;
  m.Coverage = Max(this->SampleToRes);
  m.SurfaceChamferDistance = this->Surface ? 0.5 * (m.PointToSurfaceMean + Mean(this->SampleToRes)) : nan;
  m.MeanNearestNeighbor = Mean(this->NNRes);
  ExactSum var;
  double mn = std::numeric_limits<double>::infinity();
  for (double d : this->NNRes)
  {
    var.Add((d - m.MeanNearestNeighbor) * (d - m.MeanNearestNeighbor));
    mn = std::min(mn, d);
  }
  m.StdNearestNeighbor = this->NRes > 0 ? std::sqrt(var.Value() / this->NRes) : 0.0;
  m.MinNearestNeighbor = this->NRes > 0 ? mn : 0.0;
  m.Uniformity = m.MeanNearestNeighbor > 0.0
    ? 100.0 * (1.0 - m.StdNearestNeighbor / m.MeanNearestNeighbor)
    : 0.0;
  m.SurfaceArea = this->Surface ? this->Area : nan;
  m.RelativeRadius = (this->Surface && this->Area > 0.0 && this->NRes > 0)
    ? m.MinNearestNeighbor / std::sqrt(2.0 * this->Area / (std::sqrt(3.0) * this->NRes))
    : nan;
  m.CompressionRatio = this->NRes > 0 ? static_cast<double>(this->NRef) / this->NRes : 0.0;
  return m;
}
//------------------------------------------------------------------------------
TriangleQualityParts MeasureTriangleParts(
  const double* points, const std::int32_t* triangles, std::int64_t nTriangles)
{
  TriangleQualityParts q;
  q.Areas.reserve(static_cast<std::size_t>(std::max<std::int64_t>(nTriangles, 0)));
  q.MinimumAngle = std::numeric_limits<double>::infinity();
  for (std::int64_t t = 0; t < nTriangles; ++t)
  {
    const double* x[3];
    for (int k = 0; k < 3; ++k)
    {
      x[k] = points + 3 * static_cast<std::size_t>(triangles[3 * t + k]);
    }
    const double angle = SmallestAngle(x[0], x[1], x[2]);
    const double area = TriangleArea(x[0], x[1], x[2]);
    if (!std::isfinite(angle) || !std::isfinite(area))
    {
      continue;
    }
    q.MinimumAngle = std::min(q.MinimumAngle, angle);
    q.AngleSum.Add(angle);
    q.Above20 += angle > 20.0;
    q.Above30 += angle > 30.0;
    q.AreaSum.Add(area);
    q.Areas.push_back(area);
  }
  q.Triangles = static_cast<std::int64_t>(q.Areas.size());
  return q;
}

//------------------------------------------------------------------------------
TriangleQuality TriangleQualityOf(const TriangleQualityParts& merged, int bins, double binWidth)
{
  TriangleQuality q;
  q.BinWidth = binWidth;
  q.AreaCounts.assign(static_cast<std::size_t>(std::max(bins, 1)), 0.0);
  q.Triangles = merged.Triangles;
  if (q.Triangles == 0)
  {
    return q;
  }
  const double n = static_cast<double>(q.Triangles);
  q.MinimumAngle = merged.MinimumAngle;
  q.MeanMinimumAngle = merged.AngleSum.Value() / n;
  q.Above20Percent = 100.0 * static_cast<double>(merged.Above20) / n;
  q.Above30Percent = 100.0 * static_cast<double>(merged.Above30) / n;
  q.MeanArea = merged.AreaSum.Value() / n;
  return q;
}

//------------------------------------------------------------------------------
void CountRelativeAreas(
  const std::vector<double>& areas, const TriangleQuality& quality, std::vector<double>& counts)
{
  if (!(quality.MeanArea > 0.0) || !(quality.BinWidth > 0.0) || counts.empty())
  {
    return;
  }
  const double last = static_cast<double>(counts.size() - 1);
  for (double area : areas)
  {
    const double u = area / quality.MeanArea / quality.BinWidth; // compared in double
    counts[static_cast<std::size_t>(u < last ? u : last)] += 1.0;
  }
}

//------------------------------------------------------------------------------
TriangleQuality MeasureTriangles(const double* points, const std::int32_t* triangles,
  std::int64_t nTriangles, int bins, double binWidth)
{
  const TriangleQualityParts parts = MeasureTriangleParts(points, triangles, nTriangles);
  TriangleQuality q = TriangleQualityOf(parts, bins, binWidth);
  CountRelativeAreas(parts.Areas, q, q.AreaCounts);
  return q;
}
} // namespace solt
