// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTFeatureScores.h
 * @brief (private) solt::ComputeFeatureScores for a filter: progress and abort through the
 * filter (vtkFeatureDistanceField; vtkBlueNoiseResampler goes through its sampler).
 */
#ifndef SOLTFeatureScores_h
#define SOLTFeatureScores_h

#include "Core/FeatureScores.h"
#include "SOLTExecution.h"

#include <string>

/// Scores by method 0 (triangle normals) or 1 (plane pairs), progress from p0 to p1.
/// Returns false when an abort was requested.
inline bool SOLTFeatureScores(vtkAlgorithm* self, solt::FeatureDetection& detection,
  const double* xyz, solt::FeatureDetection::Index n, int method, double p0, double p1)
{
  auto silent = [](const std::string&) {};
  const solt::Execution execution = SOLTExecution(self, silent, silent);
  return solt::ComputeFeatureScores(detection, xyz, n, method, execution, p0, p1);
}

#endif
