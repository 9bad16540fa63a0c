// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FeatureScores.h
 * @brief The feature scores of a FeatureDetection by either detection method, in batches
 * that report progress and honour abort through an Execution. VTK-free.
 */
#ifndef solt_FeatureScores_h
#define solt_FeatureScores_h

#include "Execution.h"
#include "FeatureDetection.h"

namespace solt
{
/// method 0: triangle normals (FeatureDetection::ComputeScores); 1: plane pairs
/// (PlanePairScores.h) on the same points xyz (3n). Progress from p0 to p1. Returns false
/// when an abort was requested.
bool ComputeFeatureScores(FeatureDetection& detection, const double* xyz,
  FeatureDetection::Index n, int method, const Execution& execution, double p0, double p1);
} // namespace solt

#endif
