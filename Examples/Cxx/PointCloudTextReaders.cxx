// SPDX-License-Identifier: BSD-3-Clause
#include "PointCloudTextReaders.h"

#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

namespace solt_cli
{
namespace
{
//------------------------------------------------------------------------------
// What a number token holds: a double, something else, or a number beyond the double range.
enum class Number
{
  Ok,
  NotANumber,
  OutOfRange
};

// Locale-independent number parsing of a whole token ("+1.5", "1e-3", "nan", "inf").
// Magnitudes below the smallest double become 0 or subnormal, as strtod rounds them;
// magnitudes above the largest double are OutOfRange, never infinity.
Number ParseNumber(std::string_view token, double& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  if (token.empty())
  {
    return Number::NotANumber;
  }
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  if (result.ptr != end)
  {
    return Number::NotANumber;
  }
  if (result.ec == std::errc::result_out_of_range)
  {
    const std::string text(token); // the program keeps the "C" locale: '.' is the point
    const double v = std::strtod(text.c_str(), nullptr);
    if (std::isinf(v))
    {
      return Number::OutOfRange;
    }
    value = v;
    return Number::Ok;
  }
  return result.ec == std::errc() ? Number::Ok : Number::NotANumber;
}

bool ParseDouble(std::string_view token, double& value)
{
  return ParseNumber(token, value) == Number::Ok;
}

//------------------------------------------------------------------------------
bool ParseInteger(std::string_view token, long long& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  if (token.empty())
  {
    return false;
  }
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

//------------------------------------------------------------------------------
// Splits one line into tokens; `#` starts a comment. Commas/semicolons separate too
// when `commas` is set (XYZ exports from spreadsheets and CloudCompare).
void Tokenize(std::string_view line, bool commas, std::vector<std::string_view>& tokens)
{
  tokens.clear();
  const size_t hash = line.find('#');
  if (hash != std::string_view::npos)
  {
    line = line.substr(0, hash);
  }
  auto isSeparator = [commas](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' ||
      (commas && (c == ',' || c == ';'));
  };
  size_t i = 0;
  while (i < line.size())
  {
    while (i < line.size() && isSeparator(line[i]))
    {
      ++i;
    }
    size_t j = i;
    while (j < line.size() && !isSeparator(line[j]))
    {
      ++j;
    }
    if (j > i)
    {
      tokens.push_back(line.substr(i, j - i));
    }
    i = j;
  }
}

//------------------------------------------------------------------------------
// A number written with a decimal comma: digits, one comma, digits, an optional exponent.
bool IsDecimalComma(std::string_view token)
{
  size_t i = !token.empty() && (token[0] == '+' || token[0] == '-') ? 1 : 0;
  auto digits = [&]() {
    const size_t start = i;
    while (i < token.size() && token[i] >= '0' && token[i] <= '9')
    {
      ++i;
    }
    return i > start;
  };
  if (!digits() || i >= token.size() || token[i] != ',')
  {
    return false;
  }
  ++i;
  if (!digits())
  {
    return false;
  }
  if (i < token.size() && (token[i] == 'e' || token[i] == 'E'))
  {
    ++i;
    i += i < token.size() && (token[i] == '+' || token[i] == '-') ? 1 : 0;
    if (!digits())
    {
      return false;
    }
  }
  return i == token.size();
}

//------------------------------------------------------------------------------
// An XYZ row such as `1,5 2,25 3,0` or `1,5;2,25;3,0`: at least two fields separated by
// blanks or semicolons, each an integer or a decimal-comma number, one of them the latter.
// Splitting it at the commas would silently read other coordinates.
bool HasDecimalCommas(std::string_view line, std::vector<std::string_view>& fields)
{
  if (line.find(',') == std::string_view::npos)
  {
    return false;
  }
  Tokenize(line, false, fields);
  std::vector<std::string_view> split;
  for (std::string_view field : fields)
  {
    for (size_t start = 0; start <= field.size();)
    {
      const size_t semicolon = std::min(field.find(';', start), field.size());
      if (semicolon > start)
      {
        split.push_back(field.substr(start, semicolon - start));
      }
      start = semicolon + 1;
    }
  }
  bool comma = false;
  for (std::string_view field : split)
  {
    long long integer = 0;
    const bool decimalComma = IsDecimalComma(field);
    if (!decimalComma && !ParseInteger(field, integer))
    {
      return false;
    }
    comma = comma || decimalComma;
  }
  return comma && split.size() >= 2;
}

//------------------------------------------------------------------------------
// Iterates over the lines of a buffer, counting them from 1.
class LineCursor
{
public:
  explicit LineCursor(std::string_view text, size_t offset = 0)
    : Text(text)
    , Position(offset)
  {
  }
  bool Next(std::string_view& line)
  {
    if (this->Position >= this->Text.size())
    {
      return false;
    }
    const size_t end = this->Text.find('\n', this->Position);
    const size_t stop = end == std::string_view::npos ? this->Text.size() : end;
    line = this->Text.substr(this->Position, stop - this->Position);
    this->Position = stop == this->Text.size() ? stop : stop + 1;
    ++this->Line;
    return true;
  }
  long long LineNumber() const { return this->Line; }
  size_t Offset() const { return this->Position; }

private:
  std::string_view Text;
  size_t Position = 0;
  long long Line = 0;
};

//------------------------------------------------------------------------------
// A token for a message: its first 40 bytes, and its length when it is longer.
std::string Quote(std::string_view token)
{
  std::string t(token.substr(0, 40));
  if (token.size() <= 40)
  {
    return "'" + t + "'";
  }
  return "'" + t + "...' (" + std::to_string(token.size()) + " characters)";
}

// Why a token is not a usable number, for one line of message.
std::string NumberProblem(std::string_view token)
{
  double v = 0.0;
  if (ParseNumber(token, v) == Number::OutOfRange)
  {
    return Quote(token) + " is out of range for a double";
  }
  if (IsDecimalComma(token))
  {
    return Quote(token) + " is not a number (decimal commas are not supported; use '.')";
  }
  return Quote(token) + " is not a number";
}

[[noreturn]] void Fail(const std::string& name, long long line, const std::string& what)
{
  std::ostringstream msg;
  msg << name;
  if (line > 0)
  {
    msg << ":" << line;
  }
  msg << ": " << what;
  throw FileError(msg.str());
}

//------------------------------------------------------------------------------
// Accumulates the rows of a cloud, dropping non-finite positions.
struct CloudBuilder
{
  std::vector<double> Points;
  std::vector<float> Normals;
  std::vector<float> Intensity;
  std::vector<unsigned char> Colors;
  std::vector<std::pair<std::string, std::vector<float>>> Extra;
  bool HasNormals = false, HasIntensity = false, HasColors = false;
  long long Skipped = 0;

  static bool Finite(const double* p)
  {
    return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
  }

  vtkSmartPointer<vtkPolyData> Finish(const std::string& name) const
  {
    const vtkIdType n = static_cast<vtkIdType>(this->Points.size() / 3);
    if (n == 0)
    {
      Fail(name, 0,
        this->Skipped > 0 ? "every point has NaN or Inf coordinates"
                          : "contains no points");
    }
    auto cloud = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    std::memcpy(points->GetVoidPointer(0), this->Points.data(), sizeof(double) * 3 * n);
    cloud->SetPoints(points);
    auto floats = [&](const char* arrayName, int components, const std::vector<float>& v) {
      vtkNew<vtkFloatArray> a;
      a->SetName(arrayName);
      a->SetNumberOfComponents(components);
      a->SetNumberOfTuples(n);
      std::memcpy(a->GetPointer(0), v.data(), sizeof(float) * components * n);
      cloud->GetPointData()->AddArray(a);
      return a.GetPointer();
    };
    if (this->HasNormals)
    {
      cloud->GetPointData()->SetNormals(floats("Normals", 3, this->Normals));
    }
    if (this->HasIntensity)
    {
      floats("Intensity", 1, this->Intensity);
    }
    for (const auto& extra : this->Extra)
    {
      floats(extra.first.c_str(), 1, extra.second);
    }
    if (this->HasColors)
    {
      vtkNew<vtkUnsignedCharArray> c;
      c->SetName("Colors");
      c->SetNumberOfComponents(3);
      c->SetNumberOfTuples(n);
      std::memcpy(c->GetPointer(0), this->Colors.data(), 3 * n);
      cloud->GetPointData()->AddArray(c);
      cloud->GetPointData()->SetScalars(c);
    }
    return cloud;
  }
};

//------------------------------------------------------------------------------
void PushNormal(CloudBuilder& b, const double* n)
{
  const bool ok = std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]);
  for (int k = 0; k < 3; ++k)
  {
    b.Normals.push_back(ok ? static_cast<float>(n[k]) : 0.0f);
  }
}
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> ParseXYZ(
  const std::string& name, std::string_view content, long long& skippedNonFinite)
{
  if (content.empty())
  {
    Fail(name, 0, "is empty");
  }
  CloudBuilder b;
  std::vector<std::string_view> tokens;
  LineCursor cursor(content);
  std::string_view line;
  size_t columns = 0;
  while (cursor.Next(line))
  {
    if (HasDecimalCommas(line, tokens))
    {
      Fail(name, cursor.LineNumber(),
        "decimal commas are not supported; use '.' (the row reads " + Quote(line) + ")");
    }
    Tokenize(line, true, tokens);
    if (tokens.empty())
    {
      continue;
    }
    if (columns == 0)
    {
      if (tokens.size() != 3 && tokens.size() != 6)
      {
        Fail(name, cursor.LineNumber(),
          "expected 3 columns (x y z) or 6 (x y z nx ny nz), found " +
            std::to_string(tokens.size()));
      }
      columns = tokens.size();
      b.HasNormals = columns == 6;
    }
    else if (tokens.size() != columns)
    {
      Fail(name, cursor.LineNumber(),
        std::to_string(tokens.size()) + " columns, expected " + std::to_string(columns) +
          " like the first row");
    }
    double v[6];
    for (size_t k = 0; k < columns; ++k)
    {
      if (!ParseDouble(tokens[k], v[k]))
      {
        Fail(name, cursor.LineNumber(), NumberProblem(tokens[k]));
      }
    }
    if (!CloudBuilder::Finite(v))
    {
      ++b.Skipped;
      continue;
    }
    b.Points.insert(b.Points.end(), v, v + 3);
    if (b.HasNormals)
    {
      PushNormal(b, v + 3);
    }
  }
  skippedNonFinite = b.Skipped;
  return b.Finish(name);
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> ParsePTS(
  const std::string& name, std::string_view content, long long& skippedNonFinite)
{
  if (content.empty())
  {
    Fail(name, 0, "is empty");
  }
  CloudBuilder b;
  std::vector<std::string_view> tokens;
  LineCursor cursor(content);
  std::string_view line;
  size_t columns = 0;
  long long declared = -1; // rows the current block's count line announced (-1: none)
  long long inBlock = 0;
  long long declaredLine = 0;
  auto closeBlock = [&]() {
    if (declared >= 0 && inBlock != declared)
    {
      Fail(name, declaredLine,
        "the count line declares " + std::to_string(declared) + " points but " +
          std::to_string(inBlock) + " rows follow (truncated or corrupt file)");
    }
  };
  while (cursor.Next(line))
  {
    Tokenize(line, false, tokens);
    if (tokens.empty())
    {
      continue;
    }
    long long count = 0;
    const bool digitsOnly = tokens.size() == 1 &&
      tokens[0].find_first_not_of("+-0123456789") == std::string_view::npos;
    if (digitsOnly && !ParseInteger(tokens[0], count))
    {
      Fail(name, cursor.LineNumber(), "point count " + Quote(tokens[0]) + " is out of range");
    }
    if (tokens.size() == 1 && ParseInteger(tokens[0], count))
    {
      if (count < 0)
      {
        Fail(name, cursor.LineNumber(), "negative point count " + std::string(tokens[0]));
      }
      closeBlock();
      declared = count;
      declaredLine = cursor.LineNumber();
      inBlock = 0;
      continue;
    }
    if (columns == 0)
    {
      if (tokens.size() != 3 && tokens.size() != 4 && tokens.size() != 6 && tokens.size() != 7)
      {
        Fail(name, cursor.LineNumber(),
          "expected x y z [intensity] [r g b] (3, 4, 6 or 7 columns), found " +
            std::to_string(tokens.size()));
      }
      columns = tokens.size();
      b.HasIntensity = columns == 4 || columns == 7;
      b.HasColors = columns >= 6;
    }
    else if (tokens.size() != columns)
    {
      Fail(name, cursor.LineNumber(),
        std::to_string(tokens.size()) + " columns, expected " + std::to_string(columns) +
          " like the first row");
    }
    double v[7];
    for (size_t k = 0; k < columns; ++k)
    {
      if (!ParseDouble(tokens[k], v[k]))
      {
        Fail(name, cursor.LineNumber(), NumberProblem(tokens[k]));
      }
    }
    ++inBlock;
    if (declared >= 0 && inBlock > declared)
    {
      Fail(name, cursor.LineNumber(),
        "more rows than the " + std::to_string(declared) + " declared on line " +
          std::to_string(declaredLine));
    }
    const size_t rgb = columns == 7 ? 4 : 3;
    if (b.HasColors)
    {
      for (size_t k = rgb; k < rgb + 3; ++k)
      {
        if (!(v[k] >= 0.0 && v[k] <= 255.0 && v[k] == std::floor(v[k])))
        {
          Fail(name, cursor.LineNumber(),
            "colour component " + Quote(tokens[k]) + " is not an integer in 0..255");
        }
      }
    }
    if (!CloudBuilder::Finite(v))
    {
      ++b.Skipped;
      continue;
    }
    b.Points.insert(b.Points.end(), v, v + 3);
    if (b.HasIntensity)
    {
      b.Intensity.push_back(static_cast<float>(v[3]));
    }
    if (b.HasColors)
    {
      for (size_t k = rgb; k < rgb + 3; ++k)
      {
        b.Colors.push_back(static_cast<unsigned char>(v[k]));
      }
    }
  }
  closeBlock();
  skippedNonFinite = b.Skipped;
  return b.Finish(name);
}

//------------------------------------------------------------------------------
namespace
{
struct PCDField
{
  std::string Name;
  int Size = 4;
  char Type = 'F';
  int Count = 1;
  size_t Offset = 0; // byte offset in a binary row
  size_t Token = 0;  // first token in an ASCII row
};

// One value of a field as double (binary data, little endian like the host x86).
double ReadBinary(const char* p, char type, int size)
{
  switch (type)
  {
    case 'F':
      if (size == 4)
      {
        float f;
        std::memcpy(&f, p, 4);
        return f;
      }
      else
      {
        double d;
        std::memcpy(&d, p, 8);
        return d;
      }
    case 'I':
      switch (size)
      {
        case 1: { int8_t v; std::memcpy(&v, p, 1); return v; }
        case 2: { int16_t v; std::memcpy(&v, p, 2); return v; }
        case 4: { int32_t v; std::memcpy(&v, p, 4); return v; }
        default: { int64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
      }
    default:
      switch (size)
      {
        case 1: { uint8_t v; std::memcpy(&v, p, 1); return v; }
        case 2: { uint16_t v; std::memcpy(&v, p, 2); return v; }
        case 4: { uint32_t v; std::memcpy(&v, p, 4); return v; }
        default: { uint64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
      }
  }
}

// rgb/rgba: PCL packs 0x00RRGGBB into the bits of a float (type F) or a uint32 (type U).
uint32_t PackedColour(const char* binary, std::string_view token, const PCDField& f, bool& ok)
{
  ok = true;
  if (binary)
  {
    uint32_t bits = 0;
    std::memcpy(&bits, binary, 4);
    return bits;
  }
  if (f.Type == 'F')
  {
    double d;
    ok = ParseDouble(token, d);
    const float fl = static_cast<float>(d);
    uint32_t bits = 0;
    std::memcpy(&bits, &fl, 4);
    return bits;
  }
  long long v = 0;
  ok = ParseInteger(token, v);
  return static_cast<uint32_t>(v);
}
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> ParsePCD(
  const std::string& name, std::string_view content, long long& skippedNonFinite)
{
  if (content.empty())
  {
    Fail(name, 0, "is empty");
  }
  std::vector<PCDField> fields;
  std::vector<int> sizes, counts;
  std::vector<char> types;
  long long width = -1, height = -1, points = -1;
  std::string data;
  LineCursor cursor(content);
  std::string_view line;
  std::vector<std::string_view> tokens;
  bool sawFields = false;
  while (data.empty() && cursor.Next(line))
  {
    Tokenize(line, false, tokens);
    if (tokens.empty())
    {
      continue;
    }
    std::string key(tokens[0]);
    for (auto& c : key)
    {
      c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    const long long at = cursor.LineNumber();
    auto integers = [&](std::vector<int>& out) {
      out.clear();
      for (size_t k = 1; k < tokens.size(); ++k)
      {
        long long v = 0;
        if (!ParseInteger(tokens[k], v) || v <= 0 || v > 1 << 20)
        {
          Fail(name, at, key + " value " + Quote(tokens[k]) + " is not a positive integer");
        }
        out.push_back(static_cast<int>(v));
      }
    };
    auto single = [&](long long& out) {
      if (tokens.size() != 2 || !ParseInteger(tokens[1], out) || out < 0)
      {
        Fail(name, at, key + " needs one non-negative integer");
      }
    };
    if (key == "VERSION" || key == "VIEWPOINT")
    {
      continue;
    }
    else if (key == "FIELDS" || key == "COLUMNS")
    {
      fields.clear();
      for (size_t k = 1; k < tokens.size(); ++k)
      {
        PCDField f;
        f.Name = std::string(tokens[k]);
        fields.push_back(f);
      }
      sawFields = true;
    }
    else if (key == "SIZE")
    {
      integers(sizes);
    }
    else if (key == "COUNT")
    {
      integers(counts);
    }
    else if (key == "TYPE")
    {
      types.clear();
      for (size_t k = 1; k < tokens.size(); ++k)
      {
        if (tokens[k].size() != 1 || std::string("FIU").find(tokens[k][0]) == std::string::npos)
        {
          Fail(name, at, "TYPE " + Quote(tokens[k]) + " is not F, I or U");
        }
        types.push_back(tokens[k][0]);
      }
    }
    else if (key == "WIDTH")
    {
      single(width);
    }
    else if (key == "HEIGHT")
    {
      single(height);
    }
    else if (key == "POINTS")
    {
      single(points);
    }
    else if (key == "DATA")
    {
      if (tokens.size() != 2)
      {
        Fail(name, at, "DATA needs one of ascii, binary, binary_compressed");
      }
      data = std::string(tokens[1]);
      if (data == "binary_compressed")
      {
        Fail(name, at,
          "DATA binary_compressed is not supported; convert it with PCL's "
          "pcl_convert_pcd_ascii_binary (mode 1: binary) first");
      }
      if (data != "ascii" && data != "binary")
      {
        Fail(name, at, "DATA " + Quote(tokens[1]) + " is not ascii, binary or binary_compressed");
      }
    }
    else
    {
      Fail(name, at,
        "not a PCD header line (unknown keyword " + Quote(tokens[0]) + "); is this a PCD file?");
    }
  }
  if (data.empty())
  {
    Fail(name, 0, "PCD header has no DATA line (not a PCD file, or truncated header)");
  }
  if (!sawFields || fields.empty())
  {
    Fail(name, 0, "PCD header has no FIELDS line");
  }
  if (sizes.size() != fields.size() || types.size() != fields.size())
  {
    Fail(name, 0,
      "PCD header lists " + std::to_string(fields.size()) + " FIELDS but " +
        std::to_string(sizes.size()) + " SIZE and " + std::to_string(types.size()) + " TYPE values");
  }
  if (counts.empty())
  {
    counts.assign(fields.size(), 1);
  }
  if (counts.size() != fields.size())
  {
    Fail(name, 0,
      "PCD header lists " + std::to_string(fields.size()) + " FIELDS but " +
        std::to_string(counts.size()) + " COUNT values");
  }
  if (height < 0)
  {
    height = 1;
  }
  // WIDTH x HEIGHT in long double: 2^62 x 4 must not overflow into a small count.
  const long double cells = static_cast<long double>(std::max(width, 0LL)) * height;
  if (cells > static_cast<long double>(content.size()))
  {
    Fail(name, 0,
      "PCD header: WIDTH x HEIGHT = " + std::to_string(width) + " x " + std::to_string(height) +
        " points, more than the file's " + std::to_string(content.size()) + " bytes can hold");
  }
  if (points < 0)
  {
    if (width < 0)
    {
      Fail(name, 0, "PCD header has neither POINTS nor WIDTH");
    }
    points = width * height;
  }
  if (width >= 0 && width * height != points)
  {
    Fail(name, 0,
      "PCD header: WIDTH x HEIGHT = " + std::to_string(width * height) + " but POINTS = " +
        std::to_string(points));
  }
  size_t rowBytes = 0, rowTokens = 0;
  std::map<std::string, size_t> byName;
  for (size_t k = 0; k < fields.size(); ++k)
  {
    PCDField& f = fields[k];
    f.Size = sizes[k];
    f.Type = types[k];
    f.Count = counts[k];
    const bool valid = f.Type == 'F' ? (f.Size == 4 || f.Size == 8)
                                     : (f.Size == 1 || f.Size == 2 || f.Size == 4 || f.Size == 8);
    if (!valid)
    {
      Fail(name, 0,
        "PCD field " + f.Name + " has TYPE " + std::string(1, f.Type) + " with SIZE " +
          std::to_string(f.Size) + ", which PCD does not define");
    }
    f.Offset = rowBytes;
    f.Token = rowTokens;
    rowBytes += static_cast<size_t>(f.Size) * f.Count;
    rowTokens += f.Count;
    byName.emplace(f.Name, k);
  }
  auto field = [&](const char* fieldName) -> const PCDField* {
    auto it = byName.find(fieldName);
    return it == byName.end() ? nullptr : &fields[it->second];
  };
  const PCDField* xyz[3] = { field("x"), field("y"), field("z") };
  for (int k = 0; k < 3; ++k)
  {
    if (!xyz[k])
    {
      Fail(name, 0, "PCD FIELDS lack x, y or z: not a point cloud");
    }
    if (xyz[k]->Count != 1)
    {
      Fail(name, 0, "PCD field " + xyz[k]->Name + " must have COUNT 1");
    }
  }
  const PCDField* normal[3] = { field("normal_x"), field("normal_y"), field("normal_z") };
  const bool hasNormals = normal[0] && normal[1] && normal[2] && normal[0]->Count == 1 &&
    normal[1]->Count == 1 && normal[2]->Count == 1;
  const PCDField* intensity = field("intensity");
  const PCDField* rgb = field("rgb") ? field("rgb") : field("rgba");
  if (rgb && (rgb->Size != 4 || rgb->Count != 1))
  {
    rgb = nullptr; // not PCL's packed colour
  }
  if (intensity && intensity->Count != 1)
  {
    intensity = nullptr;
  }
  std::vector<const PCDField*> extras;
  for (const PCDField& f : fields)
  {
    const bool known = &f == xyz[0] || &f == xyz[1] || &f == xyz[2] || &f == intensity ||
      &f == rgb || (hasNormals && (&f == normal[0] || &f == normal[1] || &f == normal[2]));
    if (!known && f.Count == 1 && f.Name != "_")
    {
      extras.push_back(&f);
    }
  }

  CloudBuilder b;
  b.HasNormals = hasNormals;
  b.HasIntensity = intensity != nullptr;
  b.HasColors = rgb != nullptr;
  for (const PCDField* f : extras)
  {
    b.Extra.emplace_back(f->Name, std::vector<float>());
  }
  // One row, from binary bytes or ASCII tokens, whatever the source.
  auto addRow = [&](const char* bytes, const std::vector<std::string_view>* row, long long at) {
    auto value = [&](const PCDField* f) {
      if (bytes)
      {
        return ReadBinary(bytes + f->Offset, f->Type, f->Size);
      }
      double v;
      if (!ParseDouble((*row)[f->Token], v))
      {
        Fail(name, at, NumberProblem((*row)[f->Token]) + " (field " + f->Name + ")");
      }
      return v;
    };
    const double p[3] = { value(xyz[0]), value(xyz[1]), value(xyz[2]) };
    if (!CloudBuilder::Finite(p))
    {
      ++b.Skipped;
      return;
    }
    b.Points.insert(b.Points.end(), p, p + 3);
    if (hasNormals)
    {
      const double n[3] = { value(normal[0]), value(normal[1]), value(normal[2]) };
      PushNormal(b, n);
    }
    if (intensity)
    {
      b.Intensity.push_back(static_cast<float>(value(intensity)));
    }
    if (rgb)
    {
      bool ok = true;
      const uint32_t c = PackedColour(bytes ? bytes + rgb->Offset : nullptr,
        bytes ? std::string_view() : (*row)[rgb->Token], *rgb, ok);
      if (!ok)
      {
        Fail(name, at, NumberProblem((*row)[rgb->Token]) + " (field rgb)");
      }
      b.Colors.push_back(static_cast<unsigned char>((c >> 16) & 0xff));
      b.Colors.push_back(static_cast<unsigned char>((c >> 8) & 0xff));
      b.Colors.push_back(static_cast<unsigned char>(c & 0xff));
    }
    for (size_t e = 0; e < extras.size(); ++e)
    {
      b.Extra[e].second.push_back(static_cast<float>(value(extras[e])));
    }
  };

  if (data == "binary")
  {
    const size_t offset = cursor.Offset();
    const size_t available = content.size() - offset;
    const long double needed = static_cast<long double>(points) * rowBytes;
    if (needed > available)
    {
      Fail(name, 0,
        "truncated binary data: POINTS " + std::to_string(points) + " x " +
          std::to_string(rowBytes) + " bytes declared, " + std::to_string(available) +
          " bytes present");
    }
    b.Points.reserve(3 * points);
    for (long long i = 0; i < points; ++i)
    {
      addRow(content.data() + offset + i * rowBytes, nullptr, 0);
    }
  }
  else
  {
    long long rows = 0;
    while (cursor.Next(line))
    {
      Tokenize(line, false, tokens);
      if (tokens.empty())
      {
        continue;
      }
      if (tokens.size() != rowTokens)
      {
        Fail(name, cursor.LineNumber(),
          std::to_string(tokens.size()) + " values, the header's FIELDS/COUNT give " +
            std::to_string(rowTokens));
      }
      if (++rows > points)
      {
        Fail(name, cursor.LineNumber(),
          "more rows than the POINTS " + std::to_string(points) + " the header declares");
      }
      addRow(nullptr, &tokens, cursor.LineNumber());
    }
    if (rows < points)
    {
      Fail(name, 0,
        "truncated ascii data: POINTS " + std::to_string(points) + " declared, " +
          std::to_string(rows) + " rows present");
    }
  }
  skippedNonFinite = b.Skipped;
  return b.Finish(name);
}

}
