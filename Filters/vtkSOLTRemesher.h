// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSOLTRemesher
 * @brief   Meshes a resampled point cloud: a manifold, consistently oriented triangle
 * mesh on exactly its points.
 *
 * vtkSOLTRemesher turns a point cloud, typically the blue-noise output of
 * vtkBlueNoiseResampler, into a triangle mesh whose vertices are the input points: the
 * Series of Local Triangulations of the cloud (`NumberOfNeighbors` nearest points, default
 * 16, range 3..64) proposes every fan triangle but those longer than `TriangleGuard`
 * (default 2) times the local spacing of their vertices; triangles that at least
 * `MinimumMultiplicity` fans agree on (default 2, range 1..3) are kept greedily (largest
 * minimum angle first) under the rule that no directed edge is used twice and that no
 * triangle faces away from a vertex's normal by more than 120 degrees (it would glue the
 * two sides of a wall thinner than the spacing), then triangles below the consensus close
 * gaps when at least `GapEdges` (default 2, range 1..3) of their edges border the mesh; a
 * vertex whose umbrella splits into several fans keeps its largest; fragments (pieces of
 * at most 10 triangles, under 1% of the mesh) are removed; boundary loops of at most
 * `MaximumHoleEdges` edges (default 12, range 0..1000, 0: no hole filling) are filled by
 * ear cutting unless they bound the surface from outside (a flat disc keeps its rim) or
 * enclose an empty disc: a loop whose centroid is farther than `HoleEmptyRadius` (default
 * 1, range 0..1000, 0: off) spacings from every point is a true hole of the sampled
 * surface, since blue noise leaves no gap that wide; with
 * `InsertUnusedPoints` (default on) each point still in no triangle is inserted into the
 * nearest triangle or joined to the nearest boundary edge; closed components are oriented
 * outward (positive signed volume), open ones like the input `Normals` when present. The
 * normals are optional (without them the fans' oriented PCA normals are used); a
 * resampled mesh's own normals, when consistent, keep thin walls and knife edges apart
 * better. Filters/Core/Remesher.h states the rules; docs/remesh.md the method, its
 * guarantees (spacing versus the local feature size) and measured figures.
 *
 * Guarantees, whatever the input: the output is edge- and vertex-manifold and every edge
 * with two triangles is used once in each direction (consistent orientation). A final
 * check repairs any vertex with two fans by removing triangles; that never happens by
 * construction, and a warning gives the count if it does.
 *
 * Output: the input points (same ids, point data passed through); triangles; cell arrays
 * `MinimumAngle` (degrees) and `Area` (float); field data (one-tuple vtkIdTypeArray
 * unless stated): `NonManifoldEdges`, `NonManifoldVertices` (both 0),
 * `NonManifoldRepairs` (triangles the vertex repair removed), `HolesFilled`,
 * `BoundaryLoops`, `Components`, `UnusedPoints`, `InsertedPoints`, and `Genus` (a
 * vtkDoubleArray: (2C - B - chi) / 2 by Euler's formula, half-integers possible on open
 * surfaces). The same counters are available from the getters after a run. Input cells
 * are ignored.
 *
 * Bad input never crashes: an empty input, fewer than 3 valid points, collinear or
 * coincident clouds give a warning and an output without triangles; NaN/Inf points are
 * skipped (counted in a warning) and stay unused; duplicates stay unused (counted). A
 * warning also reports unused points and, for a closed-looking cloud, leftover boundary
 * loops.
 *
 * Progress is reported during the neighbour search and the fans (batches), and after each
 * later step; an abort takes effect after the current batch and leaves no triangles.
 *
 * @warning The neighbour search and the fans are threaded with vtkSMPTools; the
 * selection, repair, hole filling and orientation are sequential. The output does not
 * depend on the thread count nor on the order of the input points (they are processed
 * in a spatial order that depends only on their coordinates).
 *
 * @sa vtkSOLTSurface vtkBlueNoiseResampler vtkResamplingMetrics
 */
#ifndef vtkSOLTRemesher_h
#define vtkSOLTRemesher_h

#include "SOLTFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

struct SOLTFinitePoints;
namespace solt
{
struct RemeshResult;
}

class vtkFieldData;

class SOLTFILTERS_EXPORT vtkSOLTRemesher : public vtkPolyDataAlgorithm
{
public:
  static vtkSOLTRemesher* New();
  vtkTypeMacro(vtkSOLTRemesher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Neighbours of each fan (default 16).
  vtkSetClampMacro(NumberOfNeighbors, int, 3, 64);
  vtkGetMacro(NumberOfNeighbors, int);
  ///@}

  ///@{
  /// Fans that must propose a triangle for it to be kept without closing a gap (default 2).
  vtkSetClampMacro(MinimumMultiplicity, int, 1, 3);
  vtkGetMacro(MinimumMultiplicity, int);
  ///@}

  ///@{
  /// Triangle guard (default 2, range 0..100, 0: off): a fan triangle whose longest edge
  /// exceeds this many guard lengths (median distance from a vertex to its fan ring) of
  /// its vertices is no candidate, so fans do not bridge holes of the sampled surface.
  vtkSetClampMacro(TriangleGuard, double, 0.0, 100.0);
  vtkGetMacro(TriangleGuard, double);
  ///@}

  ///@{
  /// Edges of a triangle below the consensus that must border the mesh for it to be
  /// kept as a gap filler (default 2).
  vtkSetClampMacro(GapEdges, int, 1, 3);
  vtkGetMacro(GapEdges, int);
  ///@}

  ///@{
  /// Longest boundary loop (in edges) that is filled as a hole (default 12; 0: none).
  vtkSetClampMacro(MaximumHoleEdges, int, 0, 1000);
  vtkGetMacro(MaximumHoleEdges, int);
  ///@}

  ///@{
  /// A boundary loop whose centroid lies farther than this many spacings (its vertices'
  /// mean nearest-neighbour distance) from every point is a true hole and stays open
  /// (default 1; 0: every loop up to MaximumHoleEdges is filled, as a repair wants).
  vtkSetClampMacro(HoleEmptyRadius, double, 0.0, 1000.0);
  vtkGetMacro(HoleEmptyRadius, double);
  ///@}

  ///@{
  /// Insert the points left in no triangle into the mesh (default on).
  vtkSetMacro(InsertUnusedPoints, bool);
  vtkGetMacro(InsertUnusedPoints, bool);
  vtkBooleanMacro(InsertUnusedPoints, bool);
  ///@}

  ///@{
  /// Results of the last run (also in the output's field data).
  vtkGetMacro(NumberOfNonManifoldEdges, vtkIdType);
  vtkGetMacro(NumberOfNonManifoldVertices, vtkIdType);
  vtkGetMacro(NumberOfRepairedTriangles, vtkIdType);
  vtkGetMacro(NumberOfHolesFilled, vtkIdType);
  vtkGetMacro(NumberOfBoundaryLoops, vtkIdType);
  vtkGetMacro(NumberOfComponents, vtkIdType);
  vtkGetMacro(NumberOfUnusedPoints, vtkIdType);
  vtkGetMacro(NumberOfInsertedPoints, vtkIdType);
  vtkGetMacro(Genus, double);
  ///@}

  /**
   * The topology counters of any mesh (its polygons, fan-triangulated; other cells and
   * ids outside the points are ignored), added to `counts` as one-tuple arrays named like
   * the output's field data: `NonManifoldEdges` (edges with more than two triangles),
   * `InconsistentEdges` (edges of two triangles that run along it in the same direction:
   * one of them is flipped), `NonManifoldVertices`,
   * `BoundaryLoops`, `Components`, `UnusedPoints` (points in no triangle), `Genus` (a
   * vtkDoubleArray), and `Triangles`, `DuplicateTriangles` (same three vertices as an
   * earlier triangle, in any order) and `DegenerateTriangles` (a repeated vertex or zero
   * area). Returns false (and adds nothing) for a mesh of more points than the remesher
   * supports.
   */
  static bool ComputeTopology(vtkPolyData* mesh, vtkFieldData* counts);

  ///@{
  /// Wall-clock seconds of the last run: the candidate fans (neighbours included), the
  /// consensus selection, the repairs (vertex repair, hole filling, point insertion), and
  /// the final check with the orientation and the counters.
  vtkGetMacro(CandidateTime, double);
  vtkGetMacro(SelectionTime, double);
  vtkGetMacro(RepairTime, double);
  vtkGetMacro(FinishTime, double);
  ///@}

protected:
  vtkSOLTRemesher();
  ~vtkSOLTRemesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfNeighbors = 16;
  int MinimumMultiplicity = 2;
  int GapEdges = 2;
  double TriangleGuard = 2.0;
  int MaximumHoleEdges = 12;
  double HoleEmptyRadius = 1.0;
  bool InsertUnusedPoints = true;

  vtkIdType NumberOfNonManifoldEdges = 0;
  vtkIdType NumberOfNonManifoldVertices = 0;
  vtkIdType NumberOfRepairedTriangles = 0;
  vtkIdType NumberOfHolesFilled = 0;
  vtkIdType NumberOfBoundaryLoops = 0;
  vtkIdType NumberOfComponents = 0;
  vtkIdType NumberOfUnusedPoints = 0;
  vtkIdType NumberOfInsertedPoints = 0;
  double Genus = 0.0;
  double CandidateTime = 0.0, SelectionTime = 0.0, RepairTime = 0.0, FinishTime = 0.0;

private:
  // Validates the input and runs the core; false when there is nothing to mesh (warned)
  // or on abort.
  bool Remesh(vtkPointSet* input, SOLTFinitePoints& finite, solt::RemeshResult& result);
  void WarnAboutResult(const solt::RemeshResult& result, vtkIdType numPts);

  vtkSOLTRemesher(const vtkSOLTRemesher&) = delete;
  void operator=(const vtkSOLTRemesher&) = delete;
};

#endif
