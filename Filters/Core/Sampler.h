// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Sampler.h
 * @brief Sampling a TriangleSoup: one interface, one class per mode (SamplingPlan.h's
 * SamplingMode), VTK-free.
 *
 *  - RandomSampler: Target area-weighted independent draws (paper Algorithm 2).
 *  - CountEliminationSampler: exactly Target Poisson-disk points from CandidateFactor x
 *    Target stratified candidates: distance elimination at the largest distance that keeps
 *    the target, then weighted elimination of the surplus (SampleElimination.h).
 *  - DistanceEliminationSampler: a maximal subset of the candidates with no pair closer
 *    than MinimumDistance (never violated).
 *  - FeatureAwareSampler: feature-aware blue noise (paper section 2.5, Algorithm 4):
 *    samples on the detected crease polylines first, then blue noise whose spacing is
 *    lowered near the creases, by weighted elimination around the fixed feature samples
 *    (AdaptiveElimination.h). Without features it is CountEliminationSampler.
 *  - FarthestPointSampler: exactly Target points chosen from CandidateFactor x Target
 *    stratified candidates by farthest-point selection (each next point the candidate
 *    farthest from those chosen; ties in a fixed order of the candidates), starting at
 *    candidate 0; the
 *    output is in selection order, so its first k points are a farthest-point set of k.
 *
 * Determinism: candidate i depends only on (Seed, i) and every selection breaks ties by
 * index, so a result depends on the soup and the parameters only, never on threads.
 * Progress: a sampler reports within [0, 0.6] of its filter's progress.
 */
#ifndef solt_Sampler_h
#define solt_Sampler_h

#include "Execution.h"
#include "SamplingPlan.h"
#include "SurfaceSampler.h"
#include "TriangleSoup.h"

#include <memory>
#include <vector>

namespace solt
{
/// What a sampler reads: the soup, its area sampler (weights applied), the parameters.
struct SamplingInput
{
  const TriangleSoup& Soup;
  const SurfaceSampler& Surface;
  const SamplingParameters& Parameters;
};

/// What a sampler writes.
struct SamplingResult
{
  SampleSet Samples;
  /// The exact smallest distance between two samples when the sampler knows it, else -1.
  double MinimumDistance = -1.0;
  // Feature-aware results (FeatureMode true when creases were found and used).
  bool FeatureMode = false;
  double FeatureSpacing = 0.0;         ///< the step along the creases, sigma(0)
  double SurfaceSpacing = 0.0;         ///< the spacing far from them, c
  std::vector<double> FeatureDistance; ///< D at the soup's points
  double CandidateSeconds = 0.0;
  double EliminationSeconds = 0.0;
};

class Sampler
{
public:
  virtual ~Sampler() = default;
  /// Fills `result`; returns false when it stopped (an abort, or an error reported through
  /// the execution), in which case the result is to be discarded.
  virtual bool Run(const SamplingInput& input, const Execution& execution, SamplingResult& result) = 0;
};

class RandomSampler : public Sampler
{
public:
  bool Run(const SamplingInput& input, const Execution& execution, SamplingResult& result) override;
};

class CountEliminationSampler : public Sampler
{
public:
  bool Run(const SamplingInput& input, const Execution& execution, SamplingResult& result) override;
};

class DistanceEliminationSampler : public Sampler
{
public:
  bool Run(const SamplingInput& input, const Execution& execution, SamplingResult& result) override;
};

class FeatureAwareSampler : public Sampler
{
public:
  bool Run(const SamplingInput& input, const Execution& execution, SamplingResult& result) override;
};

class FeatureDetection;

/// FeatureAwareSampler's fixed samples, appended to `samples`: along every polyline of
/// `detection` (whose points are `soup`'s) at equal steps no longer than `step`, the
/// polyline ends (vertices shared by polylines) once; each on the triangle of its edge
/// (else one incident to its nearer end) with its barycentric weights there. Sequential,
/// in polyline order.
void PlaceFeatureSamples(const TriangleSoup& soup, const FeatureDetection& detection,
  double step, SampleSet& samples);

class FarthestPointSampler : public Sampler
{
public:
  bool Run(const SamplingInput& input, const Execution& execution, SamplingResult& result) override;
};

/// The sampler of parameters.Mode (FeatureAwareSampler for BlueNoiseCount with
/// FeatureAware on).
std::unique_ptr<Sampler> MakeSampler(const SamplingParameters& parameters);

/// Stratified candidate i of m (RandomSampler: independent draw i) on the surface.
void DrawCandidate(const SamplingInput& input, bool stratified, std::int64_t m, std::int64_t i,
  std::int64_t* triangle, double bary[3], double x[3]);

/// The positions of the m stratified candidates into 3m doubles, in batches (progress
/// 0 to 0.2). Returns false on abort.
bool DrawCandidatePositions(const SamplingInput& input, std::int64_t m, const Execution& execution,
  double* positions);

/// The plan of a plain request: its warning reported, and false (the error reported)
/// when it is refused.
bool CheckedPlan(const SamplingInput& input, const Execution& execution, SamplingPlan& plan);

/// The samples `kept` (candidate ids) drawn again into result.Samples, in parallel.
void RedrawCandidates(const SamplingInput& input, bool stratified, std::int64_t m,
  const std::vector<std::int32_t>& kept, const Execution& execution, SampleSet& samples);
} // namespace solt

#endif
