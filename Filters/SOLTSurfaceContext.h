// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTSurfaceContext.h
 * @brief (private) What makes vtkSOLTSurface's pipeline compute, on one rank's owned and
 * ghost points, what it computes on the whole cloud: the whole cloud's box and centre,
 * the points' global ranks, and the cloud-wide statistics taken over all ranks.
 */
#ifndef SOLTSurfaceContext_h
#define SOLTSurfaceContext_h

#include <cstdint>
#include <vector>

struct SOLTSurfaceContext
{
  const double* Box = nullptr;          ///< the whole cloud's bounds (6)
  const double* Center = nullptr;       ///< its translation centre (3)
  const std::int64_t* GlobalRanks = nullptr; ///< per input point of the part, increasing
  double CloudMedianSpacing = -1.0;     ///< the outlier stage's s_med over all ranks
  double CloudMedianSpread = -1.0;      ///< and its S_med
  double Radius = 0.0;                  ///< radius mode: the whole cloud's automatic radius
  std::int64_t CloudSize = 0;           ///< finite points of the whole cloud
  /// Output (optional): per input point of the part, its component of the fan graph
  /// (named by a point's input id; -1 without a plane), when OrientNormals is on.
  std::vector<std::int64_t>* Components = nullptr;
};

#endif
