// SPDX-License-Identifier: BSD-3-Clause
#include "PointCloudFiles.h"

#include "VTKMessageCapture.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkCellArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPoints.h"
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
// vtkPLYReader trusts the header: a header without end_header crashes it and short binary
// data only gives warnings. Check the header and the size of the binary vertex data first.
void CheckPLY(const std::string& path, long long size)
{
  std::ifstream in(path, std::ios::binary);
  std::string head(static_cast<size_t>(std::min<long long>(size, 1 << 16)), '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  if (head.compare(0, 3, "ply") != 0)
  {
    Fail(path, "not a PLY file (it does not start with 'ply')");
  }
  const size_t end = head.find("end_header");
  const size_t eol = end == std::string::npos ? end : head.find('\n', end);
  if (eol == std::string::npos)
  {
    Fail(path, "PLY header has no end_header line (truncated or not a PLY file)");
  }
  std::istringstream lines(head.substr(0, end));
  std::string line, format;
  struct Element
  {
    std::string Name;
    long long Count = 0;
    long long RowBytes = 0; // -1 when a property is a list
    bool X = false, Y = false, Z = false;
    std::vector<bool> Lists; // per property: is it a list
    struct Property
    {
      std::string Name, Type, CountType; // CountType empty for scalars
    };
    std::vector<Property> Properties;
  };
  std::vector<Element> elements;
  auto typeSize = [](const std::string& t) -> int {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8")
      return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16")
      return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" ||
      t == "float32")
      return 4;
    if (t == "double" || t == "float64")
      return 8;
    return 0;
  };
  while (std::getline(lines, line))
  {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format")
    {
      words >> format;
    }
    else if (key == "element")
    {
      Element e;
      if (!(words >> e.Name >> e.Count) || e.Count < 0)
      {
        Fail(path, "malformed PLY header line '" + line + "'");
      }
      elements.push_back(e);
    }
    else if (key == "property")
    {
      std::string type, name;
      words >> type;
      if (elements.empty())
      {
        Fail(path, "PLY property before any element");
      }
      Element& e = elements.back();
      e.Lists.push_back(type == "list");
      if (type == "list")
      {
        std::string countType, itemType, listName;
        words >> countType >> itemType >> listName;
        if (typeSize(countType) == 0 || typeSize(itemType) == 0)
        {
          Fail(path, "malformed PLY header line '" + line + "'");
        }
        e.Properties.push_back({ listName, itemType, countType });
        e.RowBytes = -1;
        continue;
      }
      words >> name;
      if (typeSize(type) == 0)
      {
        Fail(path, "unknown PLY property type '" + type + "'");
      }
      e.Properties.push_back({ name, type, std::string() });
      if (e.RowBytes >= 0)
      {
        e.RowBytes += typeSize(type);
      }
      e.X = e.X || name == "x";
      e.Y = e.Y || name == "y";
      e.Z = e.Z || name == "z";
    }
  }
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
  {
    Fail(path, "PLY header has no valid format line");
  }
  bool hasVertices = false;
  long long bytes = static_cast<long long>(eol + 1); // data needed up to the vertices
  bool sized = true;                                 // no list element before them
  for (const Element& e : elements)
  {
    if (e.Name == "vertex")
    {
      hasVertices = true;
      if (!(e.X && e.Y && e.Z))
      {
        Fail(path, "the PLY vertex element lacks x, y or z");
      }
      if (format != "ascii" && sized && e.RowBytes > 0 && bytes + e.Count * e.RowBytes > size)
      {
        Fail(path, "truncated PLY data: " + std::to_string(e.Count) + " vertices of " +
            std::to_string(e.RowBytes) + " bytes declared, the file ends before");
      }
      break;
    }
    sized = sized && e.RowBytes >= 0;
    bytes += sized ? e.Count * e.RowBytes : 0;
  }
  if (!hasVertices)
  {
    Fail(path, "PLY header has no vertex element");
  }
  for (const Element& e : elements)
  {
    // vtkPLYReader dereferences the face list without checking it exists.
    if (e.Name == "face" && e.Count > 0)
    {
      bool indices = false;
      for (const auto& prop : e.Properties)
      {
        indices = indices || (!prop.CountType.empty() && prop.Name == "vertex_indices");
      }
      if (!indices)
      {
        Fail(path, "the PLY face element has no 'vertex_indices' list");
      }
    }
  }
  if (format != "ascii")
  {
    // Binary: vtkPLY trusts list counts and indices (a corrupt face list crashes it), so the
    // body is walked here: every list count must keep the data inside the file, and every
    // vertex index must name an existing vertex.
    std::ifstream body(path, std::ios::binary);
    body.seekg(static_cast<std::streamoff>(eol + 1));
    std::string data((std::istreambuf_iterator<char>(body)), std::istreambuf_iterator<char>());
    const bool swap = format == "binary_big_endian";
    auto integer = [&](size_t at, const std::string& type) -> long long {
      const int n = typeSize(type);
      unsigned char b[8] = {};
      std::memcpy(b, data.data() + at, n);
      if (swap)
      {
        std::reverse(b, b + n);
      }
      const bool isSigned = type == "char" || type == "int8" || type == "short" ||
        type == "int16" || type == "int" || type == "int32";
      if (type == "float" || type == "float32" || type == "double" || type == "float64")
      {
        double v = 0.0;
        if (n == 4)
        {
          float f;
          std::memcpy(&f, b, 4);
          v = f;
        }
        else
        {
          std::memcpy(&v, b, 8);
        }
        return std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e12 ? static_cast<long long>(v) : -1;
      }
      unsigned long long u = 0;
      std::memcpy(&u, b, n); // little endian host
      if (isSigned && n < 8 && (u >> (8 * n - 1)) & 1ULL)
      {
        return -static_cast<long long>((1ULL << (8 * n)) - u);
      }
      return static_cast<long long>(u);
    };
    long long vertices = 0;
    for (const Element& e : elements)
    {
      if (e.Name == "vertex")
      {
        vertices = e.Count;
      }
    }
    size_t at = 0;
    auto need = [&](size_t bytesNeeded, const Element& e) {
      if (at + bytesNeeded > data.size())
      {
        Fail(path, "truncated or corrupt PLY data in element '" + e.Name +
            "' (the file ends before its declared content)");
      }
    };
    for (const Element& e : elements)
    {
      if (e.RowBytes >= 0)
      {
        need(static_cast<size_t>(e.Count) * static_cast<size_t>(e.RowBytes), e);
        at += static_cast<size_t>(e.Count) * static_cast<size_t>(e.RowBytes);
        continue;
      }
      for (long long i = 0; i < e.Count; ++i)
      {
        for (const auto& prop : e.Properties)
        {
          if (prop.CountType.empty())
          {
            need(typeSize(prop.Type), e);
            at += typeSize(prop.Type);
            continue;
          }
          need(typeSize(prop.CountType), e);
          const long long count = integer(at, prop.CountType);
          at += typeSize(prop.CountType);
          if (count < 0 || count > 1000000)
          {
            Fail(path, "corrupt PLY data: list '" + prop.Name + "' of element '" + e.Name +
                "' has length " + std::to_string(count));
          }
          const size_t item = typeSize(prop.Type);
          need(static_cast<size_t>(count) * item, e);
          if (prop.Name == "vertex_indices" || prop.Name == "vertex_index")
          {
            for (long long k = 0; k < count; ++k)
            {
              const long long id = integer(at + k * item, prop.Type);
              if (id < 0 || id >= vertices)
              {
                Fail(path, "corrupt PLY data: element '" + e.Name + "' " + std::to_string(i) +
                    " refers to vertex " + std::to_string(id) + " of " + std::to_string(vertices));
              }
            }
          }
          at += static_cast<size_t>(count) * item;
        }
      }
    }
    return;
  }
  // ASCII: vtkPLY reads one element per line and asserts (aborts) or crashes on a short
  // line or a missing one, so the whole body is checked here: per line, one word per
  // scalar property, a count and that many words per list property, all numbers.
  std::ifstream body(path, std::ios::binary);
  body.seekg(static_cast<std::streamoff>(eol + 1));
  std::string text((std::istreambuf_iterator<char>(body)), std::istreambuf_iterator<char>());
  size_t pos = 0;
  long long lineNumber = 0;
  auto nextLine = [&](std::string& out) {
    while (pos < text.size())
    {
      const size_t nl = text.find('\n', pos);
      const size_t stop = nl == std::string::npos ? text.size() : nl;
      out = text.substr(pos, stop - pos);
      pos = stop + 1;
      ++lineNumber;
      if (out.find_first_not_of(" \t\r") != std::string::npos)
      {
        return true;
      }
    }
    return false;
  };
  std::string row;
  for (const Element& e : elements)
  {
    for (long long i = 0; i < e.Count; ++i)
    {
      if (!nextLine(row))
      {
        Fail(path, "truncated PLY data: the file ends in element '" + e.Name + "' (" +
            std::to_string(i) + " of " + std::to_string(e.Count) + " read)");
      }
      std::istringstream words(row);
      std::string word;
      auto number = [&](double& v) {
        if (!(words >> word))
        {
          Fail(path, "PLY data line " + std::to_string(lineNumber) + " of element '" + e.Name +
              "' is too short");
        }
        char* endp = nullptr;
        v = std::strtod(word.c_str(), &endp);
        if (!endp || *endp != '\0')
        {
          Fail(path, "PLY data line " + std::to_string(lineNumber) + ": '" + word.substr(0, 40) +
              "' is not a number");
        }
      };
      for (bool list : e.Lists)
      {
        double v = 0.0;
        number(v);
        if (list)
        {
          if (!(v >= 0.0 && v <= 1e6 && v == std::floor(v)))
          {
            Fail(path, "PLY data line " + std::to_string(lineNumber) + ": bad list length '" +
                word.substr(0, 40) + "'");
          }
          for (long long k = static_cast<long long>(v); k > 0; --k)
          {
            number(v);
          }
        }
      }
    }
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
  if (!solid)
  {
    Fail(path, got < 84 ? "not an STL file (too short)"
                        : "truncated or corrupt binary STL (its triangle count does not match "
                          "the file size)");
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
  const long long size = CheckReadable(path);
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
    CheckPLY(path, size);
    vtkNew<vtkPLYReader> reader;
    const size_t warnings = capture->GetWarnings().size();
    result.Data = RunReader(reader.GetPointer(), path, capture);
    // vtkPLY reports short or corrupt data (after a valid header) as generic warnings.
    if (capture->GetWarnings().size() > warnings)
    {
      Fail(path, "cannot be read: " + capture->GetWarnings()[warnings]);
    }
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
    CheckSTL(path, size);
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

namespace
{
// Binary little-endian PLY of the points (float x y z, then float nx ny nz when the data has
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
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\ncomment written by solt-resample\n"
         << "element vertex " << n << "\nproperty float x\nproperty float y\nproperty float z\n";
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
    out.Write(xyz, sizeof(xyz));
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
}

//------------------------------------------------------------------------------
void WritePolyData(vtkPolyData* data, const std::string& target, const std::string& ext,
  StagedOutputs& staged, VTKMessageCapture* capture)
{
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
  StagedFile& out = staged.Open(target);
  if (ext == "ply")
  {
    WriteBinaryPLY(data, out);
  }
  else
  {
    WriteXYZ(data, out);
  }
  out.Close();
}
}
