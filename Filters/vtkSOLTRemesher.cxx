// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSOLTRemesher.h"

#include "Core/OrientedMesh.h"
#include "Core/Remesher.h"

#include "SOLTExecution.h"
#include "SOLTFinitePoints.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTriangle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <utility>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSOLTRemesher);

namespace
{
//------------------------------------------------------------------------------
// The input's point normals (the `Normals` attribute or a 3-component array of that
// name) in compact order, or empty when there are none.
std::vector<double> CompactNormals(vtkPointSet* input, const SOLTFinitePoints& finite)
{
  vtkDataArray* normals = input->GetPointData()->GetNormals();
  if (!normals)
  {
    normals = input->GetPointData()->GetArray("Normals");
  }
  std::vector<double> out;
  if (!normals || normals->GetNumberOfComponents() != 3 ||
    normals->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    return out;
  }
  out.resize(3 * finite.Original.size());
  for (std::size_t i = 0; i < finite.Original.size(); ++i)
  {
    normals->GetTuple(finite.Original[i], out.data() + 3 * i);
    for (int c = 0; c < 3; ++c)
    {
      out[3 * i + c] = std::isfinite(out[3 * i + c]) ? out[3 * i + c] : 0.0;
    }
  }
  return out;
}

//------------------------------------------------------------------------------
void AddCount(vtkFieldData* fd, const char* name, vtkIdType value)
{
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

//------------------------------------------------------------------------------
// The triangles (compact ids) as cells on the input ids, with their minimum angle and area.
void SetTriangles(vtkPolyData* output, const std::vector<solt::Index>& tris,
  const SOLTFinitePoints& finite)
{
  const vtkIdType numTris = static_cast<vtkIdType>(tris.size() / 3);
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(numTris, 3 * numTris);
  vtkNew<vtkFloatArray> minAngle, area;
  minAngle->SetName("MinimumAngle");
  area->SetName("Area");
  minAngle->SetNumberOfTuples(numTris);
  area->SetNumberOfTuples(numTris);
  for (vtkIdType t = 0; t < numTris; ++t)
  {
    vtkIdType ids[3];
    double x[3][3];
    for (int k = 0; k < 3; ++k)
    {
      ids[k] = finite.Original[tris[3 * t + k]];
      std::copy_n(finite.XYZ.data() + 3 * static_cast<std::size_t>(tris[3 * t + k]), 3, x[k]);
    }
    polys->InsertNextCell(3, ids);
    area->SetValue(t, static_cast<float>(vtkTriangle::TriangleArea(x[0], x[1], x[2])));
    minAngle->SetValue(t, static_cast<float>(solt::MinimumAngleDegrees(x[0], x[1], x[2])));
  }
  output->SetPolys(polys);
  output->GetCellData()->AddArray(minAngle);
  output->GetCellData()->AddArray(area);
}
} // namespace

//------------------------------------------------------------------------------
vtkSOLTRemesher::vtkSOLTRemesher() = default;
vtkSOLTRemesher::~vtkSOLTRemesher() = default;

//------------------------------------------------------------------------------
int vtkSOLTRemesher::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkSOLTRemesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }
  const vtkIdType numPts = input->GetNumberOfPoints();
  SOLTFinitePoints finite;
  solt::RemeshResult result;
  const bool ok = this->Remesh(input, finite, result);
  if (input->GetPoints())
  {
    output->SetPoints(input->GetPoints());
    output->GetPointData()->PassData(input->GetPointData());
  }
  SetTriangles(output, ok ? result.Triangles : std::vector<solt::Index>(), finite);
  this->NumberOfNonManifoldEdges = result.NonManifoldEdges;
  this->NumberOfNonManifoldVertices = result.NonManifoldVertices;
  this->NumberOfRepairedTriangles = result.NonManifoldVertexRepairs;
  this->NumberOfHolesFilled = result.HolesFilled;
  this->NumberOfBoundaryLoops = result.BoundaryLoops;
  this->NumberOfComponents = result.Components;
  this->NumberOfUnusedPoints = numPts - (ok ? result.UsedPoints : 0);
  this->NumberOfInsertedPoints = result.InsertedPoints;
  this->Genus = result.Genus;
  this->CandidateTime = result.CandidateTime;
  this->SelectionTime = result.SelectionTime;
  this->RepairTime = result.RepairTime;
  this->FinishTime = result.FinishTime;
  vtkFieldData* fd = output->GetFieldData();
  AddCount(fd, "NonManifoldEdges", this->NumberOfNonManifoldEdges);
  AddCount(fd, "NonManifoldVertices", this->NumberOfNonManifoldVertices);
  AddCount(fd, "NonManifoldRepairs", this->NumberOfRepairedTriangles);
  AddCount(fd, "HolesFilled", this->NumberOfHolesFilled);
  AddCount(fd, "BoundaryLoops", this->NumberOfBoundaryLoops);
  AddCount(fd, "Components", this->NumberOfComponents);
  AddCount(fd, "UnusedPoints", this->NumberOfUnusedPoints);
  AddCount(fd, "InsertedPoints", this->NumberOfInsertedPoints);
  vtkNew<vtkDoubleArray> genus;
  genus->SetName("Genus");
  genus->InsertNextValue(this->Genus);
  fd->AddArray(genus);
  if (ok)
  {
    this->WarnAboutResult(result, numPts);
    this->UpdateProgress(1.0);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkSOLTRemesher::Remesh(
  vtkPointSet* input, SOLTFinitePoints& finite, solt::RemeshResult& result)
{
  result = solt::RemeshResult();
  const vtkIdType numPts = input->GetNumberOfPoints();
  if (numPts <= 0 || !input->GetPoints())
  {
    vtkWarningMacro("Empty input: no points to mesh.");
    return false;
  }
  if (numPts >= static_cast<vtkIdType>(std::numeric_limits<solt::Index>::max()))
  {
    vtkErrorMacro("Input has " << numPts << " points; at most "
                               << std::numeric_limits<solt::Index>::max() - 1
                               << " are supported.");
    return false;
  }
  auto silent = [](const std::string&) {};
  finite.GatherInSpatialOrder(input->GetPoints(), SOLTExecution(this, silent, silent));
  if (finite.Skipped > 0)
  {
    vtkWarningMacro(<< finite.Skipped << " of " << numPts
                    << " points have NaN or Inf coordinates; they are left out of the mesh.");
  }
  const solt::Index n = static_cast<solt::Index>(finite.GetNumberOfPoints());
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
  const std::vector<double> normals = CompactNormals(input, finite);
  solt::RemeshOptions options;
  options.NumberOfNeighbors = this->NumberOfNeighbors;
  options.MinimumMultiplicity = this->MinimumMultiplicity;
  options.GapEdges = this->GapEdges;
  options.TriangleGuard = this->TriangleGuard;
  options.MaximumHoleEdges = this->MaximumHoleEdges;
  options.HoleEmptyRadius = this->HoleEmptyRadius;
  options.InsertUnusedPoints = this->InsertUnusedPoints;
  auto warn = [this](const std::string& text) { vtkWarningMacro(<< text); };
  auto fail = [this](const std::string& text) { vtkErrorMacro(<< text); };
  return solt::Remesher::Run(finite.XYZ.data(), normals.empty() ? nullptr : normals.data(), n,
    options, SOLTExecution(this, warn, fail), result);
}

//------------------------------------------------------------------------------
void vtkSOLTRemesher::WarnAboutResult(const solt::RemeshResult& result, vtkIdType numPts)
{
  if (result.Triangles.empty())
  {
    vtkWarningMacro("No triangles: the points are coincident or collinear, or too sparse for "
                    "the neighbourhood.");
    return;
  }
  if (result.RepairDroppedTriangles > 0)
  {
    vtkWarningMacro("The final manifold check removed " << result.RepairDroppedTriangles
                                                        << " triangles around vertices with "
                                                           "several fans.");
  }
  if (this->NumberOfUnusedPoints > 0)
  {
    vtkWarningMacro(<< this->NumberOfUnusedPoints << " of " << numPts
                    << " points are in no triangle (NaN/Inf, duplicates, or points the "
                       "surface could not reach).");
  }
}

//------------------------------------------------------------------------------
bool vtkSOLTRemesher::ComputeTopology(vtkPolyData* mesh, vtkFieldData* counts)
{
  const vtkIdType numPts = mesh ? mesh->GetNumberOfPoints() : 0;
  if (!counts || numPts >= static_cast<vtkIdType>(std::numeric_limits<solt::Index>::max()))
  {
    return false;
  }
  std::vector<solt::Index> tris;
  std::set<std::array<vtkIdType, 3>> seen;
  vtkIdType duplicates = 0, degenerate = 0;
  vtkCellArray* polys = mesh ? mesh->GetPolys() : nullptr;
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  if (polys)
  {
    polys->InitTraversal();
  }
  while (polys && polys->GetNextCell(npts, ids))
  {
    if (std::any_of(ids, ids + npts, [numPts](vtkIdType p) { return p < 0 || p >= numPts; }))
    {
      continue;
    }
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      std::array<vtkIdType, 3> key = { ids[0], ids[k], ids[k + 1] };
      double x[3][3];
      for (int c = 0; c < 3; ++c)
      {
        mesh->GetPoint(key[c], x[c]);
      }
      const bool flat = !(vtkTriangle::TriangleArea(x[0], x[1], x[2]) > 0.0);
      std::sort(key.begin(), key.end());
      if (key[0] == key[1] || key[1] == key[2] || flat)
      {
        ++degenerate;
      }
      duplicates += seen.insert(key).second ? 0 : 1;
      if (key[0] != key[1] && key[1] != key[2])
      {
        for (vtkIdType v : { ids[0], ids[k], ids[k + 1] })
        {
          tris.push_back(static_cast<solt::Index>(v));
        }
      }
    }
  }
  const solt::MeshTopology topo =
    solt::ComputeMeshTopology(tris, static_cast<solt::Index>(numPts));
  // Edges of exactly two triangles that run along it in the same direction (one of them
  // flipped): (undirected edge, direction) sorted, then counted per edge.
  std::vector<std::pair<std::pair<solt::Index, solt::Index>, int>> directed;
  directed.reserve(tris.size());
  for (std::size_t t = 0; t < tris.size(); t += 3)
  {
    for (int k = 0; k < 3; ++k)
    {
      const solt::Index a = tris[t + k], b = tris[t + (k + 1) % 3];
      directed.push_back({ { std::min(a, b), std::max(a, b) }, a < b ? 1 : 0 });
    }
  }
  std::sort(directed.begin(), directed.end());
  vtkIdType inconsistent = 0;
  for (std::size_t i = 0; i < directed.size();)
  {
    std::size_t j = i;
    while (j < directed.size() && directed[j].first == directed[i].first)
    {
      ++j;
    }
    inconsistent += (j - i == 2 && directed[i].second == directed[i + 1].second) ? 1 : 0;
    i = j;
  }
  AddCount(counts, "Triangles", static_cast<vtkIdType>(tris.size() / 3));
  AddCount(counts, "NonManifoldEdges", topo.NonManifoldEdges);
  AddCount(counts, "InconsistentEdges", inconsistent);
  AddCount(counts, "NonManifoldVertices", topo.NonManifoldVertices);
  AddCount(counts, "BoundaryLoops", topo.BoundaryLoops);
  AddCount(counts, "Components", topo.Components);
  AddCount(counts, "UnusedPoints", numPts - topo.UsedPoints);
  AddCount(counts, "DuplicateTriangles", duplicates);
  AddCount(counts, "DegenerateTriangles", degenerate);
  vtkNew<vtkDoubleArray> genus;
  genus->SetName("Genus");
  genus->InsertNextValue(topo.Genus);
  counts->AddArray(genus);
  return true;
}

//------------------------------------------------------------------------------
void vtkSOLTRemesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "MinimumMultiplicity: " << this->MinimumMultiplicity << "\n";
  os << indent << "GapEdges: " << this->GapEdges << "\n";
  os << indent << "TriangleGuard: " << this->TriangleGuard << "\n";
  os << indent << "MaximumHoleEdges: " << this->MaximumHoleEdges << "\n";
  os << indent << "HoleEmptyRadius: " << this->HoleEmptyRadius << "\n";
  os << indent << "InsertUnusedPoints: " << (this->InsertUnusedPoints ? "On" : "Off") << "\n";
  os << indent << "NumberOfNonManifoldEdges: " << this->NumberOfNonManifoldEdges << "\n";
  os << indent << "NumberOfNonManifoldVertices: " << this->NumberOfNonManifoldVertices << "\n";
  os << indent << "NumberOfRepairedTriangles: " << this->NumberOfRepairedTriangles << "\n";
  os << indent << "NumberOfHolesFilled: " << this->NumberOfHolesFilled << "\n";
  os << indent << "NumberOfBoundaryLoops: " << this->NumberOfBoundaryLoops << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "NumberOfUnusedPoints: " << this->NumberOfUnusedPoints << "\n";
  os << indent << "NumberOfInsertedPoints: " << this->NumberOfInsertedPoints << "\n";
  os << indent << "Genus: " << this->Genus << "\n";
  os << indent << "CandidateTime: " << this->CandidateTime << "\n";
  os << indent << "SelectionTime: " << this->SelectionTime << "\n";
  os << indent << "RepairTime: " << this->RepairTime << "\n";
  os << indent << "FinishTime: " << this->FinishTime << "\n";
}
