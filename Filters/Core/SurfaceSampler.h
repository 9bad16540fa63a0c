// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SurfaceSampler.h
 * @brief Area-weighted random points on a triangle set (paper section 2.4, Algorithm 2),
 * VTK-free.
 *
 * A triangle is chosen through the cumulative distribution of its weighted area, then a
 * uniform point inside it from two uniforms (r1, r2): x = (1 - sqrt r1) a +
 * sqrt r1 (1 - r2) b + sqrt r1 r2 c. The optional per-triangle weight lets a caller undo
 * overlap: on a SOLT every surface point is covered by about three fan proposals, so
 * weighting a triangle by multiplicity / 3 gives a density uniform over the surface
 * rather than over the overlapping fans. Triangles with a non-finite vertex or zero area
 * get no samples. Sample i depends only on (seed, i): draw in parallel, in any order.
 * The triangle search goes through a guide table (a bucket per 4 triangles: the first
 * triangle past each bucket's start) that narrows the binary search to a few entries;
 * the triangle found is the one the search of the whole CDF finds. Memory: 8 bytes per
 * triangle for the CDF and 1 for the table (2 from 2^31 triangles). Construction: the
 * areas (random reads of the points) and the guide table are computed through the
 * execution's parallel loop when one is given, the running sum in triangle order on the
 * calling thread, so the CDF is the same for any thread count.
 */
#ifndef solt_SurfaceSampler_h
#define solt_SurfaceSampler_h

#include "Execution.h"
#include "LargeAllocator.h"

#include <cstdint>

namespace solt
{
/// The area SurfaceSampler gives the triangle (a, b, c): exact for tiny and huge
/// triangles (no under- or overflow), 0 when it is not finite and positive.
double SamplingArea(const double* a, const double* b, const double* c);

class SurfaceSampler
{
public:
  using Index = std::int32_t;

  /// weights: one multiplier per triangle, or null for 1. All arrays must outlive this.
  /// execution: its parallel loop builds the tables (null: sequential); same result.
  SurfaceSampler(const double* points, const Index* triangles, std::int64_t numTriangles,
    const double* weights = nullptr, const Execution* execution = nullptr);

  /// Total (unweighted) area of the usable triangles and their weighted area.
  double GetArea() const { return this->Area; }
  double GetWeightedArea() const { return this->WeightedArea; }
  std::int64_t GetNumberOfUsableTriangles() const { return this->Usable; }

  /// Sample i: its triangle, barycentric weights (of vertices 0, 1, 2) and position.
  void Sample(std::uint64_t seed, std::int64_t i, std::int64_t* triangle, double bary[3],
    double x[3]) const;

  /// Stratified sample i of `count` (i in [0, count)): its cumulative-area position is
  /// drawn uniformly in the i-th of `count` equal strata instead of in [0, 1), so every
  /// triangle receives its expected number of samples to within one and a set of samples
  /// has none of the Poisson clumps of independent draws. Same (seed, i) determinism.
  void SampleStratified(std::uint64_t seed, std::int64_t i, std::int64_t count,
    std::int64_t* triangle, double bary[3], double x[3]) const;

private:
  void SampleAt(std::uint64_t seed, std::int64_t i, double u, std::int64_t* triangle,
    double bary[3], double x[3]) const;
  std::int64_t FindTriangle(double target) const;
  const double* Points;
  const Index* Triangles;
  std::int64_t NumTriangles;
  LargeVector<double> CDF;
  // Bucket -> first triangle past it (FindTriangle): 32-bit entries below 2^31
  // triangles, else 64-bit ones (one of the two is empty).
  LargeVector<std::int32_t> Guide32;
  LargeVector<std::int64_t> Guide64;
  std::int64_t GuideEntries() const
  {
    return static_cast<std::int64_t>(
      this->Guide32.empty() ? this->Guide64.size() : this->Guide32.size());
  }
  std::int64_t GuideEntry(std::int64_t b) const
  {
    return this->Guide32.empty() ? this->Guide64[b] : this->Guide32[b];
  }
  double Area = 0.0;
  double WeightedArea = 0.0;
  std::int64_t Usable = 0;
};
} // namespace solt

#endif
