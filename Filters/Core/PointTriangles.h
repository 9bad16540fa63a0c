// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PointTriangles.h
 * @brief The triangles incident to each point of a triangle soup, in compressed rows
 * (a counting sort of the corners: linear, sequential, increasing triangle ids within a
 * row, so deterministic), shared by FeatureDetection and FeatureDistanceField.
 * Memory: 8 bytes per triangle corner plus 8 per point, in huge-page-backed arrays
 * (LargeAllocator.h: first touching tens of MB of 4 KB pages costs more than the sort).
 */
#ifndef solt_PointTriangles_h
#define solt_PointTriangles_h

#include "LargeAllocator.h"

#include <cstdint>
#include <vector>

namespace solt
{
struct PointTriangles
{
  /// triangles: 3 numTriangles ids in [0, n).
  PointTriangles(std::int32_t n, const std::int32_t* triangles, std::int64_t numTriangles)
    : Offsets(static_cast<std::size_t>(n) + 1, 0)
  {
    for (std::int64_t t = 0; t < 3 * numTriangles; ++t)
    {
      ++this->Offsets[triangles[t] + 1];
    }
    for (std::int32_t p = 0; p < n; ++p)
    {
      this->Offsets[p + 1] += this->Offsets[p];
    }
    this->Incident.resize(static_cast<std::size_t>(this->Offsets[n]));
    LargeVector<std::int64_t> fill(this->Offsets.begin(), this->Offsets.end() - 1);
    for (std::int64_t t = 0; t < numTriangles; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        this->Incident[fill[triangles[3 * t + k]]++] = t;
      }
    }
  }
  /// The triangles of point p: Incident[Offsets[p] .. Offsets[p + 1]).
  LargeVector<std::int64_t> Offsets;
  LargeVector<std::int64_t> Incident;
};
} // namespace solt

#endif
