// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file WindingNumberVolume.h
 * @brief Enclosed volume of a closed mesh (divergence theorem) or of a triangle soup
 * (generalized winding number on a grid), VTK-free: the volume preservation metric.
 *
 * Closed, consistently oriented meshes (every undirected edge used by exactly two
 * triangles, once in each direction): the signed volume sum_t (a . (b x c)) / 6 is exact.
 * Consistently oriented meshes with small holes (scans: the dragon's 407 holes, the
 * bunny's base): the same sum over the mesh closed up, each boundary component closed by
 * a fan from its centroid (ClosedVolume.h), when the fans add at most
 * MaximumClosingAreaPercent of the mesh's area. This is exact for the closed-up surface
 * and costs O(t log t) for the edge check; the winding number's grid below quantises the
 * volume to cells.
 *
 * Everything else, in particular the SOLT's overlapping fans: the generalized winding
 * number (Jacobson, Kavan and Sorkine-Hornung 2013)
 *     w(x) = sum_t weight_t * Omega_t(x) / (4 pi),
 * Omega_t the signed solid angle of triangle t seen from x (Van Oosterom and Strackee's
 * closed form), is evaluated at the centres of a regular grid (`resolution` cells along the
 * longest side of the bounding box, one padding cell around) and the volume is the number
 * of cells with |w| >= 1/2 times the cell volume. For SOLT soups the weights are
 * Multiplicity / 3: a triangle that all three of its vertices' fans proposed counts once,
 * disagreeing overlaps count a third each, so the fans add up to about one layer of
 * surface, the same weighting the resampler uses for area. w is robust to small holes and
 * overlaps (it is harmonic away from the surface and jumps by one across it), so it is the
 * field that survives SOLT's non-manifold output; |w| is used because the sign only
 * reflects the global orientation.
 *
 * Far triangles are grouped: a binary tree over triangle centroids (median splits, leaves
 * of 8) stores per node the weighted area vector sum w_t A_t n_t at the area-weighted
 * centroid c, and the radius r of its vertices around c. A node seen from farther than
 * 2 r contributes its dipole term (sum w A n) . (c - x) / (4 pi |c - x|^3) (Barill et al.
 * 2018, first order: about 2% error in w, harmless for the 1/2 threshold); nearer nodes
 * are opened; leaves are exact. The tree is built over the triangles sorted by the Morton
 * code of their centroids, each node split at the highest bit its codes differ in (a
 * radix tree: no per-level median search), its sums taken from its children and its
 * radius the smaller of two bounds (its box's farthest corner from c, and the children's
 * radii plus their centres' distance to c; exact at the leaves). Cost O(t log t) for the
 * sort, O(t) for the tree, about O(cells log t) for the evaluation, which EvaluateAll
 * cuts to the cells near the surface plus a coarse lattice.
 *
 * SOLT soups closed up (ClosedUpSoupVolume, ReconstructionVolume): where the fans agree
 * their weights add up to one layer and the chain sum_t weight_t t has no boundary; where
 * they disagree (two diagonals of a quad) and at holes its boundary is closed by fans, and
 * sum_t weight_t (a . (b x c)) / 6 is the integral of the closed-up soup's winding number.
 *
 * `Ambiguity` reports the share of the inside volume made of cells with 1/4 < |w| < 3/4:
 * a few percent for a closed surface at this resolution (cells cut by the surface), large
 * when the surface has big holes or is not closed at all, where the volume means little.
 *
 * Cells are independent slots (Evaluate over ranges from any thread); Finish sums in order.
 */
#ifndef solt_WindingNumberVolume_h
#define solt_WindingNumberVolume_h

#include "ClosedVolume.h"
#include "Execution.h"
#include "LargeAllocator.h"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace solt
{
class WindingNumberVolume
{
public:
  /// points: 3n doubles; triangles: 3t vertex ids; weights: t values or null (all 1).
  /// All must outlive this object. resolution: cells along the longest bounding-box side.
  /// execution (optional): its For computes the triangles' Morton codes and builds the
  /// subtrees below the top four levels in parallel (the same tree as without it).
  WindingNumberVolume(const double* points, const std::int32_t* triangles, const double* weights,
    std::int64_t nTriangles, int resolution, const Execution* execution = nullptr);

  std::int64_t GetNumberOfCells() const { return this->NCells; }
  /// The winding number at the cell centres of [begin, end).
  void Evaluate(std::int64_t begin, std::int64_t end);
  /// Every cell's winding number, coarse to fine: w at the corners of blocks of 4^3
  /// cells; a block no triangle's box comes within a cell of, whose 8 corners all fall in
  /// one class (|w| < 0.15, w > 0.85 or w < -0.85), takes their mean in every cell (w is
  /// harmonic there, so it stays on that side of Finish's bounds 1/4, 1/2 and 3/4);
  /// every other cell is evaluated. Batches
  /// through execution.BatchedFor with progress from p0 to p1; false when aborted.
  bool EvaluateAll(const Execution& execution, double p0, double p1);
  /// Cells evaluated one by one by the last EvaluateAll (the rest were filled).
  std::int64_t GetNumberOfEvaluatedCells() const { return this->EvaluatedCells; }
  /// The generalized winding number at x (thread safe).
  double WindingNumber(const double x[3]) const;

  struct Estimate
  {
    double Volume = 0.0;
    double Ambiguity = 0.0; // percent of the inside volume with 1/4 < |w| < 3/4
    double CellVolume = 0.0;
  };
  Estimate Finish() const;

private:
  struct Node
  {
    double Center[3];
    double Dipole[3];
    double Radius;
    double Area; // sum of the triangles' areas (the centre's weights)
    std::int64_t Begin, End; // range in Order
    std::int32_t Left, Right; // children, -1 at a leaf
  };
  struct Forest
  {
    std::vector<Node> Nodes;
    std::vector<double> Boxes; // 6 per node: the box of its vertices
  };
  /// Builds the subtree of Order[begin, end) (sorted by Morton code) in preorder into f
  /// from slot f.Nodes.size(); returns its slot. With built, the subtrees `depth` levels
  /// down (or leaves above) are taken from it in preorder (*next counts them).
  std::int32_t Build(std::int64_t begin, std::int64_t end, const std::vector<std::uint64_t>& codes,
    Forest& f, int depth, std::vector<Forest>* built, std::size_t* next);
  double Exact(std::int64_t t, const double x[3]) const;
  /// Per block of kBlock^3 cells (bx by bz of them, x fastest): 1 when a triangle's box,
  /// grown by one cell, meets it (all 1 past a work budget: soups of huge triangles).
  std::vector<std::uint8_t> NearBlocks(std::int64_t bx, std::int64_t by, std::int64_t bz) const;

  const double* Points;
  const std::int32_t* Triangles;
  const double* Weights;
  std::int64_t NTriangles;
  std::vector<std::int64_t> Order;
  std::vector<Node> Nodes;
  std::array<std::int64_t, 3> Dims{ { 0, 0, 0 } };
  double Origin[3] = { 0, 0, 0 };
  double Spacing = 0.0;
  std::int64_t NCells = 0;
  std::int64_t EvaluatedCells = 0;
  LargeVector<float> W;
};

/// One volume of the volume preservation metric.
struct VolumeEstimate
{
  double Volume = 0.0;
  double Ambiguity = 0.0; ///< percent, as WindingNumberVolume::Estimate
  bool Exact = false;     ///< by the divergence theorem (a closed, oriented mesh)
  bool Valid = false;     ///< false: not computed, nothing to enclose, or aborted
  bool OnGrid = false;    ///< read off the winding-number grid (SoupVolume)
};

/// The winding-number volume of a soup (arguments as WindingNumberVolume's), its cells
/// evaluated by execution.BatchedFor with progress from p0 to p1. Invalid without
/// triangles, for a degenerate bounding box, or when an abort was requested.
VolumeEstimate SoupVolume(const double* points, const std::int32_t* triangles,
  const double* weights, std::int64_t nTriangles, int resolution, const Execution& execution,
  double p0, double p1);

/// The volume a surface encloses, with no progress reported unless it is a soup: exact
/// (SignedMeshVolume) when it is closed and consistently oriented; the closed-up volume
/// (ClosedUpMeshVolume, Exact false, Ambiguity the closing fans' share of the area in
/// percent) when it is consistently oriented, unweighted (weights null or all 1) and the
/// fans add at most MaximumClosingAreaPercent; else its SoupVolume.
VolumeEstimate SurfaceVolume(const double* points,
  const std::int32_t* triangles, const double* weights, std::int64_t nTriangles, int resolution,
  const Execution& execution, double p0, double p1);

/// The volume of a reconstruction (a SOLT soup, weighted by Multiplicity / 3): the
/// integral of its winding number once closed up (ClosedUpSoupVolume; Exact false,
/// Ambiguity the closing fans' share of the weighted area in percent) when the closing
/// adds at most MaximumClosingAreaPercent, with no progress reported; else its SoupVolume.
/// Nested components count as often as they are nested (the integral of w, where the grid
/// counts |w| >= 1/2 once). closeUp false: always its SoupVolume (to compare like with
/// like against a volume that had to come from the grid, whose cells cut by the surface
/// bias it by about 0.1%).
VolumeEstimate ReconstructionVolume(const double* points, const std::int32_t* triangles,
  const double* weights, std::int64_t nTriangles, int resolution, const Execution& execution,
  double p0, double p1, bool closeUp = true);

/// A result's volume against its reference's; NaN where an estimate is invalid.
struct VolumePreservation
{
  double ReferenceVolume = 0.0;
  double ResultVolume = 0.0;
  double Error = 0.0;          ///< 100 |result - reference| / reference; NaN unless reference > 0
  double Ambiguity = 0.0;      ///< the larger of the two ambiguities
  double ReferenceExact = 0.0; ///< 1 when the reference's volume is exact, else 0
};
VolumePreservation CompareVolumes(
  const VolumeEstimate& reference, const VolumeEstimate& result);
} // namespace solt

#endif
