// SPDX-License-Identifier: BSD-3-Clause
#include "MeshFiles.h"

#include "PointCloudFiles.h"
#include "vtkSOLTRemesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"
#include "vtkNew.h"
#include "vtkPoints.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <vector>

namespace solt_cli
{
namespace
{
//------------------------------------------------------------------------------
// Point i plus the LASOrigin field data when there is one.
void AbsolutePoint(vtkPolyData* mesh, vtkIdType i, const double* origin, double* x)
{
  mesh->GetPoint(i, x);
  for (int c = 0; c < 3; ++c)
  {
    x[c] += origin[c];
  }
}

void Origin(vtkPolyData* mesh, double* origin)
{
  origin[0] = origin[1] = origin[2] = 0.0;
  vtkDataArray* a = mesh->GetFieldData()->GetArray("LASOrigin");
  if (a && a->GetNumberOfComponents() == 3 && a->GetNumberOfTuples() == 1)
  {
    a->GetTuple(0, origin);
  }
}

//------------------------------------------------------------------------------
// Binary STL: 80-byte header, triangle count, then per triangle the facet normal, three
// float corners and a zero attribute word (little endian, as on every supported host).
void WriteSTL(vtkPolyData* mesh, StagedFile& out)
{
  double origin[3];
  Origin(mesh, origin);
  char header[80] = {};
  std::snprintf(header, sizeof(header), "solt-resample remesh");
  out.Write(header, sizeof(header));
  const std::uint32_t count = static_cast<std::uint32_t>(mesh->GetNumberOfPolys());
  out.Write(&count, sizeof(count));
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    double x[3][3];
    for (int k = 0; k < 3; ++k)
    {
      AbsolutePoint(mesh, ids[k], origin, x[k]);
    }
    double u[3], w[3];
    for (int c = 0; c < 3; ++c)
    {
      u[c] = x[1][c] - x[0][c];
      w[c] = x[2][c] - x[0][c];
    }
    double nrm[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
      u[0] * w[1] - u[1] * w[0] };
    const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
    float record[12];
    for (int c = 0; c < 3; ++c)
    {
      record[c] = len > 0.0 ? static_cast<float>(nrm[c] / len) : 0.0f;
      for (int k = 0; k < 3; ++k)
      {
        record[3 + 3 * k + c] = static_cast<float>(x[k][c]);
      }
    }
    out.Write(record, sizeof(record));
    const std::uint16_t attribute = 0;
    out.Write(&attribute, sizeof(attribute));
  }
}

//------------------------------------------------------------------------------
void WriteOBJ(vtkPolyData* mesh, StagedFile& out)
{
  double origin[3];
  Origin(mesh, origin);
  char line[128];
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double x[3];
    AbsolutePoint(mesh, i, origin, x);
    const int length = std::snprintf(line, sizeof(line), "v %.17g %.17g %.17g\n", x[0], x[1], x[2]);
    out.Write(line, static_cast<size_t>(length));
  }
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    const int length = std::snprintf(line, sizeof(line), "f %lld %lld %lld\n",
      static_cast<long long>(ids[0] + 1), static_cast<long long>(ids[1] + 1),
      static_cast<long long>(ids[2] + 1));
    out.Write(line, static_cast<size_t>(length));
  }
}

double Field(vtkPolyData* mesh, const char* name)
{
  vtkDataArray* a = mesh->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : 0.0;
}
} // namespace

//------------------------------------------------------------------------------
bool IsMeshOutputFormat(const std::string& ext)
{
  return ext == "ply" || ext == "vtp" || ext == "stl" || ext == "obj";
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> RemeshCloud(
  vtkPolyData* cloud, vtkCommand* observer, int maximumHoleEdges, bool repair)
{
  vtkNew<vtkSOLTRemesher> remesher;
  remesher->SetMaximumHoleEdges(maximumHoleEdges);
  if (repair)
  {
    remesher->SetHoleEmptyRadius(0.0);
  }
  if (observer)
  {
    remesher->AddObserver(vtkCommand::ProgressEvent, observer);
  }
  remesher->SetInputData(cloud);
  remesher->Update();
  vtkSmartPointer<vtkPolyData> mesh = remesher->GetOutput();
  return mesh;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> DropUnusedPoints(vtkPolyData* mesh)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  std::vector<vtkIdType> newId(static_cast<std::size_t>(n), -1);
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    for (vtkIdType k = 0; k < npts; ++k)
    {
      newId[ids[k]] = 0;
    }
  }
  vtkIdType used = 0;
  for (vtkIdType& id : newId)
  {
    id = id == 0 ? used++ : -1;
  }
  if (used == n)
  {
    return mesh;
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(mesh->GetPoints()->GetDataType());
  points->SetNumberOfPoints(used);
  out->GetPointData()->CopyAllocate(mesh->GetPointData(), used);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (newId[i] >= 0)
    {
      points->SetPoint(newId[i], mesh->GetPoint(i));
      out->GetPointData()->CopyData(mesh->GetPointData(), i, newId[i]);
    }
  }
  out->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  cells->AllocateEstimate(polys->GetNumberOfCells(), 3);
  std::vector<vtkIdType> cell;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    cell.assign(ids, ids + npts);
    for (vtkIdType& id : cell)
    {
      id = newId[id];
    }
    cells->InsertNextCell(npts, cell.data());
  }
  out->SetPolys(cells);
  out->GetCellData()->ShallowCopy(mesh->GetCellData()); // the same cells in the same order
  out->GetFieldData()->DeepCopy(mesh->GetFieldData());
  for (const char* name : { "UnusedPoints", "DroppedPoints" })
  {
    vtkNew<vtkIdTypeArray> count;
    count->SetName(name);
    count->InsertNextValue(name[0] == 'U' ? 0 : n - used);
    out->GetFieldData()->RemoveArray(name);
    out->GetFieldData()->AddArray(count);
  }
  return out;
}

//------------------------------------------------------------------------------
void WriteMesh(vtkPolyData* mesh, const std::string& target, const std::string& ext,
  StagedOutputs& staged, VTKMessageCapture* capture)
{
  if (ext == "ply" || ext == "vtp")
  {
    WritePolyData(mesh, target, ext, staged, capture);
    return;
  }
  StagedFile& out = staged.Open(target);
  (ext == "stl" ? WriteSTL : WriteOBJ)(mesh, out);
  out.Close();
}

//------------------------------------------------------------------------------
std::string MeshSummary(vtkPolyData* mesh)
{
  std::ostringstream s;
  s << mesh->GetNumberOfPolys() << " triangles, genus " << Field(mesh, "Genus") << ", "
    << Field(mesh, "BoundaryLoops") << " boundary loop(s), " << Field(mesh, "Components")
    << " component(s), " << Field(mesh, "UnusedPoints") << " unused point(s), "
    << Field(mesh, "NonManifoldEdges") << " non-manifold edge(s) / "
    << Field(mesh, "NonManifoldVertices") << " vertices";
  vtkDataArray* angles = mesh->GetCellData()->GetArray("MinimumAngle");
  if (angles && angles->GetNumberOfTuples() > 0)
  {
    vtkIdType above20 = 0;
    for (vtkIdType t = 0; t < angles->GetNumberOfTuples(); ++t)
    {
      above20 += angles->GetTuple1(t) > 20.0;
    }
    char quality[96];
    std::snprintf(quality, sizeof(quality), ", minimum angle %.1f deg (%.1f%% above 20)",
      angles->GetRange()[0], 100.0 * above20 / angles->GetNumberOfTuples());
    s << quality;
  }
  return s.str();
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkFieldData> MeshCounters(vtkPolyData* mesh)
{
  auto counters = vtkSmartPointer<vtkFieldData>::New();
  vtkSOLTRemesher::ComputeTopology(mesh, counters);
  return counters;
}

//------------------------------------------------------------------------------
std::string CountersSummary(vtkFieldData* counters)
{
  auto value = [counters](const char* name) {
    vtkDataArray* a = counters ? counters->GetArray(name) : nullptr;
    return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : 0.0;
  };
  std::ostringstream s;
  s << value("Triangles") << " triangles, " << value("NonManifoldEdges")
    << " non-manifold edge(s), " << value("InconsistentEdges")
    << " inconsistently oriented edge(s), " << value("NonManifoldVertices")
    << " non-manifold vertices, "
    << value("BoundaryLoops") << " boundary loop(s), " << value("Components")
    << " component(s), genus " << value("Genus") << ", " << value("DuplicateTriangles")
    << " duplicate and " << value("DegenerateTriangles") << " degenerate triangle(s), "
    << value("UnusedPoints") << " unused point(s)";
  return s.str();
}
}
