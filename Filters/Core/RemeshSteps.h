// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RemeshSteps.h
 * @brief The hole filling and the insertion of unused points of the Remesher (steps 4 and
 * 5 of Remesher.h), on an OrientedMesh. VTK-free, sequential, deterministic.
 */
#ifndef solt_RemeshSteps_h
#define solt_RemeshSteps_h

#include "OrientedMesh.h"
#include "PointGrid.h"

#include <cstdint>

namespace solt
{
struct HoleFillingCounts
{
  std::int64_t Filled = 0, Triangles = 0, LeftOpen = 0;
  std::int64_t BridgeTriangles = 0; ///< removed to rejoin the parts of a split hole
};

/// Step 4: fills every boundary loop of at most maxEdges edges that is a hole (see
/// Remesher.h) by ear cutting; a loop that cannot be filled completely is left as it was.
/// A loop whose centroid lies farther than emptyRadius x its vertices' mean
/// nearest-neighbour distance from every point (grid: on the same points) encloses a part
/// of the surface the sampling left empty, a true hole, and stays open (emptyRadius <= 0:
/// no such test).
HoleFillingCounts FillHoles(
  OrientedMesh& mesh, int maxEdges, const PointGrid& grid, double emptyRadius);

/// Step 5: inserts each point that is in no triangle into the nearest triangle or boundary
/// edge found among the triangles of its k nearest points (grid: on the same points);
/// points closer than tol x (their nearest distance to a used vertex scale) to a used
/// vertex stay unused. Returns the number inserted.
std::int64_t InsertUnusedPoints(OrientedMesh& mesh, const PointGrid& grid, double tol);
} // namespace solt

#endif
