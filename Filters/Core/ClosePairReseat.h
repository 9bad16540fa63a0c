// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ClosePairReseat.h
 * @brief The count-preserving repair of the few sample pairs that a repulsion cannot
 * separate: one sample of each pair closer than a bound is moved into one of the largest
 * holes of the sample set. VTK-free.
 *
 * Where the surface is closer to itself than about one spacing (two sheets of a thin part,
 * a sharp fold, the two sides of a seam of duplicated vertices that a walk over the
 * triangles cannot cross), the repulsion of SpacingRefinement jams: a pair stays closer
 * than the rest, and the smallest pair distance, a minimum, is that pair's. FindReseats
 * lifts one sample of each such pair out of the jammed place and puts it where the
 * sample set has the most room:
 *  1. the suspects' nearest neighbours (exact, Euclidean); of each pair closer than
 *     `bound`, visited by increasing distance, the sample whose second-nearest
 *     neighbour is closer (the more crowded one) is taken out, unless one of the pair
 *     already is;
 *  2. around the remaining samples (all, or every k-th of more than 8192), the largest
 *     empty circumcircle of the sample and two angularly consecutive neighbours (within
 *     1.5 spacings, in its tangent plane) is a hole; the largest holes (at least 2048,
 *     64 per sample taken out) are walked onto the surface (SurfaceWalk, from the host's
 *     triangle) and scored by their exact distance to the nearest remaining sample;
 *  3. by decreasing score, holes farther from every accepted hole than their own score
 *     are accepted, one per sample taken out (fewer when the holes run out: those samples
 *     stay).
 * The caller moves the samples there and relaxes them (repair iterations); the hole a
 * sample lands in is smaller than a spacing, so it takes rounds (SpacingRefinement.h).
 * Cost: one PointGrid query per suspect and per host. Deterministic for any thread count
 * (ties broken by sample id).
 */
#ifndef solt_ClosePairReseat_h
#define solt_ClosePairReseat_h

#include "Execution.h"
#include "PointGrid.h"
#include "SpacingRefinement.h"

#include <cstdint>
#include <vector>

namespace solt
{
/// A sample to move: its id, its new position (on the surface) and triangle.
struct Reseat
{
  std::int64_t Sample;
  double Position[3];
  std::int64_t Triangle;
};

/// The moves described above for the n samples at `positions` (3n), with unit
/// `normals` (3n, their triangles') on `triangles` (n), on the surface `walk` walks.
/// `grid`: a PointGrid over `positions`. `suspects`: the samples whose nearest neighbour
/// may be closer than the bound (step 1 looks at those and their nearest neighbours
/// only; the caller knows the others are not). `spacing`: the hexagonal spacing of the
/// target density; `bound`: the pair distance below which one sample of the pair moves
/// (x spacing). Returns the moves by increasing sample id (empty when no suspect is
/// closer than bound x spacing to another sample, or no hole was found). *smallest: the
/// suspects' smallest nearest-neighbour distance (HUGE_VAL without suspects); *out: the
/// samples step 1 took out, increasing (the moves' samples are the first of them).
std::vector<Reseat> FindReseats(const double* positions, const float* normals,
  const std::int64_t* triangles, std::int64_t n, const PointGrid& grid,
  const std::vector<std::int64_t>& suspects, const SurfaceWalk& walk, double spacing,
  double bound, const Execution& execution, double* smallest, std::vector<std::int64_t>* out);
} // namespace solt

#endif
