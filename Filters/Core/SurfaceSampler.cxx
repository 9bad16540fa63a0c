// SPDX-License-Identifier: BSD-3-Clause
#include "SurfaceSampler.h"

#include "CounterRandom.h"

#include <algorithm>
#include <cmath>

namespace solt
{
SurfaceSampler::SurfaceSampler(
  const double* points, const Index* triangles, std::int64_t numTriangles, const double* weights)
  : Points(points)
  , Triangles(triangles)
  , NumTriangles(numTriangles)
  , CDF(static_cast<std::size_t>(numTriangles))
{
  double total = 0.0;
  for (std::int64_t t = 0; t < numTriangles; ++t)
  {
    const double* a = points + 3 * static_cast<std::size_t>(triangles[3 * t]);
    const double* b = points + 3 * static_cast<std::size_t>(triangles[3 * t + 1]);
    const double* c = points + 3 * static_cast<std::size_t>(triangles[3 * t + 2]);
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double w[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    const double w2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    // Tiny or huge triangles (edges near 1e-100 or 1e150): the squares under- or overflow,
    // std::hypot does not.
    double area = 0.5 * (w2 > 1e-280 && w2 < 1e280 ? std::sqrt(w2) : std::hypot(w[0], w[1], w[2]));
    double weight = weights ? weights[t] : 1.0;
    if (!std::isfinite(area) || !(area > 0.0) || !std::isfinite(weight) || !(weight > 0.0))
    {
      area = 0.0;
      weight = 0.0;
    }
    else
    {
      ++this->Usable;
      this->Area += area;
    }
    total += area * weight;
    this->CDF[t] = total;
  }
  this->WeightedArea = total;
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
  std::int64_t t = std::upper_bound(this->CDF.begin(), this->CDF.end(), target) - this->CDF.begin();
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
