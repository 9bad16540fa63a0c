// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ResamplingMetrics.h
 * @brief The resampling metrics of the paper's section 3.1, made exact, VTK-free.
 *
 * Inputs: a reference (points, optionally triangles) and a result point cloud.
 * Notation: d(x, S) = distance from x to the nearest point of S (exact, via PointGrid),
 * D = diagonal of the reference's bounding box. Every distance is reported in data units
 * and in percent of D.
 *
 *  - Chamfer: (mean_{r in Res} d(r, Ref) + mean_{q in Ref} d(q, Res)) / 2; and the paper's
 *    form, 100 * (mean d(r, Ref)^2 + mean d(q, Ref)^2) computed on coordinates divided by
 *    D (so it is scale free).
 *  - Surface Chamfer (reference with triangles): the same two directions measured
 *    against the reference surface instead of its vertices: (mean over the result of the
 *    point-to-surface distance + mean over the dense coverage sampling of the reference
 *    surface of d(s, Res)) / 2. The vertex form has a floor set by the vertices' own
 *    spacing; the surface form measures the resampling alone (docs/design/metrics.md).
 *  - Hausdorff: max of the two directed maxima; Hausdorff99: max of the two directed 99th
 *    percentiles (nearest-rank).
 *  - Point-to-surface (reference with triangles): mean and max over result points of the
 *    exact point-triangle distance (TriangleGrid), not the nearest vertex.
 *  - Coverage: max over a dense uniform sampling of the reference surface of the
 *    distance to the result (finds holes). The sampling is area weighted with
 *    `CoverageSamples` points drawn by a counter-based generator from `Seed` (sample i
 *    depends only on i and the seed). Without triangles the reference points are the
 *    samples.
 *  - Uniformity: nearest-neighbour distances of the result within itself, mean mu and
 *    standard deviation sigma: 100 * (1 - sigma / mu). Relative radius
 *    rho = d_min / sqrt(2 A / (sqrt(3) N)) (A: reference surface area, N: result size;
 *    the denominator is the spacing of a perfect hexagonal packing of N points on A).
 *  - Compression ratio: reference points / result points.
 *  - Triangle quality of a result that is a mesh (MeasureTriangles, the paper's Fig. 14):
 *    the minimum angle of each triangle (the angle opposite its shortest edge), their
 *    minimum, mean and the share above 20 and 30 degrees; the triangle areas relative to
 *    their mean in fixed bins of width 0.1 from 0 to 3 (the last bin also holds every
 *    larger ratio), so histograms of different meshes and sizes compare bin by bin.
 *
 * Stages are range functions (thread-safe, per-point slots); sums are exact (ExactSum.h),
 * so results depend neither on the thread count nor on the order of the points, and the
 * distributed metrics (DistributedMetrics.h) give the same bits on any split.
 *
 * Design notes: docs/design/metrics.md.
 */
#ifndef solt_ResamplingMetrics_h
#define solt_ResamplingMetrics_h

#include "ExactSum.h"
#include "Execution.h"
#include "LargeAllocator.h"
#include "PointGrid.h"
#include "SurfaceSampler.h"
#include "TriangleGrid.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace solt
{
struct ResamplingMetricsValues
{
  double Diagonal = 0.0;
  double ChamferDistance = 0.0;        // data units
  double ChamferSquaredPaper = 0.0;    // scale free, x100
  double HausdorffDistance = 0.0;      // data units
  double Hausdorff99Distance = 0.0;    // data units
  double PointToSurfaceMean = 0.0;     // NaN without reference triangles
  double PointToSurfaceMax = 0.0;      // NaN without reference triangles
  double Coverage = 0.0;               // data units
  double SurfaceChamferDistance = 0.0; // data units; NaN without reference triangles
  double MeanNearestNeighbor = 0.0;    // within the result
  double StdNearestNeighbor = 0.0;
  double MinNearestNeighbor = 0.0;
  double Uniformity = 0.0;             // percent
  double SurfaceArea = 0.0;            // NaN without reference triangles
  double RelativeRadius = 0.0;         // NaN without reference triangles
  double CompressionRatio = 0.0;
};

/// A histogram over [0, max] in equal bins: bin b is [b Width, (b + 1) Width).
struct DistanceHistogram
{
  double Width = 1.0;         ///< max / bins; 1 when every value is 0
  std::vector<double> Counts; ///< per bin (the max falls in the last)
};

/// Triangle quality of a mesh (MeasureTriangles). Angles in degrees.
struct TriangleQuality
{
  std::int64_t Triangles = 0;        ///< measured (finite corners)
  double MinimumAngle = 0.0;         ///< smallest minimum angle (0 without triangles)
  double MeanMinimumAngle = 0.0;     ///< mean of the triangles' minimum angles
  double Above20Percent = 0.0;       ///< share of triangles whose minimum angle is > 20
  double Above30Percent = 0.0;       ///< ... > 30
  double MeanArea = 0.0;             ///< mean triangle area
  double BinWidth = 0.1;             ///< of the relative-area bins
  std::vector<double> AreaCounts;    ///< triangles per bin of area / MeanArea
};

/// The quality of triangles (3 point ids each, in [0, n) of the 3n doubles `points`);
/// `bins` bins of `binWidth` (defaults: 30 bins of 0.1, so 0 to 3 times the mean area, the
/// last bin also holding every larger ratio; all zero when every triangle is degenerate).
TriangleQuality MeasureTriangles(const double* points, const std::int32_t* triangles,
  std::int64_t nTriangles, int bins = 30, double binWidth = 0.1);

/// MeasureTriangles in parts, for triangles spread over ranks: the per-triangle figures of
/// a set (exact sums, counts, minimum, the areas), merged over the sets, then the
/// relative-area counts of each set against the mean area of all of them.
struct TriangleQualityParts
{
  std::int64_t Triangles = 0;
  ExactSum AngleSum, AreaSum;
  std::int64_t Above20 = 0, Above30 = 0;
  double MinimumAngle = 0.0; ///< +inf without triangles
  std::vector<double> Areas;
};
TriangleQualityParts MeasureTriangleParts(
  const double* points, const std::int32_t* triangles, std::int64_t nTriangles);
/// The quality from the merged parts' figures (Areas unused), AreaCounts zero.
TriangleQuality TriangleQualityOf(const TriangleQualityParts& merged, int bins, double binWidth);
/// Adds to counts (quality.AreaCounts' size) the bins of `areas` relative to quality.MeanArea.
void CountRelativeAreas(
  const std::vector<double>& areas, const TriangleQuality& quality, std::vector<double>& counts);

class ResamplingMetrics
{
public:
  using Index = std::int32_t;

  /// Points are 3n doubles (best translated near the origin), triangles 3t reference
  /// vertex ids (t may be 0). All must outlive this object. Needs nRef >= 1, nRes >= 2.
  ResamplingMetrics(const double* refPoints, Index nRef, const Index* refTriangles,
    std::int64_t nRefTriangles, const double* resPoints, Index nRes, std::int64_t coverageSamples,
    std::uint64_t seed);
  ~ResamplingMetrics();

  ///@{
  /// Stages over index ranges; run each over its whole range before Finish().
  Index GetNumberOfResultPoints() const { return this->NRes; }
  Index GetNumberOfReferencePoints() const { return this->NRef; }
  std::int64_t GetNumberOfCoverageSamples() const { return this->NSamples; }
  void ResultDistances(Index begin, Index end);      // d(r, Ref), d(r, Res \ r), p2s
  void ReferenceDistances(Index begin, Index end);   // d(q, Res)
  void CoverageDistances(std::int64_t begin, std::int64_t end);
  ResamplingMetricsValues Finish() const;            // sequential reductions
  ///@}

  /// The three stages over their whole ranges by execution.BatchedFor, progress moving
  /// from progress[0] to [1] (result), [2] (reference) and [3] (coverage). Returns false
  /// when an abort was requested.
  bool Compute(const Execution& execution, const double progress[4]);

  /// Nearest-neighbour distances of the result within itself (after ResultDistances).
  const LargeVector<double>& GetNearestNeighborDistances() const { return this->NNRes; }
  /// Their histogram in `bins` bins (bins >= 1).
  DistanceHistogram GetNearestNeighborHistogram(int bins) const;

  /// Sample i of the dense uniform sampling of the reference surface.
  void CoverageSample(std::int64_t i, double* x) const;

private:
  const double* RefPoints;
  Index NRef;
  const Index* RefTriangles;
  std::int64_t NTriangles;
  const double* ResPoints;
  Index NRes;
  std::int64_t NSamples;
  std::uint64_t Seed;
  double Diagonal = 0.0;
  double Area = 0.0;
  std::unique_ptr<PointGrid> RefGrid, ResGrid;
  std::unique_ptr<TriangleGrid> Surface;
  std::unique_ptr<SurfaceSampler> Sampler;
  LargeVector<double> ResToRef, NNRes, P2S, RefToRes, SampleToRes;
};
} // namespace solt

#endif
