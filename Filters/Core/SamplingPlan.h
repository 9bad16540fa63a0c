// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SamplingPlan.h
 * @brief The sampling modes, their parameters, and the one planning function that turns a
 * request into a candidate count, a neighbour-list radius and a memory estimate (used by
 * the samplers and, through vtkBlueNoiseResampler::EstimateMemory, by the CLI). VTK-free.
 */
#ifndef solt_SamplingPlan_h
#define solt_SamplingPlan_h

#include <cstdint>
#include <string>

namespace solt
{
/// What a Sampler produces (Sampler.h has one class per mode).
enum class SamplingMode : int
{
  Random = 0,            ///< area-weighted independent draws (paper Algorithm 2)
  BlueNoiseCount = 1,    ///< exactly Target Poisson-disk points by elimination
  BlueNoiseDistance = 2, ///< a maximal subset with no pair closer than MinimumDistance
  FarthestPoint = 3      ///< exactly Target points by farthest-point selection
};

/// How feature-aware sampling finds the creases (as vtkFeatureDistanceField).
enum class FeatureMethod : int
{
  TriangleNormals = 0,
  PlanePairs = 1
};

/// Largest number of output points (and of candidates / 20) a request may imply.
constexpr std::int64_t MaximumNumberOfSamples = 100000000;

struct SamplingParameters
{
  SamplingMode Mode = SamplingMode::BlueNoiseCount;
  std::int64_t Target = 10000;  ///< output points (all modes but BlueNoiseDistance)
  double MinimumDistance = 0.0; ///< BlueNoiseDistance
  double CandidateFactor = 4.0; ///< candidates per output point (not Random)
  std::uint64_t Seed = 0;
  // Feature-aware blue noise (BlueNoiseCount only).
  bool FeatureAware = false;
  double FeatureAngle = 30.0;
  double FeatureDensityFactor = 2.0;
  double FeatureBandWidth = 2.0;
  int MinimumFeatureSize = 10;
  FeatureMethod FeatureDetection = FeatureMethod::TriangleNormals;
  int FeatureMinimumMultiplicity = 2;
};

struct SamplingPlan
{
  double Candidates = 0.0;  ///< candidate points to draw (Random: the output itself)
  double ListRadius = 0.0;  ///< elimination neighbour-list radius (0: none)
  double Bytes = 0.0;       ///< estimated peak memory of the sampling
  std::string Warning;      ///< non-empty: tell the user, then go on
  std::string Error;        ///< non-empty: refuse the request, nothing allocated
  bool Valid() const { return this->Error.empty(); }
};

/// Estimated peak memory of sampling `outputPoints` points: about 250 + 29 f bytes per
/// candidate in the blue-noise and farthest-point modes (f = candidateFactor candidates
/// per output point: positions, the cell-ordered copy and grid, ~3.6 f neighbours of 8
/// bytes, the elimination's per-candidate state), 200 bytes per point in random mode.
double EstimateSamplingBytes(SamplingMode mode, double outputPoints, double candidateFactor);

/// Physical memory of this machine in bytes (0 when unknown).
double PhysicalMemoryBytes();

/// The plan of a plain (not feature-aware) request on a surface of weighted area `area`.
/// Refuses (Error) a request beyond MaximumNumberOfSamples, or whose estimate exceeds 80%
/// of physicalBytes (when > 0).
SamplingPlan PlanSampling(const SamplingParameters& parameters, double area, double physicalBytes);
} // namespace solt

#endif
