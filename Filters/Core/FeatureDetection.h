// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FeatureDetection.h
 * @brief Sharp-feature detection on a SOLT (or any triangle soup): a per-point feature
 * score, feature points, and feature polylines (paper section 2.5), VTK-free.
 *
 * **Score.** For a point p, FeatureScore(p) is the largest angle, in degrees, between the
 * unit normals of two triangles incident to p (oriented by their winding, which SOLT makes
 * consistent when it orients normals). On a smooth surface sampled at spacing h with
 * curvature radius R it is about 2h/R (a few degrees); on a crease point it is the
 * crease's dihedral deviation (90 for a cube edge), on a corner the largest of its
 * creases. Incident fan normals rather than the neighbourhood covariance, which is high in
 * a band as wide as the neighbourhood: a SOLT fan only holds triangles incident to its
 * centre, so the score is high on the points that lie on the crease. Triangles that are
 * nearly degenerate (2 area / longest edge^2 < `SliverQuality`, 0.05) have no reliable
 * normal and are ignored. With a multiplicity array, only triangles proposed by at least
 * `minMultiplicity` fans count (a triangle only one fan proposes is often that fan
 * reaching across a crease, with a normal between the two faces, which would flag the
 * points next to the crease); a point with fewer than two such triangles uses all of its
 * triangles (an isolated crease sample whose neighbours' fans disagree).
 *
 * **Feature points**: IsFeature(p) = FeatureScore(p) >= the feature angle (default 30,
 * the usual "sharp edge" dihedral threshold).
 *
 * **Feature polylines.** A soup edge (a, b) between two feature points is a feature edge
 * when two of the triangles holding that edge (agreed ones, as above) make an angle >=
 * the feature angle (the edge is itself a crease, not a chord between two crease
 * points). Shortcut edges (a, b) that a two-edge path a-c-b nearly straight at c (angle >
 * 150 deg) replaces are dropped, so the graph follows the crease samples one by one.
 * Triangles of the graph (a crease a-b plus a flagged point c beside it, or two creases
 * plus a chord across their corner) lose the edges that do not go on straight (> 150
 * deg) into another edge at either end. Single-edge spurs from a junction to a dead end
 * (a detour to a point next to the crease) are dropped, twice. Components of fewer than
 * `minComponent` points are dropped. Then gaps are closed: a crease whose samples have
 * only sliver fans (score 0, or a low score beside slivers) breaks its polyline, so two or
 * more dangling ends whose next point along their direction is the same unflagged point
 * (a missed corner) are joined there, and every other dangling end is traced on along its
 * direction through soup neighbours (within 15 deg per step, at most 3 times its last
 * edge length per step, at most 5 steps) until it reaches another polyline; a trace that
 * reaches none is dropped (a crease that really ends). Polylines are the maximal chains
 * of that graph between points of degree != 2 (ends, corners, junctions); closed loops
 * start at their smallest id. All orders are by id: the result is deterministic.
 *
 * **Plane-pair scores** (SetPlanePairScores, from PlanePairScores.h, instead of
 * ComputeScores): the flagged points form a band about a spacing wide along each crease
 * (on a sub-spacing chamfer, its two edges and the points between), and their crease
 * directions are known, so the chaining differs. (1) Each feature point links to its
 * nearest feature neighbours ahead and behind along its crease direction (within 30 deg);
 * components of fewer than `minComponent` points stop being features. (2) A cover of the
 * band: in order of lead (nearest the crease's apex first), a point joins unless a cover
 * point's slab (2 mean spacings along its direction, 4 across) holds it. (3) Candidate
 * links between cover points (within 10 spacings and 30 deg of the direction, or within 6
 * spacings and 4 across) are accepted shortest first while both ends have a free side
 * (ahead or behind): chains, not a ladder. (4) A chain point where the chain turns by more
 * than 45 deg between crease directions more than 45 deg apart is a corner: polylines end
 * there. The detour, spur and gap steps above then run as for the triangle scores. The
 * other feature points keep IsFeature but are not on the polylines. A polyline edge is
 * then not always a soup edge (TriangleOfEdge -1).
 *
 * Threading: `ComputeTriangleNormals` (parallel over triangles) and `ComputeScores`
 * (parallel over points) are range functions, each item writing its own slots;
 * `Classify` and `ChainPolylines` are sequential and linear in the number of feature
 * points. Complexity O(n t^2) for t incident triangles per point (6 on the dragon's SOLT).
 * Memory (huge-page backed where large): 8 bytes per triangle corner, 13 per triangle and
 * 13 per point.
 *
 * Design notes and measured recall and precision: docs/design/features.md.
 */
#ifndef solt_FeatureDetection_h
#define solt_FeatureDetection_h

#include "PointTriangles.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace solt
{
class FeatureDetection
{
public:
  using Index = std::int32_t;

  /// Below this 2 area / longest edge^2 a triangle is a sliver and has no normal.
  static constexpr double SliverQuality = 0.05;

  /// points: 3n doubles; triangles: 3 numTriangles ids in [0, n); both must outlive this.
  /// multiplicity (optional, one per triangle: how many fans proposed it): triangles
  /// below minMultiplicity are left out of the scores and of the crease test.
  /// Builds the point-to-triangle incidence (sequential, linear); the triangle normals
  /// come from ComputeTriangleNormals (only the triangle scores and their crease test use
  /// them).
  FeatureDetection(const double* points, Index n, const Index* triangles,
    std::int64_t numTriangles, const std::uint8_t* multiplicity = nullptr, int minMultiplicity = 1);

  /// Unit normals (0 for a sliver) and agreement of the triangles [begin, end); call over
  /// [0, GetNumberOfTriangles()) before ComputeScores.
  void ComputeTriangleNormals(std::int64_t begin, std::int64_t end);
  std::int64_t GetNumberOfTriangles() const { return this->NumTriangles; }

  /// FeatureScore of the points [begin, end) (degrees, 0 for points with fewer than two
  /// usable incident triangles), from the triangle normals.
  void ComputeScores(Index begin, Index end);

  /// The plane-pair scores (PlanePairScores.h) instead of ComputeScores: n scores, 3n
  /// crease directions (0 where none) and k nearest neighbours per point (by increasing
  /// distance, -1 past the end). ChainPolylines then links each feature point to its
  /// nearest feature neighbour ahead and behind along its crease direction (within 30
  /// degrees of it) instead of testing the triangles of the soup edges.
  void SetPlanePairScores(std::vector<float> scores, std::vector<float> directions,
    std::vector<float> leads, LargeVector<Index> neighbours, int k, double spacing);

  /// IsFeature = score >= angle (degrees); returns the number of feature points.
  Index Classify(double angle);

  /// Chains the feature points into polylines (call after Classify with the same angle).
  /// Connected sets of crease edges with fewer than minComponent points are dropped and
  /// their points stop being features (1: nothing dropped).
  void ChainPolylines(double angle, int minComponent = 1);

  const std::vector<float>& GetScores() const { return this->Scores; }
  const std::vector<std::uint8_t>& GetIsFeature() const { return this->IsFeature; }
  /// Each polyline as point ids; a closed loop repeats its first id at the end.
  const std::vector<std::vector<Index>>& GetPolylines() const { return this->Polylines; }
  /// A triangle holding the edge (a, b) (-1 if none): used to place samples on edges.
  std::int64_t TriangleOfEdge(Index a, Index b) const;

  /// Incident triangles of point p: [IncidentBegin(p), IncidentBegin(p + 1)) into
  /// IncidentTriangles().
  std::int64_t IncidentBegin(Index p) const { return this->Rows.Offsets[p]; }
  const LargeVector<std::int64_t>& IncidentTriangles() const { return this->Rows.Incident; }
  /// The incident-triangle rows themselves (for FeatureDistanceField on the same soup).
  const PointTriangles& GetPointTriangles() const { return this->Rows; }

  /// Gaps closed by the last ChainPolylines (traces from dangling ends, missed corners).
  int GetNumberOfTracedGaps() const { return this->TracedGaps; }

private:
  /// The crease graph of ChainPolylines: each point's neighbours (sorted by id once the
  /// graph is built); Edges: its edges (a, b) in the order they were linked. Huge-page
  /// backed, as the other per-point arrays of the chaining: n list headers.
  using CreaseGraph = LargeVector<std::vector<Index>>;
  using Edges = std::vector<std::pair<Index, Index>>;

  /// The largest angle (degrees) between two of the normals, 0 with fewer than two.
  static double LargestAngle(const std::vector<const float*>& normals);
  void UsableNormals(Index p, std::vector<const float*>& out) const;
  /// v = x(a) - x(b); returns |v|.
  double Sub(Index a, Index b, double* v) const;
  /// Cosine of the angle a-c-b at c, in [-1, 1]; 1 when c coincides with a or b.
  double CosAt(Index c, Index a, Index b) const;

  // The steps of ChainPolylines (FeatureChaining.cxx), in order.
  /// Triangle scores: the soup edges between feature points whose triangles make a crease
  /// (FeatureDetection.cxx, with the other uses of the triangle normals).
  void LinkCreaseEdges(double angle, Edges& edges, CreaseGraph& adj) const;
  /// Plane-pair scores: chains through a cover of the feature points (PlanePairChaining.cxx).
  void LinkAlongCreases(int minComponent, Edges& edges, CreaseGraph& adj);
  void DropShortcuts(const Edges& edges, CreaseGraph& adj) const;
  void DropDetours(CreaseGraph& adj) const;
  void FindDetour(const CreaseGraph& adj, Index a, Index b, Index c, Edges& detour) const;
  void DropSmallComponents(int minComponent, CreaseGraph& adj);
  void CloseGaps(CreaseGraph& adj);
  double EndDirection(const CreaseGraph& adj, Index e0, double* t) const;
  Index TraceStep(Index cur, const double* t, double l0, const std::vector<Index>& path,
    Index from) const;
  LargeVector<std::uint8_t> FindChainCorners(const CreaseGraph& adj) const;

  // The steps of LinkAlongCreases (PlanePairChaining.cxx), in order.
  void DropSmallPairComponents(int minComponent);
  std::vector<Index> FindPairCover() const;
  void LinkCover(const std::vector<Index>& coverIds, Edges& edges, CreaseGraph& adj) const;
  /// x(b) - x(a) along a's crease direction and across it.
  void SplitAlong(Index a, Index b, double& along, double& across) const;

  const double* Points;
  Index N;
  const Index* Triangles;
  std::int64_t NumTriangles;
  const std::uint8_t* Multiplicity;
  int MinMultiplicity;
  PointTriangles Rows;                 // the incident triangles of each point
  LargeVector<float> TriangleNormals;  // 3 per triangle, (0,0,0) for a sliver
  LargeVector<std::uint8_t> Agreed;    // multiplicity >= the minimum
  std::vector<float> Scores;
  std::vector<float> CreaseDirections; // 3 per point with plane-pair scores, else empty
  LargeVector<Index> PairNeighbours; // k per point with plane-pair scores, else empty
  std::vector<float> PairLeads;      // 1 per point with plane-pair scores
  int PairK = 0;
  double PairSpacing = 0.0;
  std::vector<std::uint8_t> IsFeature;
  std::vector<std::vector<Index>> Polylines;
  int TracedGaps = 0;
};
} // namespace solt

#endif
