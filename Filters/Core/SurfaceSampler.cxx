// SPDX-License-Identifier: BSD-3-Clause
#include "SurfaceSampler.h"

#include "CounterRandom.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace solt
{
//------------------------------------------------------------------------------
double SamplingArea(const double* a, const double* b, const double* c)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  const double w2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  // Tiny or huge triangles (edges near 1e-100 or 1e150): the squares under- or overflow,
  // std::hypot does not.
  const double area =
    0.5 * (w2 > 1e-280 && w2 < 1e280 ? std::sqrt(w2) : std::hypot(w[0], w[1], w[2]));
  return std::isfinite(area) && area > 0.0 ? area : 0.0;
}

SurfaceSampler::SurfaceSampler(const double* points, const Index* triangles,
  std::int64_t numTriangles, const double* weights, const Execution* execution)
  : Points(points)
  , Triangles(triangles)
  , NumTriangles(numTriangles)
  , CDF(static_cast<std::size_t>(numTriangles))
{
  const Execution sequential;
  const Execution& run = execution ? *execution : sequential;
  // 1. Each usable triangle's area into CDF (0 for an unusable one), in parallel: the
  // vertex reads are random, the cost of this constructor on a large soup.
  run.For(0, numTriangles, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t t = begin; t < end; ++t)
    {
      const double* a = points + 3 * static_cast<std::size_t>(triangles[3 * t]);
      const double* b = points + 3 * static_cast<std::size_t>(triangles[3 * t + 1]);
      const double* c = points + 3 * static_cast<std::size_t>(triangles[3 * t + 2]);
      const double area = SamplingArea(a, b, c);
      const double weight = weights ? weights[t] : 1.0;
      const bool usable = area > 0.0 && std::isfinite(weight) && weight > 0.0;
      this->CDF[t] = usable ? area : 0.0;
    }
  });
  // 2. The running sums in triangle order (one thread: the same sums for any threads).
  double total = 0.0;
  for (std::int64_t t = 0; t < numTriangles; ++t)
  {
    const double area = this->CDF[t];
    if (area > 0.0)
    {
      ++this->Usable;
      this->Area += area;
      total += area * (weights ? weights[t] : 1.0);
    }
    this->CDF[t] = total;
  }
  this->WeightedArea = total;
  // 3. Guide table (one bucket per 4 triangles): Guide[b] = the first triangle whose
  // cumulative weighted area exceeds b / buckets of the total; a range of buckets starts
  // from a binary search, then walks (the CDF never decreases).
  const std::int64_t buckets = std::max<std::int64_t>(1, numTriangles / 4);
  if (numTriangles > 64 && total > 0.0 && std::isfinite(total))
  {
    const bool narrow = numTriangles <= std::numeric_limits<std::int32_t>::max();
    (narrow ? this->Guide32.resize(static_cast<std::size_t>(buckets) + 1)
            : this->Guide64.resize(static_cast<std::size_t>(buckets) + 1));
    const auto at = [total, buckets](std::int64_t b) {
      return total * static_cast<double>(b) / static_cast<double>(buckets);
    };
    run.For(0, buckets + 1, [&](std::int64_t begin, std::int64_t end) {
      std::int64_t t = std::upper_bound(this->CDF.begin(), this->CDF.end(), at(begin)) -
        this->CDF.begin();
      for (std::int64_t b = begin; b < end; ++b)
      {
        while (t < numTriangles && this->CDF[t] <= at(b))
        {
          ++t;
        }
        if (narrow)
        {
          this->Guide32[b] = static_cast<std::int32_t>(t);
        }
        else
        {
          this->Guide64[b] = t;
        }
      }
    });
  }
}

std::int64_t SurfaceSampler::FindTriangle(double target) const
{
  // The first triangle whose cumulative weighted area exceeds the target: searched
  // between the guide entries around the target's bucket when they provably enclose it
  // (a random access into the CDF touches two or three cache lines instead of about
  // twenty), else in the whole CDF; the same triangle either way.
  const auto begin = this->CDF.begin();
  if (this->GuideEntries() > 0)
  {
    const std::int64_t buckets = this->GuideEntries() - 1;
    const double f = target / this->WeightedArea * static_cast<double>(buckets);
    if (f >= 0.0 && f < static_cast<double>(buckets))
    {
      const auto b = static_cast<std::int64_t>(f);
      const std::int64_t lo = this->GuideEntry(b > 0 ? b - 1 : 0);
      const std::int64_t hi = this->GuideEntry(std::min(b + 2, buckets));
      // upper_bound over [lo, hi) equals the global one when CDF[lo - 1] <= target
      // (nothing before lo qualifies) and hi is past the answer (CDF[hi] > target).
      if ((lo == 0 || this->CDF[lo - 1] <= target) && hi < this->NumTriangles &&
        this->CDF[hi] > target)
      {
        return std::upper_bound(begin + lo, begin + hi + 1, target) - begin;
      }
    }
  }
  return std::upper_bound(begin, this->CDF.end(), target) - begin;
}

void SurfaceSampler::Sample(
  std::uint64_t seed, std::int64_t i, std::int64_t* triangle, double bary[3], double x[3]) const
{
  this->SampleAt(seed, i, CounterUniform(seed, i, 0), triangle, bary, x);
}

void SurfaceSampler::SampleStratified(std::uint64_t seed, std::int64_t i, std::int64_t count,
  std::int64_t* triangle, double bary[3], double x[3]) const
{
  const double u = (static_cast<double>(i) + CounterUniform(seed, i, 0)) / static_cast<double>(count);
  this->SampleAt(seed, i, std::min(u, 1.0), triangle, bary, x);
}

void SurfaceSampler::SampleAt(std::uint64_t seed, std::int64_t i, double u,
  std::int64_t* triangle, double bary[3], double x[3]) const
{
  const double target = u * this->WeightedArea;
  // The first triangle whose cumulative weighted area exceeds the target (never an
  // unusable one: its CDF step is empty).
  std::int64_t t = this->FindTriangle(target);
  t = std::min<std::int64_t>(t, this->NumTriangles - 1);
  while (t > 0 && this->CDF[t] == (t > 0 ? this->CDF[t - 1] : 0.0))
  {
    --t; // guards the round-off case target == WeightedArea
  }
  const double r1 = std::sqrt(CounterUniform(seed, i, 1)), r2 = CounterUniform(seed, i, 2);
  bary[0] = 1.0 - r1;
  bary[1] = r1 * (1.0 - r2);
  bary[2] = r1 * r2;
  const double* a = this->Points + 3 * static_cast<std::size_t>(this->Triangles[3 * t]);
  const double* b = this->Points + 3 * static_cast<std::size_t>(this->Triangles[3 * t + 1]);
  const double* c = this->Points + 3 * static_cast<std::size_t>(this->Triangles[3 * t + 2]);
  for (int k = 0; k < 3; ++k)
  {
    x[k] = bary[0] * a[k] + bary[1] * b[k] + bary[2] * c[k];
  }
  *triangle = t;
}
} // namespace solt
