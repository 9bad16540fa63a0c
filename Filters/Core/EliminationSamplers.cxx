// SPDX-License-Identifier: BSD-3-Clause
// CountEliminationSampler and DistanceEliminationSampler: stratified candidates, then
// SampleElimination (by count or by distance).
#include "SampleElimination.h"
#include "Sampler.h"
#include "Stopwatch.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

namespace solt
{
namespace
{
//------------------------------------------------------------------------------
// Candidates (positions only: the kept ones are drawn again at the end, which saves 32 of
// 56 bytes per candidate), the elimination, the kept candidates drawn again.
using Select = std::function<std::vector<SampleElimination::Index>(const SampleElimination&)>;
bool EliminateCandidates(const SamplingInput& input, const Execution& execution,
  const Select& select, SamplingResult& result)
{
  const SamplingParameters& p = input.Parameters;
  const double area = input.Surface.GetWeightedArea();
  SamplingPlan plan;
  if (!CheckedPlan(input, execution, plan))
  {
    return false;
  }
  using Index = SampleElimination::Index;
  const auto m = static_cast<Index>(std::llround(plan.Candidates));
  Stopwatch clock;
  LargeVector<double> cand(3 * static_cast<std::size_t>(m));
  if (!DrawCandidatePositions(input, m, execution, cand.data()))
  {
    return false;
  }
  result.CandidateSeconds = clock.Seconds();
  clock.Restart();
  auto owned = std::unique_ptr<SampleElimination>(new SampleElimination(cand.data(), m,
    plan.ListRadius, [&execution](Index n, const std::function<void(Index, Index)>& f) {
      execution.For(0, n, [&f](std::int64_t b, std::int64_t e) {
        f(static_cast<Index>(b), static_cast<Index>(e));
      });
    }));
  SampleElimination& elimination = *owned;
  LargeVector<double>().swap(cand); // copied in cell order by the elimination
  double shown = 0.5;               // progress through the passes, never backwards
  elimination.SetProgress([&execution, &shown](double f) {
    if (execution.Aborted())
    {
      return false; // already stopping: no more progress events
    }
    shown = std::max(shown, 0.5 + 0.1 * f);
    execution.Report(shown);
    return !execution.Aborted();
  });
  // One range (one list block) per thread and batch: large blocks sit on huge pages.
  const std::int64_t threads = std::max(1, execution.Threads);
  if (!execution.BatchedFor(m, 0.2, 0.5, false, [&](std::int64_t b, std::int64_t e) {
        execution.For(b, e,
          [&](std::int64_t bb, std::int64_t ee) {
            elimination.CollectNeighbors(static_cast<Index>(bb), static_cast<Index>(ee));
          },
          std::max<std::int64_t>(1, (e - b + threads - 1) / threads));
      }))
  {
    return false;
  }
  const std::vector<Index> kept = select(elimination);
  if (execution.Aborted())
  {
    return false;
  }
  // The result's smallest pair distance, from the lists (unknown, -1, when no two kept
  // points are within the list radius).
  result.MinimumDistance = elimination.MinimumDistance(kept);
  execution.Report(0.6);
  result.EliminationSeconds = clock.Seconds();
  owned.reset(); // the lists and the cells, before the kept candidates are drawn again
  RedrawCandidates(input, true, m, kept, execution, result.Samples);
  return true;
}
} // namespace

//------------------------------------------------------------------------------
bool CountEliminationSampler::Run(
  const SamplingInput& input, const Execution& execution, SamplingResult& result)
{
  const double area = input.Surface.GetWeightedArea();
  const auto target = static_cast<SampleElimination::Index>(input.Parameters.Target);
  return EliminateCandidates(input, execution,
    [area, target](const SampleElimination& elimination) {
      double achieved = 0.0;
      return elimination.EliminateToCountMaxMin(target, area, &achieved);
    },
    result);
}

//------------------------------------------------------------------------------
bool DistanceEliminationSampler::Run(
  const SamplingInput& input, const Execution& execution, SamplingResult& result)
{
  const double d = input.Parameters.MinimumDistance;
  return EliminateCandidates(input, execution,
    [d](const SampleElimination& elimination) { return elimination.EliminateToDistance(d); },
    result);
}
} // namespace solt
