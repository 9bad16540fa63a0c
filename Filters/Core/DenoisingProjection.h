// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DenoisingProjection.h
 * @brief VTK-free projection of surface samples onto moving-least-squares quadrics of the
 * nearest denoised points: the last step of the denoising (paper Algorithm 1, line 16),
 * applied to the resampled points of a denoised SOLT.
 *
 * The samples of a resampler lie on the triangles of the denoised points, whose flat
 * facets between the points keep the points' residual noise. Each sample x is moved onto
 * a moving-least-squares quadric of its nearest points:
 *
 *  1. **Fit** (`Fit`): the K nearest points (K = `Neighbors`, default 128) among those
 *     within the radius that holds K points at the density of x's 16 nearest, relative to
 *     x and scaled by 1/r_K (r_K the distance to the farthest kept), weighted by the Gaussian
 *     w = exp(-`KernelFactor` d^2 / r_K^2) (default 3: the kernel's standard deviation is
 *     r_K / sqrt(6), about the radius of the 21 nearest points; the far points weigh
 *     exp(-3), so the kernel is smooth rather than truncated). The weighted PCA of the
 *     points gives the frame (t1, t2, n); the weighted least-squares quadric height field
 *     h = a0 + a1 u + a2 v + a3 u^2 + a4 uv + a5 v^2 (a jet of order 2) gives the move
 *     a0 n, its weighted RMS residual the fit's misfit. The fit is accepted when the misfit
 *     is at most `MisfitFactor` (default 0.7) x `NoiseScale` (the input cloud's noise
 *     scale, which a fit of the denoised points should not reach) and the move at most 3
 *     noise scales and r_K / 4. Else the points within r_K / sqrt(2) (about K / 2) are
 *     fitted with a kernel factor 2/3 as large, then those within r_K / 2; when none is
 *     accepted the sample stays. A quadric across a crease, a thin part or detail finer than the kernel leaves a large
 *     misfit: those samples get a narrower kernel or keep their place on the triangles, so
 *     creases are not rounded. Samples flagged fixed (feature samples placed on a crease)
 *     never move.
 *  2. **Apply** (`Apply`, sequential O(n)): the accepted moves are added to the samples.
 *
 * Threading and determinism: `Fit` writes only the moves and flags of its range from
 * the (unchanged) samples and points; ranges may run in parallel in any order. `Apply`
 * is sequential. The result is identical for any thread count and batching.
 *
 * Complexity: a 16-nearest and a radius query and one to three 6 x 6 solves per sample; memory 4
 * doubles per sample and the grid over the points (PointGrid.h, 36 bytes per point).
 */
#ifndef solt_DenoisingProjection_h
#define solt_DenoisingProjection_h

#include "LargeAllocator.h"
#include "PointGrid.h"

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace solt
{
struct Execution;

struct DenoisingProjectionOptions
{
  /// Nearest denoised points fitted per sample, 10..128.
  int Neighbors = 128;
  /// Gaussian weights exp(-KernelFactor d^2 / r_K^2), 0.5..20.
  double KernelFactor = 3.0;
  /// The input's noise scale (data units, Denoising::GetInputNoiseScale); 0: no move.
  double NoiseScale = 0.0;
  /// A fit is accepted when its RMS residual is at most MisfitFactor x NoiseScale, 0..10.
  double MisfitFactor = 0.7;
};

class DenoisingProjection
{
public:
  using Index = PointGrid::Index;

  /// points: 3n finite coordinates (the denoised points) that outlive this object.
  /// Options are clamped to their ranges.
  DenoisingProjection(const double* points, Index n, const DenoisingProjectionOptions& options);
  ~DenoisingProjection();

  /// Stage 1 over samples [begin, end) of samples (3 per sample, in the points' frame);
  /// fixed: null or one flag per sample (1: never moved). Call Reset(count) first.
  void Fit(const double* samples, const std::uint8_t* fixed, std::int64_t begin, std::int64_t end);
  /// Sizes the per-sample buffers for count samples.
  void Reset(std::int64_t count);
  /// Stage 2 (sequential): moves the samples whose fit was accepted. Returns how many.
  std::int64_t Apply(double* samples, std::int64_t count);

  /// Both stages with progress from p0 to p1 through execution.BatchedFor. Returns false
  /// when an abort was requested (the samples are then unchanged).
  bool Run(const Execution& execution, double* samples, const std::uint8_t* fixed,
    std::int64_t count, double p0, double p1);

  /// Samples moved by the last Apply.
  std::int64_t GetNumberOfMovedSamples() const { return this->Moved; }
  const DenoisingProjectionOptions& GetOptions() const { return this->Options; }

private:
  int Gather(const double* x, Index* ids, double* d2, double* r2,
    std::vector<std::pair<double, Index>>& scratch) const;

  const double* Points;
  Index N;
  DenoisingProjectionOptions Options;
  std::unique_ptr<PointGrid> Grid;
  LargeVector<double> Moves;   // 3 per sample
  LargeVector<double> Misfits; // per sample, -1 without an accepted fit
  std::int64_t Moved = 0;
};
} // namespace solt

#endif
