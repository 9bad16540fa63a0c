// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Remesher.h
 * @brief A manifold, consistently oriented triangle mesh on exactly the points of a
 * resampled (blue-noise) cloud, VTK-free (docs/remesh.md states the method and when its
 * guarantees hold).
 *
 * Steps (`Remesher::Run`):
 *  1. **Candidates**: the k nearest neighbours (exact: a grid of cells as wide as the
 *     radius that holds the k nearest of 90% of 256 sampled points, x 1.1, serves every
 *     point with k neighbours within it; PointGrid the others) and the Series of Local
 *     Triangulations (LocalTriangulation.h, all fan triangles, MinimumMultiplicity 1, with
 *     sector completion, the triangle guard `TriangleGuard` and normal orientation): every fan
 *     triangle is a candidate with its multiplicity m (1..3 fans of its vertices proposed
 *     it), wound like the oriented normals. The guard drops fan triangles much longer than
 *     the local spacing, so fans do not bridge true holes (the bunny's base).
 *  2. **Consensus selection** (greedy, deterministic): candidates with a minimum angle of
 *     at least 1 degree, by decreasing m, then by decreasing minimum angle, then by
 *     their order (sorted vertex triples); a candidate is kept when none of its
 *     three directed edges is used yet (so every edge has at most two triangles, wound in
 *     opposite directions: edge-manifold and consistently oriented by construction). A
 *     candidate with m below `MinimumMultiplicity` is kept only when it also closes a gap:
 *     at least `GapEdges` of its edges are boundary edges of the triangles kept so far.
 *     A candidate facing away from one of its vertices' normals (the input `normals` when
 *     given, which then also wind the candidates; else the fans' oriented normals) by more
 *     than 120 degrees is never kept: it joins the two sides of a wall or knife edge
 *     thinner than the spacing.
 *  3. **Vertex repair**: a vertex whose umbrella is several fans keeps its largest fan; the
 *     triangles of the others are removed (repeated until every vertex has one fan).
 *     **Fragments**: connected pieces of at most 10 triangles that hold less than 1% of
 *     all triangles are removed (their points go to step 5).
 *  4. **Hole filling**: boundary loops of at most `MaximumHoleEdges` edges are triangulated
 *     by ear cutting (the ear of largest minimum angle among those that are convex about
 *     the loop's normal and hold no other loop vertex in the loop's plane, and whose new
 *     edge is not an edge of the mesh). A loop of more than 4 edges is left open when its
 *     reversed winding disagrees with the triangles around it (an outer boundary, not a
 *     hole: a flat disc stays a disc); one of 3 or 4 edges when it bounds a piece of 1 or 2
 *     triangles; any loop whose centroid lies farther than `HoleEmptyRadius` (1)
 *     spacings from every point (the sampling left a disc that wide empty: a true hole,
 *     or the rest of one that the candidates bridged; when such a loop shares a triangle
 *     with another boundary loop, or is two mesh edges from one, the hole was split across
 *     a waist narrower than the guard and the triangles joining the two loops (or on that
 *     path) are removed, then the vertex repair runs);
 *     any loop when no valid ear is left.
 *  5. **Unused points**: a point in no triangle (its fans never reached consensus) is
 *     inserted in the nearest triangle (1-to-3 split) when it projects inside it, or joined
 *     to the nearest boundary edge, in passes while one inserts some (at most 16: a cluster
 *     of unused points fills from its rim); a point within the degeneracy tolerance of a
 *     used vertex (a duplicate) stays unused.
 *  6. **Final check and orientation**: the vertex repair runs again (any triangle it drops
 *     is counted in `RepairDroppedTriangles` and warned about); the counters come from
 *     the vertices' umbrellas (OrientedMesh::Topology); each closed component is
 *     flipped to a positive signed volume (outward); an open component is flipped to agree
 *     with the input normals when given.
 * The output is edge- and vertex-manifold and consistently oriented in every case; the
 * genus, the boundary loops and the components equal the sampled surface's when the
 * spacing is well below the local feature size (docs/remesh.md).
 *
 * Threading: steps 1 run through the Execution's parallel loop; steps 2-6 are sequential.
 * Deterministic: the result depends only on the points (in the given order) and options.
 * Complexity: O(n k^2) for the fans, O(T log T) for the selection (T candidates).
 * Memory: besides the candidates, the neighbour grid (28 bytes per point and 4 per cell,
 * at most 8 cells per point) while the neighbours are searched.
 */
#ifndef solt_Remesher_h
#define solt_Remesher_h

#include "Execution.h"
#include "Neighborhoods.h"

#include <cstdint>
#include <vector>

namespace solt
{
struct RemeshOptions
{
  int NumberOfNeighbors = 16;   ///< k of the fans (3..64)
  int MinimumMultiplicity = 2;  ///< consensus: fans that must agree on a triangle (1..3)
  int GapEdges = 2;             ///< boundary edges a non-consensus candidate must close (1..3)
  int MaximumHoleEdges = 12;    ///< longest boundary loop filled (0: no hole filling)
  /// A loop is a true hole, left open, when its centroid is farther than this many
  /// spacings (its vertices' mean nearest-neighbour distance) from every point (0: off).
  double HoleEmptyRadius = 1.0;
  bool InsertUnusedPoints = true; ///< step 5
  double TangentThreshold = 0.5;  ///< the fans' tangent similarity filter
  /// LocalTriangulation's triangle guard: a fan triangle longer than this many guard
  /// lengths of its vertices is no candidate (0: off), so fans do not bridge true holes.
  double TriangleGuard = 2.0;
};

struct RemeshResult
{
  std::vector<Index> Triangles; ///< 3 point ids per triangle
  std::int64_t CandidateTriangles = 0;
  std::int64_t ConsensusTriangles = 0;   ///< kept with multiplicity >= MinimumMultiplicity
  std::int64_t GapTriangles = 0;         ///< kept below it, closing a gap
  std::int64_t NonManifoldVertexRepairs = 0; ///< triangles removed by the vertex repair
  std::int64_t RepairDroppedTriangles = 0;   ///< of those, removed by the final check
  std::int64_t FragmentTriangles = 0;        ///< triangles of the fragments removed (3b)
  std::int64_t HolesFilled = 0;
  std::int64_t HoleTriangles = 0;
  std::int64_t HolesLeftOpen = 0;        ///< loops not filled (too long, outer, no ear)
  std::int64_t BridgeTriangles = 0;      ///< removed to rejoin the parts of a split hole
  std::int64_t InsertedPoints = 0;
  std::int64_t UnusedPoints = 0;
  std::int64_t FlippedComponents = 0;
  /// Topology of the result (MeshTopology.h).
  std::int64_t NonManifoldEdges = 0, NonManifoldVertices = 0, BoundaryLoops = 0,
               Components = 0, Edges = 0, UsedPoints = 0;
  double Genus = 0.0; ///< (2C - B - (V - E + F)) / 2
  /// Wall-clock seconds: the candidates (step 1), the selection (2), the repairs (3-5),
  /// the final check, orientation and counters (6).
  double CandidateTime = 0.0, SelectionTime = 0.0, RepairTime = 0.0, FinishTime = 0.0;
};

class Remesher
{
public:
  /// points: 3n finite doubles (best translated near the origin); normals: 3n or null (then
  /// the orientation of open components comes from the fans' normal orientation alone).
  /// Returns false on abort (result then holds no triangle).
  static bool Run(const double* points, const double* normals, Index n,
    const RemeshOptions& options, const Execution& execution, RemeshResult& result);
};
} // namespace solt

#endif
