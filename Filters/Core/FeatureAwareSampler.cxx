// SPDX-License-Identifier: BSD-3-Clause
// FeatureAwareSampler: feature samples on the crease polylines, then blue noise around
// them whose spacing is lowered near the creases (paper section 2.5, Algorithm 4).
#include "AdaptiveElimination.h"
#include "CounterRandom.h"
#include "FeatureDetection.h"
#include "FeatureDistanceField.h"
#include "FeatureScores.h"
#include "LargeAllocator.h"
#include "Sampler.h"
#include "Stopwatch.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace solt
{
namespace
{
// Free samples keep at least this fraction of the local spacing from the feature samples
// (the nearest-neighbour distance of blue noise is about 0.7-0.8 of the hexagonal
// spacing, so the full spacing would leave a visible empty band).
constexpr double FeatureExclusion = 0.75;

//------------------------------------------------------------------------------
// A parameter outside [lo, hi] (or NaN) is clamped with a warning.
double Clamped(const char* name, double value, double lo, double hi, const char* unit,
  const Execution& execution)
{
  if (value >= lo && value <= hi)
  {
    return value;
  }
  const double c = std::isnan(value) ? lo : std::max(lo, std::min(hi, value));
  std::ostringstream s;
  s << name << " " << value << " is outside [" << lo << ", " << hi << "]" << unit << "; using "
    << c << ".";
  execution.Warning(s.str());
  return c;
}

//------------------------------------------------------------------------------
// sigma(x) = c rho(D(x)): rho = 1 / factor within the band, linear up to 1 at twice the
// band; c from the goal count and the area weighted by rho^-2 (the count of a hexagonal
// arrangement of local spacing sigma).
struct SpacingFunction
{
  double Factor = 1.0;
  double Band = 0.0;    // data units
  double Scale = 0.0;   // c
  double MeanInv2 = 1.0; // the area-weighted mean of rho^-2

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

  void Fit(const TriangleSoup& soup, const std::vector<double>& distance, double area,
    std::int64_t goal, double bandSpacings)
  {
    const double s0 = std::sqrt(2.0 * area / (std::sqrt(3.0) * static_cast<double>(goal)));
    this->Band = bandSpacings * s0;
    double integral = 0.0, weightedArea = 0.0;
    for (std::int64_t t = 0; t < soup.GetNumberOfTriangles(); ++t)
    {
      const auto* v = soup.Triangle(t);
      const double *a = soup.Point(v[0]), *b = soup.Point(v[1]), *c = soup.Point(v[2]);
      const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
      const double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2],
                   cz = u[0] * w[1] - u[1] * w[0];
      const double tArea = 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz) * soup.Weights[t];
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
      integral += tArea * inv2;
      weightedArea += tArea;
    }
    this->Scale = std::sqrt(2.0 * integral / (std::sqrt(3.0) * static_cast<double>(goal)));
    this->MeanInv2 = weightedArea > 0.0 ? integral / weightedArea : 1.0;
  }
};

//------------------------------------------------------------------------------
// The barycentric weights of the sample at f along the polyline edge (a, b): on the soup
// triangle of that edge, or (a plane-pair chain edge that is no soup edge) the nearer
// end's, from one of its triangles. -1: the end has no triangle.
std::int64_t EdgeSampleWeights(const TriangleSoup& soup, const FeatureDetection& detection,
  FeatureDetection::Index a, FeatureDetection::Index b, double f, double w[3])
{
  std::int64_t t = detection.TriangleOfEdge(a, b);
  if (t >= 0)
  {
    for (int c = 0; c < 3; ++c)
    {
      const auto v = soup.Triangle(t)[c];
      w[c] = v == a ? 1.0 - f : (v == b ? f : 0.0);
    }
    return t;
  }
  const auto v = f < 0.5 ? a : b;
  if (detection.IncidentBegin(v) == detection.IncidentBegin(v + 1))
  {
    return -1;
  }
  t = detection.IncidentTriangles()[detection.IncidentBegin(v)];
  for (int c = 0; c < 3; ++c)
  {
    w[c] = soup.Triangle(t)[c] == v ? 1.0 : 0.0;
  }
  return t;
}

} // namespace

//------------------------------------------------------------------------------
void PlaceFeatureSamples(const TriangleSoup& soup, const FeatureDetection& detection,
  double step, SampleSet& samples)
{
  std::vector<std::uint8_t> endTaken(soup.GetNumberOfPoints(), 0);
  for (const auto& line : detection.GetPolylines())
  {
    std::vector<double> arc(line.size(), 0.0);
    for (std::size_t k = 1; k < line.size(); ++k)
    {
      const double *a = soup.Point(line[k - 1]), *b = soup.Point(line[k]);
      arc[k] = arc[k - 1] +
        std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
          (a[2] - b[2]) * (a[2] - b[2]));
    }
    const double length = arc.back();
    const std::int64_t segments =
      std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(length / step - 1e-9)));
    std::size_t seg = 1;
    for (std::int64_t k = 0; k <= segments; ++k)
    {
      const double at = length * static_cast<double>(k) / static_cast<double>(segments);
      while (seg + 1 < line.size() && arc[seg] < at)
      {
        ++seg;
      }
      const auto a = line[seg - 1], b = line[seg];
      const double span = arc[seg] - arc[seg - 1];
      const double f = span > 0.0 ? std::max(0.0, std::min(1.0, (at - arc[seg - 1]) / span)) : 0.0;
      if (k == 0 || k == segments)
      {
        const auto vertex = (k == 0) ? line.front() : line.back();
        if (endTaken[vertex])
        {
          continue;
        }
        endTaken[vertex] = 1;
      }
      double w[3] = { 0.0, 0.0, 0.0 };
      const std::int64_t t = EdgeSampleWeights(soup, detection, a, b, f, w);
      if (t < 0)
      {
        continue;
      }
      double x[3];
      for (int c = 0; c < 3; ++c)
      {
        x[c] = (1.0 - f) * soup.Point(a)[c] + f * soup.Point(b)[c];
      }
      samples.Append(x, t, w);
    }
  }
}

namespace
{
//------------------------------------------------------------------------------
// Keeps exactly `count` samples, those at evenly spaced positions of their order (along
// the polylines, so every crease keeps its share).
void KeepEvenly(SampleSet& samples, std::int64_t count)
{
  const std::int64_t n = samples.GetNumberOfSamples();
  SampleSet kept;
  for (std::int64_t k = 0; k < count; ++k)
  {
    const std::int64_t i = k * n / count;
    kept.Append(&samples.Positions[3 * i], samples.Triangle[i], &samples.Barycentric[3 * i]);
  }
  samples = std::move(kept);
}

//------------------------------------------------------------------------------
// Per triangle: its weight times the largest keep probability g = (rho factor)^-2 inside
// it. rho grows with D and D is interpolated linearly, so that largest g is the one at
// the vertex nearest to a feature; a vertex that no front reached makes it 1 (the bound
// of g).
LargeVector<double> BoundedWeights(const TriangleSoup& soup, const SpacingFunction& spacing,
  const std::vector<double>& distance, const Execution& execution)
{
  LargeVector<double> weights(static_cast<std::size_t>(soup.GetNumberOfTriangles()));
  execution.For(0, soup.GetNumberOfTriangles(), [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t t = b; t < e; ++t)
    {
      const auto* v = soup.Triangle(t);
      const double d = std::min({ distance[v[0]], distance[v[1]], distance[v[2]] });
      const bool finite = std::isfinite(distance[v[0]]) && std::isfinite(distance[v[1]]) &&
        std::isfinite(distance[v[2]]);
      const double r = finite ? spacing.Rho(d) * spacing.Factor : 1.0;
      weights[t] = soup.Weights[t] / (r * r);
    }
  });
  return weights;
}

//------------------------------------------------------------------------------
// The draws 0..count-1 by increasing bucket of their cumulative-area position
// (SurfaceSampler::Sample's u = CounterUniform(seed, i, 0)), in id order within a bucket
// (a stable counting sort): in that order consecutive draws fall on neighbouring
// triangles, so the triangle search, the vertices and their distances are read in
// sequence instead of at random (each draw still writes its own slots: same result).
LargeVector<std::int32_t> DrawOrder(
  std::uint64_t seed, std::int64_t count, const Execution& execution)
{
  const std::int64_t buckets = std::max<std::int64_t>(1, count / 4);
  LargeVector<std::int32_t> bucket(static_cast<std::size_t>(count));
  execution.For(0, count, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i)
    {
      const double u = CounterUniform(seed, static_cast<std::uint64_t>(i), 0);
      bucket[i] = static_cast<std::int32_t>(
        std::min<std::int64_t>(buckets - 1, static_cast<std::int64_t>(u * buckets)));
    }
  });
  std::vector<std::int32_t> start(static_cast<std::size_t>(buckets) + 1, 0);
  for (std::int64_t i = 0; i < count; ++i)
  {
    ++start[bucket[i] + 1];
  }
  for (std::int64_t c = 0; c < buckets; ++c)
  {
    start[c + 1] += start[c];
  }
  LargeVector<std::int32_t> order(static_cast<std::size_t>(count));
  for (std::int64_t i = 0; i < count; ++i)
  {
    order[start[bucket[i]]++] = static_cast<std::int32_t>(i);
  }
  return order;
}

//------------------------------------------------------------------------------
// Candidates with density proportional to rho^-2, CandidateFactor per output point
// everywhere: independent samples of the area weighted by each triangle's bound of
// g = (rho factor)^-2, kept with probability g(x) / that bound (rejection sampling: the
// density of the kept ones is proportional to g, as with uniform samples thinned by g,
// but with few rejected: uniform samples thinned by g drew factor^2 / mean(g) samples per
// candidate, 3.6 on the dragon). Stratified samples (as the plain mode draws) were
// measured and not kept: far-half uniformity 83.99% against 84.22% on the fandisk at
// 50,000 points. Appends the kept candidates' positions to `all` and their spacings to
// `sigma`; their triangles and weights go to tri and bary.
bool DrawCandidates(const SamplingInput& input, const FeatureDistanceField& field,
  const SpacingFunction& spacing, const std::vector<double>& distance, const Execution& execution,
  LargeVector<double>& all, LargeVector<double>& sigma, LargeVector<std::int64_t>& tri,
  LargeVector<double>& bary)
{
  const SamplingParameters& p = input.Parameters;
  const TriangleSoup& soup = input.Soup;
  const LargeVector<double> bounded = BoundedWeights(soup, spacing, distance, execution);
  const SurfaceSampler sampler(soup.Points.data(), soup.Triangles.data(),
    soup.GetNumberOfTriangles(), bounded.data());
  // Expected kept = count x (integral of g) / (integral of the bounds).
  const double integral = spacing.MeanInv2 * input.Surface.GetWeightedArea() /
    (spacing.Factor * spacing.Factor);
  const double want = p.CandidateFactor * static_cast<double>(p.Target);
  const double count = integral > 0.0 ? want * sampler.GetWeightedArea() / integral : 0.0;
  if (!(count <= static_cast<double>(MaximumNumberOfSamples) * 20.0))
  {
    std::ostringstream s;
    s << "Feature-aware sampling needs " << count
      << " candidates before rejection, beyond the cap; nothing allocated.";
    execution.Error(s.str());
    return false;
  }
  const auto mu = static_cast<std::int64_t>(std::llround(count));
  // Large allocations (huge pages: the first touch of 4 KiB pages cost more than the
  // copies into them).
  LargeVector<std::int64_t> uTri(mu);
  LargeVector<double> uBary(3 * static_cast<std::size_t>(mu));
  LargeVector<double> uPos(3 * static_cast<std::size_t>(mu));
  LargeVector<double> uSigma(mu, -1.0); // < 0: rejected
  const LargeVector<std::int32_t> order = DrawOrder(p.Seed, mu, execution);
  if (!execution.BatchedFor(mu, 0.05, 0.2, [&](std::int64_t b, std::int64_t e) {
        for (std::int64_t k = b; k < e; ++k)
        {
          const std::int64_t i = order[k];
          sampler.Sample(p.Seed, i, &uTri[i], &uBary[3 * i], &uPos[3 * i]);
          const double rho = spacing.Rho(field.Interpolate(distance, uTri[i], &uBary[3 * i]));
          const double r = rho * spacing.Factor;
          const double bound = bounded[uTri[i]] / soup.Weights[uTri[i]];
          if (CounterUniform(p.Seed, static_cast<std::uint64_t>(i), 7) * bound < 1.0 / (r * r))
          {
            uSigma[i] = spacing.Scale * rho;
          }
        }
      }))
  {
    return false;
  }
  // The kept ones in draw order: the destination of each, then copied in parallel (one
  // growing append per array took longer than the draws).
  LargeVector<std::int64_t> slot(static_cast<std::size_t>(mu));
  std::int64_t kept = 0;
  for (std::int64_t i = 0; i < mu; ++i)
  {
    slot[i] = kept;
    kept += uSigma[i] >= 0.0 ? 1 : 0;
  }
  const std::size_t base = sigma.size();
  all.resize(3 * (base + static_cast<std::size_t>(kept)));
  sigma.resize(base + static_cast<std::size_t>(kept));
  tri.resize(static_cast<std::size_t>(kept));
  bary.resize(3 * static_cast<std::size_t>(kept));
  execution.For(0, mu, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i)
    {
      if (uSigma[i] >= 0.0)
      {
        const std::size_t k = static_cast<std::size_t>(slot[i]);
        std::copy_n(&uPos[3 * i], 3, &all[3 * (base + k)]);
        sigma[base + k] = uSigma[i];
        tri[k] = uTri[i];
        std::copy_n(&uBary[3 * i], 3, &bary[3 * k]);
      }
    }
  });
  return true;
}

//------------------------------------------------------------------------------
// Candidates (DrawCandidates); distance passes and weighted elimination around the fixed
// samples (pair radius min(sigma_i, sigma_j), AdaptiveElimination) to exactly the goal.
bool FreeSamples(const SamplingInput& input, const FeatureDistanceField& field,
  const SpacingFunction& spacing, const std::vector<double>& distance, const Execution& execution,
  SamplingResult& result, Stopwatch& clock)
{
  const SamplingParameters& p = input.Parameters;
  SampleSet& samples = result.Samples;
  const auto numFixed = static_cast<AdaptiveElimination::Index>(samples.GetNumberOfSamples());
  LargeVector<double> all(samples.Positions.begin(), samples.Positions.end());
  LargeVector<double> sigma(numFixed, result.FeatureSpacing);
  LargeVector<std::int64_t> candTri;
  LargeVector<double> candBary;
  if (!DrawCandidates(input, field, spacing, distance, execution, all, sigma, candTri, candBary))
  {
    return false;
  }
  const auto mk = static_cast<AdaptiveElimination::Index>(candTri.size());
  result.CandidateSeconds = clock.Seconds();
  clock.Restart();
  using Index = AdaptiveElimination::Index;
  // Lists to 10% beyond the distance passes' expected reach (the pair weights beyond it,
  // below (1 - 0.78)^8 = 5e-6 at 4 candidates per point, are left out).
  const double perPoint = static_cast<double>(mk) / std::max<std::int64_t>(1, p.Target - numFixed);
  AdaptiveElimination elimination(all.data(), numFixed, mk, sigma.data(),
    [&execution](Index count, const std::function<void(int, int)>& f) {
      execution.For(0, count, [&f](std::int64_t b, std::int64_t e) {
        f(static_cast<int>(b), static_cast<int>(e));
      });
    },
    AdaptiveElimination::ListFactorFor(perPoint, FeatureExclusion));
  elimination.SetProgress([&execution](double f) {
    if (execution.Aborted())
    {
      return false;
    }
    execution.Report(0.5 + 0.1 * f);
    return !execution.Aborted();
  });
  if (!execution.BatchedFor(mk, 0.2, 0.5, [&](std::int64_t b, std::int64_t e) {
        elimination.BuildNeighbors(static_cast<Index>(b), static_cast<Index>(e));
      }))
  {
    return false;
  }
  const auto keptFree = elimination.Eliminate(static_cast<Index>(p.Target) - numFixed, FeatureExclusion);
  if (execution.Aborted())
  {
    return false;
  }
  // The result's exact smallest pair distance from the lists when they prove it (else -1:
  // the filter searches the result).
  result.MinimumDistance = elimination.MinimumDistance();
  // The kept candidates after the fixed samples, in increasing id, filled in parallel
  // (one append at a time grew and copied the arrays).
  const auto numKept = static_cast<std::int64_t>(keptFree.size());
  samples.Resize(numFixed + numKept);
  execution.For(0, numKept, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i)
    {
      const auto k = static_cast<std::size_t>(keptFree[i]);
      const auto to = static_cast<std::size_t>(numFixed + i);
      const double* x = &all[3 * (static_cast<std::size_t>(numFixed) + k)];
      std::copy_n(x, 3, &samples.Positions[3 * to]);
      samples.Triangle[to] = candTri[k];
      std::copy_n(&candBary[3 * k], 3, &samples.Barycentric[3 * to]);
    }
  });
  execution.Report(0.6);
  result.EliminationSeconds = clock.Seconds();
  return true;
}
} // namespace

//------------------------------------------------------------------------------
bool FeatureAwareSampler::Run(
  const SamplingInput& input, const Execution& execution, SamplingResult& result)
{
  const SamplingParameters& p = input.Parameters;
  const TriangleSoup& soup = input.Soup;
  SpacingFunction spacing;
  spacing.Factor = Clamped("FeatureDensityFactor", p.FeatureDensityFactor, 1.0, 5.0, "", execution);
  const double band = Clamped("FeatureBandWidth", p.FeatureBandWidth, 0.5, 50.0, " spacings", execution);
  Stopwatch clock;
  const auto np = static_cast<FeatureDetection::Index>(soup.GetNumberOfPoints());
  FeatureDetection detection(soup.Points.data(), np, soup.Triangles.data(),
    soup.GetNumberOfTriangles(), soup.HasMultiplicity ? soup.Multiplicity.data() : nullptr,
    p.FeatureMinimumMultiplicity);
  if (!ComputeFeatureScores(detection, soup.Points.data(), np, static_cast<int>(p.FeatureDetection),
        execution, 0.0, 0.05))
  {
    return false;
  }
  if (detection.Classify(p.FeatureAngle) > 0)
  {
    detection.ChainPolylines(p.FeatureAngle, p.MinimumFeatureSize);
  }
  if (detection.GetPolylines().empty())
  {
    // No feature (a sphere): plain blue noise, identical to FeatureAware off.
    return CountEliminationSampler().Run(input, execution, result);
  }
  result.FeatureMode = true;
  FeatureDistanceField field(soup.Points.data(), np, soup.Triangles.data(),
    soup.GetNumberOfTriangles(), &detection.GetPointTriangles());
  result.FeatureDistance =
    field.Compute(detection.GetIsFeature(), [&execution](double) { return !execution.Aborted(); });
  if (execution.Aborted())
  {
    return false;
  }
  spacing.Fit(soup, result.FeatureDistance, input.Surface.GetWeightedArea(), p.Target, band);
  result.FeatureSpacing = spacing.Scale / spacing.Factor;
  result.SurfaceSpacing = spacing.Scale;
  PlaceFeatureSamples(soup, detection, result.FeatureSpacing, result.Samples);
  const std::int64_t placed = result.Samples.GetNumberOfSamples();
  const std::int64_t numFixed = std::min<std::int64_t>(placed, p.Target);
  bool ok = true;
  if (placed >= p.Target)
  {
    std::ostringstream s;
    s << "The " << placed << " feature samples reach the target of " << p.Target
      << " points: the output holds " << p.Target
      << " of them, evenly spaced in placement order (raise the target or lower "
         "FeatureDensityFactor).";
    execution.Warning(s.str());
    KeepEvenly(result.Samples, p.Target);
  }
  else
  {
    ok = FreeSamples(input, field, spacing, result.FeatureDistance, execution, result, clock);
  }
  result.Samples.Fixed.assign(result.Samples.GetNumberOfSamples(), 0);
  std::fill(result.Samples.Fixed.begin(), result.Samples.Fixed.begin() + numFixed, 1);
  return ok;
}
} // namespace solt
