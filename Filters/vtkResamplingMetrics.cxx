// SPDX-License-Identifier: BSD-3-Clause
#include "vtkResamplingMetrics.h"

#include "Core/LargeAllocator.h"
#include "Core/ResamplingMetrics.h"
#include "Core/WindingNumberVolume.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "SOLTBatchedFor.h"
#include "SOLTFinitePoints.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSOLTSurface.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkResamplingMetrics);


//------------------------------------------------------------------------------
vtkResamplingMetrics::vtkResamplingMetrics()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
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
  if (!reference || !result)
  {
    vtkErrorMacro("Both a Reference (port 0) and a Result (port 1) point set are required.");
    return 1;
  }

  // Finite points, everything translated by the reference's bounding-box centre.
  SOLTFinitePoints refPoints, resPoints;
  refPoints.Gather(reference->GetPoints());
  resPoints.Gather(result->GetPoints(), refPoints.Center);
  if (refPoints.Skipped + resPoints.Skipped > 0)
  {
    vtkWarningMacro(<< refPoints.Skipped << " reference and " << resPoints.Skipped
                    << " result points have NaN or Inf coordinates; they are skipped.");
  }
  const solt::LargeVector<double>& ref = refPoints.XYZ;
  const solt::LargeVector<double>& res = resPoints.XYZ;
  const std::vector<vtkIdType>& compactOf = refPoints.Compact;
  const vtkIdType nRef = refPoints.GetNumberOfPoints();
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

  // Reference triangles (polygons fan-triangulated), on valid vertices only.
  solt::LargeVector<solt::ResamplingMetrics::Index> tris;
  std::vector<vtkIdType> triCells; // the polygon each triangle came from
  if (auto pd = vtkPolyData::SafeDownCast(reference))
  {
    auto it = vtkSmartPointer<vtkCellArrayIterator>::Take(pd->GetPolys()->NewIterator());
    vtkIdType npts;
    const vtkIdType* pts;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      it->GetCurrentCell(npts, pts);
      for (vtkIdType k = 1; k + 1 < npts; ++k)
      {
        const vtkIdType a = compactOf[pts[0]], b = compactOf[pts[k]], c = compactOf[pts[k + 1]];
        if (a >= 0 && b >= 0 && c >= 0)
        {
          tris.insert(tris.end(), { static_cast<solt::ResamplingMetrics::Index>(a),
                                    static_cast<solt::ResamplingMetrics::Index>(b),
                                    static_cast<solt::ResamplingMetrics::Index>(c) });
          triCells.push_back(pd->GetNumberOfVerts() + pd->GetNumberOfLines() + it->GetCurrentCellId());
        }
      }
    }
  }
  const std::int64_t nTris = static_cast<std::int64_t>(tris.size() / 3);

  solt::ResamplingMetrics metrics(ref.data(), static_cast<solt::ResamplingMetrics::Index>(nRef),
    tris.data(), nTris, res.data(), static_cast<solt::ResamplingMetrics::Index>(nRes),
    this->CoverageSamples, static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->Seed)));
  this->UpdateProgress(0.05);
  bool ok = SOLTBatchedFor(this, nRes, 0.05, 0.35,
    [&](vtkIdType b, vtkIdType e) { metrics.ResultDistances(static_cast<int>(b), static_cast<int>(e)); });
  ok = ok && SOLTBatchedFor(this, nRef, 0.35, 0.5,
    [&](vtkIdType b, vtkIdType e) { metrics.ReferenceDistances(static_cast<int>(b), static_cast<int>(e)); });
  ok = ok && SOLTBatchedFor(this, metrics.GetNumberOfCoverageSamples(), 0.5, 0.65,
    [&](vtkIdType b, vtkIdType e) { metrics.CoverageDistances(b, e); });
  if (!ok)
  {
    return 1;
  }
  const solt::ResamplingMetricsValues m = metrics.Finish();

  // Volume preservation (Core/WindingNumberVolume.h): the reference's exact volume when it
  // is a closed, consistently oriented mesh, else the winding-number volume of its
  // triangles (weighted by Multiplicity / 3 when it has that array, as SOLT output does)
  // or, without triangles, of its SOLT; the result's is always that of its SOLT.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  VolumeEstimate refVolume, resVolume;
  if (this->ComputeVolume)
  {
    if (nTris > 0)
    {
      bool closed = false;
      const double v = solt::SignedMeshVolume(ref.data(), tris.data(), nTris, &closed);
      if (closed)
      {
        refVolume = { std::fabs(v), 0.0, true, true };
      }
      else
      {
        vtkDataArray* mult = reference->GetCellData()->GetArray("Multiplicity");
        std::vector<double> weights;
        if (mult && mult->GetNumberOfTuples() == reference->GetNumberOfCells())
        {
          weights.reserve(triCells.size());
          for (vtkIdType cell : triCells)
          {
            weights.push_back(mult->GetComponent(cell, 0) / 3.0);
          }
        }
        refVolume = this->SoupVolume(ref.data(), tris.data(), weights.empty() ? nullptr : weights.data(), nTris, 0.65, 0.75);
      }
    }
    else
    {
      refVolume = this->ReconstructedVolume(ref.data(), nRef, 0.65, 0.8);
    }
    resVolume = this->ReconstructedVolume(res.data(), nRes, 0.8, 0.98);
    if (this->GetAbortExecute())
    {
      return 1;
    }
  }
  const double volumeError = refVolume.Valid && resVolume.Valid && refVolume.Volume > 0.0
    ? 100.0 * std::fabs(resVolume.Volume - refVolume.Volume) / refVolume.Volume
    : nan;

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
  column("ReferenceVolume", refVolume.Valid ? refVolume.Volume : nan);
  column("ResultVolume", resVolume.Valid ? resVolume.Volume : nan);
  column("VolumeError", volumeError);
  column("VolumeAmbiguity",
    refVolume.Valid && resVolume.Valid ? std::max(refVolume.Ambiguity, resVolume.Ambiguity) : nan);
  column("ReferenceVolumeExact", refVolume.Valid ? (refVolume.Exact ? 1.0 : 0.0) : nan);

  // Histogram of the result's nearest-neighbour distances over [0, max].
  const auto& nn = metrics.GetNearestNeighborDistances();
  const int bins = this->NumberOfHistogramBins;
  double top = 0.0;
  for (double d : nn)
  {
    top = std::max(top, d);
  }
  const double width = top > 0.0 ? top / bins : 1.0;
  std::vector<double> counts(bins, 0.0);
  for (double d : nn)
  {
    counts[std::min(bins - 1, static_cast<int>(d / width))] += 1.0;
  }
  vtkNew<vtkDoubleArray> lower, upper, mid, count;
  lower->SetName("BinLower");
  upper->SetName("BinUpper");
  mid->SetName("BinCenter");
  count->SetName("Count");
  for (int b = 0; b < bins; ++b)
  {
    lower->InsertNextValue(b * width);
    upper->InsertNextValue((b + 1) * width);
    mid->InsertNextValue((b + 0.5) * width);
    count->InsertNextValue(counts[b]);
  }
  histogram->AddColumn(lower);
  histogram->AddColumn(upper);
  histogram->AddColumn(mid);
  histogram->AddColumn(count);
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
}

//------------------------------------------------------------------------------
vtkResamplingMetrics::VolumeEstimate vtkResamplingMetrics::SoupVolume(const double* points,
  const int* triangles, const double* weights, std::int64_t nTriangles, double p0, double p1)
{
  VolumeEstimate out;
  if (nTriangles <= 0)
  {
    return out;
  }
  solt::WindingNumberVolume wn(points, triangles, weights, nTriangles, this->VolumeResolution);
  if (wn.GetNumberOfCells() == 0)
  {
    return out; // no triangles or a degenerate box
  }
  if (!SOLTBatchedFor(this, wn.GetNumberOfCells(), p0, p1,
        [&](vtkIdType b, vtkIdType e) { wn.Evaluate(b, e); }))
  {
    return out;
  }
  const solt::WindingNumberVolume::Estimate e = wn.Finish();
  out = { e.Volume, e.Ambiguity, false, true };
  return out;
}

//------------------------------------------------------------------------------
vtkResamplingMetrics::VolumeEstimate vtkResamplingMetrics::ReconstructedVolume(
  const double* points, vtkIdType n, double p0, double p1)
{
  if (n < 8)
  {
    return VolumeEstimate(); // too few points to enclose anything
  }
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  std::copy(points, points + 3 * n, static_cast<double*>(pts->GetVoidPointer(0)));
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(pts);
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(cloud);
  solt->SetNumberOfNeighbors(this->VolumeNeighbors);
  // The inner SOLT's progress becomes this filter's, in [p0, (p0 + p1) / 2], and an abort
  // requested of this filter (by an observer of that progress) stops the inner SOLT.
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
  solt->Update();
  if (this->GetAbortExecute())
  {
    return VolumeEstimate();
  }
  this->UpdateProgress(p0 + 0.5 * (p1 - p0));
  vtkPolyData* surface = solt->GetOutput();
  vtkDataArray* mult = surface->GetCellData()->GetArray("Multiplicity");
  const vtkIdType nTris = surface->GetNumberOfPolys();
  if (nTris == 0 || !mult || this->GetAbortExecute())
  {
    return VolumeEstimate();
  }
  std::vector<int> tris;
  tris.reserve(3 * nTris);
  std::vector<double> weights;
  weights.reserve(nTris);
  auto it = vtkSmartPointer<vtkCellArrayIterator>::Take(surface->GetPolys()->NewIterator());
  vtkIdType npts;
  const vtkIdType* ids;
  vtkIdType cell = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
  {
    it->GetCurrentCell(npts, ids);
    tris.insert(tris.end(), { static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
    weights.push_back(mult->GetComponent(cell, 0) / 3.0);
  }
  // SOLT keeps the input points in order, so its point ids index `points`.
  return this->SoupVolume(points, tris.data(), weights.data(), nTris, p0 + 0.5 * (p1 - p0), p1);
}
