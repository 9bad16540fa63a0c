// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file OutlierDetection.h
 * @brief VTK-free scoring of the points of a cloud that do not lie on the sampled surface
 * (isolated points in empty space, scanner ghosts off the surface), from their
 * neighbourhoods and the neighbours' PCA tangent planes.
 *
 * Inputs: the points, their neighbourhoods N(p) (as for LocalTriangulation, p excluded)
 * and a unit normal per point (the PCA tangent planes of
 * LocalTriangulation::ComputeTangentPlanes; (0,0,0) = no plane). Two passes:
 *
 *  1. **Spacing** (`ComputeSpacings`): s(p), the mean distance from p to N(p), and the
 *     neighbourhood radius (the farthest neighbour's distance, for `IsIsolatedPiece`).
 *  2. **Median spacing** (`PrepareScores`, sequential): s_med, the median of s over the
 *     cloud, and S_med (below).
 *  3. **Score** (`ComputeScores`): robust ratios, each normalised by its limit,
 *     score(p) = max(R / RatioLimit, C / ResidualLimit,
 *                    min(G / G0, G C / (G0 C0)), V), G0 = SparseSpacingLimit,
 *     C0 = SparseResidualLimit:
 *     - R(p) = s(p) / median_{q in N(p)} s(q), a local distance ratio in the spirit of
 *       LOF (Breunig et al. 2000): a point in a sparser part of the cloud has sparse
 *       neighbours too, so uneven sampling density keeps R near 1; an isolated point has
 *       dense neighbours and a large R.
 *     - C(p) = median_{q in N(p), q with a plane} |n_q . (x_p - x_q)| / s(q): how far p
 *       lies from its neighbours' tangent planes, in their own spacings (plane
 *       consensus). A point of the surface lies on (near) its neighbours' planes; a
 *       ghost off the surface does not, even when a few other ghosts keep its own
 *       neighbour distances small (a small cluster is a minority of N(p), the median
 *       ignores it).
 *     - G(p) = s(p) / s_med: points in empty space far from the surface have only other
 *       such points as neighbours, so R is near 1 and their random planes give C of
 *       about 0.3; what gives them away is their spacing, many times the cloud's. The
 *       third term flags a point only when it is both sparse (G above G0) and off its
 *       neighbours' planes (C above C0 G0 / G: the sparser, the less off-plane it must
 *       be), so a sparsely sampled but smooth part of a surface stays in.
 *     - V = S_med / VolumeSpreadLimit, one value for the whole cloud. S(p) is the
 *       smallest PCA eigenvalue over the trace of p and N(p) (S16), and of p, N(p) and
 *       their neighbourhoods (S64: about four times the points, twice the radius); S_med
 *       = min(median S16, median S64) over a fixed subsample of at most 4,096 points.
 *       Near 0 on a sampled surface, about 1/6 to 1/4 for points filling a volume; the
 *       wide scale keeps two sheets a spacing or two apart, which fill a thin volume at
 *       the narrow scale, from being taken for one. Measured with 16 neighbours (k-NN
 *       at 16 and 64 points): clean meshes and the real scans of shared/data at most
 *       0.035; a bunny with Gaussian noise of 0.3% / 0.5% / 1% of its diagonal 0.04 /
 *       0.09 / 0.18 (at 1%, several spacings, its neighbourhoods are volumes); two
 *       jittered planes 1.5 spacings apart 0.09; uniform and Gaussian volume noise
 *       0.18-0.19. Above the limit (default 0.15) every point is flagged: the cloud shows
 *       no surface at the scale of its neighbourhoods. 0 for fewer than 100 points.
 *     A point is an outlier when score(p) > Threshold (default 1: one term above its
 *     limit). A point with no neighbour is an outlier; C is 0 when no neighbour has a
 *     plane. The defaults were chosen on measured clouds (docs/design/solt-surface.md).
 *
 * Threading and determinism: each pass writes only the slots of its point range and
 * reads only the previous pass, so ranges may run in parallel in any order; the result
 * does not depend on the thread count. Complexity O(n k).
 */
#ifndef solt_OutlierDetection_h
#define solt_OutlierDetection_h

#include "LargeAllocator.h"
#include "Neighborhoods.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace solt
{
struct OutlierDetectionOptions
{
  /// Limit of the local distance ratio R (the score's first term is R / RatioLimit).
  double RatioLimit = 3.0;
  /// Limit of the plane residual C, in neighbour spacings.
  double ResidualLimit = 2.5;
  /// Limits G0 and C0 of the sparse-and-off-plane term (G = s / median s).
  double SparseSpacingLimit = 4.0;
  double SparseResidualLimit = 0.25;
  /// Limit of the cloud's median neighbourhood spread S_med (the score's term V); 0: no
  /// such term.
  double VolumeSpreadLimit = 0.15;
  /// A point is an outlier when its score exceeds this (> 0).
  double Threshold = 1.0;
  ///@{
  /// Spike apexes (FlagSpikeApexes): a point of at least SpikeTriangles triangles, each
  /// of which rises above both other vertices' tangent planes at more than
  /// asin(SpikeElevation) and by more than SpikeHeight x their LocalLengthScale h, with
  /// a score above SpikeScore. SpikeScore <= 0: no such test.
  int SpikeTriangles = 5;
  double SpikeElevation = 0.6;
  double SpikeHeight = 0.5;
  double SpikeScore = 0.4;
  ///@}
  ///@{
  /// Steep-bridged pieces (FlagSteepBridgedPieces): an edge is steep when one end w
  /// sees the other x at |n_w . (x - x_w)| above BridgeElevation |x - x_w| and above
  /// BridgeHeight h(w); a piece of the triangles without their steep edges with at
  /// least BridgeMinimumVertices vertices and at least BridgeRatio distinct steep edges
  /// per vertex to larger pieces. BridgeElevation <= 0: no such test.
  double BridgeElevation = 0.5;
  double BridgeHeight = 0.5;
  double BridgeRatio = 1.5;
  int BridgeMinimumVertices = 4;
  ///@}
  ///@{
  /// Cloud-wide statistics taken by the caller over a larger cloud than these points (a
  /// distributed run: over all ranks, each point counted on its owner only, the spreads
  /// from SampleSpreads on the points a stride of the global ranks selects). >= 0
  /// replaces s_med / S_med; negative (default): taken here.
  double CloudMedianSpacing = -1.0;
  double CloudMedianSpread = -1.0;
  ///@}
};

class OutlierDetection
{
public:
  /// points: 3n doubles; normals: 3n doubles (unit, or 0 where there is no plane); both
  /// and the neighbourhoods must outlive this object.
  OutlierDetection(const double* points, const double* normals, Index n,
    const Neighborhoods& neighborhoods, const OutlierDetectionOptions& options);

  Index GetNumberOfPoints() const { return this->N; }

  ///@{
  /// Passes, each over a point range; run each over all points before the next.
  void ComputeSpacings(Index begin, Index end);
  void PrepareScores(); // sequential
  void ComputeScores(Index begin, Index end);
  ///@}

  /// Runs both passes sequentially (for tests and simple callers).
  void Run();

  ///@{
  /// Results (after ComputeScores).
  const LargeVector<float>& GetScores() const { return this->Scores; } // n
  const LargeVector<std::uint8_t>& GetOutlierFlags() const { return this->Flags; } // n, 0/1
  Index GetNumberOfOutliers() const; // sequential count of the flags
  /// Sparse points (after PrepareScores): mean neighbour distance above 3x the
  /// cloud's median; n flags, the suspects of LocalTriangulation::RemoveSmallComponents.
  std::vector<std::uint8_t> GetSparsePoints() const;
  /// Whether a small piece of the triangle set (members[0..m), compact ids) is isolated
  /// (after ComputeSpacings; the neighbourhoods may have become fan rings since): no
  /// member v is closer to its nearest point q of a larger piece (`inLargerPiece`)
  /// among its 64 nearest (`search(v, 64, ids)`) than q's mean neighbour distance s(q),
  /// and there are at most m / 8 mutual nearest-neighbour pairs (v, q'), q' of a larger
  /// piece among v's k nearest (k = GetNeighborhoodSize()) with v within q''s own
  /// neighbourhood radius (its farthest neighbour's distance). A scanner ghost, a
  /// displaced copy of a patch a few spacings or more off the surface, is one: the
  /// surface points do not count it among their nearest; a separate part of the object
  /// or a strip of a coarse vertex cloud has mutual neighbours in its neighbouring
  /// pieces, a fold of the surface half a spacing off has no gap.
  bool IsIsolatedPiece(const Index* members, std::size_t m,
    const std::function<int(Index, int, Index*)>& search,
    const std::function<bool(Index)>& inLargerPiece) const;
  /// Spike apexes (after ComputeScores, on the merged triangles: 3 numTriangles vertex
  /// ids; normals: 3n, unit or 0 where there is no plane; lengthScales: n, h(p)): sets
  /// apexes[p] = 1 (n flags, caller-owned, other entries left alone) for every point
  /// with a score above SpikeScore and at least SpikeTriangles triangles, in each of
  /// which p lies off the tangent planes of both other vertices u, |n_u . (x_p - x_u)|
  /// above SpikeElevation |x_p - x_u| and above SpikeHeight h(u). A stray point a few
  /// spacings off the surface that the score leaves in (its plane residual below the
  /// limit) is joined to the surface by such triangles only, fins standing on it; a
  /// point of the surface has triangles in its neighbours' planes (a crease vertex in
  /// either face's). Returns the number of points newly flagged. Sequential,
  /// O(numTriangles), deterministic.
  Index FlagSpikeApexes(const Index* triangles, std::size_t numTriangles,
    const double* normals, const double* lengthScales, std::uint8_t* apexes) const;
  /// Steep-bridged pieces (on the merged triangles, arguments as for FlagSpikeApexes):
  /// the vertices are split into pieces by the triangle edges that are not steep (see
  /// BridgeElevation); every piece of BridgeMinimumVertices to maxVertices vertices
  /// joined to pieces of more than maxVertices by at least BridgeRatio distinct steep
  /// edges per vertex is flagged (apexes[p] = 1 for its vertices). A ghost patch, a copy
  /// of the surface displaced by a few spacings along its normal, lies over the surface
  /// and is joined to the points under it by triangles whose edges stand steeply on the
  /// surface points' planes (the ghost points' own planes, fitted to both sheets, are
  /// tilted): 3-4 such edges per ghost point on the bunny stress clouds; a part of the
  /// surface cut off by creases or depth steps (a real scan's small objects) meets its
  /// neighbours along its rim only, at most about 0.5 per vertex. Returns the number of
  /// points newly flagged. Sequential, O(n + numTriangles), deterministic.
  Index FlagSteepBridgedPieces(const Index* triangles, std::size_t numTriangles,
    const double* normals, const double* lengthScales, int maxVertices,
    std::uint8_t* apexes) const;
  /// The largest neighbourhood (after PrepareScores).
  int GetNeighborhoodSize() const { return this->NeighborhoodSize; }
  /// S_med, the cloud's median neighbourhood spread (after PrepareScores; 0 for fewer
  /// than 100 points or when no sampled point has a plane).
  double GetMedianSpread() const { return this->MedianSpread; }
  /// S_med's subsample: at least SpreadMinimumPoints points, every max(1, n /
  /// SpreadSampleSize)-th point (in the caller's order: the spatial order).
  static constexpr Index SpreadMinimumPoints = 100;
  static constexpr Index SpreadSampleSize = 4096;
  /// The narrow (S16) and wide (S64) spreads of point p (after ComputeSpacings); false
  /// when p's neighbourhood gives none (p is then left out of S_med).
  bool SampleSpreads(Index p, double* narrow, double* wide) const;
  /// The spacings s(p) (after ComputeSpacings).
  const LargeVector<double>& GetSpacings() const { return this->Spacings; }
  /// True when S_med is above VolumeSpreadLimit: every point is flagged.
  bool IsVolume() const;
  /// Flags the points of a dropped small component (LocalTriangulation::
  /// RemoveSmallComponents) as outliers too; their scores are left as they are.
  std::uint8_t* GetMutableOutlierFlags() { return this->Flags.data(); }
  /// Frees the spacings and neighbourhood radii (12 bytes per point) once no method that
  /// reads them (GetSparsePoints, IsIsolatedPiece, GetSpacings) is called any more; the
  /// scores, flags and statistics stay.
  void ReleaseSpacings();
  ///@}

private:
  double NeighborStatistics(Index p, double* spacings, double* residuals, double* ratio) const;
  double Spread(Index p, const Index* ids, std::size_t m) const;
  void ComputeMedianSpread();

  const double* Points;
  const double* Normals;
  Index N;
  const Neighborhoods& Nbrs;
  OutlierDetectionOptions Options;

  LargeVector<double> Spacings;
  LargeVector<float> Radii; // distance to the farthest neighbour
  double MedianSpacing = 0.0;
  double MedianSpread = 0.0;
  int NeighborhoodSize = 0;
  LargeVector<float> Scores;
  LargeVector<std::uint8_t> Flags;
};
} // namespace solt

#endif
