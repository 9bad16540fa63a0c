// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlueNoiseResampler
 * @brief   Resamples a triangle surface (typically a SOLT) into a random or blue-noise
 * point cloud, for upsampling and downsampling alike.
 *
 * The input is a vtkPolyData whose polygons are the surface (polygons with more than
 * three points are fan-triangulated; vertices and lines are ignored). Modes
 * (`SamplingMode`):
 *  - RANDOM: `TargetNumberOfPoints` area-weighted random points (paper Algorithm 2).
 *  - BLUE_NOISE_COUNT (default): exactly `TargetNumberOfPoints` Poisson-disk points from
 *    `CandidateFactor` x target stratified random candidates (default 4; see below):
 *    distance elimination at
 *    the largest minimum distance that keeps the target, then weighted sample
 *    elimination (Yuksel 2015) of the surplus; see Filters/Core/SampleElimination.h for
 *    why elimination and not dart throwing. `ExactCount` is kept for API completeness: elimination always
 *    stops at exactly the target (on or off).
 *  - BLUE_NOISE_DISTANCE: a maximal-up-to-candidates subset with no two points closer
 *    than `MinimumDistance` (never violated), from CandidateFactor x A / (sqrt(3)/2 d^2)
 *    candidates.
 * The blue-noise candidates are stratified: candidate i of m falls at a uniform position
 * of the i-th of m equal slices of the cumulative (weighted) area, so each triangle gets
 * its expected number of candidates to within one, without the clumps of independent
 * draws (SurfaceSampler::SampleStratified). Bunny SOLT, 20k points, CandidateFactor 4:
 * uniformity 90.6% -> 91.6%, relative radius 0.679 -> 0.697 (factor 10: 92.4 -> 92.5%,
 * 0.727 -> 0.734). Ordering the triangles along a Morton curve first (strata as surface
 * patches) added 0.1% and was dropped. RANDOM keeps independent draws.
 * Triangle weights: when the input has the SOLT's `Multiplicity` cell array and
 * `UseMultiplicityWeights` is on (default), a triangle's weight is area x multiplicity / 3:
 * every point of a SOLT is covered by about three fan proposals, so this makes the random
 * density uniform over the surface, not over the overlapping fans (blue noise is
 * insensitive to it anyway: elimination equalises density).
 *
 * **Feature-aware** (`FeatureAware`, BLUE_NOISE_COUNT mode; paper section 2.5, Algorithm
 * 4): the input's sharp features are detected and chained into polylines as in
 * vtkFeatureDistanceField (`FeatureAngle`), and D(x), the distance along the surface to
 * them, is computed by fast marching. The local spacing is sigma(x) = c rho(D(x)) with
 * rho = 1 / `FeatureDensityFactor` within `FeatureBandWidth` plain spacings of a feature,
 * blending linearly to 1 at twice that; c follows from the target count and the area
 * weighted by rho^-2. (1) Feature samples are placed exactly on every polyline at equal
 * steps <= sigma(0) (polyline ends, corners and junctions once); (2) candidates are drawn
 * with density proportional to sigma^-2 (uniform candidates thinned), CandidateFactor per
 * output point everywhere; (3) candidates closer than 0.75 sigma to a feature sample are
 * dropped, and weighted elimination with pairwise radius min(sigma_i, sigma_j), in which
 * the feature samples weigh but are never removed, keeps exactly the target count
 * (Filters/Core/AdaptiveElimination.h). Why a varying radius and not candidate weights:
 * elimination equalises the density whatever the candidates' density, so only the radius
 * can raise it. Relaxation is not applied in this mode (a warning says so). Extra
 * output: point arrays `IsFeatureSample` (1 for the feature samples) and
 * `FeatureDistance` (D interpolated), field data `FeatureSpacing` (sigma(0), the step
 * along the features) and `SurfaceSpacing` (c). A surface without features (a sphere)
 * gives the plain blue-noise result, identical to FeatureAware off.
 *
 * `RelaxationIterations` (default 0) then pushes apart samples closer than 0.95 times the
 * hexagonal spacing (soft-disc overlap resolution) toward a jammed, near-hexagonal
 * arrangement, projecting them back onto the input surface after every iteration
 * (Filters/Core/SurfaceRelaxation.h; bunny, 20k points: uniformity 95.1% after 5
 * iterations, 97.0% after 20, 98.0% after 50). It is not applied in BLUE_NOISE_DISTANCE mode,
 * where it could break the distance guarantee (a warning says so).
 *
 * Output: points with one vertex cell each; point arrays: `Normals` (the input's point
 * normals interpolated and normalised, so consistently oriented when the input's are;
 * the triangle's geometric normal when the input has none), every other input point
 * array interpolated barycentrically (floating-point arrays) or taken from the nearest
 * vertex (integer arrays: ids, labels, categories), and `SourceTriangle` (the input
 * cell each point lies on). Field data: `MinimumDistance` (the smallest distance between
 * two output points), `RequestedMinimumDistance` (distance mode), `Seed`.
 *
 * Determinism: samples come from a counter-based generator (sample i depends only on
 * Seed and i) and the elimination is sequential with index tie-breaks, so the output is
 * identical for any thread count.
 *
 * Bad input: no polygons, zero-area polygons only, a target <= 0, a minimum distance <= 0,
 * or more than `MaximumNumberOfPoints` (100 million) requested or implied, or a request
 * whose estimated memory (about 1.3 kB per blue-noise output point at CandidateFactor 4,
 * 200 B per random point) exceeds 80% of the physical memory give an error and an empty
 * output (nothing is allocated first); NaN vertices are skipped with a
 * warning; a minimum distance larger than the surface gives a warning and one point. An
 * empty input that is one piece of several (an MPI rank's empty piece) gives an empty
 * output silently. The target count applies to each piece.
 *
 * @warning Threaded with vtkSMPTools (candidates, neighbour lists, relaxation,
 * attributes); the elimination heap is sequential.
 *
 * @sa vtkSOLTSurface vtkResamplingMetrics vtkPoissonDiskSampler
 */
#ifndef vtkBlueNoiseResampler_h
#define vtkBlueNoiseResampler_h

#include "SOLTFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class SOLTFILTERS_EXPORT vtkBlueNoiseResampler : public vtkPolyDataAlgorithm
{
public:
  static vtkBlueNoiseResampler* New();
  vtkTypeMacro(vtkBlueNoiseResampler, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SamplingModes
  {
    RANDOM = 0,
    BLUE_NOISE_COUNT = 1,
    BLUE_NOISE_DISTANCE = 2
  };

  /// Largest number of output points (and of candidates) the filter accepts: 100 million.
  static vtkIdType GetMaximumNumberOfPoints() { return 100000000; }

  ///@{
  /// Sampling mode, default BLUE_NOISE_COUNT.
  vtkSetClampMacro(SamplingMode, int, RANDOM, BLUE_NOISE_DISTANCE);
  vtkGetMacro(SamplingMode, int);
  void SetSamplingModeToRandom() { this->SetSamplingMode(RANDOM); }
  void SetSamplingModeToBlueNoiseCount() { this->SetSamplingMode(BLUE_NOISE_COUNT); }
  void SetSamplingModeToBlueNoiseDistance() { this->SetSamplingMode(BLUE_NOISE_DISTANCE); }
  ///@}

  ///@{
  /// Number of output points in RANDOM and BLUE_NOISE_COUNT modes. Default 10000.
  vtkSetMacro(TargetNumberOfPoints, vtkIdType);
  vtkGetMacro(TargetNumberOfPoints, vtkIdType);
  ///@}

  ///@{
  /// Minimum distance between output points in BLUE_NOISE_DISTANCE mode, data units.
  /// Default 0 (must be set for that mode).
  vtkSetMacro(MinimumDistance, double);
  vtkGetMacro(MinimumDistance, double);
  ///@}

  ///@{
  /// Exact target count in BLUE_NOISE_COUNT mode. Default on (elimination is exact either way).
  vtkSetMacro(ExactCount, bool);
  vtkGetMacro(ExactCount, bool);
  vtkBooleanMacro(ExactCount, bool);
  ///@}

  ///@{
  /// Relaxation iterations on the surface (soft-disc overlap resolution, see above).
  /// Default 0, range 0..1000.
  vtkSetClampMacro(RelaxationIterations, int, 0, 1000);
  vtkGetMacro(RelaxationIterations, int);
  ///@}

  ///@{
  /// Seed of the random candidates. Default 0.
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /// Candidates per output point for blue noise. Default 4, range 2..20. More candidates,
  /// better spacing, linear cost: bunny SOLT at 20k points, uniformity / relative radius
  /// 92.5% / 0.711 at 4, 94.2% / 0.752 at 8, 94.8% / 0.762 at 10, 95.7% / 0.779 at 20.
  vtkSetClampMacro(CandidateFactor, double, 2.0, 20.0);
  vtkGetMacro(CandidateFactor, double);
  ///@}

  ///@{
  /// Weight triangles by the input's `Multiplicity` / 3 when present. Default on.
  vtkSetMacro(UseMultiplicityWeights, bool);
  vtkGetMacro(UseMultiplicityWeights, bool);
  vtkBooleanMacro(UseMultiplicityWeights, bool);
  ///@}

  ///@{
  /// Feature-aware blue noise (BLUE_NOISE_COUNT mode). Default off. See the class
  /// description: feature samples on the crease polylines first, then blue noise that
  /// keeps away from them, denser near the features.
  vtkSetMacro(FeatureAware, bool);
  vtkGetMacro(FeatureAware, bool);
  vtkBooleanMacro(FeatureAware, bool);
  ///@}

  ///@{
  /// Feature threshold (degrees) of the detection, as in vtkFeatureDistanceField.
  /// Default 30, range 1..179.
  vtkSetClampMacro(FeatureAngle, double, 1.0, 179.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// How the features are detected, as vtkFeatureDistanceField's DetectionMethod: 0
  /// (default) the triangle normals of the SOLT fans, for CAD mesh vertices; 1 plane
  /// pairs fitted to the point neighbourhoods, for scans, thin sheets and chamfers
  /// narrower than the spacing.
  vtkSetClampMacro(FeatureDetectionMethod, int, 0, 1);
  vtkGetMacro(FeatureDetectionMethod, int);
  void SetFeatureDetectionMethodToTriangleNormals() { this->SetFeatureDetectionMethod(0); }
  void SetFeatureDetectionMethodToPlanePairs() { this->SetFeatureDetectionMethod(1); }
  ///@}

  ///@{
  /// Smallest connected crease (in points) that counts as a feature, as in
  /// vtkFeatureDistanceField. Default 10, range 1..100000.
  vtkSetClampMacro(MinimumFeatureSize, int, 1, 100000);
  vtkGetMacro(MinimumFeatureSize, int);
  ///@}

  ///@{
  /// How much smaller the spacing is at the features than far from them (density x
  /// factor^2). Default 2, valid 1..5 (values outside are clamped with a warning at
  /// execution; 1 = uniform density with samples on the features).
  vtkSetMacro(FeatureDensityFactor, double);
  vtkGetMacro(FeatureDensityFactor, double);
  ///@}

  ///@{
  /// Width of the denser band around features, in units of the plain spacing
  /// sqrt(2 A / (sqrt(3) N)): the spacing is reduced within D(x) < band and blends
  /// linearly back to the surface spacing up to 2 band. Default 2, valid 0.5..50
  /// (clamped with a warning at execution).
  vtkSetMacro(FeatureBandWidth, double);
  vtkGetMacro(FeatureBandWidth, double);
  ///@}

  ///@{
  /// Wall-clock seconds of the last execution: candidates, elimination (neighbours and
  /// heap), relaxation, attributes.
  vtkGetMacro(CandidateTime, double);
  vtkGetMacro(EliminationTime, double);
  vtkGetMacro(RelaxationTime, double);
  vtkGetMacro(AttributeTime, double);
  ///@}

protected:
  vtkBlueNoiseResampler() = default;
  ~vtkBlueNoiseResampler() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SamplingMode = BLUE_NOISE_COUNT;
  vtkIdType TargetNumberOfPoints = 10000;
  double MinimumDistance = 0.0;
  bool ExactCount = true;
  int RelaxationIterations = 0;
  int Seed = 0;
  double CandidateFactor = 4.0;
  bool UseMultiplicityWeights = true;
  bool FeatureAware = false;
  double FeatureAngle = 30.0;
  double FeatureDensityFactor = 2.0;
  double FeatureBandWidth = 2.0;
  int MinimumFeatureSize = 10;
  int FeatureDetectionMethod = 0;

  double CandidateTime = 0.0;
  double EliminationTime = 0.0;
  double RelaxationTime = 0.0;
  double AttributeTime = 0.0;

private:
  vtkBlueNoiseResampler(const vtkBlueNoiseResampler&) = delete;
  void operator=(const vtkBlueNoiseResampler&) = delete;
};

#endif
