// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTFeatureScores.h
 * @brief (private) The feature scores of a FeatureDetection by either method, in
 * batches that report progress and honour abort: shared by vtkFeatureDistanceField and
 * vtkBlueNoiseResampler's feature-aware path.
 */
#ifndef SOLTFeatureScores_h
#define SOLTFeatureScores_h

#include "Core/FeatureDetection.h"
#include "Core/PlanePairScores.h"
#include "SOLTBatchedFor.h"

#include <utility>
#include <vector>

/// method 0: triangle normals (FeatureDetection::ComputeScores); 1: plane pairs
/// (Core/PlanePairScores.h) on the same points xyz (3n). Progress from p0 to p1.
/// Returns false when an abort was requested.
inline bool SOLTFeatureScores(vtkAlgorithm* self, solt::FeatureDetection& detection,
  const double* xyz, solt::FeatureDetection::Index n, int method, double p0, double p1)
{
  using Index = solt::FeatureDetection::Index;
  if (method == 0)
  {
    return SOLTBatchedFor(self, n, p0, p1, [&](vtkIdType b, vtkIdType e) {
      detection.ComputeScores(static_cast<Index>(b), static_cast<Index>(e));
    });
  }
  const double step = (p1 - p0) / 3.0;
  solt::PlanePairScores pairs(xyz, n);
  if (!SOLTBatchedFor(self, n, p0, p0 + step, [&](vtkIdType b, vtkIdType e) {
        pairs.FindNeighbours(static_cast<Index>(b), static_cast<Index>(e));
      }))
  {
    return false;
  }
  pairs.FinishNeighbours();
  if (!SOLTBatchedFor(self, n, p0 + step, p0 + 2 * step, [&](vtkIdType b, vtkIdType e) {
        pairs.ComputeNormals(static_cast<Index>(b), static_cast<Index>(e));
      }))
  {
    return false;
  }
  std::vector<float> scores(n), directions(3 * static_cast<std::size_t>(n)), leads(n);
  if (!SOLTBatchedFor(self, n, p0 + 2 * step, p1, [&](vtkIdType b, vtkIdType e) {
        pairs.ComputeScores(
          static_cast<Index>(b), static_cast<Index>(e), scores.data(), directions.data(), leads.data());
      }))
  {
    return false;
  }
  detection.SetPlanePairScores(std::move(scores), std::move(directions), std::move(leads),
    pairs.TakeNeighbours(), solt::PlanePairScores::K, pairs.GetMeanSpacing());
  return true;
}

#endif
