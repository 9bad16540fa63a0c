// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SurfaceRelaxation.h
 * @brief Repulsion relaxation of samples on a triangle surface, VTK-free.
 *
 * One iteration moves every sample x_i by
 *   0.5 s * sum_j w_ij u_ij / max(1, sum_j w_ij),  w_ij = (1 - d_ij / (1.4 s))^2,
 * over the neighbours j within 1.4 s (u_ij: unit vector from x_j to x_i, s: the hexagonal
 * spacing of the target density, sqrt(2 A / (sqrt 3 N))); the 1.4 s reach (first shell
 * only) measured better than 2 s on a sphere and the bunny (uniformity 95.1% vs 95.3%,
 * relative radius 0.76 vs 0.65 at 20 iterations). The sample is then projected back to the
 * closest point of the surface (TriangleGrid), so every iteration keeps the samples on the
 * surface. A hexagonal arrangement of spacing s is a fixed point (the forces of the six
 * neighbours cancel). A variant that moved each sample to the mean of the positions at
 * distance s from its six nearest neighbours was tried and was worse (87%). Jacobi style: an iteration reads the previous positions only, so it is
 * deterministic for any thread count.
 */
#ifndef solt_SurfaceRelaxation_h
#define solt_SurfaceRelaxation_h

#include "LargeAllocator.h"
#include "PointGrid.h"
#include "SOLTCoreExport.h"
#include "TriangleGrid.h"

#include <cstdint>
#include <memory>

namespace solt
{
class SOLT_CORE_EXPORT SurfaceRelaxation
{
public:
  using Index = std::int32_t;

  /// samples: 3n positions, updated in place; triangle: n source-triangle ids, updated.
  SurfaceRelaxation(double* samples, std::int64_t* triangle, Index n, const TriangleGrid& surface,
    double spacing);
  ~SurfaceRelaxation();

  /// One iteration: BeginIteration (sequential), Move over all samples, EndIteration.
  void BeginIteration();
  void Move(Index begin, Index end);
  void EndIteration();

private:
  double* Samples;
  std::int64_t* Triangle;
  Index N;
  const TriangleGrid& Surface;
  double Spacing;
  LargeVector<double> Previous;
  std::unique_ptr<PointGrid> Grid;
};
} // namespace solt

#endif
