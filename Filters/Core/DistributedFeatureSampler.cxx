// SPDX-License-Identifier: BSD-3-Clause
// DistributedFeatureSampling: FeatureAwareSampler over the ranks (DistributedFeatures.h,
// docs/design/distributed.md "Feature-aware sampling"): global features, the feature
// distance field with ghost triangles, the spacing function fitted on the whole surface,
// the feature samples placed on every rank and kept by their triangle's owner, candidates
// on each rank's triangles, and the distributed adaptive elimination to the exact count.
#include "DistributedAdaptive.h"
#include "DistributedFeatures.h"
#include "DistributedTriangles.h"
#include "Sampler.h"

#include "CounterRandom.h"
#include "SurfaceRelaxation.h"
#include "SurfaceSampler.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace solt
{
namespace
{
using Index = FeatureDetection::Index;
constexpr double FeatureExclusion = 0.75; // FeatureAwareSampler's

double Clamp(double v, double lo, double hi)
{
  return std::isnan(v) ? lo : std::max(lo, std::min(hi, v));
}

// FeatureAwareSampler's sigma(x) = c rho(D(x)), c fitted on the whole surface (the sums
// of the ranks' own triangles, added in rank order).
struct Spacing
{
  double Factor = 1.0, Band = 0.0, Scale = 0.0, MeanInv2 = 1.0;

  double Rho(double d) const
  {
    if (!(d > this->Band))
    {
      return 1.0 / this->Factor;
    }
    if (d < 2.0 * this->Band)
    {
      return 1.0 / this->Factor + (1.0 - 1.0 / this->Factor) * (d - this->Band) / this->Band;
    }
    return 1.0;
  }

  bool Fit(Communicator& comm, const TriangleSoup& soup, const std::vector<double>& distance,
    std::int64_t goal)
  {
    double sums[2] = { 0.0, 0.0 };
    for (std::int64_t t = 0; t < soup.GetNumberOfTriangles(); ++t)
    {
      const auto* v = soup.Triangle(t);
      const double tArea =
        SamplingArea(soup.Point(v[0]), soup.Point(v[1]), soup.Point(v[2])) * soup.Weights[t];
      if (!std::isfinite(tArea))
      {
        continue;
      }
      double inv2 = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        const double r = this->Rho(distance[v[k]]);
        inv2 += 1.0 / (3.0 * r * r);
      }
      sums[0] += tArea * inv2;
      sums[1] += tArea;
    }
    Bytes mine;
    AppendBytes(mine, sums, 2);
    std::vector<Bytes> all;
    if (!comm.AllGather(mine, all))
    {
      return false;
    }
    double integral = 0.0, weighted = 0.0;
    for (const Bytes& b : all)
    {
      ByteReader reader(b);
      integral += reader.Read<double>();
      weighted += reader.Read<double>();
    }
    this->Scale = std::sqrt(2.0 * integral / (std::sqrt(3.0) * static_cast<double>(goal)));
    this->MeanInv2 = weighted > 0.0 ? integral / weighted : 1.0;
    return true;
  }
};

// FeatureAwareSampler's candidates on this rank's triangles (rejection sampling of the
// area weighted by each triangle's bound of (rho factor)^-2), their spacings appended.
void DrawCandidates(const TriangleSoup& soup, const Spacing& spacing,
  const std::vector<double>& distance, double area, const SamplingParameters& p, int rank,
  std::vector<double>& xyz, std::vector<double>& sigma, SampleSet& drawn)
{
  const std::int64_t nt = soup.GetNumberOfTriangles();
  std::vector<double> bounded(static_cast<std::size_t>(nt));
  for (std::int64_t t = 0; t < nt; ++t)
  {
    const auto* v = soup.Triangle(t);
    const double d = std::min({ distance[v[0]], distance[v[1]], distance[v[2]] });
    const bool finite = std::isfinite(distance[v[0]]) && std::isfinite(distance[v[1]]) &&
      std::isfinite(distance[v[2]]);
    const double r = finite ? spacing.Rho(d) * spacing.Factor : 1.0;
    bounded[t] = soup.Weights[t] / (r * r);
  }
  if (nt == 0)
  {
    return;
  }
  const SurfaceSampler sampler(soup.Points.data(), soup.Triangles.data(), nt, bounded.data());
  const double integral = spacing.MeanInv2 * area / (spacing.Factor * spacing.Factor);
  const double want = p.CandidateFactor * static_cast<double>(p.Target);
  const double count = integral > 0.0 ? want * sampler.GetWeightedArea() / integral : 0.0;
  const auto mu = static_cast<std::int64_t>(std::llround(std::min(count, 2e9)));
  const std::uint64_t seed = p.Seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(rank);
  for (std::int64_t i = 0; i < mu; ++i)
  {
    std::int64_t t;
    double w[3], x[3];
    sampler.Sample(seed, i, &t, w, x);
    const auto* v = soup.Triangle(t);
    double d = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      d += w[k] * distance[v[k]];
    }
    const double rho = spacing.Rho(d);
    const double r = rho * spacing.Factor;
    if (CounterUniform(seed, static_cast<std::uint64_t>(i), 7) * (bounded[t] / soup.Weights[t]) <
      1.0 / (r * r))
    {
      xyz.insert(xyz.end(), x, x + 3);
      sigma.push_back(spacing.Scale * rho);
      drawn.Append(x, t, w);
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
void GlobalFeatures::PlaceSamples(const TriangleSoup& soup, int rank, double step,
  std::int64_t target, SampleSet& own, std::int64_t* total) const
{
  // FeatureAwareSampler's placement on the feature soup (the same on every rank).
  const FeatureDetection& detection = *this->Detection;
  const TriangleSoup& fs = this->Soup;
  SampleSet all;
  PlaceFeatureSamples(fs, detection, step, all);
  const std::int64_t n = all.GetNumberOfSamples();
  const std::int64_t keep = std::min(n, target);
  *total = keep;
  for (std::int64_t k = 0; k < keep; ++k)
  {
    const std::int64_t i = keep < n ? k * n / keep : k; // KeepEvenly's
    const std::int64_t t = all.Triangle[i];
    if (this->Owner[t] != rank)
    {
      continue;
    }
    const std::int64_t local = this->Local[t];
    const auto* v = soup.Triangle(local);
    double w[3];
    ProjectedBarycentric(&all.Positions[3 * i], soup.Point(v[0]), soup.Point(v[1]),
      soup.Point(v[2]), w);
    own.Append(&all.Positions[3 * i], local, w);
  }
}

//------------------------------------------------------------------------------
bool DistributedFeatureSampling(Communicator& comm, const TriangleSoup& soup,
  const std::int64_t* pointKeys, const std::int64_t* triangleKeys, double area,
  const SamplingParameters& p, const Execution& execution, SamplingResult& result, bool* plain)
{
  *plain = false;
  const int me = comm.GetRank();
  FeatureOptions options;
  options.Angle = p.FeatureAngle;
  options.Method = static_cast<int>(p.FeatureDetection);
  options.MinimumMultiplicity = p.FeatureMinimumMultiplicity;
  options.MinimumSize = p.MinimumFeatureSize;
  GlobalFeatures features;
  if (!features.Build(comm, soup, pointKeys, triangleKeys, options, execution))
  {
    return false;
  }
  if (features.GetDetection().GetPolylines().empty())
  {
    *plain = true; // the same decision on every rank
    return true;
  }
  result.FeatureMode = true;
  Spacing spacing;
  spacing.Factor = Clamp(p.FeatureDensityFactor, 1.0, 5.0);
  const double bandSpacings = Clamp(p.FeatureBandWidth, 0.5, 50.0);
  const std::int64_t goal = std::max<std::int64_t>(1, p.Target);
  const double s0 = std::sqrt(2.0 * area / (std::sqrt(3.0) * static_cast<double>(goal)));
  spacing.Band = bandSpacings * s0;
  // D matters up to 2 bands (rho is 1 beyond).
  if (!DistributedFeatureDistance(comm, soup, features, 2.0 * spacing.Band, execution,
        result.FeatureDistance) ||
    !spacing.Fit(comm, soup, result.FeatureDistance, goal))
  {
    return false;
  }
  result.FeatureSpacing = spacing.Scale / spacing.Factor;
  result.SurfaceSpacing = spacing.Scale;
  SampleSet& samples = result.Samples;
  std::int64_t placed = 0;
  features.PlaceSamples(soup, me, result.FeatureSpacing, p.Target, samples, &placed);
  const std::int64_t numFixed = samples.GetNumberOfSamples();
  if (placed >= p.Target)
  {
    if (me == 0)
    {
      std::ostringstream s;
      s << "The feature samples reach the target of " << p.Target << " points: the output holds "
        << p.Target << " of them, evenly spaced in placement order (raise the target or lower "
        << "FeatureDensityFactor).";
      execution.Warning(s.str());
    }
    samples.Fixed.assign(static_cast<std::size_t>(numFixed), 1);
    return true;
  }
  // Candidates, then the elimination over the fixed samples and candidates of all ranks.
  std::vector<double> xyz(samples.Positions.begin(), samples.Positions.end());
  std::vector<double> sigma(static_cast<std::size_t>(numFixed), result.FeatureSpacing);
  SampleSet drawn;
  DrawCandidates(soup, spacing, result.FeatureDistance, area, p, me, xyz, sigma, drawn);
  const auto n = static_cast<std::int64_t>(sigma.size());
  SampleHalo halo;
  if (!BuildSampleHalo(comm, xyz.data(), n, spacing.Scale * (1.0 + 1e-9), true, halo, execution))
  {
    return false;
  }
  const std::int64_t nh = halo.GetNumberOfPoints();
  std::vector<double> haloSigma(static_cast<std::size_t>(nh), 0.0);
  std::vector<std::uint8_t> fixed(static_cast<std::size_t>(nh), 0), alive;
  for (std::int64_t i = 0; i < n; ++i)
  {
    haloSigma[halo.OwnedIndex[i]] = sigma[i];
    fixed[halo.OwnedIndex[i]] = i < numFixed ? 1 : 0;
  }
  std::int64_t kept = 0;
  if (!halo.Ghosts.Refresh(comm, haloSigma.data()) || !halo.Ghosts.Refresh(comm, fixed.data()) ||
    !DistributedAdaptiveElimination(comm, halo, haloSigma, fixed, p.Target - placed,
      FeatureExclusion, alive, &kept, execution))
  {
    return false;
  }
  for (std::int64_t i = numFixed; i < n; ++i)
  {
    if (alive[halo.OwnedIndex[i]])
    {
      const std::int64_t c = i - numFixed;
      samples.Append(&drawn.Positions[3 * c], drawn.Triangle[c], &drawn.Barycentric[3 * c]);
    }
  }
  samples.Fixed.assign(static_cast<std::size_t>(samples.GetNumberOfSamples()), 0);
  std::fill(samples.Fixed.begin(), samples.Fixed.begin() + numFixed, 1);
  return true;
}
} // namespace solt
