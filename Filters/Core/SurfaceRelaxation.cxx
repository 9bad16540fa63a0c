// SPDX-License-Identifier: BSD-3-Clause
#include "SurfaceRelaxation.h"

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

SurfaceRelaxation::~SurfaceRelaxation() = default;

void SurfaceRelaxation::BeginIteration()
{
  this->Previous.assign(this->Samples, this->Samples + 3 * static_cast<std::size_t>(this->N));
  this->Grid.reset(new PointGrid(this->Previous.data(), this->N));
}

void SurfaceRelaxation::Move(Index begin, Index end)
{
  const double s = this->Spacing;
  const double reach = 1.4 * s;
  constexpr int Cap = 64;
  Index ids[Cap];
  std::vector<std::pair<double, Index>> scratch;
  for (Index i = begin; i < end; ++i)
  {
    const double* x = this->Previous.data() + 3 * static_cast<std::size_t>(i);
    bool truncated;
    const int count = this->Grid->FindWithinRadius(i, reach, Cap, ids, &truncated, scratch);
    double force[3] = { 0.0, 0.0, 0.0 };
    double total = 0.0;
    for (int k = 0; k < count; ++k)
    {
      const double* y = this->Previous.data() + 3 * static_cast<std::size_t>(ids[k]);
      const double u[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
      const double d = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      if (!(d > 0.0))
      {
        continue; // coincident samples: no direction; neighbours will separate them
      }
      const double f = 1.0 - d / reach;
      const double w = f * f;
      for (int c = 0; c < 3; ++c)
      {
        force[c] += w * u[c] / d;
      }
      total += w;
    }
    const double scale = 0.5 * s / std::max(1.0, total);
    double moved[3];
    for (int c = 0; c < 3; ++c)
    {
      moved[c] = x[c] + scale * force[c];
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
} // namespace solt
