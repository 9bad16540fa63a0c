// SPDX-License-Identifier: BSD-3-Clause
#include "FeatureScores.h"

#include "PlanePairScores.h"

#include <utility>
#include <vector>

namespace solt
{
//------------------------------------------------------------------------------
bool ComputeFeatureScores(FeatureDetection& detection, const double* xyz,
  FeatureDetection::Index n, int method, const Execution& execution, double p0, double p1)
{
  using Index = FeatureDetection::Index;
  if (method == 0)
  {
    execution.For(0, detection.GetNumberOfTriangles(),
      [&](std::int64_t b, std::int64_t e) { detection.ComputeTriangleNormals(b, e); });
    return execution.BatchedFor(n, p0, p1, [&](std::int64_t b, std::int64_t e) {
      detection.ComputeScores(static_cast<Index>(b), static_cast<Index>(e));
    });
  }
  const double step = (p1 - p0) / 3.0;
  PlanePairScores pairs(xyz, n);
  if (!execution.BatchedFor(n, p0, p0 + step, [&](std::int64_t b, std::int64_t e) {
        pairs.FindNeighbours(static_cast<Index>(b), static_cast<Index>(e));
      }))
  {
    return false;
  }
  pairs.FinishNeighbours();
  if (!execution.BatchedFor(n, p0 + step, p0 + 2 * step, [&](std::int64_t b, std::int64_t e) {
        pairs.ComputeNormals(static_cast<Index>(b), static_cast<Index>(e));
      }))
  {
    return false;
  }
  std::vector<float> scores(n), directions(3 * static_cast<std::size_t>(n)), leads(n);
  if (!execution.BatchedFor(n, p0 + 2 * step, p1, [&](std::int64_t b, std::int64_t e) {
        pairs.ComputeScores(static_cast<Index>(b), static_cast<Index>(e), scores.data(),
          directions.data(), leads.data());
      }))
  {
    return false;
  }
  detection.SetPlanePairScores(std::move(scores), std::move(directions), std::move(leads),
    pairs.TakeNeighbours(), PlanePairScores::K, pairs.GetMeanSpacing());
  return true;
}
} // namespace solt
