// SPDX-License-Identifier: BSD-3-Clause
// vtkFeatureDistanceField's distributed run: the ranks detect the whole surface's
// features together, each outputs its piece's arrays (docs/design/distributed.md,
// "Feature Distance Field"). Every collective call below is reached by every rank, an
// empty piece's too.
#include "vtkFeatureDistanceField.h"

#include "Core/DistributedFeatures.h"
#include "Core/DistributedPoints.h"

#include "SOLTControllerCommunicator.h"
#include "SOLTExecution.h"
#include "SOLTGlobalKeys.h"
#include "SOLTPolyDataSoup.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

namespace
{
// A point array of the input's size: values[p] at the finite point p, `fill` elsewhere.
template <typename Array, typename Value>
void AddArray(vtkPolyData* output, const char* name, const SOLTPolyDataSoup& surface,
  typename Array::ValueType fill, const std::vector<Value>& values)
{
  vtkNew<Array> array;
  array->SetName(name);
  array->SetNumberOfTuples(output->GetNumberOfPoints());
  array->Fill(fill);
  for (std::size_t p = 0; p < surface.Original.size() && p < values.size(); ++p)
  {
    array->SetValue(surface.Original[p], values[p]);
  }
  output->GetPointData()->AddArray(array);
}

// Port 1: the polylines whose first edge's triangle this rank owns, on their own points
// (the frame of the input) with the points' global keys.
vtkIdType SetPolylines(vtkPolyData* lines, const solt::GlobalFeatures& features, int me)
{
  const solt::FeatureDetection& detection = features.GetDetection();
  const solt::TriangleSoup& fs = features.GetSoup();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("GlobalIds");
  vtkNew<vtkCellArray> cells;
  for (const auto& line : detection.GetPolylines())
  {
    std::int64_t t = line.size() > 1 ? detection.TriangleOfEdge(line[0], line[1]) : -1;
    if (t < 0 && detection.IncidentBegin(line[0]) < detection.IncidentBegin(line[0] + 1))
    {
      t = detection.IncidentTriangles()[detection.IncidentBegin(line[0])];
    }
    if (t < 0 || features.GetOwner(t) != me)
    {
      continue;
    }
    cells->InsertNextCell(static_cast<vtkIdType>(line.size()));
    for (const auto p : line)
    {
      const double* x = fs.Point(p);
      cells->InsertCellPoint(points->InsertNextPoint(
        x[0] + fs.Center[0], x[1] + fs.Center[1], x[2] + fs.Center[2]));
      ids->InsertNextValue(features.GetPointKey(p));
    }
  }
  lines->SetPoints(points);
  lines->SetLines(cells);
  lines->GetPointData()->SetGlobalIds(ids);
  return static_cast<vtkIdType>(detection.GetPolylines().size());
}
} // namespace

//------------------------------------------------------------------------------
int vtkFeatureDistanceField::RequestDistributed(
  vtkPolyData* input, vtkPolyData* output, vtkPolyData* lines)
{
  SOLTControllerCommunicator comm(this->Controller);
  const int me = comm.GetRank();
  const solt::Execution execution = SOLTExecution(
    this, [this](const std::string& m) { vtkWarningMacro(<< m); },
    [this](const std::string& m) { vtkErrorMacro(<< m); });
  output->ShallowCopy(input);
  vtkCellArray* polys = input->GetPolys();
  const bool hasPolys = input->GetNumberOfPoints() > 0 && polys && polys->GetNumberOfCells() > 0;
  // Every rank's soup in the frame of the whole surface's box centre (shared vertices
  // then have the same coordinates on both sides of a border).
  double center[3], box[6];
  SOLTPolyDataSoup surface;
  if (!SOLTGlobalBoxCentre(comm, hasPolys ? input->GetPoints() : nullptr, center))
  {
    vtkErrorMacro("The exchange between the ranks failed.");
    return 1;
  }
  if (hasPolys)
  {
    surface.Gather(input, false, center);
  }
  const solt::TriangleSoup& soup = surface.Soup;
  solt::BoundsOf(soup.Points.data(), soup.GetNumberOfPoints(), box);
  std::int64_t triangles = soup.GetNumberOfTriangles();
  if (!solt::ReduceBounds(comm, box) || !comm.AllReduce(&triangles, 1, solt::Reduction::Sum))
  {
    vtkErrorMacro("The exchange between the ranks failed.");
    return 1;
  }
  if (triangles == 0)
  {
    if (me == 0)
    {
      vtkErrorMacro("No piece has polygons: run SOLT Surface on the cloud first.");
    }
    return 1;
  }
  std::vector<std::int64_t> pointKeys, triangleKeys;
  solt::FeatureOptions options;
  options.Angle = this->FeatureAngle;
  options.Method = this->DetectionMethod;
  options.MinimumMultiplicity = this->MinimumMultiplicity;
  options.MinimumSize = this->MinimumFeatureSize;
  solt::GlobalFeatures features;
  if (!SOLTGlobalKeys(comm, input, surface, pointKeys, triangleKeys) ||
    !features.Build(comm, soup, pointKeys.data(), triangleKeys.data(), options, execution))
  {
    return 1;
  }
  const std::vector<std::uint8_t>& all = features.GetDetection().GetIsFeature();
  this->NumberOfFeaturePoints = std::accumulate(all.begin(), all.end(), vtkIdType(0));
  this->NumberOfClosedGaps = features.GetDetection().GetNumberOfTracedGaps();
  this->UpdateProgress(0.5);
  AddArray<vtkFloatArray>(output, "FeatureScore", surface, 0.0f, features.GetOwnScores());
  AddArray<vtkUnsignedCharArray>(output, "IsFeature", surface, 0, features.FeatureFlagsOn(soup));
  this->NumberOfPolylines = SetPolylines(lines, features, me);
  if (!this->ComputeDistance)
  {
    return 1;
  }
  if (this->NumberOfFeaturePoints == 0 && me == 0)
  {
    vtkWarningMacro("No feature point found (FeatureAngle " << this->FeatureAngle
                                                            << "): FeatureDistance is -1.");
  }
  const double diagonal = std::sqrt((box[3] - box[0]) * (box[3] - box[0]) +
    (box[4] - box[1]) * (box[4] - box[1]) + (box[5] - box[2]) * (box[5] - box[2]));
  const double band = this->DistanceBand > 0.0 ? this->DistanceBand : 0.1 * diagonal;
  std::vector<double> d;
  if (!solt::DistributedFeatureDistance(comm, soup, features, band / 1.5, execution, d))
  {
    return 1;
  }
  for (double& x : d)
  {
    x = std::isfinite(x) ? x : -1.0; // unreachable
  }
  AddArray<vtkDoubleArray>(output, "FeatureDistance", surface, -1.0, d);
  this->UpdateProgress(1.0);
  return 1;
}
