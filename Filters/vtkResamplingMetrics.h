// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkResamplingMetrics
 * @brief   Measures a resampled point cloud against a reference cloud or surface.
 *
 * Input port 0 (Reference): any vtkPointSet; when it is a vtkPolyData with polygons, they
 * are its surface (polygons with more than three points are fan-triangulated). Input
 * port 1 (Result): any vtkPointSet, its points only. Output port 0: a vtkTable with one
 * row and the named columns below; output port 1: a vtkTable with the histogram of the
 * result's nearest-neighbour distances (`BinLower`, `BinUpper`, `BinCenter`, `Count`);
 * output port 2: a vtkTable with the histogram of the result's triangle areas relative to
 * their mean (the paper's Fig. 14: `BinLower`, `BinUpper`, `BinCenter` in units of the mean
 * area, `Count`, `Fraction` of the triangles), 30 fixed bins of 0.1 from 0 to 3, the last
 * also holding every larger ratio; no rows when the result has no triangles.
 *
 * Columns (distances in data units, and in percent of the reference bounding-box diagonal
 * D in the `...Percent` column next to each): `ReferencePoints`, `ResultPoints`,
 * `Diagonal`, `ChamferDistance` (mean of the two directed mean nearest-neighbour
 * distances), `ChamferSquaredPaper` (the paper's form: 100 x the sum of the two directed
 * mean squared distances, on coordinates divided by D), `HausdorffDistance` (max of the two
 * directed maxima), `Hausdorff99Distance` (max of the two directed 99th percentiles),
 * `PointToSurfaceMean` and `PointToSurfaceMax` (exact point-triangle distances; NaN
 * without reference triangles), `Coverage` (max distance from `CoverageSamples` uniform
 * samples of the reference surface -- or its points without triangles -- to the result:
 * holes show here), `SurfaceChamferDistance` (the Chamfer distance against the reference
 * surface rather than its vertices: mean point-to-surface distance and mean distance from
 * the coverage samples to the result, averaged; NaN without reference triangles),
 * `Uniformity` (100 x (1 - sigma/mu) of the result's nearest-neighbour
 * distances), `MeanNearestNeighbor`, `StdNearestNeighbor`, `MinNearestNeighbor`,
 * `SurfaceArea`, `RelativeRadius` (rho = d_min / sqrt(2A / (sqrt(3) N))), and
 * `CompressionRatio` (reference points / result points). Exact formulas:
 * Filters/Core/ResamplingMetrics.h.
 *
 * Triangle quality, when the result is a vtkPolyData with polygons (a mesh, e.g. the
 * output of vtkSOLTRemesher; polygons fan-triangulated, those on NaN/Inf points skipped):
 * `ResultTriangles`, `MinimumAngle` (degrees, the smallest over all triangles),
 * `MeanMinimumAngle`, `MinimumAngleAbove20Percent` and `MinimumAngleAbove30Percent` (share
 * of triangles whose minimum angle exceeds 20 / 30 degrees) and `MeanTriangleArea`; a
 * result without triangles has `ResultTriangles` 0 and NaN in the others. The point
 * metrics use the result's points alone either way.
 *
 * Volume preservation (`ComputeVolume`, default on): `ReferenceVolume` is exact (divergence
 * theorem, `ReferenceVolumeExact` = 1) when the reference is a closed, consistently
 * oriented triangle mesh; a consistently oriented mesh with small holes (closing them
 * adds at most 5% of its area) gets the same sum with its holes closed by fans; otherwise
 * it is the generalized-winding-number volume of its triangles on a grid of
 * `VolumeResolution` cells along the longest side (SOLT soups weighted by Multiplicity /
 * 3). `ResultVolume`, and `ReferenceVolume` for a reference without triangles, is the
 * volume of the SOLT of those points (the "reconstruction of the result": vtkSOLTSurface's
 * stages with its defaults and `VolumeNeighbors` nearest, without its outlier stage): the
 * integral of its winding number with the fans' disagreements and holes closed when that
 * adds at most 5% of its area, else the grid volume; when the reference's volume came from
 * the grid, the result's does too (like with like: the grid's cells cut by the surface
 * bias both alike, by about 0.1%). `VolumeError` = 100 x |ResultVolume -
 * ReferenceVolume| / ReferenceVolume (percent). `VolumeAmbiguity` is the larger of the two
 * volumes' ambiguities (percent): for a grid volume the share of the inside volume made of
 * cells with 1/4 < |w| < 3/4, for a closed-up one the share of the area the closing added;
 * a few percent for closed surfaces, large values mean a surface with big holes (or none
 * enclosed), where the volume error
 * means little. Method and accuracy: Filters/Core/WindingNumberVolume.h. The volume
 * columns are NaN when it is off or cannot be computed (fewer than 8 result points,
 * nothing enclosed).
 *
 * Bad input: an empty reference, a result with fewer than 2 points or a missing input is
 * an error with empty output tables; NaN/Inf points are skipped with a warning.
 *
 * **Distributed runs** (`Controller`, default the global controller): with more than one
 * process and a request for one piece of several (UPDATE_NUMBER_OF_PIECES > 1, as
 * `mpirun pvbatch` and ParaView's server make), each rank passes its piece of the
 * reference and of the result (points marked vtkGhostType DUPLICATEPOINT are left to the
 * rank that owns them), and rank 0 outputs the tables (the other ranks the same columns
 * with no rows, so that views and Fetch, which append every rank's rows, show them once):
 * the metrics of the union of the pieces (appended in rank order), bit-identical to one
 * process on that union,
 * computed by reductions (nearest distances across piece borders by exact queries to the
 * ranks within reach, exact sums, maxima, global order statistics). The volume step
 * gathers the result's points and the reference's triangles (or points) on rank 0, with a
 * warning. The bad-input checks apply to the union; an empty piece is normal. A run on
 * one rank with a one-piece request makes no collective call. Design:
 * docs/design/distributed.md ("Resampling Metrics").
 *
 * Design notes (the two Chamfer forms, the winding-number volume): docs/design/metrics.md.
 *
 * @warning Threaded with vtkSMPTools; the results do not depend on the thread count
 * (per-point slots, exact sums, a counter-based sample generator) nor on the split over
 * MPI ranks.
 *
 * @sa vtkSOLTSurface
 */
#ifndef vtkResamplingMetrics_h
#define vtkResamplingMetrics_h

#include "SOLTFiltersModule.h" // For export macro
#include "vtkTableAlgorithm.h"

#include <cstdint> // For std::int64_t
#include <vector>  // For std::vector

class vtkMultiProcessController;
class vtkPointSet;
class vtkTable;
namespace solt
{
class Communicator;
struct DistanceHistogram;
struct ResamplingMetricsValues;
struct TriangleQuality;
}

class SOLTFILTERS_EXPORT vtkResamplingMetrics : public vtkTableAlgorithm
{
public:
  static vtkResamplingMetrics* New();
  vtkTypeMacro(vtkResamplingMetrics, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Convenience: the reference (port 0) and the result (port 1).
  void SetReferenceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetResultConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetReferenceData(vtkDataObject* data) { this->SetInputData(0, data); }
  void SetResultData(vtkDataObject* data) { this->SetInputData(1, data); }
  ///@}

  ///@{
  /// Number of uniform samples of the reference surface for `Coverage`. Default 200000.
  vtkSetClampMacro(CoverageSamples, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(CoverageSamples, vtkIdType);
  ///@}

  ///@{
  /// Seed of the coverage sampling. Default 0.
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /// Bins of the nearest-neighbour distance histogram (output port 1). Default 50.
  vtkSetClampMacro(NumberOfHistogramBins, int, 1, 100000);
  vtkGetMacro(NumberOfHistogramBins, int);
  ///@}

  ///@{
  /// Volume preservation error (see above). ComputeVolume default on; VolumeResolution:
  /// grid cells along the longest bounding-box side, default 64, range 8..512 (cost grows
  /// with its cube); VolumeNeighbors: k of the SOLT reconstructions, default 16, 3..64.
  vtkSetMacro(ComputeVolume, bool);
  vtkGetMacro(ComputeVolume, bool);
  vtkBooleanMacro(ComputeVolume, bool);
  vtkSetClampMacro(VolumeResolution, int, 8, 512);
  vtkGetMacro(VolumeResolution, int);
  vtkSetClampMacro(VolumeNeighbors, int, 3, 64);
  vtkGetMacro(VolumeNeighbors, int);
  ///@}

  ///@{
  /// Wall-clock seconds of the last execution: the distance and spacing metrics
  /// (MetricsTime), the volume preservation step in all (VolumeTime: both volumes, 0 when
  /// ComputeVolume is off) and, within it, the SOLT reconstructions of the clouds
  /// (ReconstructionTime).
  vtkGetMacro(MetricsTime, double);
  vtkGetMacro(VolumeTime, double);
  vtkGetMacro(ReconstructionTime, double);
  ///@}

  ///@{
  /// The processes that compute together in a distributed run (see above). Default: the
  /// global controller, vtkMultiProcessController::GetGlobalController(); null: one process.
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkResamplingMetrics();
  ~vtkResamplingMetrics() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType CoverageSamples = 200000;
  int Seed = 0;
  int NumberOfHistogramBins = 50;
  bool ComputeVolume = true;
  int VolumeResolution = 64;
  int VolumeNeighbors = 16;
  double MetricsTime = 0.0;
  double VolumeTime = 0.0;
  double ReconstructionTime = 0.0;
  vtkMultiProcessController* Controller = nullptr;

  struct VolumeEstimate
  {
    double Volume = 0.0;
    double Ambiguity = 0.0;
    bool Exact = false;
    bool Valid = false;
    bool OnGrid = false; // read off the winding-number grid
  };
  /// closeUp false: the grid's volume even where the closed-up soup's would do (to compare
  /// like with like against a reference volume from the grid).
  VolumeEstimate SoupVolume(const double* points, const int* triangles, const double* weights,
    std::int64_t nTriangles, double p0, double p1, bool closeUp = true);
  VolumeEstimate ReconstructedVolume(
    const double* points, vtkIdType n, double p0, double p1, bool closeUp = true);
  /// The reference's volume from its triangles (Core/WindingNumberVolume.h SurfaceVolume).
  VolumeEstimate SurfaceVolumeOf(const double* points, const int* triangles,
    const double* weights, std::int64_t nTriangles, double p0, double p1);

  /// The three output tables (both runs).
  void WriteTables(vtkTable* table, vtkTable* histogram, vtkTable* areaHistogram, vtkIdType nRef,
    vtkIdType nRes, const solt::ResamplingMetricsValues& m, const VolumeEstimate& refVolume,
    const VolumeEstimate& resVolume, const solt::TriangleQuality& quality,
    const solt::DistanceHistogram& distances);

  // The distributed run (vtkResamplingMetricsDistributed.cxx).
  int RequestDistributed(vtkPointSet* reference, vtkPointSet* result, vtkTable* table,
    vtkTable* histogram, vtkTable* areaHistogram);
  /// Collective: the ranks' packed volume inputs go to rank 0, which computes both volumes
  /// and sends them to every rank. False when the transport failed.
  bool VolumesOnRankZero(
    solt::Communicator& comm, const std::vector<std::uint8_t>& input, VolumeEstimate volumes[2]);

private:
  vtkResamplingMetrics(const vtkResamplingMetrics&) = delete;
  void operator=(const vtkResamplingMetrics&) = delete;
};

#endif
