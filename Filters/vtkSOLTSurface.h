// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSOLTSurface
 * @brief   Triangulates an unoriented point cloud as a Series of Local Triangulations.
 *
 * vtkSOLTSurface builds, for every input point p, a small 2D Delaunay fan of its
 * neighbourhood in p's PCA tangent plane, and merges all fans into one triangle set
 * (paper section 2.1, Algorithm 1). No normals are needed on input. The result is a
 * triangle soup on the input points that covers the sampled surface; it is the surface
 * on which SOLT's resamplers draw new points. It is not guaranteed to be a manifold:
 * fans of neighbouring points overlap, and the `Multiplicity` cell array (how many fans
 * proposed each triangle) lets a consumer weigh or filter them (`MinimumMultiplicity`).
 *
 * Per point: (1) neighbourhood S(p): the `NumberOfNeighbors` nearest points (default 16,
 * range 3..64), or in radius mode all points within `Radius` (0, the default, means
 * `RadiusFactor` (default 2.5) times the mean nearest-neighbour spacing), at most 64;
 * neighbours whose PCA normal deviates from p's, |n_p . n_q| < `TangentThreshold`
 * (default 0.5), are dropped, and so are, with `SheetSeparation` (default off), those on
 * the other side of a thin sheet (their offsets along n_p are split from p's side by a
 * gap of at least half the in-plane spacing; p's plane is then refitted to its side);
 * (2) PCA tangent plane, characteristic length h(p) = distance to the farthest kept
 * neighbour; (3) coincident or near-coincident points
 * (closer than `DegeneracyTolerance` * h, default 1e-6) are dropped or deterministically
 * jittered; (4) counter-clockwise sort and Delaunay fan by edge flips, with a
 * co-circularity rule that is the same in every fan (regular grids give no slivers); with
 * `AdaptiveNeighborhoods` (default off) a fan left with an open wedge is rebuilt from the
 * 64 nearest points: S(p) plus, per empty 45-degree sector of the tangent plane, the
 * nearest candidate in it within 2 h(p), kept when it closes wedges (density
 * transitions, where the k nearest all lie on the dense side); (5) merge with
 * deduplication by vertex triple. See Filters/Core/LocalTriangulation.h for the exact
 * rules. Between (2) and the fans, every point is scored as an outlier
 * (Filters/Core/OutlierDetection.h); with `RemoveOutliers` on (default) the outliers
 * are left out of the fans and of their neighbours' planes, and after the merge the
 * small pieces of sparse points that triangulated among themselves are removed, and so
 * are small isolated pieces (scanner ghosts: patches a few spacings off the surface,
 * held to it by no mutual fan edge and no mutual nearest neighbours), their points
 * flagged (Filters/Core/LocalTriangulation.h, RemoveSmallComponents), then the small
 * patches held to the surface by steep edges only and the apexes of spikes
 * (OutlierDetection::FlagSteepBridgedPieces, FlagSpikeApexes); a cloud
 * of at least 100 points whose neighbourhoods fill a volume rather than a surface (volume
 * noise, or noise several spacings wide) has every point flagged, with a warning. After
 * the fans, the triangle guard (`TriangleGuard`, default 3) drops fan triangles much
 * longer than the local spacing of their vertices.
 *
 * Optional denoising (`Denoise`, default off; paper Algorithm 1, line 16): after the
 * neighbourhoods are found and before the fans are built, every point is moved onto a
 * robust local plane or quadric fit of its neighbourhood, one-sided at sharp creases so
 * they are not rounded (Filters/Core/Denoising.h). The fans then use the denoised points
 * and the neighbourhoods found on the input points.
 *
 * Output: the input points with the same ids and all input point arrays passed through;
 * triangles; point arrays `Normals` (unit PCA normals, consistently oriented per
 * connected component when `OrientNormals` is on, the default; (0,0,0) for points that
 * were skipped or have no tangent plane) and `LocalLengthScale` (h(p), 0 when none),
 * `OutlierScore` (float, > OutlierThreshold means outlier) and `IsOutlier` (unsigned
 * char 0/1: the score is above the threshold, or the point was in a removed small
 * piece or bridged patch, or a spike apex), both computed whether or not RemoveOutliers is on, 0 for skipped points;
 * with `Denoise` on, the points are the denoised ones (a new vtkPoints in the input's
 * precision; the input is not modified) and the float point array `DenoiseDisplacement`
 * holds the length of each point's move (0 for skipped points, and for all points when
 * the run stopped early); cell array `Multiplicity` (unsigned char); the input's field
 * data (passed by the VTK executive: a reader's georeferencing reaches the writer).
 * Existing input cells are ignored. A warning says when more than 30% of the points are outliers;
 * when all are, the output has no triangle.
 *
 * Bad input never crashes: NaN/Inf points are skipped (counted in a warning), fewer than
 * 3 valid points, coincident or collinear clouds give a warning and an output without
 * triangles, out-of-range parameters are clamped with a warning. Coordinates are
 * processed in double precision relative to the bounding-box centre, so clouds far from
 * the origin (1e7 offsets) triangulate like clouds at the origin. An empty input warns,
 * except when it is one piece of several (a rank's empty piece in an MPI run is normal).
 *
 * Progress is reported between batches of every stage (at most 10 per stage); an abort
 * request takes effect after the current batch and leaves the input points with zero
 * `Normals` and `LocalLengthScale` and no triangles. Timings of the last run per stage
 * are available (GetNeighborsTime() ...), in seconds. Design notes and measured figures:
 * docs/design/solt-surface.md.
 *
 * @warning This class is threaded with vtkSMPTools (neighbour search, PCA, fans, the
 * merge and the triangle winding; the propagation of the normal orientation is
 * sequential). The output is identical for any number of
 * threads: every stage writes per-point slots and the merge sorts its buckets. It does not
 * depend on the order of the input points either: the points are processed in a spatial
 * (Morton) order that is a function of their coordinates only, so a permuted cloud gives
 * the same triangles (in the same cell order, with the same Multiplicity), normals and
 * scores, in its own ids; exact duplicate points are interchangeable (their ids may be
 * exchanged).
 * Neighbour queries run in parallel on SOLT's grid or a vtkStaticPointLocator, and
 * sequentially on any other user-set locator.
 *
 * @sa vtkPCANormalEstimation vtkDelaunay2D vtkSurfaceReconstructionFilter
 */
#ifndef vtkSOLTSurface_h
#define vtkSOLTSurface_h

#include "SOLTFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class vtkAbstractPointLocator;
class vtkMultiProcessController;
struct SOLTSurfaceContext;
struct SOLTRecordLayout;
class SOLTNeighborQuery;
struct SOLTFinitePoints;
namespace solt
{
class Communicator;
struct DistributedCloud;
class LocalTriangulation;
struct LocalTriangulationOptions;
struct Neighborhoods;
}

class SOLTFILTERS_EXPORT vtkSOLTSurface : public vtkPolyDataAlgorithm
{
public:
  static vtkSOLTSurface* New();
  vtkTypeMacro(vtkSOLTSurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum NeighborhoodModes
  {
    K_NEAREST = 0,
    RADIUS = 1
  };

  ///@{
  /// How S(p) is gathered: the k nearest points (default) or all points within a radius.
  vtkSetClampMacro(NeighborhoodMode, int, K_NEAREST, RADIUS);
  vtkGetMacro(NeighborhoodMode, int);
  void SetNeighborhoodModeToKNearest() { this->SetNeighborhoodMode(K_NEAREST); }
  void SetNeighborhoodModeToRadius() { this->SetNeighborhoodMode(RADIUS); }
  ///@}

  ///@{
  /// k in k-nearest mode. Default 16, valid 3..64; values outside are clamped with a
  /// warning at execution, and k is lowered (warning) when the cloud has fewer points.
  vtkSetMacro(NumberOfNeighbors, int);
  vtkGetMacro(NumberOfNeighbors, int);
  ///@}

  ///@{
  /// Radius in radius mode, in data units. 0 (default) = automatic: RadiusFactor times
  /// the mean nearest-neighbour spacing. A negative radius is an error. Neighbourhoods are
  /// capped to the 64 nearest points inside the radius (a warning says how many were).
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  vtkSetClampMacro(RadiusFactor, double, 0.1, 100.0);
  vtkGetMacro(RadiusFactor, double);
  ///@}

  ///@{
  /// Tangent-plane similarity: q stays in p's fan when |n_p . n_q| >= TangentThreshold.
  /// Default 0.5 (60 degrees); 0 keeps every neighbour.
  vtkSetClampMacro(TangentThreshold, double, 0.0, 1.0);
  vtkGetMacro(TangentThreshold, double);
  ///@}

  ///@{
  /// Relative tolerance (fraction of h(p)) under which points count as coincident and are
  /// dropped or jittered. Default 1e-6, range 0..0.1.
  vtkSetClampMacro(DegeneracyTolerance, double, 0.0, 0.1);
  vtkGetMacro(DegeneracyTolerance, double);
  ///@}

  ///@{
  /// Consistency: emit only triangles proposed by at least this many fans. Default 1
  /// (all); 2 or 3 keep the triangles neighbouring fans agree on. Clamped to 1..3 with a
  /// warning at execution.
  vtkSetMacro(MinimumMultiplicity, int);
  vtkGetMacro(MinimumMultiplicity, int);
  ///@}

  ///@{
  /// Keep the other side of a thin wall or sheet out of each fan. Default off. A
  /// neighbourhood's signed offsets along p's normal are split at their widest gap when it
  /// is at least 0.5 x the in-plane point spacing, 3 x any other gap, and both sides have
  /// 3 points; the far side leaves the fan and p's plane is refitted to its own side.
  /// Walls down to about 1 point spacing thick are separated (measured figures:
  /// docs/design/solt-surface.md). Default off: on sparse CAD clouds (a 2,048-point
  /// fandisk) some sharp creases seen through a few points look like a wall and lose
  /// triangles; turn it on for scans of thin-walled parts.
  vtkSetMacro(SheetSeparation, bool);
  vtkGetMacro(SheetSeparation, bool);
  vtkBooleanMacro(SheetSeparation, bool);
  ///@}

  ///@{
  /// Adapt the neighbourhoods of points whose fan has an open wedge (wider than 0.75 pi):
  /// the fan is rebuilt from the 64 nearest points, S(p) plus, for each of 8 equal
  /// sectors around p in its tangent plane that S(p) leaves empty, the nearest similar
  /// point of that sector within 2 h(p); the new fan is kept when it has fewer open
  /// wedges. Only fans none of whose neighbours was filtered out are widened (a filtered
  /// side is a crease or another sheet). Reduces the holes of clouds whose density varies
  /// strongly. Default off (it changes fans at the thin sharp edges of clean CAD meshes).
  /// Costs one 64-nearest query per widened fan.
  vtkSetMacro(AdaptiveNeighborhoods, bool);
  vtkGetMacro(AdaptiveNeighborhoods, bool);
  vtkBooleanMacro(AdaptiveNeighborhoods, bool);
  ///@}

  ///@{
  /// Orient normals consistently per connected component (outward for closed
  /// surfaces) and wind triangles to match. Default on.
  vtkSetMacro(OrientNormals, bool);
  vtkGetMacro(OrientNormals, bool);
  vtkBooleanMacro(OrientNormals, bool);
  ///@}

  ///@{
  /// Outlier rejection. Every point gets a score from its neighbourhood (point array
  /// `OutlierScore`, computed whether or not the rejection is on): the larger of its
  /// local distance ratio (its mean neighbour distance over the median of its
  /// neighbours', divided by 3) and its plane residual (the median distance from p to
  /// its neighbours' PCA tangent planes, in their mean neighbour distances); see
  /// Filters/Core/OutlierDetection.h. A point is an outlier (point array `IsOutlier`,
  /// 0/1) when its score exceeds `OutlierThreshold` (default 1, range 0.1..100; higher
  /// flags fewer points). With `RemoveOutliers` on (the default) outliers get no plane,
  /// no fan and a zero normal, are no vertex of any triangle, and are left out of their
  /// neighbours' tangent planes; off, they are flagged only.
  vtkSetMacro(RemoveOutliers, bool);
  vtkGetMacro(RemoveOutliers, bool);
  vtkBooleanMacro(RemoveOutliers, bool);
  vtkSetClampMacro(OutlierThreshold, double, 0.1, 100.0);
  vtkGetMacro(OutlierThreshold, double);
  ///@}

  ///@{
  /// Triangle guard G: a fan triangle (p, q1, q2) whose longest edge exceeds G times the
  /// smallest LocalLengthScale of its vertices is not proposed (a stray point joined to
  /// far neighbours would put area, hence resampled points, in empty space). Default
  /// 3; 0 = off; other values are clamped to [1, 100] with a warning.
  void SetTriangleGuard(double guard);
  vtkGetMacro(TriangleGuard, double);
  ///@}

  ///@{
  /// Results of the last execution: points flagged as outliers (also when
  /// RemoveOutliers is off), and fan triangles rejected by the triangle guard.
  vtkGetMacro(NumberOfOutliers, vtkIdType);
  vtkGetMacro(NumberOfRejectedTriangles, vtkIdType);
  ///@}

  ///@{
  /// Denoising before the fans: each point moves onto a robust local fit of its
  /// neighbourhood, one-sided at sharp creases (see the class description). Default off;
  /// off leaves the points bit-identical to the input.
  vtkSetMacro(Denoise, bool);
  vtkGetMacro(Denoise, bool);
  vtkBooleanMacro(Denoise, bool);
  ///@}

  ///@{
  /// The largest total move of a point when denoising, in local spacings (the side of
  /// the area per point of its neighbourhood). Default 1.0, valid 0..10 (0 moves
  /// nothing); values outside are clamped with a warning at execution, NaN is an error.
  vtkSetMacro(DenoiseStrength, double);
  vtkGetMacro(DenoiseStrength, double);
  ///@}

  ///@{
  /// Fit passes of the denoising, each from the previous pass's positions. Default 2,
  /// valid 1..10; values outside are clamped with a warning at execution.
  vtkSetMacro(DenoiseIterations, int);
  vtkGetMacro(DenoiseIterations, int);
  ///@}

  ///@{
  /// The locator for the neighbour queries. Default: none, SOLT's own bucket grid
  /// (solt::PointGrid: exact, ties broken by id, thread safe). Set a
  /// vtkAbstractPointLocator (e.g. vtkStaticPointLocator, vtkOctreePointLocator) to use it
  /// instead; only a vtkStaticPointLocator is queried from several threads, any other
  /// locator sequentially.
  void SetLocator(vtkAbstractPointLocator* locator);
  vtkGetObjectMacro(Locator, vtkAbstractPointLocator);
  ///@}

  ///@{
  /// Wall-clock seconds of the last execution, per stage (OrderTime: gathering the
  /// finite points in their spatial order).
  vtkGetMacro(OrderTime, double);
  vtkGetMacro(NeighborsTime, double);
  vtkGetMacro(DenoiseTime, double);
  vtkGetMacro(TangentPlaneTime, double);
  vtkGetMacro(OutlierTime, double);
  vtkGetMacro(FanTime, double);
  vtkGetMacro(MergeTime, double);
  vtkGetMacro(OrientationTime, double);
  ///@}

  ///@{
  /// Figures of the last distributed run on this rank (0 otherwise): PartitionTime moves
  /// the points to their ranks in the global spatial order, HaloTime gathers the ghost
  /// points of every stage's reach (both wall-clock seconds, collective waits included),
  /// NumberOfHaloPoints is how many ghost copies of other ranks' points the rank's part
  /// holds besides its NumberOfOwnedPoints.
  vtkGetMacro(PartitionTime, double);
  vtkGetMacro(HaloTime, double);
  vtkGetMacro(NumberOfOwnedPoints, vtkIdType);
  vtkGetMacro(NumberOfHaloPoints, vtkIdType);
  ///@}

  /// The radius used by the last execution in radius mode (after the automatic choice).
  vtkGetMacro(EffectiveRadius, double);

  ///@{
  /// The controller of a distributed run (default: the global controller,
  /// vtkMultiProcessController::GetGlobalController(), which pvbatch and ParaView's
  /// server set). With more than one process, and when the pipeline asks each rank for
  /// one piece of several (UPDATE_NUMBER_OF_PIECES > 1: what ParaView and pvbatch do;
  /// UpdatePiece(rank, ranks, 0) in a VTK application; a filter run on one rank alone
  /// asks for 1 piece and runs alone), every rank's input is one piece of the cloud, of
  /// any distribution (D3 pieces, scattered pieces, empty pieces, one rank holding
  /// everything), and the ranks compute together the triangles of the whole cloud: the points are ranked in one global spatial order, each rank takes a
  /// contiguous range of it with a halo of ghost points from the others deep enough
  /// for every stage, and the cloud-wide statistics are taken over all ranks
  /// (Filters/Core/DistributedPoints.h; docs/design/distributed.md). Each rank then
  /// outputs the points of its range (not its input piece) with their arrays, plus
  /// ghost copies (vtkGhostType DUPLICATEPOINT) of the other ranks' points its triangles
  /// use; `GlobalIds` is every point's rank in the global spatial order, which is the
  /// same for every number of ranks. A triangle is output by the rank owning its vertex
  /// of lowest global id. The triangles and per-point arrays equal those of a
  /// one-process run on the whole cloud, except where docs/design/distributed.md says
  /// otherwise. A user-set Locator is not used in a distributed run.
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /// Tiles of a run in one process (default 1: the whole cloud at once). With N > 1 the
  /// cloud's finite points are ranked in the global spatial order of a distributed run
  /// (Core/DistributedPoints.h) and cut into N contiguous ranges of it; the one-process
  /// pipeline then runs on one tile with its halo at a time, with the whole cloud's
  /// figures (centre, automatic radius, outlier medians) fixed, each triangle taken from
  /// the tile owning its vertex of lowest rank, and the orientation joined across the
  /// tiles as across ranks (docs/design/distributed.md, "Tiles"). The peak memory is one
  /// tile's pipeline plus the whole cloud's coordinates, neighbour grid and output
  /// (Core/TilePlan.h plans N for a bound). The output is the one-process output: the
  /// same points and ids, arrays and triangles (in another order), and normals (with
  /// Denoise on, the normals can differ, as in a distributed run). Ignored in a
  /// distributed run.
  vtkSetClampMacro(NumberOfTiles, int, 1, 1048576);
  vtkGetMacro(NumberOfTiles, int);
  ///@}

  ///@{
  /// The NumberOfTiles that keeps a run on numberOfPoints points within maximumBytes
  /// (1 when the whole cloud fits; Core/TilePlan.h), or 0 when even the smallest tiles
  /// do not fit; MinimumTiledMemory is then the least bound that does.
  static int PlanNumberOfTiles(double numberOfPoints, double maximumBytes);
  static double MinimumTiledMemory(double numberOfPoints);
  ///@}

protected:
  vtkSOLTSurface();
  ~vtkSOLTSurface() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NeighborhoodMode = K_NEAREST;
  int NumberOfNeighbors = 16;
  double Radius = 0.0;
  double RadiusFactor = 2.5;
  double TangentThreshold = 0.5;
  double DegeneracyTolerance = 1e-6;
  int MinimumMultiplicity = 1;
  bool OrientNormals = true;
  bool RemoveOutliers = true;
  double OutlierThreshold = 1.0;
  double TriangleGuard = 3.0;
  bool SheetSeparation = false;
  bool AdaptiveNeighborhoods = false;
  vtkAbstractPointLocator* Locator = nullptr;
  vtkMultiProcessController* Controller = nullptr;
  bool Denoise = false;
  double DenoiseStrength = 1.0;
  int DenoiseIterations = 2;

  double OrderTime = 0.0;
  double NeighborsTime = 0.0;
  double DenoiseTime = 0.0;
  double TangentPlaneTime = 0.0;
  double FanTime = 0.0;
  double MergeTime = 0.0;
  double OrientationTime = 0.0;
  double EffectiveRadius = 0.0;
  double OutlierTime = 0.0;
  double PartitionTime = 0.0;
  double HaloTime = 0.0;
  vtkIdType NumberOfOwnedPoints = 0;
  int NumberOfTiles = 1;
  vtkIdType NumberOfHaloPoints = 0;
  vtkIdType NumberOfOutliers = 0;
  vtkIdType NumberOfRejectedTriangles = 0;

private:
  // The outlier stage's verdict on the whole cloud, for the warnings.
  double OutlierMedianSpread = 0.0;
  bool CloudIsVolume = false;

  // Warns about skipped NaN/Inf points; false, with a warning or an error, when fewer than
  // 3 finite points remain or their extent overflows.
  bool ValidatePoints(const SOLTFinitePoints& finite, vtkIdType numPts);
  // Clamps NumberOfNeighbors (to [3, 64] and below the n valid points) and
  // MinimumMultiplicity (to [1, 3]) with a warning each; false, with an error, for a
  // negative or NaN radius in radius mode.
  bool ValidateParameters(vtkIdType n, int* numberOfNeighbors, int* minimumMultiplicity);
  // Warns when every point, or more than 30% of the n valid points, are outliers.
  void WarnAboutOutliers(vtkIdType n);
  // False, with a warning (an empty input, or a debug message for an empty piece of
  // several) or an error (more points than solt::Index holds), when there is nothing to do.
  bool CheckInputSize(vtkPointSet* input, vtkInformation* outInfo);
  // The warnings about the result: outliers, no triangle, points without a plane.
  void WarnAboutResult(const solt::LocalTriangulation& lt, vtkIdType n);

  // The single-process pipeline on input; context (optional) makes input one rank's
  // part of a distributed cloud (SOLTSurfaceContext.h).
  int RunPipeline(vtkPointSet* input, vtkPolyData* output, vtkInformation* outInfo,
    const SOLTSurfaceContext* context);
  // The distributed run (vtkSOLTSurfaceDistributed.cxx), collective over Controller:
  // the partition, then (RunDistributedPart) the halo, the cloud-wide statistics, the
  // pipeline on the rank's part and the owned triangles.
  int RequestDistributed(vtkPointSet* input, vtkPolyData* output, vtkInformation* outInfo);
  int RunDistributedPart(solt::Communicator& comm, const solt::DistributedCloud& cloud,
    const SOLTRecordLayout& layout, vtkPolyData* output, vtkInformation* outInfo);

  // The tiled run (vtkSOLTSurfaceTiled.cxx): NumberOfTiles parts one after another.
  int RequestTiled(vtkPointSet* input, vtkPolyData* output, vtkInformation* outInfo);

  // Zeroes the timers, counters and the outlier verdict of the previous run.
  void ResetResults();
  // The core's options from the properties, with the clamped minimum multiplicity.
  solt::LocalTriangulationOptions TriangulationOptions(int minimumMultiplicity) const;

  // The neighbourhoods of the mode (k nearest, or within radius, or the automatic radius
  // for 0, which sets EffectiveRadius), progress 0 to 0.3; false on abort or when the
  // automatic radius is 0 (all points coincide, with a warning).
  bool FindNeighborhoods(SOLTNeighborQuery& query, const SOLTFinitePoints& finite, int k,
    double radius, solt::Neighborhoods& nbrs);

  // The denoising options, clamped with a warning; false, with an error, for a NaN
  // strength.
  bool ValidateDenoiseParameters(double* strength, int* iterations);

  vtkSOLTSurface(const vtkSOLTSurface&) = delete;
  void operator=(const vtkSOLTSurface&) = delete;
};

#endif
