// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DistributedFeatures.h
 * @brief Sharp features, the feature distance field and feature-aware blue noise on a
 * surface split over the ranks of a Communicator, VTK-free
 * (docs/design/distributed.md, "Feature-aware sampling").
 *
 * **Features** (`GlobalFeatures`): (1) each rank scores the points of its own triangles
 * with complete fans (ghost triangles of the other ranks joined at shared vertices,
 * DistributedTriangles.h) and flags the feature points, as one process would; (2) the
 * ranks' triangles within R of a flagged point (R = 16 longest edges at a flagged point
 * plus 4 triangle reaches: the reach of the chaining's gap traces, 5 steps of at most 3
 * edge lengths) are gathered on every rank into one feature soup, points in the order of
 * their global keys (the ids one process gives them), triangles in the order of theirs;
 * (3) every rank runs FeatureDetection's scores, classification and chaining on that
 * soup: the same polylines on every rank, the minimum feature size decided on whole
 * components. A point of the feature soup with an incomplete fan (at its outer edge,
 * R away from every flagged point) scores at most its true score (a largest angle over
 * fewer normals), so it is no feature, as in one process.
 *
 * The replication costs the triangles near the features on every rank (a band of about
 * 16 edges around the creases): linear in the creases' length, not in the surface.
 *
 * Every function taking a Communicator is collective and returns false when the
 * transport failed or the run was aborted.
 */
#ifndef solt_DistributedFeatures_h
#define solt_DistributedFeatures_h

#include "Communicator.h"
#include "Execution.h"
#include "FeatureDetection.h"
#include "Sampler.h"
#include "TriangleSoup.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace solt
{
struct FeatureOptions
{
  double Angle = 30.0;
  int Method = 0; ///< ComputeFeatureScores' method
  int MinimumMultiplicity = 2;
  int MinimumSize = 10;
};

/// The features of the whole surface, the same on every rank.
class GlobalFeatures
{
public:
  GlobalFeatures();
  ~GlobalFeatures();

  /// soup: this rank's triangles, in the frame of all ranks. pointKeys: one per soup
  /// point, its global id; triangleKeys: one per triangle, its place in the global
  /// order (both unique over all ranks). Collective.
  bool Build(Communicator& comm, const TriangleSoup& soup, const std::int64_t* pointKeys,
    const std::int64_t* triangleKeys, const FeatureOptions& options, const Execution& execution);

  /// The gathered soup near the features (the frame of all ranks) and its detection.
  const TriangleSoup& GetSoup() const { return this->Soup; }
  const FeatureDetection& GetDetection() const { return *this->Detection; }
  /// Feature-soup triangle t: the rank that owns it and its id there.
  int GetOwner(std::int64_t t) const { return this->Owner[t]; }
  std::int64_t GetLocal(std::int64_t t) const { return this->Local[t]; }
  /// Feature-soup point p's global key.
  std::int64_t GetPointKey(std::int64_t p) const { return this->Keys[p]; }
  /// The feature scores of Build's soup points (complete fans: one process's scores).
  const std::vector<float>& GetOwnScores() const { return this->OwnScores; }
  /// Triangles of the feature soup per rank (what the replication costs).
  std::int64_t GetNumberOfTriangles() const { return this->Soup.GetNumberOfTriangles(); }

  /// One flag per point of `soup` (any soup in the frame of all ranks): 1 at the points
  /// with the coordinates of a feature point.
  std::vector<std::uint8_t> FeatureFlagsOn(const TriangleSoup& soup) const;

  /// The feature samples at <= step along every polyline (polyline ends once), as one
  /// process places them, on every rank; at most `target` (evenly in placement order
  /// when more). *total: their number. Appends this rank's ones to `own` (on `soup`'s
  /// triangles: the own triangles of Build).
  void PlaceSamples(const TriangleSoup& soup, int rank, double step, std::int64_t target,
    SampleSet& own, std::int64_t* total) const;

private:
  TriangleSoup Soup;
  std::unique_ptr<FeatureDetection> Detection;
  std::vector<std::int32_t> Owner;
  std::vector<std::int64_t> Local;
  std::vector<std::int64_t> Keys;
  std::vector<float> OwnScores;
};

/// Feature-aware blue noise (FeatureAwareSampler's) of the whole surface, each rank
/// sampling its own triangles: soup (the rank's triangles, the frame of all ranks),
/// pointKeys and triangleKeys as GlobalFeatures::Build; area: the whole weighted area;
/// p.Target: the whole target. *plain: no feature on any rank (nothing done: the caller
/// samples without features, as one process does). Collective.
bool DistributedFeatureSampling(Communicator& comm, const TriangleSoup& soup,
  const std::int64_t* pointKeys, const std::int64_t* triangleKeys, double area,
  const SamplingParameters& p, const Execution& execution, SamplingResult& result, bool* plain);

/// D (FeatureDistanceField) on the points of `soup` (the rank's triangles), from the
/// global features, within `cap` (beyond it, as far as the ghost triangles within
/// 1.5 cap reach). Collective.
bool DistributedFeatureDistance(Communicator& comm, const TriangleSoup& soup,
  const GlobalFeatures& features, double cap, const Execution& execution,
  std::vector<double>& distance);
} // namespace solt

#endif
