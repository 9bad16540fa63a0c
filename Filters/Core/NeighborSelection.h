// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NeighborSelection.h
 * @brief Which of a point's nearest points enter its fan (LocalTriangulation steps 1b and
 * 4b): sheet separation and sector completion, VTK-free.
 *
 * **Sheet separation** (`SeparateSheets`). On a thin wall or sheet the unoriented normals
 * of its two sides are antiparallel, so the tangent similarity filter keeps the far side
 * and a fan would bridge through the wall. With p's unit normal n, every neighbour q has
 * a signed offset t_q = n . (q - p) (p itself has t = 0). The offsets, sorted, are split
 * at their widest gap g into two clusters: p's side and the other side. The split is
 * clear when all of:
 *  - p's side has at least `MinOwnSheetPoints` (3, p included) points and the other side
 *    at least `MinOtherSheetPoints` (1); with fewer than `FewOtherSheetPoints` (3), each
 *    of them lies beneath p: its in-plane distance is at most `SheetBeneathRatio` (0.6)
 *    x its offset (a far wall seen through the top of p's neighbourhood, not the first
 *    points of a face beyond a crease);
 *  - g >= `SheetGapFactor` (0.5) x s, where s = sqrt(pi r^2 / m) is the in-plane spacing
 *    of p's side (m points including p, r the largest distance from p of their
 *    projections to p's tangent plane);
 *  - g >= `SheetGapContrast` (3) x the widest gap inside either cluster (a curved, noisy
 *    or creased single sheet spreads its offsets without one outstanding gap).
 * A plane fitted to both sides is tilted (the far side is not centred under p), which
 * blurs the gap; so when a split is not clear, the plane is refitted to the tentative
 * p's side and the split retried, `SheetIterations` (3) times at most, first from p's
 * PCA plane, then from the planes of p and its `SheetNearestFit` (6), then 3, nearest
 * neighbours (near a sheet's edge the far side can tilt even the 6 nearest). After a
 * clear split the normal is that of p's side. A clear split is still rejected as a sharp
 * crease (whose points must keep their planes) when none of the other side passes the
 * tangent similarity filter (across a wall the normals are antiparallel and let the far
 * side in), or when 3 or more other-side points project along one line (the smaller
 * in-plane eigenvalue below `SheetRowRatio`, 5%, of the larger: the first row of the
 * other face, where a wall's far side spreads under p). The relation is made symmetric
 * in the fans: q also leaves p's fan when p lies across q's own split (`IsAcrossSheet`).
 * Only neighbourhoods that are not flat are examined: the smallest PCA eigenvalue is at
 * least `SheetSpreadGate` (3%) of the trace (two sheets 0.5 spacing apart give about 5%;
 * a clean smooth surface far less).
 * Measured figures (down to which thickness it works) are in docs/design/solt-surface.md.
 *
 * **Sector completion** (`CompleteSectors`). Where the density changes quickly a point's
 * k nearest can all lie on the dense side: its fan has a wedge wider than the maximum
 * wedge angle that stays open, and the triangles towards the sparse side are proposed by
 * nobody (a hole). Given a wider candidate list sorted by distance, the first ones (the
 * original neighbourhood) are kept, and for each of `NumberOfSectors` (8) equal angular
 * sectors of p's tangent plane that none of them falls in, the nearest candidate of that
 * sector within `reach` is added. With every sector occupied no wedge is wider than two
 * sectors (pi/2), below the maximum wedge angle.
 *
 * Both are functions of p's data only (deterministic, thread safe). At most 64 ids
 * (`LocalTriangulation::MaxNeighbors`), one bit each in the masks.
 */
#ifndef solt_NeighborSelection_h
#define solt_NeighborSelection_h

#include "Neighborhoods.h"

#include <cstdint>

namespace solt
{
constexpr int MinOwnSheetPoints = 3;
constexpr int MinOtherSheetPoints = 1;
constexpr int FewOtherSheetPoints = 3;
constexpr double SheetBeneathRatio = 0.6;
constexpr double SheetGapFactor = 0.5;
constexpr double SheetGapContrast = 3.0;
constexpr double SheetSpreadGate = 0.03;
constexpr int SheetIterations = 3;
constexpr int SheetNearestFit = 6;
constexpr double SheetRowRatio = 0.05;
constexpr int NumberOfSectors = 8;

/// PCA normal (unit, into normal) of x0 and the points ids[i], i < count, whose bit in
/// `skip` is clear (bits for i < 64); false when they have no plane (fewer than 2 distinct
/// points, or collinear: the two largest eigenvalues differ by more than 1e6). *spread,
/// when given, gets the smallest eigenvalue over the trace (0 for points on a plane).
bool FitPlaneNormal(const double* points, const double* x0, const Index* ids,
  std::int64_t count, std::uint64_t skip, double* normal, double* spread);

/// Sheet separation: bit i set when ids[i] (i < count <= 64) lies on the other side of a
/// thin sheet from p (position xp, unit normal np, PCA spread `spread`); 0 when the
/// offsets show no clear split or it looks like a crease (`similar`, bit i: ids[i] passes
/// the tangent similarity filter). After a split, np is refitted to p's side and *cut is the
/// offset along it midway between the two sides (0: no split), so that a point x is on
/// the other side when t = np . (x - xp) is beyond the cut (IsAcrossSheet).
std::uint64_t SeparateSheets(const double* points, const double* xp, double* np,
  const Index* ids, int count, double spread, std::uint64_t similar, double* cut);

/// Whether offset t (along the normal the cut was computed for) is beyond the cut.
inline bool IsAcrossSheet(double t, double cut)
{
  return cut > 0.0 ? t > cut : (cut < 0.0 && t < cut);
}

/// Sector completion: returns the bit mask of the chosen ids[i] (i < count <= 64): every
/// eligible one among the first `keep`, plus, per sector that none of those falls in, the
/// nearest eligible candidate of that sector (ids are sorted by increasing distance)
/// closer than `reach` to p. `eligible`: bit i set when ids[i] may enter the fan.
std::uint64_t CompleteSectors(const double* points, const double* xp, const double* np,
  const Index* ids, int count, int keep, std::uint64_t eligible, double reach);
} // namespace solt

#endif
