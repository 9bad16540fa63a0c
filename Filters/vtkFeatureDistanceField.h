// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFeatureDistanceField
 * @brief   Detects the sharp features of a SOLT surface, chains them into polylines and
 * computes the distance along the surface to the nearest feature.
 *
 * The input is a triangle surface, typically the output of vtkSOLTSurface (overlapping,
 * non-manifold fans are expected; polygons with more than three points are
 * fan-triangulated, vertices and lines are ignored). Paper section 2.5, Algorithm 4.
 *
 *  1. **Feature score** (point array `FeatureScore`, float, degrees), by
 *     `DetectionMethod`:
 *     - TRIANGLE_NORMALS (default): the largest angle between the normals of two
 *       triangles incident to the point (slivers ignored). Triangle normals follow the
 *       triangles' winding, which vtkSOLTSurface makes consistent (OrientNormals on, its
 *       default). See Filters/Core/FeatureDetection.h for why fan normals rather than
 *       neighbourhood covariance.
 *     - PLANE_PAIRS: from the point positions only, the deviation of a crease between two
 *       planes fitted to one-sided groups of the point's 20 nearest neighbours, when the
 *       point lies on that crease's apex (Filters/Core/PlanePairScores.h). For scans of
 *       CAD parts, thin sheets and chamfers narrower than the spacing, where SOLT fans mix
 *       the two sides of a crease. It also flags bends tighter than about 20 spacings on
 *       smooth organic scans and is less precise on CAD mesh vertices: not the default.
 *       Its polylines are chained through a cover of the flagged band
 *       (FeatureDetection.h).
 *  2. **Feature points** (point array `IsFeature`, unsigned char 0/1): FeatureScore >=
 *     `FeatureAngle` (default 30 degrees, range 1..179), and in a connected set of crease
 *     edges of at least `MinimumFeatureSize` points (default 10).
 *  3. **Feature polylines** (output port 1): the crease edges between feature points
 *     chained into polylines between corners, ends and junctions (closed loops when a
 *     crease closes); points are the input's points (same ids).
 *  4. **Feature distance** (point array `FeatureDistance`, double, data units): the
 *     geodesic distance along the surface to the nearest feature point, 0 on features,
 *     by fast marching on the triangle soup (Filters/Core/FeatureDistanceField.h says why
 *     not the heat method). Points that no feature can reach (other components, no
 *     features at all) get -1. `ComputeDistance` (default on) turns it off.
 *
 * Output port 0: the input (shallow copy) with the three point arrays added.
 *
 * Bad input: no points or no polygons give an error and empty outputs; NaN/Inf points
 * are skipped with a warning (score 0, not a feature, distance -1); a surface without
 * features (a sphere) gives an all-zero `IsFeature`, no polylines and `FeatureDistance`
 * -1 everywhere (with a warning only if ComputeDistance is on).
 *
 * **Distributed runs** (`Controller`, default the global controller): with more than one
 * process and a request for one piece of several, each rank's input is its piece of the
 * surface and the ranks detect the whole surface's features together
 * (vtkFeatureDistanceFieldDistributed.cxx, docs/design/distributed.md): FeatureScore and
 * IsFeature of every point are one process's, the polylines are one process's (each
 * output once, by the rank owning the triangle of its first edge, on port 1's own points
 * with their `GlobalIds`), `FeatureDistance` is one process's up to `DistanceBand` and an
 * upper bound beyond. Point and cell `GlobalIds` of the input, when present, give the
 * global order (else the ranks' points and cells in rank order).
 *
 * Determinism: scores are per-point slots; chaining and marching are sequential with
 * id-ordered ties, so the result is identical for any thread count. Cost: linear in the
 * number of points for the scores (PLANE_PAIRS costs more than TRIANGLE_NORMALS),
 * O((n + t) log n) for the distance.
 *
 * Design notes, measured recall and precision, timings: docs/design/features.md,
 * docs/benchmarks.md.
 *
 * @warning The scores are computed with vtkSMPTools; chaining and marching are sequential.
 *
 * @sa vtkSOLTSurface vtkBlueNoiseResampler vtkFeatureEdges
 */
#ifndef vtkFeatureDistanceField_h
#define vtkFeatureDistanceField_h

#include "SOLTFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class vtkMultiProcessController;

class SOLTFILTERS_EXPORT vtkFeatureDistanceField : public vtkPolyDataAlgorithm
{
public:
  static vtkFeatureDistanceField* New();
  vtkTypeMacro(vtkFeatureDistanceField, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How FeatureScore is computed (see the class comment).
  enum DetectionMethods
  {
    /// The largest angle between two incident triangles' normals (default): for the
    /// SOLT of CAD mesh vertices and clouds that sample each side of a crease with
    /// fans of their own.
    TRIANGLE_NORMALS = 0,
    /// Plane pairs fitted to the point neighbourhoods (Filters/Core/PlanePairScores.h):
    /// for scan-like clouds, thin sheets and chamfers narrower than the spacing, where
    /// fans mix the two sides of a crease.
    PLANE_PAIRS = 1
  };

  ///@{
  /// The detection method, TRIANGLE_NORMALS (default) or PLANE_PAIRS.
  vtkSetClampMacro(DetectionMethod, int, TRIANGLE_NORMALS, PLANE_PAIRS);
  vtkGetMacro(DetectionMethod, int);
  void SetDetectionMethodToTriangleNormals() { this->SetDetectionMethod(TRIANGLE_NORMALS); }
  void SetDetectionMethodToPlanePairs() { this->SetDetectionMethod(PLANE_PAIRS); }
  ///@}

  ///@{
  /// Feature threshold on FeatureScore, degrees. Default 30, range 1..179.
  vtkSetClampMacro(FeatureAngle, double, 1.0, 179.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// Only triangles proposed by at least this many fans (the input's `Multiplicity` cell
  /// array; ignored when absent) make the scores and the crease test. Default 2, range
  /// 1..3: a triangle that only one fan proposes is often a fan reaching across a crease
  /// (a "bent" triangle whose normal is between the two faces), which would flag the
  /// points next to the crease; triangles on either face are proposed by 2 or 3 fans.
  vtkSetClampMacro(MinimumMultiplicity, int, 1, 3);
  vtkGetMacro(MinimumMultiplicity, int);
  ///@}

  ///@{
  /// Connected sets of crease edges with fewer points than this are not features (their
  /// points get IsFeature 0): noise on scans and coarse smooth surfaces make small
  /// clusters of large triangle angles, creases make long chains. Default 10, range
  /// 1..100000 (1 keeps every feature point, even isolated ones).
  vtkSetClampMacro(MinimumFeatureSize, int, 1, 100000);
  vtkGetMacro(MinimumFeatureSize, int);
  ///@}

  ///@{
  /// Compute the `FeatureDistance` array. Default on.
  vtkSetMacro(ComputeDistance, bool);
  vtkGetMacro(ComputeDistance, bool);
  vtkBooleanMacro(ComputeDistance, bool);
  ///@}

  ///@{
  /// Distributed runs: the width (data units) of the band of the other ranks' triangles
  /// each rank marches on; FeatureDistance of its points is one process's up to it (an
  /// upper bound beyond). 0 (default): a tenth of the whole surface's bounding-box
  /// diagonal.
  vtkSetClampMacro(DistanceBand, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(DistanceBand, double);
  ///@}

  ///@{
  /// The controller of distributed runs (default the global controller; null: one
  /// process).
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /// Number of feature points and of polylines found by the last execution (over all
  /// ranks in a distributed run), and of the
  /// crease gaps it closed (traces from dangling polyline ends and missed corners,
  /// Filters/Core/FeatureDetection.h).
  vtkGetMacro(NumberOfFeaturePoints, vtkIdType);
  vtkGetMacro(NumberOfPolylines, vtkIdType);
  vtkGetMacro(NumberOfClosedGaps, int);

protected:
  vtkFeatureDistanceField();
  ~vtkFeatureDistanceField() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // The distributed run (vtkFeatureDistanceFieldDistributed.cxx).
  int RequestDistributed(vtkPolyData* input, vtkPolyData* output, vtkPolyData* lines);

  double FeatureAngle = 30.0;
  int MinimumMultiplicity = 2;
  int DetectionMethod = TRIANGLE_NORMALS;
  int MinimumFeatureSize = 10;
  bool ComputeDistance = true;
  double DistanceBand = 0.0;
  vtkMultiProcessController* Controller = nullptr;
  vtkIdType NumberOfFeaturePoints = 0;
  vtkIdType NumberOfPolylines = 0;
  int NumberOfClosedGaps = 0;

private:
  vtkFeatureDistanceField(const vtkFeatureDistanceField&) = delete;
  void operator=(const vtkFeatureDistanceField&) = delete;
};

#endif
