// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSOLTLASWriter.h"

#include "SOLTLASArrays.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkStringArray.h"
#include "vtkTypeTraits.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSOLTLASWriter);

namespace
{
//------------------------------------------------------------------------------
// The field-data tuple `name` with `n` finite components, or false.
bool FieldValues(vtkFieldData* fd, const char* name, int n, double* out)
{
  vtkDataArray* a = fd ? vtkDataArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
  if (!a || a->GetNumberOfTuples() < 1 || a->GetNumberOfComponents() * a->GetNumberOfTuples() < n)
  {
    return false;
  }
  for (int k = 0; k < n; ++k)
  {
    out[k] = a->GetComponent(k / a->GetNumberOfComponents(), k % a->GetNumberOfComponents());
    if (!std::isfinite(out[k]))
    {
      return false;
    }
  }
  return true;
}

// Copies the point array `name` (components values per point) into column, converted to
// T (rounded and clamped for integers); leaves column empty when there is no such array.
template <typename T>
void Column(vtkPointData* pd,
  const char* name,
  std::size_t n,
  std::vector<T>& column,
  int components = 1)
{
  vtkDataArray* a = pd->GetArray(name);
  column.clear();
  // Colors may come as RGBA (VTK's colour arrays): the first three components are used.
  const bool enough = components == 3 ? a && a->GetNumberOfComponents() >= 3
                                      : a && a->GetNumberOfComponents() == components;
  if (!enough || a->GetNumberOfTuples() != vtkIdType(n))
  {
    return;
  }
  column.resize(n * components);
  if (a->HasStandardMemoryLayout() && a->GetDataType() == vtkTypeTraits<T>::VTK_TYPE_ID &&
    a->GetNumberOfComponents() == components)
  {
    std::memcpy(column.data(), a->GetVoidPointer(0), column.size() * sizeof(T)); // same type
    return;
  }
  const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < components; ++k)
    {
      double v = a->GetComponent(vtkIdType(i), k);
      if (std::is_integral<T>::value)
      {
        v = std::isfinite(v) ? std::min(hi, std::max(lo, std::round(v))) : 0.0;
      }
      column[i * components + k] = static_cast<T>(v);
    }
  }
}

// Every other numeric point array of 1-3 components as an extra-bytes column.
void ExtraColumns(vtkPointData* pd,
  std::size_t n,
  solt::LASPoints& p,
  std::vector<std::string>& warnings)
{
  std::set<std::string> used;
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = pd->GetArray(i);
    solt::LASValueType type;
    if (!a || !a->GetName() || solt_las::StandardNames().count(a->GetName()) ||
      a->GetNumberOfComponents() > 3 || a->GetNumberOfTuples() != vtkIdType(n) ||
      !solt_las::LASType(a->GetDataType(), a->GetDataTypeSize(), type))
    {
      continue;
    }
    solt::LASExtraColumn c;
    c.Descriptor.Name = a->GetName();
    if (c.Descriptor.Name.size() > 32)
    {
      warnings.push_back(
        "extra-bytes name \"" + c.Descriptor.Name + "\" truncated to 32 characters");
      c.Descriptor.Name.resize(32);
    }
    if (c.Descriptor.Name.empty() || !used.insert(c.Descriptor.Name).second)
    {
      warnings.push_back("point array \"" + std::string(a->GetName()) +
        "\" not written: its extra-bytes name is empty or already used");
      continue;
    }
    c.Type = type;
    c.Components = a->GetNumberOfComponents();
    c.Values.resize(n * c.Components * solt::LASValueSize(type));
    if (a->HasStandardMemoryLayout())
    {
      // The values as they are (the type is the array's own; 64-bit integers stay exact).
      std::memcpy(c.Values.data(), a->GetVoidPointer(0), c.Values.size());
    }
    else
    {
      for (std::size_t t = 0; t < n; ++t)
      {
        for (int k = 0; k < c.Components; ++k)
        {
          c.Set(t * c.Components + k, a->GetComponent(vtkIdType(t), k));
        }
      }
    }
    p.Extra.push_back(std::move(c));
  }
}

//------------------------------------------------------------------------------
void GatherPoints(vtkPointSet* input, solt::LASPoints& p, std::vector<std::string>& warnings)
{
  const std::size_t n = static_cast<std::size_t>(input->GetNumberOfPoints());
  p.Count = n;
  FieldValues(input->GetFieldData(), "LASOrigin", 3, p.Origin);
  p.XYZ.resize(3 * n);
  vtkDataArray* xyz = input->GetPoints()->GetData();
  if (xyz->HasStandardMemoryLayout() && xyz->GetDataType() == VTK_DOUBLE)
  {
    std::memcpy(p.XYZ.data(), xyz->GetVoidPointer(0), p.XYZ.size() * sizeof(double));
  }
  else
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      for (int a = 0; a < 3; ++a)
      {
        p.XYZ[3 * i + a] = xyz->GetComponent(vtkIdType(i), a);
      }
    }
  }
  vtkPointData* pd = input->GetPointData();
  solt_las::ForEachStandardColumn(p, [pd, n](const char* name, int, auto& column, int comps) {
    Column(pd, name, n, column, comps);
  });
  for (const std::string& name : solt_las::StandardNames())
  {
    vtkAbstractArray* a = pd->GetAbstractArray(name.c_str());
    if (a && !vtkDataArray::SafeDownCast(pd->GetAbstractArray(name.c_str())))
    {
      warnings.push_back("point array " + name + " is not numeric: not written");
    }
    else if (a &&
      (a->GetNumberOfTuples() != vtkIdType(n) ||
        (name == "Colors" || name == "WaveformXYZ" ? a->GetNumberOfComponents() < 3
                                                   : a->GetNumberOfComponents() != 1)))
    {
      warnings.push_back("point array " + name + " has " +
        std::to_string(a->GetNumberOfComponents()) +
        " components or the wrong size for its LAS field: not written");
    }
  }
  ExtraColumns(pd, n, p, warnings);
}

int AutomaticFormat(vtkPointSet* input)
{
  double format = -1;
  if (FieldValues(input->GetFieldData(), "LASPointFormat", 1, &format) && format >= 0 &&
    format <= 10 && format == std::floor(format))
  {
    return static_cast<int>(format);
  }
  vtkPointData* pd = input->GetPointData();
  vtkDataArray* colors = pd->GetArray("Colors");
  const bool hasColors = colors && colors->GetNumberOfComponents() >= 3;
  return hasColors ? (pd->GetArray("NIR") ? 8 : 7) : 6;
}

void HeaderOptions(vtkPointSet* input, solt::LASWriteOptions& o)
{
  vtkFieldData* fd = input->GetFieldData();
  double v[3];
  if (FieldValues(fd, "LASScale", 3, v) && v[0] > 0 && v[1] > 0 && v[2] > 0)
  {
    std::copy(v, v + 3, o.Scale);
  }
  if (FieldValues(fd, "LASOffset", 3, v))
  {
    std::copy(v, v + 3, o.Offset);
    o.HasOffset = true;
  }
  if (FieldValues(fd, "LASGlobalEncoding", 1, v) && v[0] >= 0 && v[0] < 65536)
  {
    o.GlobalEncoding = static_cast<std::uint16_t>(v[0]);
  }
  if (FieldValues(fd, "LASFileSourceId", 1, v) && v[0] >= 0 && v[0] < 65536)
  {
    o.FileSourceId = static_cast<std::uint16_t>(v[0]);
  }
  vtkStringArray* system =
    fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray("LASSystemIdentifier")) : nullptr;
  if (system && system->GetNumberOfValues() > 0)
  {
    o.SystemIdentifier = system->GetValue(0).substr(0, 32);
  }
  o.GeneratingSoftware = "SOLT vtkSOLTLASWriter";
}
}

// The input's coordinate-system records (field data LASProjection<id>, as the reader gives
// them) as VLRs; a warning when only GeoTIFF keys describe it and the point format (6-10)
// allows only a WKT.
std::vector<solt::LASVariableRecord> ProjectionRecords(
  vtkFieldData* fd, int pointFormat, std::string& warning)
{
  std::vector<solt::LASVariableRecord> records;
  bool wkt = false, geoTiff = false;
  for (int i = 0; fd && i < fd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = fd->GetAbstractArray(i);
    const int id = a ? solt_las::ProjectionRecordId(a->GetName()) : -1;
    if (id < 0 || a->GetDataTypeSize() != 1 || !a->IsNumeric())
    {
      continue;
    }
    solt::LASVariableRecord r;
    r.UserId = "LASF_Projection";
    r.RecordId = static_cast<std::uint16_t>(id);
    r.Description = id == 2112 ? "OGC COORDINATE SYSTEM WKT" : "SOLT: from the input";
    const auto* bytes = static_cast<const unsigned char*>(a->GetVoidPointer(0));
    r.Data.assign(bytes, bytes + a->GetNumberOfValues() * a->GetNumberOfComponents());
    wkt = wkt || id == 2112;
    geoTiff = geoTiff || (id >= 34735 && id <= 34737);
    records.push_back(std::move(r));
  }
  if (geoTiff && !wkt && pointFormat >= 6)
  {
    warning = "the coordinate system is given as GeoTIFF keys, which LAS 1.4 does not allow "
              "with point format " +
      std::to_string(pointFormat) +
      " (only a WKT): written, but readers may ignore it; choose a point format of 0-5 to "
      "keep it valid";
  }
  return records;
}

//------------------------------------------------------------------------------
vtkSOLTLASWriter::vtkSOLTLASWriter() = default;

vtkSOLTLASWriter::~vtkSOLTLASWriter()
{
  this->SetFileName(nullptr);
}

vtkPointSet* vtkSOLTLASWriter::GetInput()
{
  return vtkPointSet::SafeDownCast(this->Superclass::GetInput());
}

int vtkSOLTLASWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

//------------------------------------------------------------------------------
void vtkSOLTLASWriter::WriteData()
{
  this->OutputString.clear();
  this->WrittenPointFormat = -1;
  vtkPointSet* input = this->GetInput();
  if (!input || !input->GetPoints() || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("No points to write: the input is empty.");
    return;
  }
  if (!this->WriteToOutputString && (!this->FileName || !*this->FileName))
  {
    vtkErrorMacro("No FileName: set the LAS file to write (or WriteToOutputString).");
    return;
  }
  solt::LASPoints points;
  std::vector<std::string> warnings;
  GatherPoints(input, points, warnings);
  for (const std::string& w : warnings)
  {
    vtkWarningMacro(<< w);
  }
  solt::LASWriteOptions options;
  options.VersionMinor = 4;
  options.PointFormat = this->PointFormat >= 0 ? this->PointFormat : AutomaticFormat(input);
  HeaderOptions(input, options);
  std::string projectionWarning;
  options.Records =
    ProjectionRecords(input->GetFieldData(), options.PointFormat, projectionWarning);
  if (!projectionWarning.empty())
  {
    vtkWarningMacro(<< projectionWarning);
  }
  solt::LASWriter writer;
  std::string error;
  if (!writer.Prepare(points, options, error))
  {
    vtkErrorMacro(<< error << "; nothing written.");
    return;
  }
  const auto progress = [this](double f) { this->UpdateProgress(f); };
  const auto aborted = [this]() { return this->GetAbortExecute() != 0; };
  if (this->WriteToOutputString)
  {
    std::ostringstream out;
    if (writer.Write(out, progress, aborted))
    {
      this->OutputString = out.str();
    }
  }
  else
  {
    std::ofstream out(this->FileName, std::ios::binary | std::ios::trunc);
    if (!out)
    {
      vtkErrorMacro("Cannot open " << this->FileName << " for writing; nothing written.");
      return;
    }
    if (!writer.Write(out, progress, aborted))
    {
      out.close();
      std::remove(this->FileName);
      if (!aborted())
      {
        vtkErrorMacro(
          "Writing " << this->FileName << " failed (disk full?); the file is removed.");
      }
      return;
    }
  }
  if (aborted())
  {
    return;
  }
  this->WrittenPointFormat = options.PointFormat;
}

//------------------------------------------------------------------------------
void vtkSOLTLASWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "PointFormat: " << this->PointFormat << "\n";
  os << indent << "WriteToOutputString: " << (this->WriteToOutputString ? "On" : "Off") << "\n";
  os << indent << "WrittenPointFormat: " << this->WrittenPointFormat << "\n";
}
