// SPDX-License-Identifier: BSD-3-Clause
#include "vtkResamplingMetrics.h"

#include "Core/LocalTriangulation.h"
#include "Core/ResamplingMetrics.h"
#include "Core/Stopwatch.h"
#include "Core/WindingNumberVolume.h"

#include "SOLTBatchedFor.h"
#include "SOLTExecution.h"
#include "SOLTFinitePoints.h"
#include "SOLTNeighborQuery.h"
#include "SOLTPolyDataSoup.h"
#include "vtkCallbackCommand.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSOLTSurface.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

vtkStandardNewMacro(vtkResamplingMetrics);
vtkCxxSetObjectMacro(vtkResamplingMetrics, Controller, vtkMultiProcessController);

namespace
{
// The core stages' execution: this filter's threads, progress, abort and messages.
solt::Execution FilterExecution(vtkAlgorithm* self)
{
  return SOLTExecution(
    self, [self](const std::string& text) { vtkWarningWithObjectMacro(self, << text); },
    [self](const std::string& text) { vtkErrorWithObjectMacro(self, << text); });
}

// The filter's VolumeEstimate (a protected aggregate of the same fields) from the core's.
template <typename Estimate>
Estimate FromCore(const solt::VolumeEstimate& e)
{
  return { e.Volume, e.Ambiguity, e.Exact, e.Valid, e.OnGrid };
}

// ... and back.
template <typename Estimate>
solt::VolumeEstimate ToCore(const Estimate& e)
{
  return { e.Volume, e.Ambiguity, e.Exact, e.Valid, e.OnGrid };
}

// A SOLT reconstruction as a weighted soup: compact points (translated), triangles on
// them, weights Multiplicity / 3.
struct ReconstructionSoup
{
  SOLTFinitePoints Points;
  solt::LargeVector<std::int32_t> Triangles; // huge pages: no fault per 4 KiB page
  solt::LargeVector<double> Weights;
};

// The stages of vtkSOLTSurface (RunLocalTriangulation) with `solt`'s settings, minus the
// outlier stage (its scores, exclusion and small pieces) and the output arrays: the fans
// of vtkSOLTSurface with RemoveOutliers off, in the same spatial order, so the same
// triangles and multiplicities. `solt` is never executed: its progress (0 to 0.95, relayed
// by the caller's observer) and abort flag are the batches'. False on abort or when there
// is nothing to triangulate.
bool Reconstruct(vtkSOLTSurface* solt, vtkPoints* points, ReconstructionSoup* out)
{
  auto silent = [](const std::string&) {};
  out->Points.GatherInSpatialOrder(points, SOLTExecution(solt, silent, silent));
  const solt::Index n = static_cast<solt::Index>(out->Points.GetNumberOfPoints());
  const int k = std::min<int>(solt->GetNumberOfNeighbors(), n - 1);
  if (k < 3 || !std::isfinite(out->Points.Extent))
  {
    return false; // too few points, or a span beyond the double range (no grid)
  }
  SOLTNeighborQuery query(out->Points.XYZ, n, nullptr);
  solt::Neighborhoods nbrs;
  if (!SOLTFindKNearest(solt, query, n, k, nbrs))
  {
    return false;
  }
  solt::LocalTriangulationOptions options;
  options.TangentThreshold = solt->GetTangentThreshold();
  options.DegeneracyTolerance = solt->GetDegeneracyTolerance();
  options.MinimumMultiplicity = std::max(1, std::min(3, solt->GetMinimumMultiplicity()));
  options.TriangleGuard = solt->GetTriangleGuard();
  options.SheetSeparation = solt->GetSheetSeparation();
  using LT = solt::LocalTriangulation;
  LT lt(out->Points.XYZ.data(), nullptr, n, nbrs, options);
  if (solt->GetAdaptiveNeighborhoods())
  {
    lt.SetCandidateSearch([&query](solt::Index p, int count, solt::Index* ids) {
      bool truncated;
      return query.Find(p, count, -1.0, ids, &truncated);
    });
  }
  auto stage = [&lt](void (LT::*f)(solt::Index, solt::Index)) {
    return [&lt, f](vtkIdType b, vtkIdType e) {
      (lt.*f)(static_cast<solt::Index>(b), static_cast<solt::Index>(e));
    };
  };
  bool ok = SOLTBatchedFor(solt, n, 0.3, 0.4, stage(&LT::ComputeTangentPlanes)) &&
    SOLTBatchedFor(solt, n, 0.4, 0.42, stage(&LT::SeparateSheets)) &&
    SOLTBatchedFor(solt, n, 0.42, 0.62, stage(&LT::BuildFans)) &&
    SOLTBatchedFor(solt, lt.CollectOpenFans(), 0.62, 0.66, query.IsThreadSafe(),
      stage(&LT::WidenOpenFans)) &&
    SOLTBatchedFor(solt, n, 0.66, 0.68, stage(&LT::ComputeGuardLengths)) &&
    SOLTBatchedFor(solt, n, 0.68, 0.7, stage(&LT::GuardFans)) &&
    SOLTBatchedFor(solt, n, 0.7, 0.7, stage(&LT::ApplySheetNormals));
  query.Release();
  if (!ok)
  {
    return false;
  }
  lt.ReleaseFanBuffers();
  ok = SOLTBatchedFor(solt, n, 0.7, 0.75, stage(&LT::CountProposals));
  if (ok)
  {
    lt.PrepareProposalBuckets();
  }
  ok = ok && SOLTBatchedFor(solt, n, 0.75, 0.8, stage(&LT::FillProposals)) &&
    SOLTBatchedFor(solt, n, 0.8, 0.85, stage(&LT::SortProposalBuckets));
  if (ok)
  {
    lt.PrepareTriangles();
  }
  ok = ok && SOLTBatchedFor(solt, n, 0.85, 0.9, stage(&LT::EmitTriangles));
  if (!ok)
  {
    return false;
  }
  lt.ReleaseProposals();
  if (solt->GetOrientNormals())
  {
    lt.OrientNormals();
    ok = SOLTBatchedFor(solt, lt.GetNumberOfTriangles(), 0.9, 0.95,
      [&lt](vtkIdType b, vtkIdType e) { lt.OrientTriangles(b, e); });
  }
  const auto& triangles = lt.GetTriangles();
  const auto& multiplicity = lt.GetMultiplicity();
  out->Triangles.assign(triangles.begin(), triangles.end());
  out->Weights.resize(multiplicity.size());
  std::transform(multiplicity.begin(), multiplicity.end(), out->Weights.begin(),
    [](std::uint8_t m) { return m / 3.0; });
  return ok;
}

// Whether the two point sets together span less than the double range on every axis (the
// grids of the metrics need a finite extent).
bool FiniteSpan(const double* a, vtkIdType na, const double* b, vtkIdType nb)
{
  double lo[3] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  for (const auto& set : { std::make_pair(a, na), std::make_pair(b, nb) })
  {
    for (vtkIdType i = 0; i < set.second; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        lo[j] = std::min(lo[j], set.first[3 * i + j]);
        hi[j] = std::max(hi[j], set.first[3 * i + j]);
      }
    }
  }
  return std::isfinite(hi[0] - lo[0]) && std::isfinite(hi[1] - lo[1]) &&
    std::isfinite(hi[2] - lo[2]);
}

// Output port 0: one row, every metric a named column (distances also in percent of D).
void AddMetricColumns(vtkTable* table, vtkIdType nRef, vtkIdType nRes,
  const solt::ResamplingMetricsValues& m, const solt::VolumePreservation& v)
{
  const double D = m.Diagonal > 0.0 ? m.Diagonal : 1.0;
  auto column = [table](const std::string& name, double value) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->InsertNextValue(value);
    table->AddColumn(a);
  };
  auto distance = [&](const std::string& name, double value) {
    column(name, value);
    column(name + "Percent", 100.0 * value / D);
  };
  column("ReferencePoints", static_cast<double>(nRef));
  column("ResultPoints", static_cast<double>(nRes));
  column("Diagonal", m.Diagonal);
  distance("ChamferDistance", m.ChamferDistance);
  column("ChamferSquaredPaper", m.ChamferSquaredPaper);
  distance("HausdorffDistance", m.HausdorffDistance);
  distance("Hausdorff99Distance", m.Hausdorff99Distance);
  distance("PointToSurfaceMean", m.PointToSurfaceMean);
  distance("PointToSurfaceMax", m.PointToSurfaceMax);
  distance("Coverage", m.Coverage);
  distance("SurfaceChamferDistance", m.SurfaceChamferDistance);
  column("Uniformity", m.Uniformity);
  distance("MeanNearestNeighbor", m.MeanNearestNeighbor);
  distance("StdNearestNeighbor", m.StdNearestNeighbor);
  distance("MinNearestNeighbor", m.MinNearestNeighbor);
  column("SurfaceArea", m.SurfaceArea);
  column("RelativeRadius", m.RelativeRadius);
  column("CompressionRatio", m.CompressionRatio);
  column("ReferenceVolume", v.ReferenceVolume);
  column("ResultVolume", v.ResultVolume);
  column("VolumeError", v.Error);
  column("VolumeAmbiguity", v.Ambiguity);
  column("ReferenceVolumeExact", v.ReferenceExact);
}

// Output port 0's triangle-quality columns (NaN without triangles).
void AddTriangleColumns(vtkTable* table, const solt::TriangleQuality& q)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool some = q.Triangles > 0;
  auto column = [table](const char* name, double value) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    table->AddColumn(a);
  };
  column("ResultTriangles", static_cast<double>(q.Triangles));
  column("MinimumAngle", some ? q.MinimumAngle : nan);
  column("MeanMinimumAngle", some ? q.MeanMinimumAngle : nan);
  column("MinimumAngleAbove20Percent", some ? q.Above20Percent : nan);
  column("MinimumAngleAbove30Percent", some ? q.Above30Percent : nan);
  column("MeanTriangleArea", some ? q.MeanArea : nan);
}

// Output port 2: the relative triangle-area histogram (no rows without triangles).
void AddAreaHistogramColumns(vtkTable* histogram, const solt::TriangleQuality& q)
{
  vtkNew<vtkDoubleArray> lower, upper, mid, count, fraction;
  lower->SetName("BinLower");
  upper->SetName("BinUpper");
  mid->SetName("BinCenter");
  count->SetName("Count");
  fraction->SetName("Fraction");
  const int bins = q.Triangles > 0 ? static_cast<int>(q.AreaCounts.size()) : 0;
  for (int b = 0; b < bins; ++b)
  {
    lower->InsertNextValue(b * q.BinWidth);
    upper->InsertNextValue((b + 1) * q.BinWidth);
    mid->InsertNextValue((b + 0.5) * q.BinWidth);
    count->InsertNextValue(q.AreaCounts[b]);
    fraction->InsertNextValue(q.AreaCounts[b] / static_cast<double>(q.Triangles));
  }
  for (vtkDoubleArray* a : { lower.Get(), upper.Get(), mid.Get(), count.Get(), fraction.Get() })
  {
    histogram->AddColumn(a);
  }
}

// The result's triangles (its polygons, fan-triangulated, on finite points).
solt::TriangleQuality ResultTriangleQuality(vtkPointSet* result, const double* center)
{
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(result);
  if (!mesh || mesh->GetNumberOfPolys() == 0)
  {
    return solt::TriangleQuality();
  }
  SOLTPolyDataSoup soup;
  soup.Gather(mesh, false, center);
  return solt::MeasureTriangles(soup.Soup.Points.data(), soup.Soup.Triangles.data(),
    soup.Soup.GetNumberOfTriangles());
}

// Output port 1: the histogram's bins and counts.
void AddHistogramColumns(vtkTable* histogram, const solt::DistanceHistogram& h)
{
  vtkNew<vtkDoubleArray> lower, upper, mid, count;
  lower->SetName("BinLower");
  upper->SetName("BinUpper");
  mid->SetName("BinCenter");
  count->SetName("Count");
  const double width = h.Width;
  const int bins = static_cast<int>(h.Counts.size());
  for (int b = 0; b < bins; ++b)
  {
    lower->InsertNextValue(b * width);
    upper->InsertNextValue((b + 1) * width);
    mid->InsertNextValue((b + 0.5) * width);
    count->InsertNextValue(h.Counts[b]);
  }
  histogram->AddColumn(lower);
  histogram->AddColumn(upper);
  histogram->AddColumn(mid);
  histogram->AddColumn(count);
}
} // namespace

//------------------------------------------------------------------------------
vtkResamplingMetrics::vtkResamplingMetrics()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkResamplingMetrics::~vtkResamplingMetrics()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
void vtkResamplingMetrics::WriteTables(vtkTable* table, vtkTable* histogram,
  vtkTable* areaHistogram, vtkIdType nRef, vtkIdType nRes, const solt::ResamplingMetricsValues& m,
  const VolumeEstimate& refVolume, const VolumeEstimate& resVolume,
  const solt::TriangleQuality& quality, const solt::DistanceHistogram& distances)
{
  AddMetricColumns(
    table, nRef, nRes, m, solt::CompareVolumes(ToCore(refVolume), ToCore(resVolume)));
  AddTriangleColumns(table, quality);
  AddHistogramColumns(histogram, distances);
  AddAreaHistogramColumns(areaHistogram, quality);
}

//------------------------------------------------------------------------------
int vtkResamplingMetrics::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkResamplingMetrics::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* reference = vtkPointSet::GetData(inputVector[0]);
  vtkPointSet* result = vtkPointSet::GetData(inputVector[1]);
  vtkTable* table = vtkTable::GetData(outputVector, 0);
  vtkTable* histogram = vtkTable::GetData(outputVector, 1);
  vtkTable* areaHistogram = vtkTable::GetData(outputVector, 2);
  this->MetricsTime = this->VolumeTime = this->ReconstructionTime = 0.0;
  if (!reference || !result)
  {
    vtkErrorMacro("Both a Reference (port 0) and a Result (port 1) point set are required.");
    return 1;
  }
  // Distributed when the ranks run this filter together: several processes, and the
  // pipeline asks this rank for one piece of several (a run on one rank alone asks for one).
  if (this->Controller && this->Controller->GetNumberOfProcesses() > 1 &&
    outputVector->GetInformationObject(0)->Get(
      vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1)
  {
    return this->RequestDistributed(reference, result, table, histogram, areaHistogram);
  }

  // Finite points, everything translated by the reference's bounding-box centre; the
  // reference's triangles (its polygons, fan-triangulated, on finite points), weighted by
  // Multiplicity / 3 when it has that array (one value per cell), as SOLT output does.
  SOLTPolyDataSoup refSurface;
  refSurface.CellMultiplicityOnly = true;
  refSurface.Gather(reference, true);
  if (refSurface.InvalidCells > 0)
  {
    vtkWarningMacro(<< refSurface.InvalidCells
                    << " reference polygons name points it does not have; they are skipped.");
  }
  const solt::TriangleSoup& refSoup = refSurface.Soup;
  SOLTFinitePoints resPoints;
  resPoints.Gather(result->GetPoints(), refSoup.Center);
  if (refSurface.SkippedPoints + resPoints.Skipped > 0)
  {
    vtkWarningMacro(<< refSurface.SkippedPoints << " reference and " << resPoints.Skipped
                    << " result points have NaN or Inf coordinates; they are skipped.");
  }
  const vtkIdType nRef = refSoup.GetNumberOfPoints();
  const vtkIdType nRes = resPoints.GetNumberOfPoints();
  if (nRef < 1 || nRes < 2)
  {
    vtkErrorMacro("The reference needs at least 1 valid point and the result at least 2 (got "
      << nRef << " and " << nRes << "); no metrics.");
    return 1;
  }
  const vtkIdType limit = std::numeric_limits<solt::ResamplingMetrics::Index>::max() - 1;
  if (nRef > limit || nRes > limit)
  {
    vtkErrorMacro("At most " << limit << " points per input are supported.");
    return 1;
  }
  const double* ref = refSoup.Points.data();
  const double* res = resPoints.XYZ.data();
  if (!FiniteSpan(ref, nRef, res, nRes))
  {
    vtkErrorMacro("The coordinates span more than the double range; no metrics.");
    return 1;
  }
  const std::int64_t nTris = refSoup.GetNumberOfTriangles();

  const solt::Execution execution = FilterExecution(this);
  solt::Stopwatch clock;
  solt::ResamplingMetrics metrics(ref, static_cast<solt::ResamplingMetrics::Index>(nRef),
    refSoup.Triangles.data(), nTris, res, static_cast<solt::ResamplingMetrics::Index>(nRes),
    this->CoverageSamples, static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->Seed)));
  this->UpdateProgress(0.05);
  const double stages[4] = { 0.05, 0.35, 0.5, 0.65 };
  if (!metrics.Compute(execution, stages))
  {
    return 1;
  }
  const solt::ResamplingMetricsValues m = metrics.Finish();
  this->MetricsTime = clock.Seconds();
  clock.Restart();

  // Volume preservation (Core/WindingNumberVolume.h): the reference's exact volume when it
  // is a closed, consistently oriented mesh, else the winding-number volume of its
  // triangles or, without triangles, of its SOLT; the result's is always that of its SOLT.
  VolumeEstimate refVolume, resVolume;
  if (this->ComputeVolume)
  {
    refVolume = nTris > 0
      ? this->SurfaceVolumeOf(ref, refSoup.Triangles.data(),
          refSoup.HasMultiplicity ? refSoup.Weights.data() : nullptr, nTris, 0.65, 0.75)
      : this->ReconstructedVolume(ref, nRef, 0.65, 0.8);
    // Like with like: a reference volume from the grid (which the cells the surface cuts
    // bias by about 0.1%) is compared with the result's on the grid too.
    resVolume = this->ReconstructedVolume(res, nRes, 0.8, 0.98, !refVolume.OnGrid);
    this->VolumeTime = clock.Seconds();
    if (this->GetAbortExecute())
    {
      return 1;
    }
  }

  this->WriteTables(table, histogram, areaHistogram, nRef, nRes, m, refVolume, resVolume,
    ResultTriangleQuality(result, refSoup.Center),
    metrics.GetNearestNeighborHistogram(this->NumberOfHistogramBins));
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkResamplingMetrics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CoverageSamples: " << this->CoverageSamples << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "NumberOfHistogramBins: " << this->NumberOfHistogramBins << "\n";
  os << indent << "ComputeVolume: " << this->ComputeVolume << "\n";
  os << indent << "VolumeResolution: " << this->VolumeResolution << "\n";
  os << indent << "VolumeNeighbors: " << this->VolumeNeighbors << "\n";
  os << indent << "MetricsTime: " << this->MetricsTime << "\n";
  os << indent << "VolumeTime: " << this->VolumeTime << "\n";
  os << indent << "ReconstructionTime: " << this->ReconstructionTime << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}

//------------------------------------------------------------------------------
vtkResamplingMetrics::VolumeEstimate vtkResamplingMetrics::SurfaceVolumeOf(const double* points,
  const int* triangles, const double* weights, std::int64_t nTriangles, double p0, double p1)
{
  return FromCore<VolumeEstimate>(solt::SurfaceVolume(points, triangles, weights, nTriangles,
    this->VolumeResolution, FilterExecution(this), p0, p1));
}

//------------------------------------------------------------------------------
vtkResamplingMetrics::VolumeEstimate vtkResamplingMetrics::SoupVolume(const double* points,
  const int* triangles, const double* weights, std::int64_t nTriangles, double p0, double p1,
  bool closeUp)
{
  return FromCore<VolumeEstimate>(solt::ReconstructionVolume(points, triangles, weights,
    nTriangles, this->VolumeResolution, FilterExecution(this), p0, p1, closeUp));
}

//------------------------------------------------------------------------------
vtkResamplingMetrics::VolumeEstimate vtkResamplingMetrics::ReconstructedVolume(
  const double* points, vtkIdType n, double p0, double p1, bool closeUp)
{
  if (n < 8)
  {
    return VolumeEstimate(); // too few points to enclose anything
  }
  // The points as they are (no copy): the gather below reads them once, in spatial order.
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetArray(const_cast<double*>(points), 3 * n, 1);
  vtkNew<vtkPoints> pts;
  pts->SetData(xyz);
  // A default vtkSOLTSurface's settings, k = VolumeNeighbors (Reconstruct: its stages
  // without the outlier stage). Its progress becomes this filter's, in [p0, (p0 + p1) / 2],
  // and an abort requested of this filter (by an observer of that progress) stops it.
  vtkNew<vtkSOLTSurface> solt;
  solt->SetNumberOfNeighbors(this->VolumeNeighbors);
  struct Forward
  {
    vtkResamplingMetrics* Self;
    double From, To;
  } forward{ this, p0, p0 + 0.5 * (p1 - p0) };
  vtkNew<vtkCallbackCommand> relay;
  relay->SetClientData(&forward);
  relay->SetCallback([](vtkObject* caller, unsigned long, void* client, void* call) {
    auto f = static_cast<Forward*>(client);
    if (!f->Self->GetAbortExecute()) // stopping: no more progress events
    {
      f->Self->UpdateProgress(f->From + (f->To - f->From) * *static_cast<double*>(call));
    }
    if (f->Self->GetAbortExecute())
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  });
  solt->AddObserver(vtkCommand::ProgressEvent, relay);
  solt::Stopwatch clock;
  ReconstructionSoup soup;
  const bool built = Reconstruct(solt, pts, &soup);
  this->ReconstructionTime += clock.Seconds();
  if (this->GetAbortExecute() || !built || soup.Weights.empty())
  {
    return VolumeEstimate();
  }
  this->UpdateProgress(p0 + 0.5 * (p1 - p0));
  if (this->GetAbortExecute())
  {
    return VolumeEstimate();
  }
  return this->SoupVolume(soup.Points.XYZ.data(), soup.Triangles.data(), soup.Weights.data(),
    static_cast<std::int64_t>(soup.Weights.size()), p0 + 0.5 * (p1 - p0), p1, closeUp);
}
