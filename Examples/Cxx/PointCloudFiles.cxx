// SPDX-License-Identifier: BSD-3-Clause
#include "PointCloudFiles.h"

#include "VTKMessageCapture.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSTLReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace solt_cli
{
namespace
{
//------------------------------------------------------------------------------
[[noreturn]] void Fail(const std::string& path, const std::string& what)
{
  throw FileError(path + ": " + what);
}

//------------------------------------------------------------------------------
// Checks the file is a readable, non-empty regular file, and returns its size.
long long CheckReadable(const std::string& path)
{
  struct stat info;
  if (::stat(path.c_str(), &info) != 0)
  {
    Fail(path, std::strerror(errno));
  }
  if (S_ISDIR(info.st_mode))
  {
    Fail(path, "is a directory, not a point cloud file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    Fail(path, std::string("cannot open: ") + std::strerror(errno));
  }
  if (info.st_size == 0)
  {
    Fail(path, "is empty");
  }
  return static_cast<long long>(info.st_size);
}

//------------------------------------------------------------------------------
std::string ReadAll(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  if (!in && !in.eof())
  {
    Fail(path, "read error");
  }
  return content.str();
}

//------------------------------------------------------------------------------
void ThrowCaptured(const std::string& path, VTKMessageCapture* capture, const char* what)
{
  if (capture && capture->HasErrors())
  {
    const std::string first = capture->GetErrors().front();
    capture->Clear();
    Fail(path, std::string(what) + ": " + first);
  }
}

//------------------------------------------------------------------------------
template <typename Reader>
vtkSmartPointer<vtkPointSet> RunReader(
  Reader* reader, const std::string& path, VTKMessageCapture* capture)
{
  reader->SetFileName(path.c_str());
  reader->Update();
  ThrowCaptured(path, capture, "cannot be read");
  return vtkSmartPointer<vtkPointSet>(reader->GetOutput());
}

//------------------------------------------------------------------------------
bool StartsWith(const std::string& path, const char* magic)
{
  std::ifstream in(path, std::ios::binary);
  std::string head(std::strlen(magic), '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  return in && head == magic;
}
}

//------------------------------------------------------------------------------
std::string Extension(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return std::string();
  }
  std::string ext = path.substr(dot + 1);
  for (auto& c : ext)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return ext;
}

bool IsInputFormat(const std::string& ext)
{
  return ext == "ply" || ext == "vtp" || ext == "obj" || ext == "stl" || ext == "xyz" ||
    ext == "pts" || ext == "pcd";
}

bool IsCloudOutputFormat(const std::string& ext)
{
  return ext == "ply" || ext == "vtp" || ext == "xyz";
}

bool IsSurfaceOutputFormat(const std::string& ext)
{
  return ext == "ply" || ext == "vtp";
}

//------------------------------------------------------------------------------
InputCloud ReadPointCloud(const std::string& path, VTKMessageCapture* capture)
{
  InputCloud result;
  result.Format = Extension(path);
  if (!IsInputFormat(result.Format))
  {
    Fail(path, "unknown input format '." + result.Format +
        "' (readable: .ply .vtp .obj .stl .xyz .pts .pcd)");
  }
  CheckReadable(path);
  if (result.Format == "xyz" || result.Format == "pts" || result.Format == "pcd")
  {
    const std::string content = ReadAll(path);
    auto parse = result.Format == "xyz" ? ParseXYZ : result.Format == "pts" ? ParsePTS : ParsePCD;
    result.Cloud = parse(path, content, result.SkippedNonFinite);
    result.Data = result.Cloud;
    return result;
  }
  if (result.Format == "ply")
  {
    // vtkPLYReader reports a non-PLY file only through a generic warning.
    if (!StartsWith(path, "ply"))
    {
      Fail(path, "not a PLY file (it does not start with 'ply')");
    }
    vtkNew<vtkPLYReader> reader;
    result.Data = RunReader(reader.GetPointer(), path, capture);
  }
  else if (result.Format == "vtp")
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    if (!reader->CanReadFile(path.c_str()))
    {
      capture->Clear();
      Fail(path, "not a VTK XML PolyData (.vtp) file");
    }
    result.Data = RunReader(reader.GetPointer(), path, capture);
  }
  else if (result.Format == "obj")
  {
    vtkNew<vtkOBJReader> reader;
    result.Data = RunReader(reader.GetPointer(), path, capture);
  }
  else
  {
    vtkNew<vtkSTLReader> reader;
    result.Data = RunReader(reader.GetPointer(), path, capture);
  }
  if (!result.Data || result.Data->GetNumberOfPoints() == 0)
  {
    Fail(path, "contains no points (or is not a valid ." + result.Format + " file)");
  }
  result.Cloud = vtkSmartPointer<vtkPolyData>::New();
  result.Cloud->SetPoints(result.Data->GetPoints());
  result.Cloud->GetPointData()->PassData(result.Data->GetPointData());
  return result;
}

//------------------------------------------------------------------------------
void WritePolyData(
  vtkPolyData* data, const std::string& path, const std::string& ext, VTKMessageCapture* capture)
{
  if (ext == "xyz")
  {
    FILE* out = std::fopen(path.c_str(), "w");
    if (!out)
    {
      Fail(path, std::string("cannot write: ") + std::strerror(errno));
    }
    vtkDataArray* normals = data->GetPointData()->GetNormals();
    if (normals && normals->GetNumberOfComponents() != 3)
    {
      normals = nullptr;
    }
    const bool doubles = data->GetPoints() && data->GetPoints()->GetDataType() == VTK_DOUBLE;
    const char* row = doubles ? "%.17g %.17g %.17g" : "%.9g %.9g %.9g";
    bool ok = true;
    for (vtkIdType i = 0; i < data->GetNumberOfPoints() && ok; ++i)
    {
      double p[3];
      data->GetPoint(i, p);
      ok = std::fprintf(out, row, p[0], p[1], p[2]) > 0;
      if (normals)
      {
        double n[3];
        normals->GetTuple(i, n);
        ok = ok && std::fprintf(out, " %.7g %.7g %.7g", n[0], n[1], n[2]) > 0;
      }
      ok = ok && std::fputc('\n', out) != EOF;
    }
    ok = std::fclose(out) == 0 && ok;
    if (!ok)
    {
      Fail(path, std::string("write error: ") + std::strerror(errno));
    }
    return;
  }
  int written = 0;
  if (ext == "ply")
  {
    vtkNew<vtkPLYWriter> writer;
    writer->SetInputData(data);
    writer->SetFileName(path.c_str());
    writer->SetFileTypeToBinary();
    writer->SetDataByteOrderToLittleEndian();
    if (data->GetPointData()->GetArray("Colors"))
    {
      writer->SetArrayName("Colors"); // used when it is 3 or 4 unsigned chars
    }
    writer->AddComment("written by solt-resample");
    written = writer->Write();
  }
  else
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(data);
    writer->SetFileName(path.c_str());
    written = writer->Write();
  }
  ThrowCaptured(path, capture, "cannot be written");
  if (written != 1)
  {
    Fail(path, "cannot be written");
  }
}

//------------------------------------------------------------------------------
void CheckWritable(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string(".")
    : slash == 0                                     ? std::string("/")
                                                     : path.substr(0, slash);
  struct stat info;
  if (::stat(dir.c_str(), &info) != 0 || !S_ISDIR(info.st_mode))
  {
    Fail(path, "cannot be written: the folder " + dir + " does not exist");
  }
  if (::access(dir.c_str(), W_OK) != 0)
  {
    Fail(path, "cannot be written: the folder " + dir + " is not writable");
  }
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
  {
    Fail(path, "is a directory");
  }
}

//------------------------------------------------------------------------------
StagedOutputs::~StagedOutputs()
{
  if (!this->Committed)
  {
    for (const auto& file : this->Files)
    {
      std::remove(file.first.c_str());
    }
  }
}

std::string StagedOutputs::Stage(const std::string& target)
{
  const size_t slash = target.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string() : target.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? target : target.substr(slash + 1);
  const std::string ext = Extension(target);
  const std::string temp = dir + "." + base + ".tmp" + std::to_string(::getpid()) +
    (ext.empty() ? std::string() : "." + ext);
  this->Files.emplace_back(temp, target);
  return temp;
}

void StagedOutputs::Commit()
{
  for (size_t f = 0; f < this->Files.size(); ++f)
  {
    if (std::rename(this->Files[f].first.c_str(), this->Files[f].second.c_str()) != 0)
    {
      const std::string why = std::strerror(errno);
      for (size_t done = 0; done < f; ++done)
      {
        std::remove(this->Files[done].second.c_str()); // all or nothing
      }
      Fail(this->Files[f].second, "cannot be created: " + why);
    }
  }
  this->Committed = true;
}
}
