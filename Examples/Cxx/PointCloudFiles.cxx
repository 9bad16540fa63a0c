// SPDX-License-Identifier: BSD-3-Clause
#include "PointCloudFiles.h"

#include "VTKMessageCapture.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPoints.h"
#include "vtkSOLTLASReader.h"
#include "vtkSOLTLASWriter.h"
#include "vtkSTLReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iterator>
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
std::string ReadAll(const std::string& path, long long size)
{
  std::ifstream in(path, std::ios::binary);
  std::string content(static_cast<size_t>(size), '\0');
  in.read(&content[0], static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size))
  {
    Fail(path, "read error (the file changed or could not be read to its end)");
  }
  return content;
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
// vtkSOLTLASReader: its first error ("vtkSOLTLASReader: <file>: <why>") becomes one line
// naming the user's file once.
vtkSmartPointer<vtkPointSet> RunLASReader(const std::string& path, VTKMessageCapture* capture)
{
  vtkNew<vtkSOLTLASReader> reader; // origin = the header's offset: exact, and kept on write
  reader->SetFileName(path.c_str());
  try
  {
    reader->Update();
  }
  catch (const std::bad_alloc&)
  {
    capture->Clear();
    Fail(path, "cannot be read: not enough memory for its points");
  }
  if (capture && capture->HasErrors())
  {
    std::string first = capture->GetErrors().front();
    capture->Clear();
    const size_t named = first.find(path + ": ");
    if (named != std::string::npos)
    {
      first = first.substr(named + path.size() + 2);
    }
    Fail(path, first);
  }
  return vtkSmartPointer<vtkPointSet>(reader->GetOutput());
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
// The text of a file we parse ourselves: a UTF-8 byte-order mark (some Windows editors
// write one) is skipped; UTF-16 text is refused, it would read as garbage bytes.
std::string_view WithoutByteOrderMark(const std::string& path, const std::string& content)
{
  if (content.compare(0, 3, "\xEF\xBB\xBF") == 0)
  {
    return std::string_view(content).substr(3);
  }
  if (content.compare(0, 2, "\xFF\xFE") == 0 || content.compare(0, 2, "\xFE\xFF") == 0)
  {
    Fail(path, "starts with a UTF-16 byte-order mark: save it as UTF-8 or ASCII text");
  }
  return content;
}

//------------------------------------------------------------------------------
// The counts a VTP's Piece elements declare, before vtkXMLPolyDataReader allocates them:
// VTK's compressors shrink a 32 KiB block to no fewer than ~50 bytes (~650 to 1), and a
// point or a cell takes at least 3 (resp. 1) bytes, so more than 1024 of them per byte
// of file is a corrupt count (NumberOfPoints="1152921504606846981": a 2^60-point malloc).
void CheckVTPCounts(const std::string& path, const std::string& content)
{
  const char* counts[] = { "NumberOfPoints", "NumberOfVerts", "NumberOfLines",
    "NumberOfStrips", "NumberOfPolys" };
  const long double limit = 1024.0L * static_cast<long double>(content.size());
  for (size_t piece = content.find("<Piece"); piece != std::string::npos;
       piece = content.find("<Piece", piece + 1))
  {
    const std::string tag = content.substr(piece, content.find('>', piece) - piece);
    for (const char* count : counts)
    {
      const size_t at = tag.find(std::string(count) + "=\"");
      if (at == std::string::npos)
      {
        continue;
      }
      const size_t start = at + std::strlen(count) + 2;
      const size_t length = std::min<size_t>(40, tag.find('"', start) - start);
      const std::string value = tag.substr(start, length);
      if (!(std::strtold(value.c_str(), nullptr) <= limit))
      {
        Fail(path, std::string("declares ") + count + "=\"" + value + "\", more than its " +
            std::to_string(content.size()) +
            " bytes can hold even compressed (truncated or corrupt file)");
      }
    }
  }
}

//------------------------------------------------------------------------------
// Cells read by a VTK reader must name existing points (the filters and the metrics
// index the points with them): the first bad index fails the read.
void CheckCells(const std::string& path, vtkPointSet* data)
{
  vtkPolyData* poly = vtkPolyData::SafeDownCast(data);
  if (!poly)
  {
    return;
  }
  const vtkIdType n = poly->GetNumberOfPoints();
  const std::pair<vtkCellArray*, const char*> kinds[] = { { poly->GetVerts(), "vertex cell" },
    { poly->GetLines(), "line" }, { poly->GetPolys(), "polygon" },
    { poly->GetStrips(), "triangle strip" } };
  for (const auto& kind : kinds)
  {
    vtkCellArray* cells = kind.first;
    if (!cells || cells->GetNumberOfCells() == 0)
    {
      continue;
    }
    if (!cells->IsValid())
    {
      Fail(path, std::string("corrupt ") + kind.second +
          " offsets (not increasing from 0 to the connectivity's length)");
    }
    vtkIdType npts = 0;
    const vtkIdType* ids = nullptr;
    auto iter = vtk::TakeSmartPointer(cells->NewIterator());
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
    {
      iter->GetCurrentCell(npts, ids);
      for (vtkIdType k = 0; k < npts; ++k)
      {
        if (ids[k] < 0 || ids[k] >= n)
        {
          Fail(path, std::string(kind.second) + " " + std::to_string(iter->GetCurrentCellId()) +
              " refers to point " + std::to_string(ids[k]) + "; the file has " +
              std::to_string(n) + " points (0.." + std::to_string(n - 1) + ")");
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
// Extents SOLT can work in: the bounding box's longest side must stay within
// [1e-60, 1e60] (or be 0: coincident points, which the filters report). Beyond, the
// squared areas of its triangles leave the double range.
void CheckExtent(const std::string& path, vtkPoints* points)
{
  // The box of the cloud's bulk: per axis from the 1st to the 99th percentile of an evenly
  // strided sample (at most 65,536 points), so a few far strays (which the filters handle)
  // do not make a sound cloud look out of range.
  std::vector<double> v[3];
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  double full[3][2] = { { HUGE_VAL, -HUGE_VAL }, { HUGE_VAL, -HUGE_VAL }, { HUGE_VAL, -HUGE_VAL } };
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    for (int c = 0; c < 3 && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); ++c)
    {
      full[c][0] = std::min(full[c][0], p[c]);
      full[c][1] = std::max(full[c][1], p[c]);
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    if (full[c][0] <= full[c][1] && !std::isfinite(full[c][1] - full[c][0]))
    {
      Fail(path, "coordinates span more than the double range allows: the bounding box's "
                 "longest side is beyond the double range; rescale the cloud");
    }
  }
  const vtkIdType step = std::max<vtkIdType>(1, n / 65536);
  for (vtkIdType i = 0; i < n; i += step)
  {
    double p[3];
    points->GetPoint(i, p);
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
    {
      for (int c = 0; c < 3; ++c)
      {
        v[c].push_back(p[c]);
      }
    }
  }
  if (v[0].empty())
  {
    return; // no finite point: reported later
  }
  double lo[3], hi[3];
  for (int c = 0; c < 3; ++c)
  {
    const std::size_t m = v[c].size(), a = m / 100, b = m - 1 - m / 100;
    std::nth_element(v[c].begin(), v[c].begin() + a, v[c].end());
    lo[c] = v[c][a];
    std::nth_element(v[c].begin(), v[c].begin() + b, v[c].end());
    hi[c] = v[c][b];
  }
  const double side = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
  char shown[32];
  std::snprintf(shown, sizeof(shown), "%.3g", side);
  if (!(side <= 1e60))
  {
    Fail(path, std::string("coordinates span more than the double range allows: the longest "
                           "side of the box holding 98% of the points is ") +
        (std::isinf(side) ? "beyond the double range" : shown) +
        ", above 1e+60 (squared triangle areas would overflow); rescale the cloud");
  }
  if (side > 0.0 && side < 1e-60)
  {
    Fail(path, std::string("coordinates span less than the double range allows: the longest "
                           "side of the box holding 98% of the points is ") +
        shown + ", below 1e-60 (squared triangle areas would underflow); rescale the cloud");
  }
}

//------------------------------------------------------------------------------
// vtkSTLReader reads a short binary STL without complaint: check its triangle count.
void CheckSTL(const std::string& path, long long size)
{
  std::ifstream in(path, std::ios::binary);
  char header[84] = {};
  in.read(header, 84);
  const std::streamsize got = in.gcount();
  std::string start(header, static_cast<size_t>(got));
  const size_t first = start.find_first_not_of(" \t\r\n");
  const bool solid = first != std::string::npos && start.compare(first, 5, "solid") == 0;
  if (got == 84)
  {
    uint32_t count = 0;
    std::memcpy(&count, header + 80, 4);
    if (84 + 50 * static_cast<long long>(count) == size)
    {
      return; // binary, complete
    }
  }
  if (start.compare(0, 3, "\xEF\xBB\xBF") == 0)
  {
    Fail(path, "starts with a UTF-8 byte-order mark: remove it (an ASCII STL starts with "
               "'solid', a binary one's triangle count matches its size)");
  }
  if (!solid)
  {
    Fail(path, got < 84 ? "not an STL file (too short)"
                        : "truncated or corrupt binary STL (its triangle count does not match "
                          "the file size)");
  }
  // ASCII: text only (printable, tab, newline, carriage return). vtkSTLReader takes a
  // control byte inside a keyword for the start of an endless token and grows its buffers
  // without bound, and it reads a file with a few other bytes as binary, trusting a
  // triangle count made of text.
  in.clear();
  in.seekg(0);
  char buffer[1 << 16];
  long long offset = 0;
  while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0)
  {
    const std::streamsize count = in.gcount();
    for (std::streamsize k = 0; k < count; ++k)
    {
      const unsigned char c = static_cast<unsigned char>(buffer[k]);
      if (!((c >= 0x20 && c < 0x7f) || c == '\t' || c == '\n' || c == '\r'))
      {
        char shown[96];
        std::snprintf(shown, sizeof(shown),
          "an ASCII STL holds a byte that is not text (0x%02x at offset %lld)", c, offset + k);
        Fail(path, shown);
      }
    }
    offset += count;
  }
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
    ext == "pts" || ext == "pcd" || ext == "las";
}

bool IsCloudOutputFormat(const std::string& ext)
{
  return ext == "ply" || ext == "vtp" || ext == "xyz" || ext == "las";
}

std::string FormatHint(const std::string& ext)
{
  return ext == "laz" ? "LAZ (compressed LAS) is not supported: decompress it to LAS first, "
                        "e.g. with `laszip -i f.laz -o f.las` or `pdal translate f.laz f.las`"
                      : std::string();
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
  if (!FormatHint(result.Format).empty())
  {
    Fail(path, FormatHint(result.Format));
  }
  if (!IsInputFormat(result.Format))
  {
    Fail(path, "unknown input format '." + result.Format +
        "' (readable: .ply .vtp .obj .stl .xyz .pts .pcd .las)");
  }
  const long long size = CheckReadable(path);
  const std::string& f = result.Format;
  if (f == "xyz" || f == "pts" || f == "pcd" || f == "ply" || f == "obj")
  {
    const std::string content = ReadAll(path, size);
    const std::string_view text = WithoutByteOrderMark(path, content);
    if (f == "ply" || f == "obj")
    {
      long long skippedFaces = 0;
      result.Data = (f == "ply" ? ParsePLY : ParseOBJ)(path, text, skippedFaces);
      if (skippedFaces > 0 && capture)
      {
        capture->DisplayWarningText((path + ": " + std::to_string(skippedFaces) +
          " faces with fewer than 3 corners were ignored").c_str());
      }
    }
    else
    {
      auto parse = f == "xyz" ? ParseXYZ : f == "pts" ? ParsePTS : ParsePCD;
      result.Data = parse(path, text, result.SkippedNonFinite);
    }
  }
  else if (f == "vtp")
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    if (!reader->CanReadFile(path.c_str()))
    {
      capture->Clear();
      Fail(path, "not a VTK XML PolyData (.vtp) file");
    }
    CheckVTPCounts(path, ReadAll(path, size));
    try
    {
      result.Data = RunReader(reader.GetPointer(), path, capture);
    }
    catch (const std::bad_alloc&)
    {
      capture->Clear();
      Fail(path, "cannot be read: it declares more points or cells than fit in memory");
    }
    CheckCells(path, result.Data);
  }
  else if (f == "las")
  {
    result.Data = RunLASReader(path, capture);
  }
  else
  {
    CheckSTL(path, size);
    vtkNew<vtkSTLReader> reader;
    result.Data = RunReader(reader.GetPointer(), path, capture);
  }
  if (!result.Data || result.Data->GetNumberOfPoints() == 0)
  {
    Fail(path, "contains no points (or is not a valid ." + result.Format + " file)");
  }
  CheckExtent(path, result.Data->GetPoints());
  if (f == "xyz" || f == "pts" || f == "pcd")
  {
    result.Cloud = vtkPolyData::SafeDownCast(result.Data); // points only already
    return result;
  }
  result.Cloud = vtkSmartPointer<vtkPolyData>::New();
  result.Cloud->SetPoints(result.Data->GetPoints());
  result.Cloud->GetPointData()->PassData(result.Data->GetPointData());
  result.Cloud->GetFieldData()->PassData(result.Data->GetFieldData()); // georeferencing
  return result;
}

namespace
{
// Binary little-endian PLY of the points (x y z: double when the points are double, float
// when they are float, so no coordinate is rounded; then float nx ny nz when the data has
// 3-component Normals, then uchar red green blue when it has a 3- or 4-component unsigned
// char Colors array) and of the polygons (uchar count, int ids). Our own writer: Debian's
// VTK 9.1 vtkPLYWriter drops the normals and colours that ParaView's 9.2 one writes, so
// the output would depend on the build mode.
void WriteBinaryPLY(vtkPolyData* data, StagedFile& out)
{
  vtkDataArray* normals = data->GetPointData()->GetNormals();
  if (normals && normals->GetNumberOfComponents() != 3)
  {
    normals = nullptr;
  }
  vtkDataArray* colors = data->GetPointData()->GetArray("Colors");
  if (colors &&
    !(colors->GetDataType() == VTK_UNSIGNED_CHAR &&
      (colors->GetNumberOfComponents() == 3 || colors->GetNumberOfComponents() == 4)))
  {
    colors = nullptr;
  }
  const vtkIdType n = data->GetNumberOfPoints();
  vtkCellArray* polys = data->GetPolys();
  const vtkIdType faces = polys ? polys->GetNumberOfCells() : 0;
  // float32 keeps 24 bits: at a 1e9 offset its step is 64 units, which would collapse a
  // double cloud far from the origin onto a few points.
  const bool doubles = data->GetPoints() && data->GetPoints()->GetDataType() == VTK_DOUBLE;
  const char* xyzType = doubles ? "double" : "float";
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\ncomment written by solt-resample\n"
         << "element vertex " << n << "\nproperty " << xyzType << " x\nproperty " << xyzType
         << " y\nproperty " << xyzType << " z\n";
  if (normals)
  {
    header << "property float nx\nproperty float ny\nproperty float nz\n";
  }
  if (colors)
  {
    header << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  }
  header << "element face " << faces << "\nproperty list uchar int vertex_indices\nend_header\n";
  out.Write(header.str());
  static_assert(sizeof(float) == 4 && sizeof(std::int32_t) == 4, "PLY float and int are 4 bytes");
  // x86-64 and arm64 are little endian, as the header says.
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    const float xyz[3] = { static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]) };
    if (doubles)
    {
      out.Write(p, sizeof(p));
    }
    else
    {
      out.Write(xyz, sizeof(xyz));
    }
    if (normals)
    {
      double v[3];
      normals->GetTuple(i, v);
      const float f[3] = { static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]) };
      out.Write(f, sizeof(f));
    }
    if (colors)
    {
      const unsigned char c[3] = { static_cast<unsigned char>(colors->GetComponent(i, 0)),
        static_cast<unsigned char>(colors->GetComponent(i, 1)),
        static_cast<unsigned char>(colors->GetComponent(i, 2)) };
      out.Write(c, sizeof(c));
    }
  }
  if (polys)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
    {
      const unsigned char count = static_cast<unsigned char>(std::min<vtkIdType>(npts, 255));
      out.Write(&count, 1);
      for (vtkIdType k = 0; k < count; ++k)
      {
        const std::int32_t id = static_cast<std::int32_t>(ids[k]);
        out.Write(&id, sizeof(id));
      }
    }
  }
}

//------------------------------------------------------------------------------
// `x y z [nx ny nz]` rows: 17 significant digits for double points (they read back
// identically), 9 for float ones, 7 for the normals.
void WriteXYZ(vtkPolyData* data, StagedFile& out)
{
  vtkDataArray* normals = data->GetPointData()->GetNormals();
  if (normals && normals->GetNumberOfComponents() != 3)
  {
    normals = nullptr;
  }
  const bool doubles = data->GetPoints() && data->GetPoints()->GetDataType() == VTK_DOUBLE;
  const char* row = doubles ? "%.17g %.17g %.17g" : "%.9g %.9g %.9g";
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    char line[256];
    double p[3];
    data->GetPoint(i, p);
    int length = std::snprintf(line, sizeof(line), row, p[0], p[1], p[2]);
    if (normals)
    {
      double v[3];
      normals->GetTuple(i, v);
      length += std::snprintf(
        line + length, sizeof(line) - length, " %.7g %.7g %.7g", v[0], v[1], v[2]);
    }
    line[length++] = '\n';
    out.Write(line, static_cast<size_t>(length));
  }
}

//------------------------------------------------------------------------------
// The LASOrigin field data (vtkSOLTLASReader's points are relative to it), or null.
vtkDataArray* LASOrigin(vtkPolyData* data)
{
  vtkDataArray* origin = data->GetFieldData()->GetArray("LASOrigin");
  return origin && origin->GetNumberOfComponents() == 3 && origin->GetNumberOfTuples() == 1
    ? origin
    : nullptr;
}

//------------------------------------------------------------------------------
// For the formats without field data (.ply, .xyz): the points moved back to absolute
// coordinates (point + LASOrigin, double), so the file is in the input's frame.
vtkSmartPointer<vtkPolyData> Absolute(vtkPolyData* data)
{
  vtkDataArray* origin = LASOrigin(data);
  double o[3] = { 0.0, 0.0, 0.0 };
  if (origin)
  {
    origin->GetTuple(0, o);
  }
  if ((o[0] == 0.0 && o[1] == 0.0 && o[2] == 0.0) || !data->GetPoints())
  {
    return data;
  }
  auto shifted = vtkSmartPointer<vtkPolyData>::New();
  shifted->ShallowCopy(data);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const vtkIdType n = data->GetNumberOfPoints();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    points->SetPoint(i, p[0] + o[0], p[1] + o[1], p[2] + o[2]);
  }
  shifted->SetPoints(points);
  return shifted;
}
}

//------------------------------------------------------------------------------
void WritePolyData(vtkPolyData* data, const std::string& target, const std::string& ext,
  StagedOutputs& staged, VTKMessageCapture* capture)
{
  if (ext == "las")
  {
    // In memory, like .vtp; point format, scale and offset from the input's LAS field data
    // when it has some (vtkSOLTLASWriter), LASOrigin added back.
    vtkNew<vtkSOLTLASWriter> writer;
    writer->SetInputData(data);
    writer->WriteToOutputStringOn();
    const int written = writer->Write();
    ThrowCaptured(target, capture, "cannot be written");
    if (written != 1 || writer->GetOutputString().empty())
    {
      Fail(target, "cannot be written: the LAS writer failed");
    }
    const std::string& bytes = writer->GetOutputString();
    staged.Write(target, bytes.data(), bytes.size());
    return;
  }
  if (ext == "vtp")
  {
    // VTK's XML writer crashes on a write error of its file (full disk, file-size limit):
    // it writes to memory, StagedFile writes the bytes with checked calls.
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(data);
    writer->WriteToOutputStringOn();
    // Inline binary, not VTK's default appended raw data: Debian 12's patched expat (2.5.0
    // +deb12u5, the 2.6 reparse deferral) makes VTK's readers reject appended files.
    writer->SetDataModeToBinary();
    const int written = writer->Write();
    ThrowCaptured(target, capture, "cannot be written");
    if (written != 1)
    {
      Fail(target, "cannot be written: VTK's XML writer failed");
    }
    const std::string bytes = writer->GetOutputString();
    staged.Write(target, bytes.data(), bytes.size());
    return;
  }
  const vtkSmartPointer<vtkPolyData> absolute = Absolute(data);
  StagedFile& out = staged.Open(target);
  if (ext == "ply")
  {
    WriteBinaryPLY(absolute, out);
  }
  else
  {
    WriteXYZ(absolute, out);
  }
  out.Close();
}
}
