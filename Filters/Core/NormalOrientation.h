// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NormalOrientation.h
 * @brief Consistent orientation of the PCA normals of a Series of Local Triangulations,
 * per connected component of its fan graph (step 6 of LocalTriangulation), and the
 * winding of its triangles to match.
 *
 * PCA normals have an arbitrary sign. `OrientNormalsPerComponent` propagates one sign per
 * connected component of the fan graph (p -- q when q is in p's ring), seeded at the
 * component's lowest id, most trusted relation first (Hoppe et al. 1992, "Surface
 * reconstruction from unorganized points", with a bucketed priority queue of 64 levels):
 *  - **winding relation**: when the fans of p and q hold a common triangle, each winds it
 *    counter-clockwise about its own normal, so the two normals lie on the same side of
 *    the surface iff the windings agree. This holds across sharp creases, where
 *    n_p . n_q is small or negative; these relations rank above all others;
 *  - otherwise the sign of n_p . n_q.
 * Within each kind, relations rank by |n_p . n_q|. A point without a tangent plane is
 * neither oriented nor crossed. The component is then flipped as a whole when its flux
 * sum_p n_p . (x_p - c) h_p^2 (c: the component's centroid) is negative: by the divergence
 * theorem the flux of outward normals is 3x the enclosed volume, so closed surfaces get
 * outward normals. The rings are the adjacency: no extra graph is stored.
 *
 * `WindTrianglesLikeNormals` then swaps two vertices of every triangle whose geometric
 * normal points against the sum of its vertices' normals.
 *
 * Threading and determinism: `OrientNormalsPerComponent` is sequential and deterministic
 * (seeds by increasing id, each priority level last in, first out). Memory: O(n) bytes
 * plus the queue. `WindTrianglesLikeNormals` writes only the triangles of its range; the
 * caller may run ranges in parallel.
 */
#ifndef solt_NormalOrientation_h
#define solt_NormalOrientation_h

#include "Neighborhoods.h"

#include <cstdint>

namespace solt
{
/// The fans of a LocalTriangulation, read-only: the graph along which normals are
/// oriented. Every pointer covers NumberOfPoints entries (Points: 3 per point).
struct FanRings
{
  Index NumberOfPoints = 0;
  const double* Points = nullptr;
  /// Ring of p: Rings->Ids[Rings->Offsets[p] ...], RingSize[p] ids counter-clockwise
  /// about p's (unoriented) normal.
  const Neighborhoods* Rings = nullptr;
  const std::uint8_t* RingSize = nullptr;
  /// Bit j of ClosedWedges[p]: the wedge ring[j] -> ring[j + 1] is the fan triangle
  /// (p, ring[j], ring[j + 1]); an open wedge is a boundary gap.
  const std::uint64_t* ClosedWedges = nullptr;
  /// 0 for a point without a tangent plane (its normal is (0,0,0)).
  const std::uint8_t* HasPlane = nullptr;
  /// h(p), the weight of p in the flux (the area of p's patch is about h^2).
  const double* LengthScales = nullptr;
};

/// Flips normals (3 per point, unit or 0) in place so that they are consistent per
/// connected component of the fan graph, and outward on closed surfaces. components
/// (optional, n): every point's component, named by its lowest id (-1: no plane).
void OrientNormalsPerComponent(
  const FanRings& fans, double* normals, Index* components = nullptr);

/// Triangles [begin, end) of `triangles` (3 point ids each): swaps vertices 1 and 2 of a
/// triangle whose geometric normal (b - a) x (c - a) points against the sum of its three
/// vertices' normals.
void WindTrianglesLikeNormals(const double* points, const double* normals,
  Index* triangles, std::int64_t begin, std::int64_t end);
} // namespace solt

#endif
