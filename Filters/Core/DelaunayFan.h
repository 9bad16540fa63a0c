// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DelaunayFan.h
 * @brief The fan of one point p: p's star in the 2D Delaunay triangulation of its
 * neighbours projected to p's tangent plane (steps 3 and 4 of LocalTriangulation).
 *
 * Per point, in this order: `Clear`, `Add` every neighbour kept by the tangent similarity
 * filter, then
 *  - `Project` (step 3): the neighbours are projected to the tangent plane and scaled by
 *    1/h. With tol the degeneracy tolerance, a neighbour within tol*h of p in 3D (a
 *    duplicate of p) or whose projection falls within tol of p is dropped;
 *  - `SeparateCoincident` (step 3): of two neighbours that coincide in 3D (within tol*h)
 *    the larger id is dropped (consistently in every fan); two that only coincide in
 *    projection (within tol) are separated by a deterministic jitter of 2*tol of the
 *    larger id, in a direction hashed from that id, so no fan triangle degenerates;
 *  - `SortCounterClockwise` (step 4): the neighbours are sorted by angle; one straight
 *    behind a nearer one on the same ray (angles within 1e-9 rad) is dropped;
 *  - `LinkRing` (step 4): consecutive neighbours form the fan triangles (p, q_i, q_i+1); a
 *    wedge wider than the given maximum angle is a boundary gap and stays open;
 *  - `FlipToDelaunay` (step 4): the empty-circumcircle criterion is enforced by Lawson
 *    edge flips: flipping the spoke p-q_i of a convex quad (p, q_i-1, q_i, q_i+1) removes
 *    q_i from p's star. The result is p's star in the 2D Delaunay triangulation of its
 *    projected neighbourhood. Exactly co-circular quads (|incircle| below 1e-10 of its
 *    scale, e.g. regular grids) are decided by a rule that depends only on the quad's
 *    four global ids (keep the diagonal holding the smallest id), so every fan that sees
 *    the quad picks the same diagonal and a flip is never undone (no flip-flopping, no
 *    slivers from disagreeing fans);
 *  - `WriteRing`: the ring, counter-clockwise from the lowest angle, and its closed wedges.
 * `SortCounterClockwise` returns the ring size: with fewer than 2 there is no fan and the
 * remaining steps are skipped.
 *
 * Angles are std::atan2's: every decision of step 4 that reads one (the order, the same
 * ray, the wedge gap, the convexity at p) is the one atan2's angles give. Angles within
 * 1e-6 rad of a decision are evaluated with atan2, the others approximated within 4e-8
 * rad (docs/design/solt-surface.md). Neighbours with equal angle and distance are
 * ordered by their position in the neighbourhood.
 *
 * Complexity: O(k^2) for k neighbours (at most 64): the pair test of SeparateCoincident
 * (a branch-free scan first, the jitter loop only when some pair is that close), the
 * rank sort of up to 16 angles (std::sort beyond) and the flips. Threading: an object
 * holds the scratch storage of one fan, reused from point to point; use one per thread.
 */
#ifndef solt_DelaunayFan_h
#define solt_DelaunayFan_h

#include "Neighborhoods.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace solt
{
class DelaunayFan
{
public:
  /// Storage for k neighbours, to avoid reallocations from point to point (the steps
  /// grow it as needed).
  void Reserve(int k);

  /// Starts a new fan (no neighbour).
  void Clear() { this->C.clear(); }

  /// Adds neighbour `id`, at 3D distance `distance` from p.
  void Add(Index id, double distance) { this->C.push_back({ 0.0, 0.0, distance, id, false }); }

  /// The neighbours added since Clear (dropped ones included).
  std::size_t GetNumberOfNeighbors() const { return this->C.size(); }

  /// Step 3: projection of the neighbours (coordinates in `points`, 3 per id) to the
  /// plane through `center` with unit normal `normal`, scaled by 1/h; drops duplicates of
  /// p. h > 0 is p's characteristic length, tol the relative degeneracy tolerance.
  void Project(const double* points, const double* center, const double* normal, double h,
    double tol);

  /// Step 3: drops or jitters neighbours that coincide with another (see the file comment).
  /// hashIds (optional, one per point id): the ids the jitter directions are hashed from
  /// (the global ranks in a distributed run), instead of the point ids themselves.
  void SeparateCoincident(
    const double* points, double h, double tol, const std::int64_t* hashIds = nullptr);

  /// Step 4: counter-clockwise order, neighbours hidden on a ray dropped. Returns the
  /// number of ring points left.
  int SortCounterClockwise();

  /// Step 4: links the sorted ring and closes every wedge narrower than maxWedgeAngle.
  void LinkRing(double maxWedgeAngle);

  /// Step 4: Lawson flips until p's star is Delaunay; `center` is p's global id (for the
  /// co-circularity rule).
  void FlipToDelaunay(Index center);

  /// Writes the ring's ids to ring[0 .. count) counter-clockwise from the lowest angle,
  /// sets bit j of *closedWedges when the wedge ring[j] -> ring[j + 1] is a fan triangle,
  /// and returns count.
  int WriteRing(Index* ring, std::uint64_t* closedWedges) const;

private:
  bool AnyCoincidentPair(double tol);
  struct Sorted;
  static void SortSorted(Sorted* a, std::size_t count);
  static void RankByAngle(Sorted* a, std::size_t count, Sorted* scratch);
  void MakeExact(Sorted& s) const;
  bool WedgeBelow(int a, int b, double limit);
  bool ExactWedgeBelow(int a, int b, double limit);

  struct Candidate
  {
    double X, Y, Dist;
    Index Id;
    bool Drop;
  };
  // A kept neighbour in the angular sort: its angle, distance and candidate index.
  struct Sorted
  {
    double Angle, Dist;
    int Candidate;
    bool Exact; // Angle is atan2's (else within 4e-8 rad of it)
  };
  std::vector<Candidate> C;
  std::vector<Sorted> Order, Scratch;
  // The ring after the sort, counter-clockwise: coordinates, angles and ids.
  std::vector<double> RX, RY, RAngle;
  std::vector<Index> RId;
  std::vector<std::uint8_t> RExact;
  std::vector<int> Prev, Next, Stack;
  std::vector<std::uint8_t> Alive, Closed;
  int M = 0; // ring size
};
} // namespace solt

#endif
