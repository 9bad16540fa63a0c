// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSOLTSurface.h"

#include "Core/LocalTriangulation.h"
#include "Core/Neighborhoods.h"
#include "Core/PointGrid.h"
#include "Core/Stopwatch.h"

#include "SOLTBatchedFor.h"
#include "SOLTExecution.h"
#include "SOLTFinitePoints.h"
#include "SOLTLargeArray.h"
#include "SOLTMergeStage.h"
#include "SOLTNeighborQuery.h"
#include "SOLTOutlierStage.h"
#include "SOLTSmallPiecesSearch.h"
#include "SOLTSurfaceContext.h"
#include "SOLTSurfaceDenoising.h"

#include "vtkAbstractPointLocator.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStaticPointLocator.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkSOLTSurface);
vtkCxxSetObjectMacro(vtkSOLTSurface, Locator, vtkAbstractPointLocator);
vtkCxxSetObjectMacro(vtkSOLTSurface, Controller, vtkMultiProcessController);

namespace
{
//------------------------------------------------------------------------------
// One LocalTriangulation stage over a range of points (or triangles), for SOLTBatchedFor.
template <typename IndexT>
struct StageFunctor
{
  solt::LocalTriangulation& Triangulation;
  void (solt::LocalTriangulation::*Stage)(IndexT, IndexT);

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    (this->Triangulation.*this->Stage)(static_cast<IndexT>(begin), static_cast<IndexT>(end));
  }
};

// Where the core's stages store their wall-clock seconds.
struct StageTimes
{
  double* TangentPlanes;
  double* Outliers;
  double* Fans;
  double* Merge;
  double* Orientation;
};

//------------------------------------------------------------------------------
// How RunLocalTriangulation runs the optional stages.
struct StageOptions
{
  bool RemoveOutliers;
  bool OrientNormals;
  bool ParallelSearch; // the candidate search of the sector completion is thread safe
  double Start;        // progress at the tangent planes: 0.3, or 0.32 after denoising
  solt::CandidateSearch Search; // k nearest, for the isolated small pieces (sequential)
  SOLTNeighborQuery* Query;     // Search's grid, suspended but for the searches
  solt::Index* Components = nullptr; // optional: the fan graph's components (orientation)
  std::int64_t CloudSize = 0;        // a distributed run's whole cloud (0: these points)
  // Optional: the compact points, whose pages go back to the system while the merge runs
  // (nothing reads them then: about 24 bytes per point off its peak), and the input points
  // they are computed again from after it.
  SOLTFinitePoints* Finite = nullptr;
  vtkPoints* Input = nullptr;
  // Optional: the points of Search's grid (none with a user's locator), for the isolated
  // small pieces' scans (SOLTSmallPiecesSearch).
  const solt::LargeVector<double>* GridPoints = nullptr;
};

// The core's steps 1-6 (LocalTriangulation.h) with their progress windows (Start to
// 0.95): the outlier stage and the sheet separation between the planes and the fans, the
// sector completion and the triangle guard after the fans. Returns false on abort; the
// times of the stages not reached are left unchanged.
bool RunLocalTriangulation(vtkAlgorithm* self, solt::LocalTriangulation& lt,
  solt::OutlierDetection& outliers, const StageOptions& stages, const StageTimes& times)
{
  using LT = solt::LocalTriangulation;
  using PointStage = StageFunctor<solt::Index>;
  const vtkIdType n = lt.GetNumberOfPoints();
  solt::Stopwatch clock;
  bool ok =
    SOLTBatchedFor(self, n, stages.Start, 0.35, PointStage{ lt, &LT::ComputeTangentPlanes });
  *times.TangentPlanes = clock.Seconds();
  clock.Restart();
  ok = ok && SOLTRunOutlierStage(self, lt, outliers, stages.RemoveOutliers, 0.35, 0.4);
  *times.Outliers = clock.Seconds();
  clock.Restart();
  ok = ok && SOLTBatchedFor(self, n, 0.4, 0.42, PointStage{ lt, &LT::SeparateSheets });
  *times.TangentPlanes += clock.Seconds();
  clock.Restart();
  ok = ok && SOLTBatchedFor(self, n, 0.42, 0.62, PointStage{ lt, &LT::BuildFans });
  // Sector completion of the open fans (none without a candidate search).
  ok = ok && SOLTBatchedFor(self, lt.CollectOpenFans(), 0.62, 0.66, stages.ParallelSearch,
               PointStage{ lt, &LT::WidenOpenFans });
  ok = ok && SOLTBatchedFor(self, n, 0.66, 0.68, PointStage{ lt, &LT::ComputeGuardLengths });
  ok = ok && SOLTBatchedFor(self, n, 0.68, 0.7, PointStage{ lt, &LT::GuardFans });
  ok = ok && SOLTBatchedFor(self, n, 0.7, 0.7, PointStage{ lt, &LT::ApplySheetNormals });
  *times.Fans = clock.Seconds();
  clock.Restart();
  stages.Query->Suspend(); // no query until the small pieces
  if (ok)
  {
    lt.ReleaseFanBuffers();
    lt.CompactNeighborRows(); // the merge's peak: only the rings are read from here on
    if (stages.Finite)
    {
      stages.Finite->ReleaseXYZ();
    }
  }
  ok = ok && SOLTRunMergeStage(self, lt, 0.7, 0.9);
  if (stages.Finite)
  {
    stages.Finite->RestoreXYZ(stages.Input);
  }
  *times.Merge = clock.Seconds();
  if (ok && stages.RemoveOutliers)
  {
    clock.Restart();
    lt.PrepareMutualEdges();
    ok = SOLTBatchedFor(self, n, 0.9, 0.9, PointStage{ lt, &LT::MarkMutualEdges });
    if (ok)
    {
      SOLTSmallPiecesSearch search(stages.Query, stages.GridPoints, stages.Search);
      SOLTRemoveSmallComponents(lt, outliers,
        [&search](solt::Index p, int count, solt::Index* ids) { return search(p, count, ids); },
        stages.CloudSize);
      // Nothing past the small pieces queries the grid or reads the spacings: both freed
      // before the orientation (about 40 bytes per point).
      stages.Query->Suspend();
      outliers.ReleaseSpacings();
    }
    *times.Outliers += clock.Seconds();
  }
  if (ok && stages.OrientNormals)
  {
    clock.Restart();
    lt.OrientNormals(stages.Components);
    ok = SOLTBatchedFor(self, lt.GetNumberOfTriangles(), 0.9, 0.95,
      StageFunctor<std::int64_t>{ lt, &LT::OrientTriangles });
    *times.Orientation = clock.Seconds();
  }
  return ok;
}

//------------------------------------------------------------------------------
// Cell offsets 0, 3, 6, ... of a triangles-only vtkCellArray.
template <typename T>
struct TriangleOffsetsFunctor
{
  T* Offsets;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType t = begin; t < end; ++t)
    {
      this->Offsets[t] = static_cast<T>(3 * t);
    }
  }
};

//------------------------------------------------------------------------------
// Triangle connectivity, from compact ids to input ids.
template <typename T>
struct ConnectivityFunctor
{
  const solt::Index* Triangles;
  const vtkIdType* Original;
  T* Connectivity;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType t = begin; t < end; ++t)
    {
      this->Connectivity[t] = static_cast<T>(this->Original[this->Triangles[t]]);
    }
  }
};

//------------------------------------------------------------------------------
// The triangles of lt as the cells of polys, in input ids, stored in ArrayT (32 or 64 bit).
template <typename ArrayT>
void SetTriangleCells(
  vtkCellArray* polys, const solt::LocalTriangulation& lt, const std::vector<vtkIdType>& original)
{
  using T = typename ArrayT::ValueType;
  const std::int64_t numTris = lt.GetNumberOfTriangles();
  auto offsets = vtkSmartPointer<ArrayT>::New();
  auto connectivity = vtkSmartPointer<ArrayT>::New();
  SOLTAllocateLarge(offsets.Get(), numTris + 1, 1);
  SOLTAllocateLarge(connectivity.Get(), 3 * numTris, 1);
  TriangleOffsetsFunctor<T> offsetsFunctor{ offsets->GetPointer(0) };
  vtkSMPTools::For(0, numTris + 1, offsetsFunctor);
  ConnectivityFunctor<T> connectivityFunctor{ lt.GetTriangles().data(), original.data(),
    connectivity->GetPointer(0) };
  vtkSMPTools::For(0, 3 * numTris, connectivityFunctor);
  polys->SetData(offsets.Get(), connectivity.Get());
}

//------------------------------------------------------------------------------
// The arrays vtkSOLTSurface adds to its output. Their point arrays (zero normals and
// lengths, no cell) are allocated when the results are copied or, on an early return,
// when they are attached, so that every return attaches them and the merge, the peak of
// the filter's memory, does not hold them yet.
struct SurfaceArrays
{
  vtkNew<vtkFloatArray> Normals;
  vtkNew<vtkFloatArray> LengthScales;
  vtkNew<vtkCellArray> Polys;
  vtkNew<vtkUnsignedCharArray> Multiplicity;
  std::unique_ptr<SOLTOutlierArrays> Outliers;
  vtkIdType NumberOfPoints;

  explicit SurfaceArrays(vtkIdType numPts)
    : NumberOfPoints(numPts)
  {
    this->Normals->SetName("Normals");
    this->LengthScales->SetName("LocalLengthScale");
    this->Multiplicity->SetName("Multiplicity");
  }

  void Allocate()
  {
    if (this->Outliers)
    {
      return;
    }
    this->Outliers.reset(new SOLTOutlierArrays(this->NumberOfPoints));
    SOLTAllocateLarge(this->Normals.Get(), this->NumberOfPoints, 3);
    this->Normals->Fill(0.0);
    SOLTAllocateLarge(this->LengthScales.Get(), this->NumberOfPoints, 1);
    this->LengthScales->Fill(0.0);
  }

  void CopyOutliers(const solt::OutlierDetection& outliers, const std::vector<vtkIdType>& original)
  {
    this->Allocate();
    this->Outliers->CopyResults(outliers, original);
  }

  // The core's results, from compact ids to input ids.
  void CopyResults(const solt::LocalTriangulation& lt, const std::vector<vtkIdType>& original)
  {
    this->Allocate();
    const auto& normals = lt.GetNormals();
    const auto& lengths = lt.GetLengthScales();
    float* nOut = this->Normals->GetPointer(0);
    float* lOut = this->LengthScales->GetPointer(0);
    for (solt::Index i = 0; i < lt.GetNumberOfPoints(); ++i)
    {
      const vtkIdType o = original[i];
      for (int c = 0; c < 3; ++c)
      {
        nOut[3 * o + c] = static_cast<float>(normals[3 * static_cast<std::size_t>(i) + c]);
      }
      lOut[o] = static_cast<float>(lengths[i]);
    }
    // 32-bit cell storage when the connectivity fits (halves the output's largest array).
    const std::int64_t numTris = lt.GetNumberOfTriangles();
    if (3 * numTris < static_cast<std::int64_t>(std::numeric_limits<std::int32_t>::max()))
    {
      SetTriangleCells<vtkTypeInt32Array>(this->Polys, lt, original);
    }
    else
    {
      SetTriangleCells<vtkTypeInt64Array>(this->Polys, lt, original);
    }
    this->Multiplicity->SetNumberOfTuples(numTris);
    std::copy(lt.GetMultiplicity().begin(), lt.GetMultiplicity().end(),
      this->Multiplicity->GetPointer(0));
  }

  void AttachTo(vtkPolyData* output)
  {
    this->Allocate();
    output->SetPolys(this->Polys);
    output->GetPointData()->AddArray(this->LengthScales);
    output->GetPointData()->SetNormals(this->Normals);
    output->GetCellData()->AddArray(this->Multiplicity);
    this->Outliers->AttachTo(output);
  }
};
//------------------------------------------------------------------------------
// The global ranks of a distributed part's points in compact order (none without one).
std::vector<std::int64_t> GlobalRanksOf(
  const SOLTSurfaceContext* context, const SOLTFinitePoints& finite)
{
  std::vector<std::int64_t> ranks;
  for (std::size_t i = 0; context && i < finite.Original.size(); ++i)
  {
    ranks.push_back(context->GlobalRanks[finite.Original[i]]);
  }
  return ranks;
}

// The fan graph's components from compact to input ids, each named by the input id of
// its lowest (compact) point.
void StoreComponents(const std::vector<solt::Index>& components, const SOLTFinitePoints& finite,
  vtkIdType numPts, std::vector<std::int64_t>* out)
{
  out->assign(static_cast<std::size_t>(numPts), -1);
  for (std::size_t i = 0; i < components.size(); ++i)
  {
    (*out)[finite.Original[i]] = components[i] < 0 ? -1 : finite.Original[components[i]];
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkSOLTSurface::vtkSOLTSurface()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkSOLTSurface::~vtkSOLTSurface()
{
  this->SetLocator(nullptr);
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
int vtkSOLTSurface::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkSOLTSurface::ValidatePoints(const SOLTFinitePoints& finite, vtkIdType numPts)
{
  if (finite.Skipped > 0)
  {
    vtkWarningMacro(<< finite.Skipped << " of " << numPts
                    << " points have NaN or Inf coordinates; they are skipped (no triangles, "
                       "zero normal).");
  }
  const vtkIdType n = finite.GetNumberOfPoints();
  if (n < 3)
  {
    vtkWarningMacro("Only " << n << " valid point(s): at least 3 are needed for a triangle.");
    return false;
  }
  if (!std::isfinite(finite.Extent))
  {
    vtkErrorMacro("Coordinates span more than the double range; nothing done.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkSOLTSurface::ValidateParameters(vtkIdType n, int* numberOfNeighbors,
  int* minimumMultiplicity)
{
  int k = this->NumberOfNeighbors;
  if (k < 3 || k > solt::LocalTriangulation::MaxNeighbors)
  {
    const int clamped = std::max(3, std::min(solt::LocalTriangulation::MaxNeighbors, k));
    vtkWarningMacro("NumberOfNeighbors " << k << " is outside [3, "
                                         << solt::LocalTriangulation::MaxNeighbors
                                         << "]; using " << clamped << ".");
    k = clamped;
  }
  if (this->NeighborhoodMode == K_NEAREST && k > n - 1)
  {
    vtkWarningMacro("NumberOfNeighbors " << k << " exceeds the " << n - 1
                                         << " other valid points; using " << n - 1 << ".");
    k = static_cast<int>(n - 1);
  }
  int minMult = this->MinimumMultiplicity;
  if (minMult < 1 || minMult > 3)
  {
    const int clamped = std::max(1, std::min(3, minMult));
    vtkWarningMacro("MinimumMultiplicity " << minMult << " is outside [1, 3]; using " << clamped
                                           << ".");
    minMult = clamped;
  }
  *numberOfNeighbors = k;
  *minimumMultiplicity = minMult;
  if (this->NeighborhoodMode == RADIUS && !(this->Radius >= 0.0))
  {
    vtkErrorMacro("Radius " << this->Radius
                            << " is invalid in radius mode: use a positive radius, or 0 for "
                               "automatic.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkSOLTSurface::ValidateDenoiseParameters(double* strength, int* iterations)
{
  if (std::isnan(this->DenoiseStrength))
  {
    vtkErrorMacro("DenoiseStrength is NaN: use a value in [0, " << solt::Denoising::MaximumStrength
                                                                << "] local spacings.");
    return false;
  }
  *strength = std::max(0.0, std::min(solt::Denoising::MaximumStrength, this->DenoiseStrength));
  if (*strength != this->DenoiseStrength)
  {
    vtkWarningMacro("DenoiseStrength " << this->DenoiseStrength << " is outside [0, "
                                       << solt::Denoising::MaximumStrength << "]; using "
                                       << *strength << ".");
  }
  *iterations =
    std::max(1, std::min(solt::Denoising::MaximumIterations, this->DenoiseIterations));
  if (*iterations != this->DenoiseIterations)
  {
    vtkWarningMacro("DenoiseIterations " << this->DenoiseIterations << " is outside [1, "
                                         << solt::Denoising::MaximumIterations << "]; using "
                                         << *iterations << ".");
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkSOLTSurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->ResetResults();
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }
  // Distributed when the ranks run this filter together: several processes, and the
  // pipeline asks each for one piece of several (a filter run on one rank alone, say
  // inside another filter, asks for the whole data: 1 piece).
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (this->Controller && this->Controller->GetNumberOfProcesses() > 1 &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1)
  {
    return this->RequestDistributed(input, output, outInfo);
  }
  if (this->NumberOfTiles > 1)
  {
    return this->RequestTiled(input, output, outInfo);
  }
  return this->RunPipeline(input, output, outInfo, nullptr);
}

//------------------------------------------------------------------------------
int vtkSOLTSurface::RunPipeline(vtkPointSet* input, vtkPolyData* output, vtkInformation* outInfo,
  const SOLTSurfaceContext* context)
{
  const vtkIdType numPts = input->GetNumberOfPoints();
  if (!this->CheckInputSize(input, outInfo))
  {
    return 1;
  }

  // Same points, same ids, every input point array passed through (the executive has
  // passed the input's field data already: vtkDemandDrivenPipeline::ExecuteDataStart).
  output->SetPoints(input->GetPoints());
  output->GetPointData()->PassData(input->GetPointData());
  SurfaceArrays arrays(numPts);
  SOLTSurfaceDenoising denoising(this->Denoise, output);

  // Finite points, translated to the bounding-box centre in double precision, in a
  // spatial order that depends only on the coordinates: every stage below works in that
  // order (ties by rank, jitter seeded by rank, orientation from the lowest rank), so the
  // result does not depend on the input order; the outputs are mapped back to input ids.
  solt::Stopwatch clock;
  SOLTFinitePoints finite;
  auto silent = [](const std::string&) {};
  finite.GatherInSpatialOrder(input->GetPoints(), SOLTExecution(this, silent, silent),
    context ? context->Box : nullptr, context ? context->Center : nullptr);
  this->OrderTime = clock.Seconds();
  std::vector<vtkIdType>().swap(finite.Compact); // input id -> compact id: not used here
  if (!this->ValidatePoints(finite, numPts))
  {
    arrays.AttachTo(output);
    return 1;
  }
  const solt::Index n = static_cast<solt::Index>(finite.GetNumberOfPoints());
  int k = 0, minMult = 0;
  if (!this->ValidateParameters(context ? context->CloudSize : n, &k, &minMult))
  {
    arrays.AttachTo(output);
    return 1;
  }

  // Neighbourhoods, from SOLT's bucket grid (default) or the user's locator.
  clock.Restart();
  SOLTNeighborQuery query(finite.XYZ, n, this->Locator);
  solt::Neighborhoods nbrs;
  const bool found =
    this->FindNeighborhoods(query, finite, k, context ? context->Radius : this->Radius, nbrs);
  this->NeighborsTime = clock.Seconds();
  if (!found)
  {
    query.Release();
    arrays.AttachTo(output);
    return 1;
  }
  if (!this->AdaptiveNeighborhoods)
  {
    // Without the sector completion nothing queries the grid before the small pieces
    // (which resume it): freed through the planes, the fans and the merge.
    query.Suspend();
  }

  // Optional denoising (Core/Denoising.h), progress 0.3 to 0.32: the fans use the moved
  // points; the neighbourhoods stay those of the input points (docs/design/denoising.md).
  solt::DenoisingOptions denoiseOptions;
  if (this->Denoise)
  {
    if (!this->ValidateDenoiseParameters(&denoiseOptions.Strength, &denoiseOptions.Iterations) ||
      !denoising.Run(this, finite, nbrs, nullptr, denoiseOptions, 0.3, 0.32, &this->DenoiseTime))
    {
      arrays.AttachTo(output);
      return 1;
    }
  }

  // The core: tangent planes, fans, merge, orientation.
  solt::LocalTriangulation solt(
    denoising.Positions(finite), nullptr, n, nbrs, this->TriangulationOptions(minMult));
  // Sector completion and the isolated small pieces query the same grid or locator as
  // the neighbourhoods (built on the input positions, also when denoising moved them).
  const solt::CandidateSearch search = [&query](solt::Index p, int count, solt::Index* ids) {
    bool truncated;
    return query.Find(p, count, -1.0, ids, &truncated);
  };
  if (this->AdaptiveNeighborhoods)
  {
    solt.SetCandidateSearch(search);
  }
  // A distributed part: the whole cloud's ranks for the jitter, its outlier statistics.
  const std::vector<std::int64_t> hashIds = GlobalRanksOf(context, finite);
  solt.SetHashIds(context ? hashIds.data() : nullptr);
  solt::OutlierDetectionOptions outlierOptions;
  outlierOptions.Threshold = this->OutlierThreshold;
  outlierOptions.CloudMedianSpacing = context ? context->CloudMedianSpacing : -1.0;
  outlierOptions.CloudMedianSpread = context ? context->CloudMedianSpread : -1.0;
  solt::OutlierDetection outliers(
    denoising.Positions(finite), solt.GetNormals().data(), n, nbrs, outlierOptions);
  const StageTimes times{ &this->TangentPlaneTime, &this->OutlierTime, &this->FanTime,
    &this->MergeTime, &this->OrientationTime };
  std::vector<solt::Index> components(context && context->Components ? n : 0, -1);
  const StageOptions stages{ this->RemoveOutliers, this->OrientNormals, query.IsThreadSafe(),
    this->Denoise ? 0.32 : 0.3, search, &query, components.empty() ? nullptr : components.data(),
    context ? context->CloudSize : 0, &finite, input->GetPoints(),
    this->Locator ? nullptr : &finite.XYZ };
  bool ok = RunLocalTriangulation(this, solt, outliers, stages, times);
  if (ok && !components.empty())
  {
    StoreComponents(components, finite, numPts, context->Components);
  }
  query.Release();
  if (ok)
  {
    denoising.SetOutputPoints(output, input->GetPoints(), finite);
    // The rows, the compact points and the spacings have no reader left: freed before
    // the output arrays are allocated (about 108 bytes per point at k = 16), so that
    // the copy of the results does not hold them on top of the merge's state.
    nbrs.Release();
    solt::LargeVector<double>().swap(finite.XYZ);
    outliers.ReleaseSpacings();
    arrays.CopyResults(solt, finite.Original);
    arrays.CopyOutliers(outliers, finite.Original);
    this->NumberOfOutliers = outliers.GetNumberOfOutliers();
    this->OutlierMedianSpread = outliers.GetMedianSpread();
    this->CloudIsVolume = outliers.IsVolume();
    this->NumberOfRejectedTriangles = solt.GetNumberOfRejectedTriangles();
  }
  arrays.AttachTo(output);
  if (!ok)
  {
    return 1;
  }

  this->WarnAboutResult(solt, n);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSOLTSurface::ResetResults()
{
  this->NeighborsTime = this->TangentPlaneTime = this->FanTime = this->MergeTime =
    this->OrientationTime = this->EffectiveRadius = this->DenoiseTime = this->OrderTime = 0.0;
  this->OutlierTime = this->PartitionTime = this->HaloTime = 0.0;
  this->NumberOfOwnedPoints = this->NumberOfHaloPoints = 0;
  this->NumberOfOutliers = this->NumberOfRejectedTriangles = 0;
  this->OutlierMedianSpread = 0.0;
  this->CloudIsVolume = false;
}

//------------------------------------------------------------------------------
solt::LocalTriangulationOptions vtkSOLTSurface::TriangulationOptions(int minimumMultiplicity) const
{
  solt::LocalTriangulationOptions options;
  options.TangentThreshold = this->TangentThreshold;
  options.DegeneracyTolerance = this->DegeneracyTolerance;
  options.MinimumMultiplicity = minimumMultiplicity;
  options.TriangleGuard = this->TriangleGuard;
  options.SheetSeparation = this->SheetSeparation;
  return options;
}

//------------------------------------------------------------------------------
bool vtkSOLTSurface::FindNeighborhoods(SOLTNeighborQuery& query, const SOLTFinitePoints& finite,
  int k, double radius, solt::Neighborhoods& nbrs)
{
  const solt::Index n = static_cast<solt::Index>(finite.GetNumberOfPoints());
  if (this->NeighborhoodMode == K_NEAREST)
  {
    return SOLTFindKNearest(this, query, n, k, nbrs);
  }
  return SOLTFindRadiusNeighborhoods(
    this, query, finite.XYZ.data(), n, radius, this->RadiusFactor, nbrs, &this->EffectiveRadius);
}

//------------------------------------------------------------------------------
bool vtkSOLTSurface::CheckInputSize(vtkPointSet* input, vtkInformation* outInfo)
{
  const vtkIdType numPts = input->GetNumberOfPoints();
  if (numPts <= 0 || !input->GetPoints())
  {
    // An empty piece is normal in a distributed (MPI) run: no warning then.
    if (outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1)
    {
      vtkDebugMacro("Empty piece: no points to triangulate.");
    }
    else
    {
      vtkWarningMacro("Empty input: no points to triangulate.");
    }
    return false;
  }
  if (numPts >= static_cast<vtkIdType>(std::numeric_limits<solt::Index>::max()))
  {
    vtkErrorMacro("Input has " << numPts << " points; at most "
                               << std::numeric_limits<solt::Index>::max() - 1
                               << " are supported.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkSOLTSurface::WarnAboutResult(const solt::LocalTriangulation& lt, vtkIdType n)
{
  const solt::Index degenerate = lt.GetNumberOfDegeneratePoints();
  this->WarnAboutOutliers(n);
  if (this->RemoveOutliers && this->NumberOfOutliers == n)
  {
    // WarnAboutOutliers said why there is no triangle.
  }
  else if (lt.GetNumberOfTriangles() == 0)
  {
    vtkWarningMacro("No triangles: the points are coincident or collinear, or too sparse for "
                    "the chosen neighbourhood.");
  }
  else if (degenerate > 0)
  {
    vtkWarningMacro(<< degenerate << " points have a collinear or coincident neighbourhood "
                                     "and no tangent plane (zero normal).");
  }
}

//------------------------------------------------------------------------------
void vtkSOLTSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NeighborhoodMode: "
     << (this->NeighborhoodMode == K_NEAREST ? "KNearest" : "Radius") << "\n";
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "RadiusFactor: " << this->RadiusFactor << "\n";
  os << indent << "TangentThreshold: " << this->TangentThreshold << "\n";
  os << indent << "DegeneracyTolerance: " << this->DegeneracyTolerance << "\n";
  os << indent << "MinimumMultiplicity: " << this->MinimumMultiplicity << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "NumberOfTiles: " << this->NumberOfTiles << "\n";
  os << indent << "OrientNormals: " << (this->OrientNormals ? "On" : "Off") << "\n";
  os << indent << "RemoveOutliers: " << (this->RemoveOutliers ? "On" : "Off") << "\n";
  os << indent << "OutlierThreshold: " << this->OutlierThreshold << "\n";
  os << indent << "TriangleGuard: " << this->TriangleGuard << "\n";
  os << indent << "NumberOfOutliers: " << this->NumberOfOutliers << "\n";
  os << indent << "NumberOfRejectedTriangles: " << this->NumberOfRejectedTriangles << "\n";
  os << indent << "OutlierTime: " << this->OutlierTime << "\n";
  os << indent << "SheetSeparation: " << (this->SheetSeparation ? "On" : "Off") << "\n";
  os << indent << "AdaptiveNeighborhoods: " << (this->AdaptiveNeighborhoods ? "On" : "Off")
     << "\n";
  os << indent << "Locator: " << this->Locator << "\n";
  os << indent << "Denoise: " << (this->Denoise ? "On" : "Off") << "\n";
  os << indent << "DenoiseStrength: " << this->DenoiseStrength << "\n";
  os << indent << "DenoiseIterations: " << this->DenoiseIterations << "\n";
  os << indent << "EffectiveRadius: " << this->EffectiveRadius << "\n";
  os << indent << "OrderTime: " << this->OrderTime << "\n";
  os << indent << "NeighborsTime: " << this->NeighborsTime << "\n";
  os << indent << "DenoiseTime: " << this->DenoiseTime << "\n";
  os << indent << "TangentPlaneTime: " << this->TangentPlaneTime << "\n";
  os << indent << "FanTime: " << this->FanTime << "\n";
  os << indent << "MergeTime: " << this->MergeTime << "\n";
  os << indent << "OrientationTime: " << this->OrientationTime << "\n";
}

//------------------------------------------------------------------------------
void vtkSOLTSurface::SetTriangleGuard(double guard)
{
  double g = guard;
  if (!(g == 0.0 || (g >= 1.0 && g <= 100.0)))
  {
    g = !(g > 0.0) ? 0.0 : std::max(1.0, std::min(100.0, g)); // NaN and negatives: off
    vtkWarningMacro("TriangleGuard " << guard << " is neither 0 (off) nor in [1, 100]; using "
                                     << g << ".");
  }
  if (this->TriangleGuard != g)
  {
    this->TriangleGuard = g;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkSOLTSurface::WarnAboutOutliers(vtkIdType n)
{
  const vtkIdType flagged = this->NumberOfOutliers;
  const char* effect = this->RemoveOutliers ? "" : " (RemoveOutliers is off: they are kept)";
  if (flagged == n && this->CloudIsVolume)
  {
    vtkWarningMacro("All " << n << " points were flagged as outliers: the neighbourhoods "
                    "fill a volume, not a surface (median spread along the normal "
                    << this->OutlierMedianSpread << " of the scatter, a sampled surface "
                    "gives below 0.05): noise larger than the spacing, or no surface"
                    << (this->RemoveOutliers ? "; no triangles" : effect) << ".");
  }
  else if (flagged == n)
  {
    vtkWarningMacro("All " << n << " points were flagged as outliers: the cloud shows no "
                                   "surface"
                           << (this->RemoveOutliers ? ", no triangles" : effect) << ".");
  }
  else if (flagged > 0.3 * static_cast<double>(n))
  {
    vtkWarningMacro(<< flagged << " of " << n << " points (more than 30%) were flagged as "
                                                 "outliers"
                    << effect << "; check the cloud or raise OutlierThreshold.");
  }
}
