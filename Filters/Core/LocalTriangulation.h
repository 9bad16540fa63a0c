// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LocalTriangulation.h
 * @brief VTK-free core of the Series of Local Triangulations (SOLT), paper section 2.1,
 * Algorithm 1.
 *
 * For each point p of an unoriented cloud, given its neighbourhood N(p) (ids sorted by
 * increasing distance, p excluded):
 *
 *  1. **Tangent plane** (`ComputeTangentPlanes`): PCA of {p} u N(p) about its centroid
 *     (Eigen's direct 3x3 solver); the normal is the eigenvector of the smallest eigenvalue.
 *     A neighbourhood whose two largest eigenvalues differ by more than 1e6 (collinear) or
 *     that holds fewer than 2 distinct points has no plane; such a point gets no fan.
 *     **Sheet separation** (optional, `SheetSeparation`, on by default): the neighbours'
 *     signed offsets along the normal are split into p's side and the other side of a
 *     thin sheet when they show a clear gap (NeighborSelection.h states the criterion);
 *     the other side is kept out of p's fan, and p's plane is refitted to its own side.
 *  2. **Tangent similarity filter** (`BuildFans`): q in N(p) is kept only when
 *     |n_p . n_q| >= TangentThreshold (normals are unoriented). This removes points of
 *     nearby sheets (thin plates, the other side of a blade) from the fan. The
 *     characteristic length h(p) is the distance to the farthest kept neighbour
 *     (output as `LocalLengthScale`).
 *  3. **Projection and jitter**: kept neighbours are projected to p's tangent plane and
 *     scaled by 1/h; duplicates of p and of each other are dropped (the larger id, in
 *     every fan alike) and neighbours that coincide only in projection are separated by
 *     a deterministic jitter (DelaunayFan.h states the rules and tolerances).
 *  4. **Counter-clockwise sort and Delaunay fan** (DelaunayFan.h): neighbours are sorted
 *     by angle, consecutive pairs form the fan triangles (p, q_i, q_i+1); a wedge wider
 *     than `MaxWedgeAngle` (0.75 pi) is a boundary gap and stays open. Lawson edge flips
 *     then make the fan p's star in the 2D Delaunay triangulation of its projected
 *     neighbourhood, with a co-circularity rule that depends only on global ids, so every
 *     fan that sees a co-circular quad (regular grids) picks the same diagonal.
 *     **Sector completion** (optional, with a `CandidateSearch`): a fan left with an
 *     open wedge although no neighbour was filtered out (`CollectOpenFans`; a filtered
 *     side is a crease or another sheet and stays open) is rebuilt (`WidenOpenFans`)
 *     from the 64 nearest candidates: p's neighbourhood plus, per empty angular sector
 *     of p's tangent plane, the nearest similar candidate in it within `WideningReach`
 *     (2) h(p) (NeighborSelection.h). The new fan replaces the old one when it has fewer open
 *     wedges and fits in p's row; h(p) is kept. This closes the fans of points whose
 *     k nearest all lie on one side (a density transition).
 *  5. **Merge**: every fan triangle is a proposal. Proposals are bucketed by their smallest
 *     vertex id, sorted inside the bucket, and deduplicated by vertex triple; the number of
 *     fans proposing a triangle is its multiplicity. Only triangles proposed by at least
 *     `MinimumMultiplicity` fans are emitted (1 keeps the union, 2 or 3 keep triangles the
 *     fans agree on, so overlapping fans do not double-count area). Output order: by
 *     sorted vertex triple. A triangle's winding is that of its lowest-id proposer.
 *  Optional, between these steps (vtkSOLTSurface runs them): **outlier exclusion**
 *  (`ExcludePoints`, `RefitTangentPlanes`, after step 1; the scores come from
 *  OutlierDetection.h): excluded points get no plane and no fan and are dropped from
 *  every fan; the **triangle guard** (`ComputeGuardLengths`, `GuardFans`, after step
 *  4): a fan triangle whose longest edge exceeds TriangleGuard x the smallest guard
 *  length g (the median distance from a vertex to its ring) of its vertices is not
 *  proposed; **small pieces** (`RemoveSmallComponents`, after step 5).
 *  6. **Normal orientation** (`OrientNormals`, optional; NormalOrientation.h): per
 *     connected component of the fan graph, orientation is propagated from the lowest id
 *     along the fan edges, most trusted relation first (Hoppe et al. 1992): shared
 *     triangle windings, then the sign of n_p . n_q; each component is then flipped as a
 *     whole so that closed surfaces get outward normals (divergence theorem). Triangles
 *     are finally wound to agree with their vertices' normals (`OrientTriangles`).
 *
 * Threading and determinism: every stage is a function of a point range [begin, end)
 * that writes only the slots of those points (or uses relaxed atomic counters whose
 * final values are order-independent); the caller may run ranges in parallel in any
 * order. Buckets are sorted before use, so the output is identical for any thread count.
 * `OrientNormals` is sequential.
 *
 * Complexity: O(n k^2) for the fans (k <= 64 neighbours), O(n k log k) for the merge.
 * Memory: the neighbour ids are overwritten in place by the fan rings.
 */
#ifndef solt_LocalTriangulation_h
#define solt_LocalTriangulation_h

#include "LargeAllocator.h"
#include "Neighborhoods.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace solt
{
class DelaunayFan;

struct LocalTriangulationOptions
{
  /// Minimum |n_p . n_q| for q to stay in p's fan (0 keeps all, 1 only parallel planes).
  double TangentThreshold = 0.5;
  /// Relative tolerance (fraction of h) under which points count as coincident.
  double DegeneracyTolerance = 1e-6;
  /// Minimum number of fans that must propose a triangle for it to be emitted (1..3).
  int MinimumMultiplicity = 1;
  /// Triangle guard G: a fan triangle whose longest edge exceeds G x the smallest
  /// positive guard length g of its three vertices (g(p): the median distance from p to
  /// its fan ring) is not proposed. 0 (default here) = off.
  double TriangleGuard = 0.0;
  /// Keep the other side of a thin sheet out of the fans (step 1b).
  bool SheetSeparation = true;
};

/// Up to `count` nearest points of point p (p excluded) into ids, by increasing distance;
/// returns how many. Called from several threads at once unless the caller runs
/// WidenOpenFans sequentially.
using CandidateSearch = std::function<int(Index p, int count, Index* ids)>;

class LocalTriangulation
{
public:
  static constexpr int MaxNeighbors = 64;
  static constexpr double MaxWedgeAngle = 0.75 * 3.14159265358979323846;
  /// Sector completion adds candidates closer than this many h(p) to p.
  static constexpr double WideningReach = 2.0;

  /// points: 3n doubles, best translated near the origin by the caller; valid: n flags
  /// (0 = skip this point: NaN/Inf input), may be null. The neighbourhoods are modified
  /// in place (they become the fan rings) and must outlive this object.
  LocalTriangulation(const double* points, const std::uint8_t* valid, Index n,
    Neighborhoods& neighborhoods, const LocalTriangulationOptions& options);
  ~LocalTriangulation();
  LocalTriangulation(const LocalTriangulation&) = delete;
  LocalTriangulation& operator=(const LocalTriangulation&) = delete;

  Index GetNumberOfPoints() const { return this->N; }

  ///@{
  /// Stages, each over a point range; run each stage over all points before the next.
  void ComputeTangentPlanes(Index begin, Index end);
  void SeparateSheets(Index begin, Index end); // step 1b, when SheetSeparation is on
  void BuildFans(Index begin, Index end);
  /// Sector completion (step 4b), when a candidate search is set: CollectOpenFans
  /// (sequential) lists the points whose fan has an open wedge and returns their count c;
  /// WidenOpenFans then runs over list positions [begin, end) of [0, c).
  void SetCandidateSearch(CandidateSearch search) { this->Search = std::move(search); }
  /// Optional, n ids (caller-owned, increasing with the point ids): what the jitter of
  /// step 3 hashes instead of the point ids. A distributed run passes the points' global
  /// ranks, so that a rank's part of the cloud is jittered as in the whole cloud.
  void SetHashIds(const std::int64_t* ids) { this->HashIds = ids; }
  Index CollectOpenFans();
  void WidenOpenFans(Index begin, Index end);
  void ComputeGuardLengths(Index begin, Index end); // optional triangle guard: g(p)
  void GuardFans(Index begin, Index end); // then the guard itself
  /// After the fans: the normals of the points split from a sheet become their refitted
  /// planes' (until then the tangent similarity filter reads the PCA normals).
  void ApplySheetNormals(Index begin, Index end);
  /// Sequential, after the fans (ApplySheetNormals): frees the buffers only the fans read
  /// (guard lengths, row and sheet flags, sheet planes), before the merge.
  void ReleaseFanBuffers();
  /// Keeps only each point's fan ring in the neighbour rows (Neighborhoods::CompactRows),
  /// after ReleaseFanBuffers: the later steps (proposals, mutual edges, orientation) read
  /// nothing else. For a caller that does not read the full rows afterwards.
  void CompactNeighborRows();
  void CountProposals(Index begin, Index end);
  void PrepareProposalBuckets(); // sequential
  void FillProposals(Index begin, Index end);
  void SortProposalBuckets(Index begin, Index end);
  void PrepareTriangles(); // sequential
  /// Instead of PrepareTriangles, for a caller that emits the buckets in increasing
  /// ranges (sequential calls): PrepareTriangleOffsets, then AdvanceEmission(e) before
  /// EmitTriangles over each range [b, e), b the previous range's e. The triangles are
  /// sized up to bucket e only, and the pages of the proposals of the ranges emitted
  /// before go back to the system, so that the merge does not hold all the proposals and
  /// all the triangles at once.
  void PrepareTriangleOffsets();
  void AdvanceEmission(Index end);
  void EmitTriangles(Index begin, Index end);
  void ReleaseProposals(); // sequential: frees the merge's buffers and counters (one merge)
  /// Sequential, optional. components (optional, n): every point's component of the fan
  /// graph, named by its lowest id (-1 for a point without a plane).
  void OrientNormals(Index* components = nullptr);
  void OrientTriangles(std::int64_t begin, std::int64_t end); // optional, after OrientNormals
  ///@}

  ///@{
  /// Outlier exclusion (optional, OutlierDetection.h): flags (n, caller-owned, 1 =
  /// excluded) set after ComputeTangentPlanes; RefitTangentPlanes then clears the planes
  /// of the excluded points and refits those of their neighbours without them. Excluded
  /// points get no plane and no fan, and are no vertex of any other fan.
  void ExcludePoints(const std::uint8_t* excluded);
  void RefitTangentPlanes(Index begin, Index end);
  /// Whether a piece (its vertices, sorted) is to be removed; inLargerPiece(q) tells
  /// whether q is a vertex of a piece with more than the test's vertex limit.
  using PieceTest = std::function<bool(
    const Index* members, std::size_t count, const std::function<bool(Index)>& inLargerPiece)>;
  /// After EmitTriangles (sequential): removes the triangles of every connected piece
  /// with at most maxVertices vertices of which at least half are suspects (n flags;
  /// null: every point is), and the triangles touching every piece of the mutual fan
  /// edges (q in p's ring and p in q's) with at most min(maxTested, largest piece / 20)
  /// vertices for which `test` (may be empty) returns true; sets dropped[v] = 1 (n
  /// flags, may be null) for their vertices; returns the number of triangles removed.
  std::int64_t RemoveSmallComponents(int maxVertices, const std::uint8_t* suspects,
    std::uint8_t* dropped, int maxTested = 0, const PieceTest& test = {});
  /// After EmitTriangles (sequential): removes every triangle with a vertex v with
  /// (vertices[v] & mask) != 0 (n flags), keeping the others' order; returns the number
  /// removed.
  std::int64_t RemoveTrianglesOf(const std::uint8_t* vertices, std::uint8_t mask = 0xff);
  /// Optional, after the fans and before RemoveSmallComponents with a test, to run in
  /// parallel: PrepareMutualEdges (sequential) allocates, MarkMutualEdges over point
  /// ranges records which ring edges are mutual (q in p's ring and p in q's);
  /// RemoveSmallComponents does it sequentially otherwise, and frees the marks.
  void PrepareMutualEdges() { this->MutualEdges.assign(static_cast<std::size_t>(this->N), 0); }
  void MarkMutualEdges(Index begin, Index end);
  ///@}

  /// Runs every stage sequentially (for tests and simple callers).
  void Run(bool orientNormals);

  ///@{
  /// Results.
  const LargeVector<double>& GetNormals() const { return this->Normals; } // 3n, unit or 0
  const LargeVector<double>& GetLengthScales() const { return this->LengthScales; } // n
  const LargeVector<Index>& GetTriangles() const { return this->Triangles; } // 3T
  const LargeVector<std::uint8_t>& GetMultiplicity() const { return this->Multiplicity; }
  std::int64_t GetNumberOfTriangles() const
  {
    return static_cast<std::int64_t>(this->Triangles.size() / 3);
  }
  /// Fan triangles the triangle guard rejected (after GuardFans).
  std::int64_t GetNumberOfRejectedTriangles() const
  {
    return this->RejectedTriangles.load(std::memory_order_relaxed);
  }
  /// Points whose neighbourhood had no tangent plane (collinear or coincident).
  Index GetNumberOfDegeneratePoints() const;
  /// Fan ring of p (after BuildFans): the kept neighbours in counter-clockwise order.
  const Index* GetRing(Index p) const { return this->Nbrs.Ids.data() + this->Nbrs.Offsets[p]; }
  ///@}

private:
  // A proposal of bucket A (its smallest vertex) in 8 bytes: the other two vertices X, Y
  // in the proposing fan's winding (A, X, Y) (31 bits each: ids are below 2^31) and the
  // proposer's role, 0 when it is A, 1 when it is min(X, Y), 2 when it is max(X, Y); the
  // role orders proposers as their ids do (A < min < max).
  using Proposal = std::uint64_t;
  void FitTangentPlane(Index p);
  bool IsExcluded(Index p) const { return this->Excluded && this->Excluded[p]; }
  bool IsSimilar(const double* np, Index q) const;
  double GatherSimilarNeighbors(
    Index p, const Index* ids, std::int64_t count, std::uint64_t skip, DelaunayFan& fan) const;
  int TriangulateFan(Index p, DelaunayFan& fan, double h, Index* ring, std::uint64_t* closed);
  void BuildFan(Index p, DelaunayFan& fan);
  const double* FanNormal(Index p) const;
  bool IsAcrossSheetOf(Index p, Index q) const;
  void WidenFan(Index p, DelaunayFan& fan);

  const double* Points;
  const std::uint8_t* Valid;
  Index N;
  Neighborhoods& Nbrs;
  LocalTriangulationOptions Options;
  const std::uint8_t* Excluded = nullptr;
  std::atomic<std::int64_t> RejectedTriangles{ 0 };

  LargeVector<double> Normals;
  LargeVector<std::uint8_t> HasPlane;
  LargeVector<double> LengthScales;
  LargeVector<std::uint8_t> RingSize;
  LargeVector<std::uint64_t> ClosedWedges; // bit j: wedge ring[j] -> ring[j+1] closed
  LargeVector<double> GuardLengths; // n when the triangle guard is on, else empty
  LargeVector<std::uint64_t> MutualEdges; // n after PrepareMutualEdges, else empty
  LargeVector<std::uint8_t> WholeRow; // every neighbour of p passed the filters
  LargeVector<std::uint64_t> OtherSheet; // bit i: neighbour i of p is across a sheet
  LargeVector<double> SheetCuts;         // offset along n_p between p's sheet and the other
  LargeVector<double> SheetNormals;      // 3n: p's plane refitted to its side of a sheet
  LargeVector<float> Spreads;            // smallest PCA eigenvalue / trace
  CandidateSearch Search;
  const std::int64_t* HashIds = nullptr;
  LargeVector<Index> OpenFans;

  std::unique_ptr<std::atomic<std::int32_t>[]> Counters; // per point, reused per stage
  LargeVector<std::int64_t> BucketOffsets;
  LargeVector<Proposal> Proposals;
  std::int64_t NumberOfProposals = 0;
  LargeVector<std::int64_t> TriangleOffsets;
  Index EmittedBuckets = 0; // AdvanceEmission's last end

  LargeVector<Index> Triangles;
  LargeVector<std::uint8_t> Multiplicity;
};
} // namespace solt

#endif
