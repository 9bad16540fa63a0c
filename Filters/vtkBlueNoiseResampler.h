// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlueNoiseResampler
 * @brief   Resamples a triangle surface (typically a SOLT) into a random, blue-noise or
 * farthest-point cloud, for upsampling and downsampling alike.
 *
 * The input is a vtkPolyData whose polygons are the surface (polygons with more than
 * three points are fan-triangulated; vertices and lines are ignored). Modes
 * (`SamplingMode`; one core sampler each, Filters/Core/Sampler.h):
 *  - RANDOM: `TargetNumberOfPoints` area-weighted random points (paper Algorithm 2).
 *  - BLUE_NOISE_COUNT (default): exactly `TargetNumberOfPoints` Poisson-disk points from
 *    `CandidateFactor` x target stratified candidates: distance elimination at the largest
 *    minimum distance that keeps the target, then weighted sample elimination (Yuksel
 *    2015) of the surplus (Filters/Core/SampleElimination.h).
 *  - BLUE_NOISE_DISTANCE: a maximal subset of CandidateFactor x A / (sqrt(3)/2 d^2)
 *    candidates with no two points closer than `MinimumDistance` (never violated).
 *  - FARTHEST_POINT: exactly `TargetNumberOfPoints` points chosen among CandidateFactor x
 *    target stratified candidates, each the candidate farthest from those chosen before
 *    (the farthest-point sampling of Open3D, PCL and PDAL, on the surface); the output is
 *    in selection order, so its first k points are a farthest-point set of k.
 * Stratified candidates: candidate i of m falls at a uniform position of the i-th of m
 * equal slices of the cumulative (weighted) area, so each triangle gets its expected
 * number of candidates to within one. Triangle weights: with the SOLT's `Multiplicity`
 * cell array and `UseMultiplicityWeights` on (default), area x multiplicity / 3 (every
 * point of a SOLT is covered by about three fan proposals). Any other triangle mesh (a
 * CAD mesh's own triangles) has no `Multiplicity`: area weights, and every triangle
 * counts for the feature detection whatever `FeatureMinimumMultiplicity`.
 *
 * **Feature-aware** (`FeatureAware`, BLUE_NOISE_COUNT mode; paper section 2.5, Algorithm
 * 4): the input's creases are detected (`FeatureDetectionMethod`, `FeatureAngle`,
 * `MinimumFeatureSize`, `FeatureMinimumMultiplicity`, as vtkFeatureDistanceField) and
 * chained into polylines, and D(x), the distance along the surface to them, is computed
 * by fast marching. The local spacing is sigma(x) = c rho(D(x)), rho = 1 /
 * `FeatureDensityFactor` within `FeatureBandWidth` plain spacings of a crease, blending
 * linearly to 1 at twice that; c follows from the target count. Feature samples are
 * placed on every polyline at equal steps <= sigma(0); candidates of density ~ sigma^-2
 * closer than 0.75 sigma to a feature sample are dropped, and weighted elimination with
 * pair radius min(sigma_i, sigma_j), in which the feature samples weigh but are never
 * removed, keeps exactly the target count (Filters/Core/AdaptiveElimination.h). Extra
 * output: point arrays `IsFeatureSample`, `FeatureDistance`; field data `FeatureSpacing`
 * (sigma(0)) and `SurfaceSpacing` (c). A surface without creases gives the plain
 * BLUE_NOISE_COUNT result. Relaxation is not applied in this mode (a warning says so).
 *
 * **Spacing refinement** (`RefinementIterations`, default 12; BLUE_NOISE_COUNT mode
 * without creases in feature-aware mode): the eliminated samples are moved for a few
 * iterations by a soft-disc repulsion with momentum within the surface (contact at 0.92
 * of the hexagonal spacing s), the second half of them only pushing apart the pairs
 * closer than 0.88 s, each sample walked back onto the surface along the
 * triangles that share a vertex after every iteration (Filters/Core/SpacingRefinement.h).
 * Without relaxation, pairs still closer than 0.80 s (where the surface comes within a
 * spacing of itself: thin plates, folds, seams) then have one sample moved into a hole
 * of the sample set, in a few rounds (Filters/Core/ClosePairReseat.h).
 * It raises the nearest-neighbour uniformity from about 92% to about 98% and the smallest
 * pair distance from about 0.71 s to about 0.8 s, at a fraction of the elimination's time
 * (figures per mesh: docs/design/resampling.md). The count stays exact; 0 gives the
 * elimination's samples. RANDOM, BLUE_NOISE_DISTANCE and FARTHEST_POINT outputs and the
 * feature-aware result are never refined (they keep their own meaning).
 *
 * `RelaxationIterations` (default 0) then pushes apart samples closer than 0.95 times the
 * hexagonal spacing and projects them back onto the surface after every iteration
 * (Filters/Core/SurfaceRelaxation.h); not in BLUE_NOISE_DISTANCE mode, where it could
 * break the distance guarantee (a warning says so).
 *
 * Output: points (double for double input, float otherwise) with one vertex cell each;
 * point arrays `Normals` (the input's point normals -- the normals attribute, else a
 * 3-component floating array named `Normals` -- interpolated and normalised; the
 * triangle's geometric normal when the input has none), every other numeric input point
 * array by its attribute policy (below), `SourceTriangle` (the input cell of each point).
 * Field data: the input's field data (passed by the VTK executive), and the filter's own
 * arrays, which replace input arrays of the same name: `MinimumDistance` (the smallest
 * distance between two output points), `RequestedMinimumDistance` (distance mode), `Seed`,
 * `AttributePolicy` (strings "name:categorical" or "name:continuous", one per
 * transferred input point array, Normals included when the input has them).
 *
 * **Attribute policy** (Filters/Core/AttributePolicy.h, docs/attributes.md). Each input
 * point array is CONTINUOUS (the barycentric blend of the sample's triangle's three
 * vertices, in double; integer types rounded to nearest and clamped to their range) or
 * CATEGORICAL (the value of one vertex: the largest barycentric weight, ties to the
 * smallest input point id; the same vertex for every categorical array of a sample, so
 * a ReturnNumber stays paired with its NumberOfReturns). Default rule, first match wins:
 *  1. the name is listed in `CategoricalArrays` or `ContinuousArrays`;
 *  2. CATEGORICAL for the known categorical names Classification, ReturnNumber,
 *     NumberOfReturns, PointSourceId, UserData, ScannerChannel, ClassificationFlags,
 *     ScanDirectionFlag, EdgeOfFlightLine, Class (any case) and for id and label names
 *     (Id, Ids, Label, Labels; a name ending in Id, Ids, ID, IDs, Label, Labels after a
 *     lower-case letter or digit, or in _id, _ids, _label, _labels), whatever the type;
 *  3. CONTINUOUS for the default continuous names Intensity, Colors, Color, RGB, RGBA,
 *     NIR, Red, Green, Blue, Infrared, ScanAngleRank (any case), whatever the type;
 *  4. CATEGORICAL for any other integer array, CONTINUOUS for any other floating one.
 * The normals are always blended and renormalised. Non-numeric arrays (strings), the
 * GlobalIds attribute and `vtkGhostType` (the input points' bookkeeping in a distributed
 * run) are not carried. A name in both lists is an error (empty output); a listed name that is not an
 * input point array gives a warning naming it and the arrays that exist. The policy is
 * the same in every mode, with feature-aware sampling and after relaxation (the
 * attributes are transferred once, from each final sample's triangle and weights).
 *
 * Determinism: candidate i depends only on Seed and i, and every selection breaks ties
 * by index: the output is identical for any thread count.
 *
 * Bad input: no polygons, zero-area polygons only, a target <= 0, a minimum distance <= 0,
 * more than GetMaximumNumberOfPoints() (100 million) points requested or implied, or a
 * request whose estimated memory (EstimateMemory) exceeds 80% of the physical memory give
 * an error and an empty output (nothing is allocated first); NaN vertices are skipped with
 * a warning; a minimum distance larger than the surface gives a warning and one point. An
 * empty input that is one piece of several (an MPI rank's empty piece) gives an empty
 * output silently.
 *
 * **Distributed runs** (`Controller`, default the global controller): with more than one
 * process and a request for one piece of several (UPDATE_NUMBER_OF_PIECES > 1, as
 * vtkSOLTSurface), the ranks sample the whole surface together, each its own piece's
 * triangles (the distributed SOLT's owned triangles), and each outputs its own samples:
 * the target is split by weighted area (global sums), the count mode's distance search,
 * elimination and spacing refinement and the distance mode's elimination read a halo of
 * the other ranks' candidates and samples through the controller, so that the count is
 * exact and no pair across a piece border is closer than the elimination allows; the
 * relaxation pushes each rank's samples with the other ranks' nearby samples as ghosts.
 * FeatureAware finds the whole surface's features together (the same polylines and
 * feature samples as one process) and eliminates over all ranks to the exact count.
 * RANDOM mode splits the count by area; FARTHEST_POINT samples each piece on its own with
 * its area's share of the target (a warning says so).
 * `MinimumDistance` is the whole output's. Design and figures: docs/design/distributed.md.
 *
 * Design notes and measurements: docs/design/resampling.md.
 *
 * @warning Threaded with vtkSMPTools (candidates, neighbour lists, elimination rounds,
 * spacing refinement, relaxation, attributes); the farthest-point selection and the
 * elimination's heap tail are sequential.
 *
 * @sa vtkSOLTSurface vtkFeatureDistanceField vtkResamplingMetrics vtkPoissonDiskSampler
 */
#ifndef vtkBlueNoiseResampler_h
#define vtkBlueNoiseResampler_h

#include "SOLTFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <vector> // For the attribute kinds

class vtkMultiProcessController;
class vtkPointData;
namespace solt
{
class Communicator;
class SurfaceSampler;
enum class AttributeKind;
struct Execution;
struct SampleSet;
struct SamplingParameters;
struct SamplingResult;
struct TriangleSoup;
}
struct SOLTPolyDataSoup;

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
    BLUE_NOISE_DISTANCE = 2,
    FARTHEST_POINT = 3
  };

  enum FeatureDetectionMethods
  {
    TRIANGLE_NORMALS = 0, ///< the triangle normals of the SOLT fans (CAD mesh vertices)
    PLANE_PAIRS = 1       ///< plane pairs fitted to the point neighbourhoods (scans, sheets)
  };

  /// Largest number of output points (and of candidates) the filter accepts: 100 million.
  static vtkIdType GetMaximumNumberOfPoints() { return 100000000; }

  ///@{
  /// Sampling mode, default BLUE_NOISE_COUNT.
  vtkSetClampMacro(SamplingMode, int, RANDOM, FARTHEST_POINT);
  vtkGetMacro(SamplingMode, int);
  void SetSamplingModeToRandom() { this->SetSamplingMode(RANDOM); }
  void SetSamplingModeToBlueNoiseCount() { this->SetSamplingMode(BLUE_NOISE_COUNT); }
  void SetSamplingModeToBlueNoiseDistance() { this->SetSamplingMode(BLUE_NOISE_DISTANCE); }
  void SetSamplingModeToFarthestPoint() { this->SetSamplingMode(FARTHEST_POINT); }
  ///@}

  ///@{
  /// Number of output points in RANDOM, BLUE_NOISE_COUNT and FARTHEST_POINT modes (exact).
  /// Default 10000.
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
  /// Relaxation iterations on the surface (soft-disc overlap resolution, see above).
  /// Default 0, range 0..1000.
  vtkSetClampMacro(RelaxationIterations, int, 0, 1000);
  vtkGetMacro(RelaxationIterations, int);
  ///@}

  ///@{
  /// Spacing refinement iterations after the elimination (BLUE_NOISE_COUNT mode, not the
  /// feature-aware result; see the class description). Default 12, range 0..100; 0: the
  /// elimination's samples unchanged.
  vtkSetClampMacro(RefinementIterations, int, 0, 100);
  vtkGetMacro(RefinementIterations, int);
  ///@}

  ///@{
  /// Seed of the random candidates. Default 0.
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /// Candidates per output point for blue noise and farthest-point sampling. Default 4,
  /// range 2..20: more candidates, better spacing, linear cost.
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
  /// How the features are detected, as vtkFeatureDistanceField's DetectionMethod:
  /// TRIANGLE_NORMALS (default) or PLANE_PAIRS.
  vtkSetClampMacro(FeatureDetectionMethod, int, TRIANGLE_NORMALS, PLANE_PAIRS);
  vtkGetMacro(FeatureDetectionMethod, int);
  void SetFeatureDetectionMethodToTriangleNormals() { this->SetFeatureDetectionMethod(TRIANGLE_NORMALS); }
  void SetFeatureDetectionMethodToPlanePairs() { this->SetFeatureDetectionMethod(PLANE_PAIRS); }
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
  /// Triangles of a SOLT proposed by fewer fans than this do not count for the feature
  /// detection (vtkFeatureDistanceField's MinimumMultiplicity; inputs without the
  /// `Multiplicity` array use every triangle). Default 2, range 1..255.
  vtkSetClampMacro(FeatureMinimumMultiplicity, int, 1, 255);
  vtkGetMacro(FeatureMinimumMultiplicity, int);
  ///@}

  ///@{
  /// Attribute policy overrides (see the class description): names of input point arrays,
  /// separated by ',' or ';' (blanks around a name are ignored), forced CATEGORICAL
  /// (`CategoricalArrays`) or CONTINUOUS (`ContinuousArrays`). Default null (empty): the
  /// default rule for every array. Names compare exactly (case-sensitive).
  vtkSetStringMacro(CategoricalArrays);
  vtkGetStringMacro(CategoricalArrays);
  vtkSetStringMacro(ContinuousArrays);
  vtkGetStringMacro(ContinuousArrays);
  ///@}

  ///@{
  /// With a denoised SOLT as input (it has the point array `DenoiseDisplacement`,
  /// vtkSOLTSurface's Denoise), the samples are then moved onto moving-least-squares
  /// quadrics of the nearest denoised points, except near creases and feature samples
  /// (Filters/Core/DenoisingProjection.h; not in BLUE_NOISE_DISTANCE mode, whose distance it
  /// could break, nor in a distributed run). Default on; no effect on other inputs.
  vtkSetMacro(ProjectDenoisedSamples, bool);
  vtkGetMacro(ProjectDenoisedSamples, bool);
  vtkBooleanMacro(ProjectDenoisedSamples, bool);
  ///@}

  ///@{
  /// The controller of a distributed run (see the class description). Default: the
  /// global controller, vtkMultiProcessController::GetGlobalController(); null: one process.
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /// Estimated peak memory in bytes of sampling `numberOfPoints` output points in mode
  /// `samplingMode` with `candidateFactor` candidates each (the estimate the filter refuses
  /// a request with, above 80% of the physical memory; for callers that check first).
  static double EstimateMemory(int samplingMode, double numberOfPoints, double candidateFactor);

  ///@{
  /// Wall-clock seconds of the last execution: candidates, elimination (neighbours and
  /// heap), spacing refinement, relaxation, projection of denoised samples, attributes.
  vtkGetMacro(CandidateTime, double);
  vtkGetMacro(EliminationTime, double);
  vtkGetMacro(RefinementTime, double);
  vtkGetMacro(RelaxationTime, double);
  vtkGetMacro(ProjectionTime, double);
  vtkGetMacro(AttributeTime, double);
  ///@}

protected:
  vtkBlueNoiseResampler();
  ~vtkBlueNoiseResampler() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SamplingMode = BLUE_NOISE_COUNT;
  vtkIdType TargetNumberOfPoints = 10000;
  double MinimumDistance = 0.0;
  int RelaxationIterations = 0;
  int RefinementIterations = 12;
  int Seed = 0;
  double CandidateFactor = 4.0;
  bool UseMultiplicityWeights = true;
  bool FeatureAware = false;
  double FeatureAngle = 30.0;
  double FeatureDensityFactor = 2.0;
  double FeatureBandWidth = 2.0;
  int MinimumFeatureSize = 10;
  int FeatureDetectionMethod = TRIANGLE_NORMALS;
  int FeatureMinimumMultiplicity = 2;
  char* CategoricalArrays = nullptr;
  char* ContinuousArrays = nullptr;
  bool ProjectDenoisedSamples = true;
  vtkMultiProcessController* Controller = nullptr;

  double CandidateTime = 0.0;
  double EliminationTime = 0.0;
  double RefinementTime = 0.0;
  double RelaxationTime = 0.0;
  double ProjectionTime = 0.0;
  double AttributeTime = 0.0;

private:
  bool ValidateParameters();
  bool ResolveAttributePolicy(vtkPointData* inPD, std::vector<solt::AttributeKind>& kinds);
  solt::SamplingParameters GetSamplingParameters();
  bool Refine(const solt::TriangleSoup& soup, double area, const solt::Execution& execution,
    solt::SamplingResult& result);
  bool Relax(const solt::TriangleSoup& soup, double area, const solt::Execution& execution,
    solt::SamplingResult& result);
  bool ProjectDenoised(vtkPolyData* input, const solt::TriangleSoup& soup,
    const solt::Execution& execution, solt::SamplingResult& result);
  // The distributed run (vtkBlueNoiseResamplerDistributed.cxx).
  int RequestDistributed(vtkPolyData* input, vtkPolyData* output);
  bool SampleDistributed(solt::Communicator& comm, const SOLTPolyDataSoup& gathered,
    const solt::SurfaceSampler* surface, const std::vector<double>& areas,
    const solt::Execution& execution, solt::SamplingResult& result);
  bool SampleCountDistributed(solt::Communicator& comm, const SOLTPolyDataSoup& gathered,
    const solt::SurfaceSampler* surface, const std::vector<double>& areas,
    const solt::Execution& execution, solt::SamplingResult& result);
  bool SampleDistanceDistributed(solt::Communicator& comm, const SOLTPolyDataSoup& gathered,
    const solt::SurfaceSampler* surface, const std::vector<double>& areas,
    const solt::Execution& execution, solt::SamplingResult& result);
  bool RefineDistributed(solt::Communicator& comm, const solt::TriangleSoup& soup, double area,
    const solt::Execution& execution, solt::SampleSet& samples);
  bool RelaxDistributed(solt::Communicator& comm, const solt::TriangleSoup& soup, double area,
    const solt::Execution& execution, solt::SamplingResult& result);
  void WriteOutput(vtkPolyData* input, const SOLTPolyDataSoup& gathered,
    const solt::SamplingResult& result, const std::vector<solt::AttributeKind>& kinds,
    vtkPolyData* output);

  vtkBlueNoiseResampler(const vtkBlueNoiseResampler&) = delete;
  void operator=(const vtkBlueNoiseResampler&) = delete;
};

#endif
