// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TriangleGrid.h
 * @brief Exact closest-point queries against a triangle set (mesh or SOLT soup), VTK-free.
 *
 * Triangles are binned into a uniform grid (each into every cell its bounding box
 * overlaps; about as many cells as triangles, capped at 64 cells per triangle on
 * average). A query visits shells of cells around the query point until the best
 * distance found is below the distance to the unvisited cells, and computes the exact
 * point-triangle distance (Ericson, Real-Time Collision Detection, 5.1.5). Degenerate
 * triangles are handled as segments or points. Queries are const and thread safe.
 */
#ifndef solt_TriangleGrid_h
#define solt_TriangleGrid_h

#include "LargeAllocator.h"

#include <cstdint>

namespace solt
{
/// Squared distance from p to triangle (a, b, c); the closest point into q when given.
double PointTriangleDistance2(
  const double* p, const double* a, const double* b, const double* c, double* q = nullptr);

class TriangleGrid
{
public:
  using Index = std::int32_t;

  /// points: 3n doubles, triangles: 3t vertex ids; both must outlive the grid.
  TriangleGrid(const double* points, const Index* triangles, std::int64_t numTriangles);

  /// Squared distance from x to the nearest triangle (infinity when there is none); the
  /// triangle's id into *triangle and the closest point into q when given.
  double Closest(const double* x, std::int64_t* triangle = nullptr, double* q = nullptr) const;

  /// The same answer as Closest (the same triangle, ties to the smaller id), faster when
  /// x is near triangle `hint` (a valid id): only the cells within x's distance to the
  /// hint are scanned, since the closest triangle cannot be farther.
  double ClosestNear(const double* x, std::int64_t hint, std::int64_t* triangle = nullptr,
    double* q = nullptr) const;

private:
  void CellOf(const double* x, int c[3]) const;
  double TriangleDistance2(const double* x, std::int64_t t, double* q = nullptr) const;

  const double* Points;
  const Index* Triangles;
  std::int64_t NumTriangles;
  double Origin[3];
  double CellSize;
  int Dims[3];
  LargeVector<std::int64_t> CellStart;
  LargeVector<std::int64_t> CellTriangles;
};
} // namespace solt

#endif
