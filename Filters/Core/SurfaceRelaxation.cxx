// SPDX-License-Identifier: BSD-3-Clause
#include "SurfaceRelaxation.h"

#include "SpacingRefinement.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace solt
{
SurfaceRelaxation::SurfaceRelaxation(double* samples, std::int64_t* triangle, Index n,
  const TriangleGrid& surface, double spacing)
  : Samples(samples)
  , Triangle(triangle)
  , N(n)
  , Surface(surface)
  , Spacing(spacing)
{
}

void SurfaceRelaxation::SetNumberOfMovedSamples(Index moved)
{
  this->Moved = std::min(moved, this->N);
}

SurfaceRelaxation::~SurfaceRelaxation() = default;

void SurfaceRelaxation::BeginIteration()
{
  this->Previous.assign(this->Samples, this->Samples + 3 * static_cast<std::size_t>(this->N));
  this->Grid.reset(new PointGrid(this->Previous.data(), this->N));
}

void SurfaceRelaxation::Move(Index begin, Index end)
{
  const double s = this->Spacing;
  const double r = 0.95 * s; // contact distance (header: measured against r = 0.97 .. 1.05 s)
  constexpr double Step = 0.3;
  const double maxMove = 0.5 * s;
  constexpr int Cap = 64;
  Index ids[Cap];
  std::vector<std::pair<double, Index>> scratch;
  for (Index i = begin; i < std::min(end, this->Moved); ++i)
  {
    const double* x = this->Previous.data() + 3 * static_cast<std::size_t>(i);
    bool truncated;
    const int count = this->Grid->FindWithinRadius(i, r, Cap, ids, &truncated, scratch);
    double move[3] = { 0.0, 0.0, 0.0 };
    for (int k = 0; k < count; ++k)
    {
      const double* y = this->Previous.data() + 3 * static_cast<std::size_t>(ids[k]);
      const double u[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
      const double d = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      if (!(d > 0.0) || d >= r)
      {
        continue; // coincident samples: no direction; neighbours will separate them
      }
      const double push = Step * (r - d) / d;
      for (int c = 0; c < 3; ++c)
      {
        move[c] += push * u[c];
      }
    }
    const double length = std::sqrt(move[0] * move[0] + move[1] * move[1] + move[2] * move[2]);
    const double scale = length > maxMove ? maxMove / length : 1.0;
    double moved[3];
    for (int c = 0; c < 3; ++c)
    {
      moved[c] = x[c] + scale * move[c];
    }
    double q[3];
    std::int64_t t = -1;
    this->Surface.Closest(moved, &t, q);
    double* out = this->Samples + 3 * static_cast<std::size_t>(i);
    if (t >= 0)
    {
      out[0] = q[0];
      out[1] = q[1];
      out[2] = q[2];
      this->Triangle[i] = t;
    }
  }
}

void SurfaceRelaxation::EndIteration()
{
  this->Grid.reset();
  LargeVector<double>().swap(this->Previous);
}
//------------------------------------------------------------------------------
void ProjectedBarycentric(const double* q, const double* a, const double* b, const double* c,
  double* w)
{
  double v0[3], v1[3], v2[3];
  for (int k = 0; k < 3; ++k)
  {
    v0[k] = b[k] - a[k];
    v1[k] = c[k] - a[k];
    v2[k] = q[k] - a[k];
  }
  auto dot = [](const double* x, const double* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  const double d00 = dot(v0, v0), d01 = dot(v0, v1), d11 = dot(v1, v1);
  const double d20 = dot(v2, v0), d21 = dot(v2, v1);
  const double den = d00 * d11 - d01 * d01;
  if (!(std::fabs(den) > 0.0))
  {
    w[0] = 1.0;
    w[1] = w[2] = 0.0;
    return;
  }
  w[1] = std::min(1.0, std::max(0.0, (d11 * d20 - d01 * d21) / den));
  w[2] = std::min(1.0 - w[1], std::max(0.0, (d00 * d21 - d01 * d20) / den));
  w[0] = 1.0 - w[1] - w[2];
}

//------------------------------------------------------------------------------
namespace
{
// The samples' barycentric weights on their (new) triangles.
void Reweigh(const TriangleSoup& soup, const Execution& execution, SampleSet& samples)
{
  execution.For(0, samples.GetNumberOfSamples(), [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i)
    {
      const auto* v = soup.Triangle(samples.Triangle[i]);
      ProjectedBarycentric(&samples.Positions[3 * i], soup.Point(v[0]), soup.Point(v[1]),
        soup.Point(v[2]), &samples.Barycentric[3 * i]);
    }
  });
}
} // namespace

bool RelaxSamplesWithGhosts(const TriangleSoup& soup, double spacing, int iterations,
  const Execution& execution, SampleSet& samples, const LargeVector<double>& ghosts,
  const std::function<bool(double*)>& refresh, double p0, double p1)
{
  const std::int64_t owned = samples.GetNumberOfSamples();
  if (iterations <= 0 || !(spacing > 0.0))
  {
    return true;
  }
  SampleSet all = AppendGhosts(samples, ghosts);
  const std::int64_t n = all.GetNumberOfSamples();
  LargeVector<double>& positions = all.Positions;
  std::vector<std::int64_t>& triangle = all.Triangle;
  TriangleGrid surface(soup.Points.data(), soup.Triangles.data(), soup.GetNumberOfTriangles());
  SurfaceRelaxation relax(positions.data(), triangle.data(),
    static_cast<SurfaceRelaxation::Index>(n), surface, spacing);
  relax.SetNumberOfMovedSamples(static_cast<SurfaceRelaxation::Index>(owned));
  bool ok = true;
  for (int it = 0; it < iterations; ++it)
  {
    relax.BeginIteration();
    // No abort inside: every rank must reach every refresh (a collective call).
    execution.For(0, owned, [&](std::int64_t b, std::int64_t e) {
      relax.Move(static_cast<SurfaceRelaxation::Index>(b), static_cast<SurfaceRelaxation::Index>(e));
    });
    relax.EndIteration();
    ok = refresh(positions.data()) && ok;
    execution.Report(p0 + (p1 - p0) * (it + 1) / iterations);
  }
  if (!ok)
  {
    return false;
  }
  std::copy_n(positions.begin(), 3 * owned, samples.Positions.begin());
  std::copy_n(triangle.begin(), owned, samples.Triangle.begin());
  Reweigh(soup, execution, samples);
  return true;
}

bool RelaxSamples(const TriangleSoup& soup, double area, int iterations,
  const Execution& execution, SampleSet& samples, double p0, double p1)
{
  const std::int64_t n = samples.GetNumberOfSamples();
  TriangleGrid surface(soup.Points.data(), soup.Triangles.data(), soup.GetNumberOfTriangles());
  const double spacing = std::sqrt(2.0 * area / (std::sqrt(3.0) * n));
  SurfaceRelaxation relax(samples.Positions.data(), samples.Triangle.data(),
    static_cast<SurfaceRelaxation::Index>(n), surface, spacing);
  bool ok = true;
  for (int it = 0; it < iterations && ok; ++it)
  {
    relax.BeginIteration();
    const double from = p0 + (p1 - p0) * it / iterations;
    const double to = from + (p1 - p0) / iterations;
    ok = execution.BatchedFor(n, from, to, [&](std::int64_t b, std::int64_t e) {
      relax.Move(static_cast<SurfaceRelaxation::Index>(b), static_cast<SurfaceRelaxation::Index>(e));
    });
    relax.EndIteration();
  }
  if (!ok)
  {
    return false;
  }
  Reweigh(soup, execution, samples);
  return true;
}
} // namespace solt
