// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SpacingRefinement.h
 * @brief The refinement that ends the blue-noise count mode: a few iterations of
 * soft-disc repulsion with momentum, walked along the surface, then a repair of the
 * closest pairs. VTK-free.
 *
 * With s the hexagonal spacing of the target density, sqrt(2 A / (sqrt 3 N)):
 *  1. The neighbours of every sample within 1.6 s are listed (at most 24, nearest
 *     first), and a unit normal is kept per sample (its triangle's). Before each later
 *     iteration, the samples that moved at least 0.34 s since the lists (one of any
 *     unlisted pair that came within 0.92 s must have) are checked against the others;
 *     the lists are built again when such a pair exists, so no contact goes unseen.
 *  2. Repulsion iterations (Jacobi style: an iteration reads the previous positions
 *     only): sample i moves within its tangent plane (normal n_i) by
 *       m_i = 0.5 sqrt(2 / k_i) sum_j (sqrt(r^2 - h_ij^2) - t_ij) v_ij + 0.4 (x_i - x_i^prev)
 *     over the k_i neighbours closer than r = 0.92 s, where x_i - x_j has the normal part
 *     h_ij and the tangential part t_ij v_ij (v_ij a unit vector): the tangential move
 *     that brings the pair to distance r, which is r - d_ij along the pair on a flat
 *     surface and the sideways move a thin part needs; the last term is the momentum of
 *     the sample's last move. The move is capped at s / 4.
 *  3. Repair iterations (the second half, iterations / 2): the same with r = 0.88 s and a
 *     cap of s / 10, which moves only the samples of the pairs closer than that: the
 *     smallest pair distance is a minimum, one bad pair sets it.
 *  4. Close-pair repair (RefineSpacing with repairClosePairs, ClosePairReseat.h; the
 *     resampler turns it off when RelaxationIterations > 0): when a pair is still
 *     closer than 0.80 s (where the surface comes within a spacing of itself: thin
 *     plates, folds, seams of duplicated vertices the walk cannot cross), one sample of
 *     each such pair moves into one of the largest holes and the samples within 4 s of
 *     the moves get 16 repair iterations (the others stay); up to 8 rounds, the samples
 *     end as in the round with the largest smallest distance. Without such a pair, this
 *     is one scan of the lists and changes nothing.
 *  After every iteration each sample is projected back onto the surface by a local walk
 *  (SurfaceWalk): it stays on its triangle while its projection falls inside it, else it
 *  moves to the closest of the triangles that share a vertex with its triangle, until
 *  none is closer (at most 8 moves). Moving only between triangles that share a vertex,
 *  a sample does not jump to another sheet of the surface (the other side of a thin
 *  part) as a global closest-point query can, which would create a close pair. The
 *  samples keep their count; their triangles and barycentric weights are updated.
 *
 * Deterministic for any thread count: every step of an iteration reads only what the
 * previous one wrote, and the walk breaks ties by the smaller triangle id. Cost: about 8
 * neighbour distances and one walk step per sample and iteration, no global search.
 *
 * Design notes and measurements: docs/design/resampling.md ("Spacing refinement").
 */
#ifndef solt_SpacingRefinement_h
#define solt_SpacingRefinement_h

#include "Execution.h"
#include "LargeAllocator.h"
#include "TriangleSoup.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace solt
{
/// Local closest-point projection on a TriangleSoup, by walking over the triangles that
/// share a vertex (the soup's vertex -> triangle incidence, built once).
class SurfaceWalk
{
public:
  explicit SurfaceWalk(const TriangleSoup& soup);

  /// The closest point q of x on the surface near triangle *triangle (a valid id), which
  /// is updated; returns the squared distance. At most `maxSteps` moves to another
  /// triangle.
  double Project(const double* x, std::int64_t* triangle, double* q, int maxSteps = 8) const;
  /// Project, given a copy of the vertices of *triangle (9 doubles: a, b, c): the same
  /// answer, without reading the soup when x projects inside that triangle.
  double ProjectFrom(const double* x, const double* corners, std::int64_t* triangle, double* q,
    int maxSteps = 8) const;

private:
  const TriangleSoup& Soup;
  /// Per point + 1: offsets into Incident, 32-bit below 2^32 corners, else 64-bit (one of
  /// the two is filled).
  LargeVector<std::uint32_t> Start32;
  LargeVector<std::int64_t> Start64;
  /// Triangles of each point, ascending: 32-bit ids below 2^32 triangles (12 bytes per
  /// triangle less, the refinement's largest buffer), else 64-bit ones.
  LargeVector<std::uint32_t> Incident32;
  LargeVector<std::int64_t> Incident64;
  std::int64_t StartOf(std::int64_t p) const
  {
    return this->Start64.empty() ? static_cast<std::int64_t>(this->Start32[p]) : this->Start64[p];
  }
  std::int64_t IncidentTriangle(std::int64_t s) const
  {
    return this->Incident64.empty() ? static_cast<std::int64_t>(this->Incident32[s])
                                    : this->Incident64[s];
  }
};

/// `samples` followed by `ghosts` (3 doubles each, in the soup's frame; triangle 0,
/// weights 0): the set in which a rank of a distributed run moves its own samples among
/// the other ranks' (RefineSpacingWithGhosts, RelaxSamplesWithGhosts).
SampleSet AppendGhosts(const SampleSet& samples, const LargeVector<double>& ghosts);

/// Refines `samples` (on `soup`, hexagonal spacing of their count on `area`) by
/// `iterations` iterations as described above, progress from p0 to p1. *smallest (when
/// given): the exact smallest distance between two refined samples (from the neighbour
/// lists, and a search for the samples that moved far enough to meet unlisted ones).
/// Returns false when an abort was requested (the samples are then to be discarded).
/// repairClosePairs: run step 4 (off when a relaxation moves every sample afterwards).
bool RefineSpacing(const TriangleSoup& soup, double area, int iterations,
  const Execution& execution, SampleSet& samples, double p0, double p1,
  double* smallest = nullptr, bool repairClosePairs = true);
/// The refinement of one rank's `samples` among `ghosts` (the positions, 3 each in the
/// soup's frame, of the other ranks' samples within 1.6 spacing of them), with the
/// spacing of the whole surface's target given: the same iterations, the owned samples
/// move and are walked on `soup` (this rank's triangles), and after every iteration
/// refresh(positions) (owned first, then the ghosts, 3 doubles each) must overwrite the
/// ghosts' positions with their owners' new ones; it is called on every iteration and
/// returns false when the transport failed. Returns false on that or on an abort.
bool RefineSpacingWithGhosts(const TriangleSoup& soup, double spacing, int iterations,
  const Execution& execution, SampleSet& samples, const LargeVector<double>& ghosts,
  const std::function<bool(double*)>& refresh, double p0, double p1);
} // namespace solt

#endif
