// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSOLTLASReader.h"

#include "SOLTLASArrays.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkSOLTLASReader);

namespace
{
//------------------------------------------------------------------------------
// A point array of the VTK type vtkType holding a copy of the column (components x n).
// The column is released once copied (the output and the decoded file never both hold
// all of it).
template <typename T>
void AddColumn(vtkPointData* pd,
  const char* name,
  int vtkType,
  std::vector<T>& column,
  int components = 1)
{
  if (column.empty())
  {
    return;
  }
  const int bytes = vtkDataArray::GetDataTypeSize(vtkType);
  const std::size_t tuples = column.size() * sizeof(T) / (std::size_t(bytes) * components);
  vtkSmartPointer<vtkDataArray> array =
    vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(vtkType));
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(tuples));
  std::memcpy(array->GetVoidPointer(0), column.data(), column.size() * sizeof(T));
  std::vector<T>().swap(column);
  pd->AddArray(array);
}

void AddTriple(vtkFieldData* fd, const char* name, const double* v)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->InsertNextTuple(v);
  fd->AddArray(a);
}

void AddInts(vtkFieldData* fd, const char* name, std::initializer_list<int> values)
{
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(static_cast<int>(values.size()));
  a->SetNumberOfTuples(1);
  int k = 0;
  for (int v : values)
  {
    a->SetTypedComponent(0, k++, v);
  }
  fd->AddArray(a);
}

void AddString(vtkFieldData* fd, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

// The coordinate-system records as field data (their raw payloads, which the writer
// writes back), and the OGC WKT as a string for the user to read.
void AddProjection(const std::vector<solt::LASVariableRecord>& records, vtkFieldData* fd)
{
  for (const solt::LASVariableRecord& r : records)
  {
    const std::string name = solt_las::ProjectionArrayName(r.RecordId);
    if (r.UserId != "LASF_Projection" || fd->HasArray(name.c_str()))
    {
      continue;
    }
    vtkNew<vtkUnsignedCharArray> bytes;
    bytes->SetName(name.c_str());
    bytes->SetNumberOfValues(static_cast<vtkIdType>(r.Data.size()));
    std::copy(r.Data.begin(), r.Data.end(), bytes->GetPointer(0));
    fd->AddArray(bytes);
    if (r.RecordId == 2112)
    {
      const auto end = std::find(r.Data.begin(), r.Data.end(), '\0');
      AddString(fd, "LASCoordinateSystemWKT", std::string(r.Data.begin(), end));
    }
  }
}

//------------------------------------------------------------------------------
void FillOutput(solt::LASFile& file, vtkPolyData* output)
{
  solt::LASPoints& p = file.Points;
  const vtkIdType n = static_cast<vtkIdType>(p.Count);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  if (n > 0)
  {
    std::memcpy(points->GetVoidPointer(0), p.XYZ.data(), p.XYZ.size() * sizeof(double));
  }
  std::vector<double>().swap(p.XYZ);
  output->SetPoints(points);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i <= n; ++i)
  {
    offsets->SetValue(i, i);
    if (i < n)
    {
      connectivity->SetValue(i, i);
    }
  }
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  output->SetVerts(verts);

  vtkPointData* pd = output->GetPointData();
  solt_las::ForEachStandardColumn(p, [pd](const char* name, int type, auto& column, int comps) {
    AddColumn(pd, name, type, column, comps);
  });
  for (solt::LASExtraColumn& c : p.Extra)
  {
    std::string name = c.Name();
    while (solt_las::StandardNames().count(name) || pd->HasArray(name.c_str()))
    {
      name = "Extra" + name;
    }
    AddColumn(pd, name.c_str(), solt_las::VTKType(c.Type), c.Values, c.Components);
  }

  const solt::LASHeader& h = file.Header;
  vtkFieldData* fd = output->GetFieldData();
  AddTriple(fd, "LASOrigin", p.Origin);
  AddTriple(fd, "LASScale", h.Scale);
  AddTriple(fd, "LASOffset", h.Offset);
  AddInts(fd, "LASVersion", { h.VersionMajor, h.VersionMinor });
  AddInts(fd, "LASPointFormat", { h.PointFormat });
  AddInts(fd, "LASGlobalEncoding", { h.GlobalEncoding });
  AddInts(fd, "LASFileSourceId", { h.FileSourceId });
  AddString(fd, "LASSystemIdentifier", h.SystemIdentifier);
  AddString(fd, "LASGeneratingSoftware", h.GeneratingSoftware);
  AddProjection(file.Records, fd);
}
}

//------------------------------------------------------------------------------
vtkSOLTLASReader::vtkSOLTLASReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkSOLTLASReader::~vtkSOLTLASReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkSOLTLASReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!output)
  {
    vtkErrorMacro("Missing output.");
    return 0;
  }
  output->Initialize();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName: set the LAS file to read.");
    return 1;
  }
  solt::LASReadOptions options;
  options.Origin = this->OriginMode == BOUNDS_CENTER
    ? solt::LASReadOptions::OriginMode::BoundsCenter
    : solt::LASReadOptions::OriginMode::HeaderOffset;
  options.Progress = [this](double f) { this->UpdateProgress(0.9 * f); };
  options.AbortRequested = [this]() { return this->GetAbortExecute() != 0; };
  options.Warn = [this](const std::string& m)
  { vtkWarningMacro(<< m << " (" << this->FileName << ")"); };
  solt::LASFile file;
  std::string error;
  if (!solt::ReadLASFile(this->FileName, options, file, error))
  {
    if (error != "aborted")
    {
      vtkErrorMacro(<< this->FileName << ": " << error);
    }
    return 1;
  }
  if (file.Points.Count == 0)
  {
    vtkWarningMacro(<< this->FileName << ": the LAS file has no points.");
  }
  FillOutput(file, output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSOLTLASReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent
     << "OriginMode: " << (this->OriginMode == BOUNDS_CENTER ? "BOUNDS_CENTER" : "HEADER_OFFSET")
     << "\n";
}
