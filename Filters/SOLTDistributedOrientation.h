// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTDistributedOrientation.h
 * @brief (private) The orientation of vtkSOLTSurface's normals over the ranks of a
 * distributed run (docs/design/distributed.md).
 *
 * Each rank's part has its components of the fan graph oriented on their own; a
 * component is named (rank << 40 | its lowest point's index in the part) and votes,
 * through every ghost point of the first two rings it holds, on whether it agrees with
 * the owner's component of that point (the sum of n_ghost . n_owner). The votes,
 * gathered everywhere, join the components into the whole cloud's, each with a parity
 * to its lowest-named member; every joined component then gets the sign one process
 * gives it: the flux sum n_p . (x_p - c) h_p^2 over its owned points, c their centroid.
 */
#ifndef SOLTDistributedOrientation_h
#define SOLTDistributedOrientation_h

#include "Core/Communicator.h"
#include "Core/DistributedPoints.h"

#include <cstdint>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

class vtkPolyData;

/// part: the pipeline's output on the rank's part (points in the halo's order, Normals,
/// LocalLengthScale); components: per part point, its component (-1: none). Flips the
/// part's Normals in place. Collective; false when the transport failed.
bool SOLTOrientAcrossRanks(solt::Communicator& comm, const solt::HaloCloud& halo,
  const std::vector<std::int64_t>& components, vtkPolyData* part, const double* center);

/// The components joined by the votes (component a, component b, sum of the dots of
/// their normals at shared points): group[node] = (the lowest node of its joined
/// component, its parity to it), breadth first from the lowest node. The votes' order
/// does not matter.
void SOLTJoinComponents(const std::vector<std::tuple<std::int64_t, std::int64_t, double>>& votes,
  std::map<std::int64_t, std::pair<std::int64_t, int>>& group);

/// Every triangle of part wound counter-clockwise about the sum of its vertices' normals.
void SOLTWindLikeNormals(vtkPolyData* part);

#endif
