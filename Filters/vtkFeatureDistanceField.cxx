// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFeatureDistanceField.h"

#include "Core/FeatureDetection.h"
#include "Core/FeatureDistanceField.h"

#include "SOLTFeatureScores.h"
#include "SOLTPolyDataSoup.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <numeric>
#include <vector>

vtkStandardNewMacro(vtkFeatureDistanceField);
vtkCxxSetObjectMacro(vtkFeatureDistanceField, Controller, vtkMultiProcessController);

namespace
{
// A point array of the input's size: values[p] at the finite point p, `fill` elsewhere.
template <typename Array, typename Value>
void AddPointArray(vtkPolyData* output, const char* name, const SOLTPolyDataSoup& surface,
  typename Array::ValueType fill, const std::vector<Value>& values)
{
  const vtkIdType numInput = output->GetNumberOfPoints();
  vtkNew<Array> array;
  array->SetName(name);
  array->SetNumberOfTuples(numInput);
  for (vtkIdType i = 0; i < numInput; ++i)
  {
    array->SetValue(i, fill);
  }
  for (std::size_t p = 0; p < surface.Original.size(); ++p)
  {
    array->SetValue(surface.Original[p], values[p]);
  }
  output->GetPointData()->AddArray(array);
}

// Port 1: the feature polylines on the input's points. Returns their number.
vtkIdType SetPolylines(vtkPolyData* lines, vtkPoints* points, const SOLTPolyDataSoup& surface,
  const solt::FeatureDetection& detection)
{
  vtkNew<vtkCellArray> cells;
  for (const auto& line : detection.GetPolylines())
  {
    cells->InsertNextCell(static_cast<vtkIdType>(line.size()));
    for (const auto p : line)
    {
      cells->InsertCellPoint(surface.Original[p]);
    }
  }
  lines->SetPoints(points);
  lines->SetLines(cells);
  return cells->GetNumberOfCells();
}
} // namespace

//------------------------------------------------------------------------------
vtkFeatureDistanceField::vtkFeatureDistanceField()
{
  this->SetNumberOfOutputPorts(2);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkFeatureDistanceField::~vtkFeatureDistanceField()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
int vtkFeatureDistanceField::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkFeatureDistanceField::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* lines = vtkPolyData::GetData(outputVector, 1);
  this->NumberOfFeaturePoints = this->NumberOfPolylines = 0;
  this->NumberOfClosedGaps = 0;
  if (!input || !output || !lines)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }
  // Distributed when the ranks run this filter together: several processes, and the
  // pipeline asks this rank for one piece of several.
  if (this->Controller && this->Controller->GetNumberOfProcesses() > 1 &&
    outputVector->GetInformationObject(0)->Get(
      vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1)
  {
    return this->RequestDistributed(input, output, lines);
  }
  vtkCellArray* polys = input->GetPolys();
  if (input->GetNumberOfPoints() == 0 || !polys || polys->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input has no polygons: run SOLT Surface on the cloud first.");
    return 1;
  }
  output->ShallowCopy(input);

  // Finite points (compact ids), triangles on them and their Multiplicity.
  SOLTPolyDataSoup surface;
  surface.Gather(input, false);
  if (surface.InvalidCells > 0)
  {
    vtkWarningMacro(<< surface.InvalidCells
                    << " polygons name points the input does not have; they are skipped.");
  }
  if (surface.SkippedPoints > 0)
  {
    vtkWarningMacro(<< surface.SkippedPoints << " NaN or Inf points are skipped (not features).");
  }
  const solt::TriangleSoup& soup = surface.Soup;
  const auto n = static_cast<solt::FeatureDetection::Index>(soup.GetNumberOfPoints());
  const std::int64_t numTris = soup.GetNumberOfTriangles();

  solt::FeatureDetection detection(soup.Points.data(), n, soup.Triangles.data(), numTris,
    soup.Multiplicity.data(), this->MinimumMultiplicity);
  if (!SOLTFeatureScores(this, detection, soup.Points.data(), n, this->DetectionMethod, 0.0, 0.4))
  {
    return 1;
  }
  detection.Classify(this->FeatureAngle);
  detection.ChainPolylines(this->FeatureAngle, this->MinimumFeatureSize);
  this->NumberOfClosedGaps = detection.GetNumberOfTracedGaps();
  // Counted after the chaining, which drops the sets smaller than MinimumFeatureSize.
  const std::vector<std::uint8_t>& isFeature = detection.GetIsFeature();
  this->NumberOfFeaturePoints = std::accumulate(isFeature.begin(), isFeature.end(), vtkIdType(0));
  this->UpdateProgress(0.5);

  AddPointArray<vtkFloatArray>(output, "FeatureScore", surface, 0.0f, detection.GetScores());
  AddPointArray<vtkUnsignedCharArray>(output, "IsFeature", surface, 0, isFeature);
  this->NumberOfPolylines = SetPolylines(lines, input->GetPoints(), surface, detection);

  if (this->ComputeDistance)
  {
    if (this->NumberOfFeaturePoints == 0)
    {
      vtkWarningMacro("No feature point found (FeatureAngle " << this->FeatureAngle
                                                              << "): FeatureDistance is -1.");
    }
    solt::FeatureDistanceField field(
      soup.Points.data(), n, soup.Triangles.data(), numTris, &detection.GetPointTriangles());
    std::vector<double> d = field.Compute(isFeature, [this](double f) {
      this->UpdateProgress(0.5 + 0.5 * f);
      return !this->GetAbortExecute();
    });
    if (this->GetAbortExecute())
    {
      return 1;
    }
    for (double& x : d)
    {
      x = std::isfinite(x) ? x : -1.0; // unreachable
    }
    AddPointArray<vtkDoubleArray>(output, "FeatureDistance", surface, -1.0, d);
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkFeatureDistanceField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "MinimumMultiplicity: " << this->MinimumMultiplicity << "\n";
  os << indent << "DetectionMethod: " << this->DetectionMethod << "\n";
  os << indent << "MinimumFeatureSize: " << this->MinimumFeatureSize << "\n";
  os << indent << "ComputeDistance: " << (this->ComputeDistance ? "On" : "Off") << "\n";
  os << indent << "DistanceBand: " << this->DistanceBand << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "NumberOfFeaturePoints: " << this->NumberOfFeaturePoints << "\n";
  os << indent << "NumberOfClosedGaps: " << this->NumberOfClosedGaps << "\n";
  os << indent << "NumberOfPolylines: " << this->NumberOfPolylines << "\n";
}
