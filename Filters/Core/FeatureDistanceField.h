// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FeatureDistanceField.h
 * @brief D(x): the distance along a triangle soup (a SOLT) from every point to the
 * nearest feature point (paper section 2.5, Algorithm 4), VTK-free.
 *
 * **Method: fast marching on the soup** (Kimmel and Sethian 1998, "Computing geodesic
 * paths on manifolds"), with Dijkstra edge updates as the fallback. Points are accepted in
 * increasing order of D (a binary heap, ties by id); when point a is accepted, every
 * triangle (a, b, c) incident to a proposes for c: (1) the edge update D(a) + |ac|, and,
 * when b is accepted too, (2) the plane-wave update: the unit gradient g in the
 * triangle's plane with g . (b - a) = D(b) - D(a), pointing towards c, gives
 * D(c) = D(a) + g . (c - a), used only when the characteristic through c enters the
 * triangle through the edge ab (upwind causality) and D(c) >= max(D(a), D(b)).
 * D(c) is the smallest proposal of any triangle.
 *
 * Fast marching rather than the heat method / signed heat method (Crane et al. 2013, Feng
 * and Crane 2024) that the paper uses: the cotangent Laplacian of overlapping,
 * non-manifold fans is indefinite, while fast marching needs no global system (each
 * triangle is a local estimate, overlapping or duplicated triangles only add proposals,
 * the minimum is taken). The result is exact for straight fronts in a plane (distance to
 * a straight crease on a flat face), first-order accurate elsewhere (errors of a fraction
 * of the spacing; where two fronts meet, the plane-wave update underestimates slightly),
 * and 0 exactly on the sources. Points not connected to any source keep +infinity.
 *
 * Design notes and measured errors: docs/design/features.md.
 *
 * Complexity O((n + t) log n) time, sequential (the front order is inherently
 * sequential): an indexed heap (each point in it once), each point's triangles copied
 * contiguously, the next point's row prefetched. Memory 12 bytes per triangle corner
 * (plus the rows' 8 when they are built here) plus 25 per point. Deterministic.
 */
#ifndef solt_FeatureDistanceField_h
#define solt_FeatureDistanceField_h

#include "PointTriangles.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace solt
{
class FeatureDistanceField
{
public:
  using Index = std::int32_t;

  /// points: 3n doubles; triangles: 3 numTriangles ids in [0, n); both must outlive this.
  /// rows (optional): the point-to-triangle rows of these triangles already built (e.g.
  /// FeatureDetection's), which must outlive this; else they are built here.
  FeatureDistanceField(const double* points, Index n, const Index* triangles, std::int64_t numTriangles,
    const PointTriangles* rows = nullptr);

  /// D for every point, 0 at the sources (flag != 0), +infinity where unreachable.
  /// progress(fraction accepted) is called every few thousand accepted points and stops
  /// the march (the rest stays +infinity) when it returns false; it may be empty.
  std::vector<double> Compute(const std::vector<std::uint8_t>& sources,
    const std::function<bool(double)>& progress = {}) const;

  /// Plane-wave (fast marching) updates, on by default; off leaves the edge updates only
  /// (Dijkstra on the soup's edges, which overestimates off the mesh's edge directions),
  /// kept for comparison.
  void SetPlaneWaveUpdates(bool on) { this->PlaneWaveUpdates = on; }

  /// D at a point inside triangle t with barycentric weights w (of its vertices 0, 1, 2).
  double Interpolate(const std::vector<double>& d, std::int64_t t, const double* w) const;

private:
  const double* Points;
  Index N;
  const Index* Triangles;
  std::int64_t NumTriangles;
  std::unique_ptr<PointTriangles> OwnRows; // when none were given
  const PointTriangles& Rows;
  bool PlaneWaveUpdates = true;
};
} // namespace solt

#endif
