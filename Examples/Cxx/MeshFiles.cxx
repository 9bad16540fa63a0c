// SPDX-License-Identifier: BSD-3-Clause
#include "MeshFiles.h"

#include "PointCloudFiles.h"
#include "vtkSOLTRemesher.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPoints.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>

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
vtkSmartPointer<vtkPolyData> RemeshCloud(vtkPolyData* cloud, vtkCommand* observer)
{
  vtkNew<vtkSOLTRemesher> remesher;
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
    << " component(s), " << Field(mesh, "UnusedPoints") << " unused point(s)";
  return s.str();
}
}
