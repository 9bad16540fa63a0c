// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SurfaceRelaxation.h
 * @brief Repulsion relaxation of samples on a triangle surface, VTK-free.
 *
 * One iteration resolves overlaps of soft discs (position-based, Jacobi style): with s
 * the hexagonal spacing of the target density, sqrt(2 A / (sqrt 3 N)), and r = 0.95 s,
 * every sample moves by
 *   0.3 * sum_j max(0, r - d_ij) u_ij      (u_ij: unit vector from x_j to x_i),
 * capped at s / 2, then is projected back to the closest point of the surface
 * (TriangleGrid), so every iteration keeps the samples on the surface. Only pairs closer
 * than r push, so a jammed, near-hexagonal arrangement is a fixed point; r slightly
 * below s leaves room for the defects a curved surface needs. An iteration reads the
 * previous positions only: deterministic for any thread count.
 *
 * Design notes and measurements: docs/design/resampling.md ("Relaxation").
 */
#ifndef solt_SurfaceRelaxation_h
#define solt_SurfaceRelaxation_h

#include "LargeAllocator.h"
#include "PointGrid.h"
#include "TriangleGrid.h"
#include "Execution.h"
#include "TriangleSoup.h"

#include <cstdint>
#include <functional>
#include <memory>

namespace solt
{
class SurfaceRelaxation
{
public:
  using Index = std::int32_t;

  /// samples: 3n positions, updated in place; triangle: n source-triangle ids, updated.
  /// Move(begin, end) moves samples of [0, moved) only (default: all n); the others (the
  /// ghost copies of another rank's samples) push but stay where they are.
  SurfaceRelaxation(double* samples, std::int64_t* triangle, Index n, const TriangleGrid& surface,
    double spacing);
  ~SurfaceRelaxation();

  /// Only samples [0, moved) move (the default: all); see the constructor.
  void SetNumberOfMovedSamples(Index moved);

  /// One iteration: BeginIteration (sequential), Move over all samples, EndIteration.
  void BeginIteration();
  void Move(Index begin, Index end);
  void EndIteration();

private:
  double* Samples;
  std::int64_t* Triangle;
  Index N;
  const TriangleGrid& Surface;
  double Spacing;
  Index Moved = N;
  LargeVector<double> Previous;
  std::unique_ptr<PointGrid> Grid;
};

/// The relaxation step of the resampler: `iterations` iterations of SurfaceRelaxation on
/// `samples` (on `soup`, hexagonal spacing of their count on `area`), then their
/// barycentric weights recomputed on their (new) triangles. Progress from p0 to p1.
/// Returns false when an abort was requested (the samples are then to be discarded).
bool RelaxSamples(const TriangleSoup& soup, double area, int iterations,
  const Execution& execution, SampleSet& samples, double p0 = 0.6, double p1 = 0.9);

/// RelaxSamples on one rank's samples among the ghost copies of the other ranks' samples
/// near them (3 doubles each, in the soup's frame; the rank of a distributed run): the
/// owned samples move, on this rank's triangles; after every iteration
/// refresh(positions) (owned first, then the ghosts) must overwrite the ghosts' positions
/// with their owners' new ones (collective: called on every iteration; false when the
/// transport failed). `spacing` is the whole output's hexagonal spacing. Returns false on a
/// failed refresh.
bool RelaxSamplesWithGhosts(const TriangleSoup& soup, double spacing, int iterations,
  const Execution& execution, SampleSet& samples, const LargeVector<double>& ghosts,
  const std::function<bool(double*)>& refresh, double p0, double p1);

/// Barycentric weights w of q (on or near triangle a, b, c) by projection, clamped to
/// the triangle; (1, 0, 0) for a degenerate triangle.
void ProjectedBarycentric(const double* q, const double* a, const double* b, const double* c,
  double* w);
} // namespace solt

#endif
