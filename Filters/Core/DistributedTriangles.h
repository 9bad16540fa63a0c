// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DistributedTriangles.h
 * @brief A rank's triangles and, after them, the other ranks' triangles within a band of
 * them (ghost triangles), joined at bit-identical shared vertices. VTK-free.
 *
 * Every rank's soup must be in one frame (the whole surface's box centre), so that a
 * vertex two pieces share has the same coordinates on both and a ghost triangle joins
 * the own ones there. Ghost triangles are found by their centroids (a halo of radius
 * band + 2 x the largest centroid-vertex distance of all ranks' triangles): every other
 * rank's triangle with a point within `band` of an own triangle is among them.
 *
 * Uses: the distributed refinement and relaxation (a sample pushed across a border walks
 * onto the neighbour's triangles; HandOver then gives it to that triangle's owner), and
 * the distributed feature stages (complete fans for the feature scores of the own
 * points; the feature distance field within its cap of them).
 *
 * Every function taking a Communicator is collective and returns false when the
 * transport failed.
 */
#ifndef solt_DistributedTriangles_h
#define solt_DistributedTriangles_h

#include "Communicator.h"
#include "DistributedSampling.h"
#include "TriangleSoup.h"

#include <cstdint>
#include <vector>

namespace solt
{
class BorderTriangles
{
public:
  /// soup: this rank's triangles (the frame shared by all ranks). attributes on: the
  /// ghost triangles keep their owners' weights and multiplicities (off: weight 0,
  /// multiplicity 255, the walking soup of the refinement). Collective.
  bool Build(Communicator& comm, const TriangleSoup& soup, double band, bool attributes = false);

  /// Own triangles first ([0, GetNumberOfOwned())), own points first (the input soup's
  /// ids), then the ghosts'.
  const TriangleSoup& GetSoup() const { return this->Soup; }
  std::int64_t GetNumberOfOwned() const { return this->Own; }
  /// Ghost triangle g (soup triangle GetNumberOfOwned() + g): its owner and its id there.
  int GetGhostOwner(std::int64_t g) const { return this->GhostOwner[g]; }
  std::int64_t GetGhostLocal(std::int64_t g) const { return this->GhostLocal[g]; }

  /// Samples on a ghost triangle go to its owner, which appends them (in rank order) on
  /// its own triangle. Collective.
  bool HandOver(Communicator& comm, SampleSet& samples) const;

private:
  void Join(const SampleHalo& halo, const std::vector<double>& corners,
    const std::vector<std::int64_t>& local, const std::vector<double>& attributes);

  TriangleSoup Soup;
  std::int64_t Own = 0;
  std::vector<std::int32_t> GhostOwner;
  std::vector<std::int64_t> GhostLocal;
};

/// The largest centroid-vertex distance of all ranks' triangles (0 for none). Collective.
bool GlobalTriangleReach(Communicator& comm, const TriangleSoup& soup, double* reach);
} // namespace solt

#endif
