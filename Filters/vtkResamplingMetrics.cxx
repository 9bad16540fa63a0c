// SPDX-License-Identifier: BSD-3-Clause
#include "vtkResamplingMetrics.h"

#include "Core/LargeAllocator.h"
#include "Core/ResamplingMetrics.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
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
        }
      }
    }
  }
  const std::int64_t nTris = static_cast<std::int64_t>(tris.size() / 3);

  solt::ResamplingMetrics metrics(ref.data(), static_cast<solt::ResamplingMetrics::Index>(nRef),
    tris.data(), nTris, res.data(), static_cast<solt::ResamplingMetrics::Index>(nRes),
    this->CoverageSamples, static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->Seed)));
  this->UpdateProgress(0.1);
  bool ok = SOLTBatchedFor(this, nRes, 0.1, 0.5,
    [&](vtkIdType b, vtkIdType e) { metrics.ResultDistances(static_cast<int>(b), static_cast<int>(e)); });
  ok = ok && SOLTBatchedFor(this, nRef, 0.5, 0.7,
    [&](vtkIdType b, vtkIdType e) { metrics.ReferenceDistances(static_cast<int>(b), static_cast<int>(e)); });
  ok = ok && SOLTBatchedFor(this, metrics.GetNumberOfCoverageSamples(), 0.7, 0.95,
    [&](vtkIdType b, vtkIdType e) { metrics.CoverageDistances(b, e); });
  if (!ok)
  {
    return 1;
  }
  const solt::ResamplingMetricsValues m = metrics.Finish();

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
  column("Uniformity", m.Uniformity);
  distance("MeanNearestNeighbor", m.MeanNearestNeighbor);
  distance("StdNearestNeighbor", m.StdNearestNeighbor);
  distance("MinNearestNeighbor", m.MinNearestNeighbor);
  column("SurfaceArea", m.SurfaceArea);
  column("RelativeRadius", m.RelativeRadius);
  column("CompressionRatio", m.CompressionRatio);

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
}
