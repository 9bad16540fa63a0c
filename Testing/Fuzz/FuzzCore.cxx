// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   FuzzCore.cxx
 * @brief  libFuzzer target: SOLT::Core alone on raw arrays, no VTK. The cloud and the
 * parameters are decoded as for the filter target (FuzzInput.h); the parameters are
 * brought into the ranges the filters validate before they call the core.
 *
 * Stages, as vtkSOLTSurface and vtkBlueNoiseResampler run them: finite points relative to
 * their bounding-box centre; solt::PointGrid k-nearest and radius neighbourhoods;
 * solt::LocalTriangulation (every stage, normal orientation optional); the triangles as a
 * TriangleSoup, solt::SurfaceSampler, the sampler of the mode (MakeSampler) and
 * solt::RelaxSamples.
 *
 * Promises checked: the grid's k-nearest answers are exact and ordered by (distance, id)
 * (compared with a brute-force search for a few points), radius answers lie within the
 * radius; triangles name three distinct points, normals are unit or zero, multiplicities
 * at least the minimum; the samplers, when they report no error, give exactly the target
 * in the count modes (feature-aware: or only the feature samples, when they reach it; at
 * least one point in distance mode, no pair closer than the distance), finite positions on existing triangles, barycentric weights in [0, 1] that
 * sum to 1.
 */
#include "FuzzCheck.h"
#include "FuzzInput.h"

#include "LocalTriangulation.h"
#include "PointGrid.h"
#include "Sampler.h"
#include "SamplingPlan.h"
#include "SurfaceRelaxation.h"
#include "SurfaceSampler.h"
#include "TriangleSoup.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace
{
using Index = solt::Index;
constexpr double MaxDistanceCandidates = 20000.0;

double Distance2(const double* a, const double* b)
{
  return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
    (a[2] - b[2]) * (a[2] - b[2]);
}

// The finite points translated to their bounding-box centre (SOLTFinitePoints' rule);
// returns the largest side (inf when it overflows).
double Centered(const std::vector<double>& in, std::vector<double>& xyz)
{
  double lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  for (std::size_t i = 0; i + 2 < in.size(); i += 3)
  {
    if (std::isfinite(in[i]) && std::isfinite(in[i + 1]) && std::isfinite(in[i + 2]))
    {
      xyz.insert(xyz.end(), &in[i], &in[i] + 3);
      for (int c = 0; c < 3; ++c)
      {
        lo[c] = std::min(lo[c], in[i + c]);
        hi[c] = std::max(hi[c], in[i + c]);
      }
    }
  }
  double extent = 0.0;
  for (int c = 0; c < 3 && !xyz.empty(); ++c)
  {
    const double center = 0.5 * (lo[c] + hi[c]);
    extent = std::max(extent, hi[c] - lo[c]);
    for (std::size_t i = c; i < xyz.size(); i += 3)
    {
      xyz[i] -= center;
    }
  }
  return extent;
}

// k nearest of point q by brute force, by (distance, id).
void CheckKNearest(const std::vector<double>& xyz, const solt::PointGrid& grid, Index q, int k)
{
  const Index n = static_cast<Index>(xyz.size() / 3);
  std::vector<std::pair<double, Index>> all;
  for (Index j = 0; j < n; ++j)
  {
    if (j != q)
    {
      all.emplace_back(Distance2(&xyz[3 * q], &xyz[3 * j]), j);
    }
  }
  std::sort(all.begin(), all.end());
  std::vector<Index> ids(k);
  std::vector<double> d2(k);
  const int found = grid.FindKNearest(q, k, ids.data(), d2.data());
  SOLT_FUZZ_CHECK(found == std::min<int>(k, n - 1), "%d of %d nearest found among %d points", found,
    k, n);
  for (int j = 0; j < found; ++j)
  {
    SOLT_FUZZ_CHECK(ids[j] == all[j].second && d2[j] == all[j].first,
      "neighbour %d of point %d: grid %d (d2 %.17g), brute force %d (d2 %.17g)", j, q, ids[j],
      d2[j], all[j].second, all[j].first);
  }
}

// Neighbourhoods as vtkSOLTSurface builds them: k nearest, or within radius (cap 64).
solt::Neighborhoods Neighbours(const std::vector<double>& xyz, const solt::PointGrid& grid,
  const solt_fuzz::SurfaceParameters& s, double extent)
{
  const Index n = static_cast<Index>(xyz.size() / 3);
  solt::Neighborhoods nbrs;
  nbrs.Offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  const double r = s.RadiusFraction * extent;
  if (s.NeighborhoodMode == 0 || !(r > 0.0))
  {
    const int k = std::max(1, std::min({ solt::LocalTriangulation::MaxNeighbors,
                                std::max(3, s.NumberOfNeighbors), n - 1 }));
    nbrs.Ids.resize(static_cast<std::size_t>(n) * k);
    for (Index i = 0; i < n; ++i)
    {
      nbrs.Offsets[i + 1] = nbrs.Offsets[i] + k;
      const int found = grid.FindKNearest(i, k, nbrs.Ids.data() + static_cast<std::size_t>(i) * k);
      SOLT_FUZZ_CHECK(found == k, "%d of %d neighbours", found, k);
    }
    return nbrs;
  }
  constexpr int cap = solt::LocalTriangulation::MaxNeighbors;
  std::vector<std::pair<double, Index>> scratch;
  Index ids[cap];
  for (Index i = 0; i < n; ++i)
  {
    bool truncated = false;
    const int found = grid.FindWithinRadius(i, r, cap, ids, &truncated, scratch);
    SOLT_FUZZ_CHECK(found >= 0 && found <= cap, "%d within the radius, cap %d", found, cap);
    for (int j = 0; j < found; ++j)
    {
      SOLT_FUZZ_CHECK(ids[j] != i && ids[j] >= 0 && ids[j] < n, "radius neighbour id %d", ids[j]);
      SOLT_FUZZ_CHECK(Distance2(&xyz[3 * i], &xyz[3 * ids[j]]) <= r * r, "neighbour outside the radius");
    }
    nbrs.Ids.insert(nbrs.Ids.end(), ids, ids + found);
    nbrs.Offsets[i + 1] = nbrs.Offsets[i] + found;
  }
  return nbrs;
}

void CheckTriangulation(const solt::LocalTriangulation& solt, Index n, int minimumMultiplicity)
{
  const auto& triangles = solt.GetTriangles();
  const auto& multiplicity = solt.GetMultiplicity();
  SOLT_FUZZ_CHECK(multiplicity.size() * 3 == triangles.size(), "one multiplicity per triangle");
  for (std::size_t t = 0; t < multiplicity.size(); ++t)
  {
    const Index a = triangles[3 * t], b = triangles[3 * t + 1], c = triangles[3 * t + 2];
    SOLT_FUZZ_CHECK(a >= 0 && a < n && b >= 0 && b < n && c >= 0 && c < n, "triangle ids in range");
    SOLT_FUZZ_CHECK(a != b && b != c && a != c, "triangle (%d %d %d) on distinct points", a, b, c);
    SOLT_FUZZ_CHECK(multiplicity[t] >= minimumMultiplicity, "multiplicity %d under %d",
      multiplicity[t], minimumMultiplicity);
  }
  const auto& normals = solt.GetNormals();
  for (Index i = 0; i < n; ++i)
  {
    const double* v = &normals[3 * static_cast<std::size_t>(i)];
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    SOLT_FUZZ_CHECK(len == 0.0 || std::fabs(len - 1.0) < 1e-9, "normal %d has length %g", i, len);
    SOLT_FUZZ_CHECK(std::isfinite(solt.GetLengthScales()[i]), "length scale %d", i);
  }
}

solt::SamplingParameters SamplingParameters(const solt_fuzz::ResamplerParameters& r)
{
  solt::SamplingParameters p;
  p.Mode = static_cast<solt::SamplingMode>(r.Mode);
  p.Target = std::max<long long>(1, r.Target);
  p.CandidateFactor = std::max(2.0, std::min(20.0, r.CandidateFactor));
  p.Seed = r.Seed;
  p.FeatureAware = r.FeatureAware && r.Mode == 1;
  p.FeatureAngle = std::max(1.0, std::min(179.0, r.FeatureAngle));
  p.FeatureDensityFactor = r.FeatureDensityFactor; // the sampler clamps these two
  p.FeatureBandWidth = r.FeatureBandWidth;
  p.MinimumFeatureSize = std::max(1, r.MinimumFeatureSize);
  p.FeatureDetection = r.PlanePairs ? solt::FeatureMethod::PlanePairs : solt::FeatureMethod::TriangleNormals;
  p.FeatureMinimumMultiplicity = std::max(1, r.FeatureMinimumMultiplicity);
  return p;
}

void CheckSamples(const solt::SamplingParameters& p, const solt::TriangleSoup& soup,
  const solt::SampleSet& samples)
{
  const std::int64_t n = samples.GetNumberOfSamples();
  // Feature-aware: when the feature samples alone reach the target, they are the output
  // (with a warning), however many they are.
  const bool onlyFeatures = !samples.Fixed.empty() &&
    std::all_of(samples.Fixed.begin(), samples.Fixed.end(), [](std::uint8_t f) { return f != 0; });
  if (p.Mode == solt::SamplingMode::BlueNoiseDistance)
  {
    SOLT_FUZZ_CHECK(n >= 1, "distance mode gives at least one point");
  }
  else if (onlyFeatures)
  {
    SOLT_FUZZ_CHECK(n >= p.Target, "%lld feature samples only, under the target %lld",
      static_cast<long long>(n), static_cast<long long>(p.Target));
  }
  else
  {
    SOLT_FUZZ_CHECK(n == p.Target, "mode %d: %lld samples for a target of %lld",
      static_cast<int>(p.Mode), static_cast<long long>(n), static_cast<long long>(p.Target));
  }
  SOLT_FUZZ_CHECK(samples.Positions.size() == 3 * static_cast<std::size_t>(n) &&
      samples.Barycentric.size() == 3 * static_cast<std::size_t>(n),
    "positions and weights, 3 per sample");
  for (std::int64_t i = 0; i < n; ++i)
  {
    const double* x = &samples.Positions[3 * i];
    const double* w = &samples.Barycentric[3 * i];
    SOLT_FUZZ_CHECK(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]),
      "sample %lld at (%g, %g, %g)", static_cast<long long>(i), x[0], x[1], x[2]);
    SOLT_FUZZ_CHECK(samples.Triangle[i] >= 0 && samples.Triangle[i] < soup.GetNumberOfTriangles(),
      "sample %lld on triangle %lld of %lld", static_cast<long long>(i),
      static_cast<long long>(samples.Triangle[i]), static_cast<long long>(soup.GetNumberOfTriangles()));
    SOLT_FUZZ_CHECK(w[0] >= -1e-12 && w[1] >= -1e-12 && w[2] >= -1e-12 &&
        std::fabs(w[0] + w[1] + w[2] - 1.0) < 1e-9,
      "sample %lld has weights (%g, %g, %g)", static_cast<long long>(i), w[0], w[1], w[2]);
  }
  if (p.Mode == solt::SamplingMode::BlueNoiseDistance && n <= 1500)
  {
    const double d2 = p.MinimumDistance * p.MinimumDistance * (1.0 - 1e-9);
    for (std::int64_t i = 0; i < n; ++i)
    {
      for (std::int64_t j = i + 1; j < n; ++j)
      {
        SOLT_FUZZ_CHECK(Distance2(&samples.Positions[3 * i], &samples.Positions[3 * j]) >= d2,
          "samples %lld and %lld closer than MinimumDistance %g", static_cast<long long>(i),
          static_cast<long long>(j), p.MinimumDistance);
      }
    }
  }
}
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const solt_fuzz::FuzzCase f = solt_fuzz::Decode(data, size);
  std::vector<double> xyz;
  const double extent = Centered(f.Points, xyz);
  const Index n = static_cast<Index>(xyz.size() / 3);
  if (n < 3 || !std::isfinite(extent))
  {
    return 0; // the filters stop here (a warning or an error)
  }

  // Neighbourhoods.
  const solt::PointGrid grid(xyz.data(), n);
  const int k = std::max(1, std::min<int>(n - 1, solt::LocalTriangulation::MaxNeighbors));
  for (std::uint32_t q = 0; q < 3; ++q)
  {
    CheckKNearest(xyz, grid, static_cast<Index>((f.Resampler.Seed + 7919u * q) % n),
      1 + static_cast<int>((f.Resampler.Seed >> (8 * q)) % k));
  }
  solt::Neighborhoods nbrs = Neighbours(xyz, grid, f.Surface, extent);

  // Local triangulation.
  const solt_fuzz::SurfaceParameters& s = f.Surface;
  solt::LocalTriangulationOptions options;
  options.TangentThreshold = std::max(0.0, std::min(1.0, s.TangentThreshold));
  options.DegeneracyTolerance = std::max(0.0, std::min(0.1, s.DegeneracyTolerance));
  options.MinimumMultiplicity = std::max(1, std::min(3, s.MinimumMultiplicity));
  solt::LocalTriangulation solt(xyz.data(), nullptr, n, nbrs, options);
  solt.Run(s.OrientNormals);
  CheckTriangulation(solt, n, options.MinimumMultiplicity);
  if (solt.GetNumberOfTriangles() == 0)
  {
    return 0;
  }

  // The soup and its sampling.
  solt::TriangleSoup soup;
  soup.Points.assign(xyz.begin(), xyz.end());
  soup.Triangles.assign(solt.GetTriangles().begin(), solt.GetTriangles().end());
  soup.HasMultiplicity = true;
  for (std::int64_t t = 0; t < solt.GetNumberOfTriangles(); ++t)
  {
    const std::uint8_t mult = solt.GetMultiplicity()[t];
    soup.Multiplicity.push_back(mult);
    soup.Weights.push_back(f.Resampler.MultiplicityWeights ? mult / 3.0 : 1.0);
    soup.SourceCell.push_back(t);
  }
  const solt::SurfaceSampler surface(
    soup.Points.data(), soup.Triangles.data(), soup.GetNumberOfTriangles(), soup.Weights.data());
  if (surface.GetNumberOfUsableTriangles() == 0)
  {
    return 0; // the resampler's error
  }
  solt::SamplingParameters p = SamplingParameters(f.Resampler);
  const double area = surface.GetWeightedArea();
  p.MinimumDistance = std::max(extent * std::pow(10.0, -f.Resampler.DistanceExponent),
    std::sqrt(p.CandidateFactor * area / (0.5 * std::sqrt(3.0) * MaxDistanceCandidates)));
  std::string error;
  solt::Execution execution;
  execution.Fail = [&error](const std::string& m) { error = error.empty() ? m : error; };
  solt::SamplingResult result;
  const bool ok = solt::MakeSampler(p)->Run({ soup, surface, p }, execution, result);
  SOLT_FUZZ_CHECK(ok || !error.empty(), "a sampler that stops without an abort reports an error");
  if (!ok)
  {
    return 0;
  }
  SOLT_FUZZ_CHECK(error.empty(), "a sampler that reported '%s' returns false", error.c_str());
  CheckSamples(p, soup, result.Samples);
  const int iterations = f.Resampler.RelaxationIterations;
  if (iterations > 0 && p.Mode != solt::SamplingMode::BlueNoiseDistance && !result.FeatureMode &&
    result.Samples.GetNumberOfSamples() > 1)
  {
    SOLT_FUZZ_CHECK(solt::RelaxSamples(soup, area, iterations, execution, result.Samples),
      "relaxation without an abort completes");
    p.Mode = solt::SamplingMode::Random; // the count stays; distances are no longer kept
    CheckSamples(p, soup, result.Samples);
  }
  return 0;
}
