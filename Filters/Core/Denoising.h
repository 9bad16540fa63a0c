// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Denoising.h
 * @brief VTK-free crease-preserving point denoising: every point is moved onto a robust
 * local fit of its neighbourhood, one-sided at sharp creases (paper Algorithm 1, line 16,
 * "optionally apply smoothing or denoising").
 *
 * Per iteration, two stages, each a function of a point range [begin, end), with a
 * sequential O(n) step between them:
 *
 *  1. **Normals** (`ComputeNormals`): the PCA of {p} u N(p) at the current positions gives
 *     p's unoriented normal and its roughness sqrt(lambda_min). On the first iteration
 *     also the local spacing s(p) = r_k sqrt(pi / k), r_k the distance to the farthest of
 *     the k neighbours used (the side of the area per point of the neighbourhood disc).
 *  2. **Noise scale** (`EstimateNoise`): sigma = the median roughness over the cloud.
 *  3. **Fit** (`FitPoints`): {p} u N(p), scaled by 1/r_k, is fitted in the frame (t1, t2, n_p) at
 *     p by a weighted least-squares height field: the quadric h = a0 + a1 u + a2 v + a3 u^2 + a4
 *     uv + a5 v^2 (a jet of order 2) when it explains more than the plane h = a0 + a1 u + a2 v (F
 *     statistic of the three quadratic terms above 1), else the plane: the quadric's height at p
 *     has about 4 times the plane's variance, the plane's is biased inwards on curved parts.
 *     Weights are Gaussian in the distance to p, then one Tukey-biweight refit on the residuals
 *     (cut at 4.685 x their MAD scale), so a stray neighbour does not pull the fit. p moves by a0
 *     along n_p. **Creases**: a point is a crease candidate when the plain fit leaves residuals
 *     above 2 sigma and its neighbours' normals spread like two groups `CreaseAngle` apart. Its
 *     neighbours are then split in two groups (seeded by the two most different normals,
 *     reassigned three times to the nearer group plane); when both groups hold at least 4
 *     neighbours, their robust planes differ by at least `CreaseAngle` and leave under 0.7 x the
 *     plain fit's residual scale, only p's side (the group whose plane leaves p the smaller
 *     residual) is fitted, by a robust plane in that plane's frame, so a cube's edge is not
 *     rounded. Doubtful fits (a candidate not resolved as a crease, e.g. a corner, or a one-sided
 *     fit) that leave a residual scale above 1.5 sigma do not move p.
 *
 * Threading and determinism: stage 1 writes only the normals, roughness (and spacings) of
 * its range, the fit stage only the next positions and crease flags of its range, from the
 * current positions; the caller may run ranges in parallel in any order, and
 * `FinishIteration` (sequential, O(1)) swaps the buffers. The result is identical for any
 * thread count and batching.
 *
 * Complexity: O(n k) per stage and iteration (k <= 64); memory 12 doubles per point.
 */
#ifndef solt_Denoising_h
#define solt_Denoising_h

#include "LargeAllocator.h"
#include "Neighborhoods.h"

#include <cstdint>

namespace solt
{
struct Execution;

struct DenoisingOptions
{
  /// Largest total move of a point, in local spacings s(p); 0 moves nothing.
  double Strength = 1.0;
  /// Fit passes; each uses the previous pass's positions (the neighbourhoods stay).
  int Iterations = 2;
  /// Smallest angle between the two planes of a crease, in degrees.
  double CreaseAngle = 20.0;
};

class Denoising
{
public:
  static constexpr double MaximumStrength = 10.0;
  static constexpr int MaximumIterations = 10;

  /// xyz: 3n coordinates (kept alive and unchanged by the caller), nbrs: their
  /// neighbourhoods, excluded: null or n flags. Options are clamped to their ranges.
  Denoising(const double* xyz, Index n, const Neighborhoods& nbrs,
    const std::uint8_t* excluded, const DenoisingOptions& options);

  /// Stage 1 of the current iteration over points [begin, end).
  void ComputeNormals(Index begin, Index end);
  /// Between the stages (sequential, O(n)): the noise scale of the cloud, the median over
  /// the points of sqrt(lambda_min) of their PCA (the RMS distance to the PCA plane).
  void EstimateNoise();
  /// Stage 2 of the current iteration over points [begin, end).
  void FitPoints(Index begin, Index end);
  /// Ends the current iteration: its fitted positions become the current ones.
  void FinishIteration();

  /// All iterations with progress from p0 to p1 through execution.BatchedFor. Returns
  /// false when an abort was requested (the positions are then those of the last
  /// finished iteration).
  bool Run(const Execution& execution, double p0, double p1);

  Index GetNumberOfPoints() const { return this->N; }
  int GetNumberOfIterations() const { return this->Options.Iterations; }
  /// The current positions (3n): the denoised points after Run.
  const LargeVector<double>& GetPositions() const { return this->Current; }
  /// |current - input| of point p.
  double GetDisplacement(Index p) const;
  /// Per point: 1 when it was fitted one-sidedly at a crease in the last fit stage.
  const LargeVector<std::uint8_t>& GetCreaseFlags() const { return this->Crease; }
  /// Points fitted one-sidedly at a crease in the last fit stage.
  Index GetNumberOfCreasePoints() const;
  const DenoisingOptions& GetOptions() const { return this->Options; }
  /// The noise scale of the input points (EstimateNoise of the first iteration, data
  /// units; 0 before it): what a fit of the denoised points may leave as residual.
  double GetInputNoiseScale() const { return this->InputNoiseScale; }

private:
  const double* Input;
  Index N;
  const Neighborhoods& Nbrs;
  const std::uint8_t* Excluded;
  DenoisingOptions Options;
  int Iteration = 0;
  LargeVector<double> Current;
  LargeVector<double> Next;
  LargeVector<double> Normals; // 3n, unit or zero
  LargeVector<double> Spacing; // s(p) of the input positions
  LargeVector<std::uint8_t> Crease;
  LargeVector<double> Roughness; // sqrt(lambda_min) of p's PCA, -1 without a normal
  double NoiseScale = 0.0;
  double InputNoiseScale = 0.0;
};
} // namespace solt

#endif
