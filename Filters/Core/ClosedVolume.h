// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ClosedVolume.h
 * @brief Volumes by the divergence theorem, VTK-free: of a closed mesh, of a consistently
 * oriented mesh with holes once closed up, and of a weighted triangle soup (a SOLT's fans)
 * once its chain boundary is closed up. Used by WindingNumberVolume.h's SurfaceVolume and
 * ReconstructionVolume before their grid.
 *
 * A closed, consistently oriented mesh (every undirected edge used by exactly two
 * triangles, once in each direction) encloses sum_t (a . (b x c)) / 6 exactly. A mesh or
 * soup with a boundary is closed up first: its boundary edges (for a mesh, the directed
 * edges whose reverse no triangle has; for a weighted soup, the net weight per undirected
 * edge of the chain sum_t weight_t t) are grouped in components (edges sharing a vertex),
 * and each edge (a, b) of weight m gets the closing triangle (b, a, c) of weight m, c its
 * component's centroid. A boundary is a cycle (at every vertex the weights leaving and
 * entering agree), so the closing spokes cancel and the closed-up chain has no boundary:
 * the sum is then the integral of its winding number, independent of the origin. For a
 * SOLT soup weighted by Multiplicity / 3, fans that agree add up to one layer with no
 * boundary; fans that disagree (a quad split along both diagonals: four triangles of
 * weight 2/3) leave a third of the quad's edges, closed by a fan in the quad.
 *
 * Cost O(t log k) (edges grouped by vertex with a counting sort, each group sorted, on
 * huge pages). With an Execution the per-vertex passes (the groups' sorts, the boundary
 * and net weights) run in parallel over fixed blocks of vertices whose boundary edges are
 * concatenated in order; the grouping and the volume and area sums stay sequential: the
 * same bits for any thread count, and as without an Execution.
 */
#ifndef solt_ClosedVolume_h
#define solt_ClosedVolume_h

#include "Execution.h"

#include <cstdint>

namespace solt
{
/// Signed volume sum (a . (b x c)) / 6 of the triangles (3 ids each into 3n doubles). Sets
/// *closedAndOriented when every undirected edge has exactly two triangles traversing it
/// in opposite directions.
double SignedMeshVolume(const double* points, const std::int32_t* triangles,
  std::int64_t nTriangles, bool* closedAndOriented);

/// A mesh closed up (see the file comment). Oriented false: a directed edge used twice, a
/// degenerate edge or a negative id (not consistently oriented), or no triangles; then the
/// rest is 0. BoundaryEdges: the directed edges whose reverse no triangle has (0: closed,
/// Volume is then SignedMeshVolume's). AddedAreaPercent: the closing fans' area in percent
/// of the mesh's.
struct ClosedUpVolume
{
  bool Oriented = false;
  std::int64_t BoundaryEdges = 0;
  double Volume = 0.0;
  double AddedAreaPercent = 0.0;
};
ClosedUpVolume ClosedUpMeshVolume(const double* points, const std::int32_t* triangles,
  std::int64_t nTriangles, const Execution* execution = nullptr);

/// The same for a weighted soup (weights null: all 1), e.g. a SOLT's fans weighted by
/// Multiplicity / 3: its boundary is that of the chain sum_t weight_t t (per undirected
/// edge, the weights traversing it one way minus the other way; edges with a net weight
/// are closed by fans carrying it), so overlapping fans that agree cancel and only where
/// they disagree, and at real holes, is anything added. Volume is then the integral of the
/// closed-up soup's winding number. Oriented false only for a negative id, a degenerate
/// edge or no triangles.
ClosedUpVolume ClosedUpSoupVolume(const double* points, const std::int32_t* triangles,
  const double* weights, std::int64_t nTriangles, const Execution* execution = nullptr);

/// SurfaceVolume closes up a consistently oriented mesh whose closing fans add at most this
/// share of its area (percent); larger holes are left to the winding number.
constexpr double MaximumClosingAreaPercent = 5.0;
} // namespace solt

#endif
