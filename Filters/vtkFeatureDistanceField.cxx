// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFeatureDistanceField.h"

#include "Core/FeatureDetection.h"
#include "Core/FeatureDistanceField.h"

#include "SOLTFeatureScores.h"
#include "SOLTFinitePoints.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkFeatureDistanceField);

//------------------------------------------------------------------------------
vtkFeatureDistanceField::vtkFeatureDistanceField()
{
  this->SetNumberOfOutputPorts(2);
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
  vtkCellArray* polys = input->GetPolys();
  if (input->GetNumberOfPoints() == 0 || !polys || polys->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input has no polygons: run SOLT Surface on the cloud first.");
    return 1;
  }
  output->ShallowCopy(input);

  // Finite points (compact ids) and triangles on them.
  SOLTFinitePoints finite;
  finite.Gather(input->GetPoints());
  if (finite.Skipped > 0)
  {
    vtkWarningMacro(<< finite.Skipped << " NaN or Inf points are skipped (not features).");
  }
  std::vector<solt::FeatureDetection::Index> tris;
  std::vector<std::uint8_t> multiplicity;
  vtkDataArray* multArray = input->GetCellData()->GetArray("Multiplicity");
  const vtkIdType cellOffset = input->GetNumberOfVerts() + input->GetNumberOfLines();
  {
    auto it = vtkSmartPointer<vtkCellArrayIterator>::Take(polys->NewIterator());
    vtkIdType npts;
    const vtkIdType* pts;
    vtkIdType polyIndex = 0;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++polyIndex)
    {
      it->GetCurrentCell(npts, pts);
      const double mult = multArray ? multArray->GetTuple1(cellOffset + polyIndex) : 255.0;
      for (vtkIdType k = 1; k + 1 < npts; ++k)
      {
        const vtkIdType a = finite.Compact[pts[0]], b = finite.Compact[pts[k]],
                        c = finite.Compact[pts[k + 1]];
        if (a >= 0 && b >= 0 && c >= 0)
        {
          tris.insert(tris.end(), { static_cast<solt::FeatureDetection::Index>(a),
                                    static_cast<solt::FeatureDetection::Index>(b),
                                    static_cast<solt::FeatureDetection::Index>(c) });
          multiplicity.push_back(static_cast<std::uint8_t>(std::max(0.0, std::min(255.0, mult))));
        }
      }
    }
  }
  const auto n = static_cast<solt::FeatureDetection::Index>(finite.GetNumberOfPoints());
  const std::int64_t numTris = static_cast<std::int64_t>(tris.size() / 3);

  solt::FeatureDetection detection(finite.XYZ.data(), n, tris.data(), numTris,
    multiplicity.data(), this->MinimumMultiplicity);
  if (!SOLTFeatureScores(this, detection, finite.XYZ.data(), n, this->DetectionMethod, 0.0, 0.4))
  {
    return 1;
  }
  this->NumberOfFeaturePoints = detection.Classify(this->FeatureAngle);
  detection.ChainPolylines(this->FeatureAngle, this->MinimumFeatureSize);
  this->NumberOfClosedGaps = detection.GetNumberOfTracedGaps();
  this->NumberOfFeaturePoints = 0;
  for (const auto f : detection.GetIsFeature())
  {
    this->NumberOfFeaturePoints += f;
  }
  this->UpdateProgress(0.5);

  const vtkIdType numInput = input->GetNumberOfPoints();
  vtkNew<vtkFloatArray> score;
  score->SetName("FeatureScore");
  score->SetNumberOfTuples(numInput);
  vtkNew<vtkUnsignedCharArray> isFeature;
  isFeature->SetName("IsFeature");
  isFeature->SetNumberOfTuples(numInput);
  for (vtkIdType i = 0; i < numInput; ++i)
  {
    score->SetValue(i, 0.0f);
    isFeature->SetValue(i, 0);
  }
  for (solt::FeatureDetection::Index p = 0; p < n; ++p)
  {
    score->SetValue(finite.Original[p], detection.GetScores()[p]);
    isFeature->SetValue(finite.Original[p], detection.GetIsFeature()[p]);
  }
  output->GetPointData()->AddArray(score);
  output->GetPointData()->AddArray(isFeature);

  // Port 1: the polylines on the input's points.
  {
    vtkNew<vtkCellArray> cells;
    for (const auto& line : detection.GetPolylines())
    {
      cells->InsertNextCell(static_cast<vtkIdType>(line.size()));
      for (const auto p : line)
      {
        cells->InsertCellPoint(finite.Original[p]);
      }
    }
    lines->SetPoints(input->GetPoints());
    lines->SetLines(cells);
    this->NumberOfPolylines = cells->GetNumberOfCells();
  }

  if (this->ComputeDistance)
  {
    if (this->NumberOfFeaturePoints == 0)
    {
      vtkWarningMacro("No feature point found (FeatureAngle " << this->FeatureAngle
                                                              << "): FeatureDistance is -1.");
    }
    solt::FeatureDistanceField field(finite.XYZ.data(), n, tris.data(), numTris, &detection.GetPointTriangles());
    const auto d = field.Compute(detection.GetIsFeature(), [this](double f) {
      this->UpdateProgress(0.5 + 0.5 * f);
      return !this->GetAbortExecute();
    });
    if (this->GetAbortExecute())
    {
      return 1;
    }
    vtkNew<vtkDoubleArray> distance;
    distance->SetName("FeatureDistance");
    distance->SetNumberOfTuples(numInput);
    for (vtkIdType i = 0; i < numInput; ++i)
    {
      distance->SetValue(i, -1.0);
    }
    for (solt::FeatureDetection::Index p = 0; p < n; ++p)
    {
      if (std::isfinite(d[p]))
      {
        distance->SetValue(finite.Original[p], d[p]);
      }
    }
    output->GetPointData()->AddArray(distance);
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
  os << indent << "NumberOfFeaturePoints: " << this->NumberOfFeaturePoints << "\n";
  os << indent << "NumberOfClosedGaps: " << this->NumberOfClosedGaps << "\n";
  os << indent << "NumberOfPolylines: " << this->NumberOfPolylines << "\n";
}
