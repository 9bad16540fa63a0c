// SPDX-License-Identifier: BSD-3-Clause
#include "Sampler.h"

#include "Stopwatch.h"

#include <cmath>

namespace solt
{
//------------------------------------------------------------------------------
std::unique_ptr<Sampler> MakeSampler(const SamplingParameters& parameters)
{
  switch (parameters.Mode)
  {
    case SamplingMode::Random:
      return std::unique_ptr<Sampler>(new RandomSampler);
    case SamplingMode::BlueNoiseDistance:
      return std::unique_ptr<Sampler>(new DistanceEliminationSampler);
    case SamplingMode::FarthestPoint:
      return std::unique_ptr<Sampler>(new FarthestPointSampler);
    case SamplingMode::BlueNoiseCount:
    default:
      if (parameters.FeatureAware)
      {
        return std::unique_ptr<Sampler>(new FeatureAwareSampler);
      }
      return std::unique_ptr<Sampler>(new CountEliminationSampler);
  }
}

//------------------------------------------------------------------------------
void DrawCandidate(const SamplingInput& input, bool stratified, std::int64_t m, std::int64_t i,
  std::int64_t* triangle, double bary[3], double x[3])
{
  if (stratified)
  {
    input.Surface.SampleStratified(input.Parameters.Seed, i, m, triangle, bary, x);
  }
  else // Algorithm 2: independent draws
  {
    input.Surface.Sample(input.Parameters.Seed, i, triangle, bary, x);
  }
}

//------------------------------------------------------------------------------
bool DrawCandidatePositions(const SamplingInput& input, std::int64_t m, const Execution& execution,
  double* positions)
{
  return execution.BatchedFor(m, 0.0, 0.2, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i)
    {
      std::int64_t t;
      double w[3];
      DrawCandidate(input, true, m, i, &t, w, positions + 3 * i);
    }
  });
}

//------------------------------------------------------------------------------
bool CheckedPlan(const SamplingInput& input, const Execution& execution, SamplingPlan& plan)
{
  plan = PlanSampling(input.Parameters, input.Surface.GetWeightedArea(), PhysicalMemoryBytes());
  if (!plan.Warning.empty())
  {
    execution.Warning(plan.Warning);
  }
  if (!plan.Valid())
  {
    execution.Error(plan.Error);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void RedrawCandidates(const SamplingInput& input, bool stratified, std::int64_t m,
  const std::vector<std::int32_t>& kept, const Execution& execution, SampleSet& samples)
{
  const auto n = static_cast<std::int64_t>(kept.size());
  samples.Resize(n);
  execution.For(0, n, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i)
    {
      DrawCandidate(input, stratified, m, kept[i], &samples.Triangle[i], &samples.Barycentric[3 * i],
        &samples.Positions[3 * i]);
    }
  });
}

//------------------------------------------------------------------------------
bool RandomSampler::Run(const SamplingInput& input, const Execution& execution, SamplingResult& result)
{
  SamplingPlan plan;
  if (!CheckedPlan(input, execution, plan))
  {
    return false;
  }
  Stopwatch clock;
  const auto m = static_cast<std::int64_t>(std::llround(plan.Candidates));
  SampleSet& samples = result.Samples;
  samples.Resize(m);
  const bool ok = execution.BatchedFor(m, 0.0, 0.2, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i)
    {
      DrawCandidate(input, false, m, i, &samples.Triangle[i], &samples.Barycentric[3 * i],
        &samples.Positions[3 * i]);
    }
  });
  result.CandidateSeconds = clock.Seconds();
  return ok;
}
} // namespace solt
