// SPDX-License-Identifier: BSD-3-Clause
#include "PointCloudTextReaders.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

namespace solt_cli
{
namespace
{
//------------------------------------------------------------------------------
// A double as float without undefined behaviour: beyond the float range, the largest
// float of its sign (NaN stays NaN).
float SaturatedFloat(double v)
{
  if (std::isnan(v))
  {
    return std::numeric_limits<float>::quiet_NaN();
  }
  const double top = std::numeric_limits<float>::max();
  return static_cast<float>(std::max(-top, std::min(top, v)));
}

//------------------------------------------------------------------------------
// A colour channel: clamped to 0..255, NaN as 0.
unsigned char ColorChannel(double v)
{
  return v >= 255.0 ? 255 : (v > 0.0 ? static_cast<unsigned char>(v) : 0);
}

//------------------------------------------------------------------------------
// A normal as floats: a direction, so one beyond the float range is scaled into it first;
// NaN/Inf normals become (0, 0, 0).
void PushFloatNormal(std::vector<float>& out, const double* n)
{
  const bool ok = std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]);
  const double big = std::max({ std::fabs(n[0]), std::fabs(n[1]), std::fabs(n[2]) });
  const double scale = ok && big > 1e30 ? 1.0 / big : 1.0;
  for (int k = 0; k < 3; ++k)
  {
    out.push_back(ok ? static_cast<float>(n[k] * scale) : 0.0f);
  }
}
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
  PushFloatNormal(b.Normals, n);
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
      b.Intensity.push_back(SaturatedFloat(v[3]));
    }
    if (b.HasColors)
    {
      for (size_t k = rgb; k < rgb + 3; ++k)
      {
        b.Colors.push_back(ColorChannel(v[k]));
      }
    }
  }
  closeBlock();
  skippedNonFinite = b.Skipped;
  return b.Finish(name);
}

//------------------------------------------------------------------------------
// PCD: header lines, the checked layout of the fields, the roles of the fields, rows.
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

// The header as written, keyword by keyword (-1: not given).
struct PCDHeaderLines
{
  std::vector<std::string> Names;
  std::vector<int> Sizes, Counts;
  std::vector<char> Types;
  long long Width = -1, Height = -1, Points = -1;
  bool SawFields = false;
  std::string Data;      // ascii, binary or binary_compressed
  size_t DataOffset = 0; // the first byte after the DATA line
};

// The header checked: every field laid out in a row, the point count, the data kind.
struct PCDHeader
{
  std::vector<PCDField> Fields;
  long long Points = 0;
  std::string Data;
  size_t DataOffset = 0;
  size_t RowBytes = 0, RowTokens = 0;
  size_t PackedRowBytes = 0; // without the `_` padding fields (binary_compressed)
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
    const float fl = SaturatedFloat(d);
    uint32_t bits = 0;
    std::memcpy(&bits, &fl, 4);
    return bits;
  }
  long long v = 0;
  ok = ParseInteger(token, v);
  return static_cast<uint32_t>(v);
}

//------------------------------------------------------------------------------
// SIZE and COUNT values: positive integers (a field of 2^20 values is plenty).
void PCDIntegers(const std::string& name, long long at, const std::string& key,
  const std::vector<std::string_view>& tokens, std::vector<int>& out)
{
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
}

// WIDTH, HEIGHT, POINTS: one non-negative integer.
long long PCDCount(const std::string& name, long long at, const std::string& key,
  const std::vector<std::string_view>& tokens)
{
  long long v = -1;
  if (tokens.size() != 2 || !ParseInteger(tokens[1], v) || v < 0)
  {
    Fail(name, at, key + " needs one non-negative integer");
  }
  return v;
}

//------------------------------------------------------------------------------
PCDHeaderLines ReadPCDHeaderLines(const std::string& name, std::string_view content)
{
  PCDHeaderLines h;
  LineCursor cursor(content);
  std::string_view line;
  std::vector<std::string_view> tokens;
  while (h.Data.empty() && cursor.Next(line))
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
    if (key == "VERSION" || key == "VIEWPOINT")
    {
      continue;
    }
    else if (key == "FIELDS" || key == "COLUMNS")
    {
      h.Names.assign(tokens.begin() + 1, tokens.end());
      h.SawFields = true;
    }
    else if (key == "SIZE" || key == "COUNT")
    {
      PCDIntegers(name, at, key, tokens, key == "SIZE" ? h.Sizes : h.Counts);
    }
    else if (key == "TYPE")
    {
      h.Types.clear();
      for (size_t k = 1; k < tokens.size(); ++k)
      {
        if (tokens[k].size() != 1 || std::string("FIU").find(tokens[k][0]) == std::string::npos)
        {
          Fail(name, at, "TYPE " + Quote(tokens[k]) + " is not F, I or U");
        }
        h.Types.push_back(tokens[k][0]);
      }
    }
    else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS")
    {
      (key == "WIDTH" ? h.Width : key == "HEIGHT" ? h.Height : h.Points) =
        PCDCount(name, at, key, tokens);
    }
    else if (key == "DATA")
    {
      h.Data = tokens.size() == 2 ? std::string(tokens[1]) : std::string("?");
      if (h.Data != "ascii" && h.Data != "binary" && h.Data != "binary_compressed")
      {
        Fail(name, at, "DATA needs one of ascii, binary, binary_compressed");
      }
    }
    else
    {
      Fail(name, at,
        "not a PCD header line (unknown keyword " + Quote(tokens[0]) + "); is this a PCD file?");
    }
  }
  if (h.Data.empty())
  {
    Fail(name, 0, "PCD header has no DATA line (not a PCD file, or truncated header)");
  }
  h.DataOffset = cursor.Offset();
  return h;
}

//------------------------------------------------------------------------------
// The header's lists must agree, WIDTH x HEIGHT must be POINTS and fit in the file, every
// TYPE/SIZE pair must be one PCD defines; the fields are then laid out in a row.
PCDHeader MakePCDHeader(const std::string& name, const PCDHeaderLines& h, size_t fileSize)
{
  if (!h.SawFields || h.Names.empty())
  {
    Fail(name, 0, "PCD header has no FIELDS line");
  }
  const size_t n = h.Names.size();
  if (h.Sizes.size() != n || h.Types.size() != n)
  {
    Fail(name, 0,
      "PCD header lists " + std::to_string(n) + " FIELDS but " + std::to_string(h.Sizes.size()) +
        " SIZE and " + std::to_string(h.Types.size()) + " TYPE values");
  }
  if (!h.Counts.empty() && h.Counts.size() != n)
  {
    Fail(name, 0,
      "PCD header lists " + std::to_string(n) + " FIELDS but " +
        std::to_string(h.Counts.size()) + " COUNT values");
  }
  const long long height = h.Height < 0 ? 1 : h.Height;
  // WIDTH x HEIGHT in long double: 2^62 x 4 must not overflow into a small count.
  const long double cells = static_cast<long double>(std::max(h.Width, 0LL)) * height;
  if (cells > static_cast<long double>(fileSize))
  {
    Fail(name, 0,
      "PCD header: WIDTH x HEIGHT = " + std::to_string(h.Width) + " x " +
        std::to_string(height) + " points, more than the file's " + std::to_string(fileSize) +
        " bytes can hold");
  }
  if (h.Points < 0 && h.Width < 0)
  {
    Fail(name, 0, "PCD header has neither POINTS nor WIDTH");
  }
  PCDHeader header;
  header.Points = h.Points < 0 ? h.Width * height : h.Points;
  if (h.Width >= 0 && h.Width * height != header.Points)
  {
    Fail(name, 0,
      "PCD header: WIDTH x HEIGHT = " + std::to_string(h.Width * height) + " but POINTS = " +
        std::to_string(header.Points));
  }
  header.Data = h.Data;
  header.DataOffset = h.DataOffset;
  for (size_t k = 0; k < n; ++k)
  {
    PCDField f;
    f.Name = h.Names[k];
    f.Size = h.Sizes[k];
    f.Type = h.Types[k];
    f.Count = h.Counts.empty() ? 1 : h.Counts[k];
    const bool valid = f.Type == 'F' ? (f.Size == 4 || f.Size == 8)
                                     : (f.Size == 1 || f.Size == 2 || f.Size == 4 || f.Size == 8);
    if (!valid)
    {
      Fail(name, 0,
        "PCD field " + f.Name + " has TYPE " + std::string(1, f.Type) + " with SIZE " +
          std::to_string(f.Size) + ", which PCD does not define");
    }
    f.Offset = header.RowBytes;
    f.Token = header.RowTokens;
    header.RowBytes += static_cast<size_t>(f.Size) * f.Count;
    header.PackedRowBytes += f.Name == "_" ? 0 : static_cast<size_t>(f.Size) * f.Count;
    header.RowTokens += f.Count;
    header.Fields.push_back(f);
  }
  return header;
}

//------------------------------------------------------------------------------
// What the fields are: positions (required), normals, intensity, packed colour, others.
struct PCDRoles
{
  const PCDField* XYZ[3] = { nullptr, nullptr, nullptr };
  const PCDField* Normal[3] = { nullptr, nullptr, nullptr };
  bool HasNormals = false;
  const PCDField* Intensity = nullptr;
  const PCDField* RGB = nullptr;
  std::vector<const PCDField*> Extras;

  PCDRoles(const std::string& name, const PCDHeader& header)
  {
    auto field = [&](const char* fieldName) -> const PCDField* {
      for (const PCDField& f : header.Fields)
      {
        if (f.Name == fieldName)
        {
          return &f;
        }
      }
      return nullptr;
    };
    const char* axes[3] = { "x", "y", "z" };
    const char* normals[3] = { "normal_x", "normal_y", "normal_z" };
    this->HasNormals = true;
    for (int k = 0; k < 3; ++k)
    {
      this->XYZ[k] = field(axes[k]);
      if (!this->XYZ[k])
      {
        Fail(name, 0, "PCD FIELDS lack x, y or z: not a point cloud");
      }
      if (this->XYZ[k]->Count != 1)
      {
        Fail(name, 0, "PCD field " + this->XYZ[k]->Name + " must have COUNT 1");
      }
      this->Normal[k] = field(normals[k]);
      this->HasNormals = this->HasNormals && this->Normal[k] && this->Normal[k]->Count == 1;
    }
    this->Intensity = field("intensity");
    this->Intensity = this->Intensity && this->Intensity->Count == 1 ? this->Intensity : nullptr;
    this->RGB = field("rgb") ? field("rgb") : field("rgba");
    if (this->RGB && (this->RGB->Size != 4 || this->RGB->Count != 1))
    {
      this->RGB = nullptr; // not PCL's packed colour
    }
    for (const PCDField& f : header.Fields)
    {
      auto in = [&f](const PCDField* const* slots) {
        return &f == slots[0] || &f == slots[1] || &f == slots[2];
      };
      const bool known = in(this->XYZ) || &f == this->Intensity || &f == this->RGB ||
        (this->HasNormals && in(this->Normal));
      if (!known && f.Count == 1 && f.Name != "_")
      {
        this->Extras.push_back(&f);
      }
    }
  }
};

//------------------------------------------------------------------------------
// Adds one PCD row, from binary bytes or ASCII tokens, to a CloudBuilder.
class PCDRows
{
public:
  PCDRows(const std::string& name, const PCDRoles& roles, CloudBuilder& builder)
    : Name(name)
    , Roles(roles)
    , Builder(builder)
  {
    builder.HasNormals = roles.HasNormals;
    builder.HasIntensity = roles.Intensity != nullptr;
    builder.HasColors = roles.RGB != nullptr;
    for (const PCDField* f : roles.Extras)
    {
      builder.Extra.emplace_back(f->Name, std::vector<float>());
    }
  }

  /// `bytes`: a binary row; otherwise `tokens` of the ASCII row on line `line`.
  void Add(const char* bytes, const std::vector<std::string_view>* tokens, long long line)
  {
    const PCDRoles& r = this->Roles;
    CloudBuilder& b = this->Builder;
    this->Bytes = bytes;
    this->Tokens = tokens;
    this->Line = line;
    const double p[3] = { this->Value(r.XYZ[0]), this->Value(r.XYZ[1]), this->Value(r.XYZ[2]) };
    if (!CloudBuilder::Finite(p))
    {
      ++b.Skipped;
      return;
    }
    b.Points.insert(b.Points.end(), p, p + 3);
    if (r.HasNormals)
    {
      const double n[3] = { this->Value(r.Normal[0]), this->Value(r.Normal[1]),
        this->Value(r.Normal[2]) };
      PushNormal(b, n);
    }
    if (r.Intensity)
    {
      b.Intensity.push_back(SaturatedFloat(this->Value(r.Intensity)));
    }
    if (r.RGB)
    {
      bool ok = true;
      const uint32_t c = PackedColour(bytes ? bytes + r.RGB->Offset : nullptr,
        bytes ? std::string_view() : (*tokens)[r.RGB->Token], *r.RGB, ok);
      if (!ok)
      {
        Fail(this->Name, line, NumberProblem((*tokens)[r.RGB->Token]) + " (field rgb)");
      }
      b.Colors.push_back(static_cast<unsigned char>((c >> 16) & 0xff));
      b.Colors.push_back(static_cast<unsigned char>((c >> 8) & 0xff));
      b.Colors.push_back(static_cast<unsigned char>(c & 0xff));
    }
    for (size_t e = 0; e < r.Extras.size(); ++e)
    {
      b.Extra[e].second.push_back(SaturatedFloat(this->Value(r.Extras[e])));
    }
  }

private:
  double Value(const PCDField* f) const
  {
    if (this->Bytes)
    {
      return ReadBinary(this->Bytes + f->Offset, f->Type, f->Size);
    }
    double v;
    const std::string_view token = (*this->Tokens)[f->Token];
    if (!ParseDouble(token, v))
    {
      Fail(this->Name, this->Line, NumberProblem(token) + " (field " + f->Name + ")");
    }
    return v;
  }

  const std::string& Name;
  const PCDRoles& Roles;
  CloudBuilder& Builder;
  const char* Bytes = nullptr;
  const std::vector<std::string_view>* Tokens = nullptr;
  long long Line = 0;
};

//------------------------------------------------------------------------------
// LZF (liblzf's format, which PCL's binary_compressed uses): literal runs (control byte
// < 32: that many plus one bytes follow) and back references (length in the top 3 bits,
// extended by a byte when 7; offset in the low 5 bits and the next byte). Returns false
// when the stream reads or writes out of bounds, or does not fill `out` exactly.
bool DecompressLZF(std::string_view in, std::vector<char>& out)
{
  size_t ip = 0, op = 0;
  while (ip < in.size())
  {
    const unsigned ctrl = static_cast<unsigned char>(in[ip++]);
    if (ctrl < 32)
    {
      const size_t len = ctrl + 1;
      if (len > in.size() - ip || len > out.size() - op)
      {
        return false;
      }
      std::memcpy(out.data() + op, in.data() + ip, len);
      ip += len;
      op += len;
      continue;
    }
    size_t len = ctrl >> 5;
    if (len == 7)
    {
      if (ip >= in.size())
      {
        return false;
      }
      len += static_cast<unsigned char>(in[ip++]);
    }
    if (ip >= in.size())
    {
      return false;
    }
    const size_t back = ((ctrl & 0x1f) << 8) + static_cast<unsigned char>(in[ip++]) + 1;
    len += 2;
    if (back > op || len > out.size() - op)
    {
      return false;
    }
    for (size_t k = 0; k < len; ++k, ++op) // may overlap: byte by byte
    {
      out[op] = out[op - back];
    }
  }
  return op == out.size();
}

// binary_compressed: uint32 compressed and uncompressed sizes, then LZF data holding each
// non-padding field of every point in turn (x x x ... y y y ...); returned as binary rows.
std::vector<char> UnpackPCD(const std::string& name, const PCDHeader& header,
  std::string_view content)
{
  const std::string_view data = content.substr(header.DataOffset);
  uint32_t sizes[2] = { 0, 0 };
  if (data.size() < 8)
  {
    Fail(name, 0, "truncated binary_compressed data: the two sizes are missing");
  }
  std::memcpy(sizes, data.data(), 8);
  const long double expected = static_cast<long double>(header.Points) * header.PackedRowBytes;
  if (sizes[0] > data.size() - 8 || sizes[1] != expected)
  {
    Fail(name, 0,
      "truncated or corrupt binary_compressed data: " + std::to_string(sizes[0]) +
        " compressed bytes (" + std::to_string(data.size() - 8) + " present) for " +
        std::to_string(sizes[1]) + " bytes, POINTS " + std::to_string(header.Points) +
        " need " + std::to_string(header.Points * header.PackedRowBytes));
  }
  std::vector<char> packed(sizes[1]);
  if (!DecompressLZF(data.substr(8, sizes[0]), packed))
  {
    Fail(name, 0, "corrupt binary_compressed data (the LZF stream does not decode to " +
        std::to_string(sizes[1]) + " bytes)");
  }
  const size_t n = static_cast<size_t>(header.Points);
  std::vector<char> rows(n * header.RowBytes, 0);
  size_t column = 0; // where the current field's values start in `packed`
  for (const PCDField& f : header.Fields)
  {
    const size_t bytes = static_cast<size_t>(f.Size) * f.Count;
    if (f.Name == "_")
    {
      continue; // padding: not stored, zero in the rows
    }
    for (size_t i = 0; i < n; ++i)
    {
      std::memcpy(rows.data() + i * header.RowBytes + f.Offset, packed.data() + column + i * bytes,
        bytes);
    }
    column += n * bytes;
  }
  return rows;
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
  const PCDHeader header = MakePCDHeader(name, ReadPCDHeaderLines(name, content), content.size());
  const PCDRoles roles(name, header);
  CloudBuilder b;
  PCDRows rows(name, roles, b);
  if (header.Data == "binary" || header.Data == "binary_compressed")
  {
    std::vector<char> unpacked;
    const char* data = content.data() + header.DataOffset;
    if (header.Data == "binary_compressed")
    {
      unpacked = UnpackPCD(name, header, content);
      data = unpacked.data();
    }
    const size_t available = content.size() - header.DataOffset;
    const long double needed = static_cast<long double>(header.Points) * header.RowBytes;
    if (header.Data == "binary" && needed > available)
    {
      Fail(name, 0,
        "truncated binary data: POINTS " + std::to_string(header.Points) + " x " +
          std::to_string(header.RowBytes) + " bytes declared, " + std::to_string(available) +
          " bytes present");
    }
    b.Points.reserve(3 * static_cast<size_t>(header.Points));
    for (long long i = 0; i < header.Points; ++i)
    {
      rows.Add(data + i * header.RowBytes, nullptr, 0);
    }
  }
  else
  {
    LineCursor cursor(content, header.DataOffset);
    const long long headerLines =
      std::count(content.begin(), content.begin() + header.DataOffset, '\n');
    std::string_view line;
    std::vector<std::string_view> tokens;
    long long count = 0;
    while (cursor.Next(line))
    {
      Tokenize(line, false, tokens);
      const long long at = headerLines + cursor.LineNumber();
      if (tokens.empty())
      {
        continue;
      }
      if (tokens.size() != header.RowTokens)
      {
        Fail(name, at,
          std::to_string(tokens.size()) + " values, the header's FIELDS/COUNT give " +
            std::to_string(header.RowTokens));
      }
      if (++count > header.Points)
      {
        Fail(name, at,
          "more rows than the POINTS " + std::to_string(header.Points) + " the header declares");
      }
      rows.Add(nullptr, &tokens, at);
    }
    if (count < header.Points)
    {
      Fail(name, 0,
        "truncated ascii data: POINTS " + std::to_string(header.Points) + " declared, " +
          std::to_string(count) + " rows present");
    }
  }
  skippedNonFinite = b.Skipped;
  return b.Finish(name);
}

//------------------------------------------------------------------------------
// PLY: header, values of the body (ASCII or binary), vertex and face elements.
namespace
{
enum class PLYType
{
  None,
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64
};

// Both spellings of the format's types (char/int8, uchar/uint8, ..., float/float32).
PLYType PLYTypeNamed(std::string_view t)
{
  static const std::pair<const char*, PLYType> names[] = { { "char", PLYType::Int8 },
    { "int8", PLYType::Int8 }, { "uchar", PLYType::UInt8 }, { "uint8", PLYType::UInt8 },
    { "short", PLYType::Int16 }, { "int16", PLYType::Int16 }, { "ushort", PLYType::UInt16 },
    { "uint16", PLYType::UInt16 }, { "int", PLYType::Int32 }, { "int32", PLYType::Int32 },
    { "uint", PLYType::UInt32 }, { "uint32", PLYType::UInt32 }, { "float", PLYType::Float32 },
    { "float32", PLYType::Float32 }, { "double", PLYType::Float64 },
    { "float64", PLYType::Float64 } };
  for (const auto& n : names)
  {
    if (t == n.first)
    {
      return n.second;
    }
  }
  return PLYType::None;
}

int PLYSize(PLYType t)
{
  switch (t)
  {
    case PLYType::Int8:
    case PLYType::UInt8:
      return 1;
    case PLYType::Int16:
    case PLYType::UInt16:
      return 2;
    case PLYType::Int32:
    case PLYType::UInt32:
    case PLYType::Float32:
      return 4;
    case PLYType::Float64:
      return 8;
    default:
      return 0;
  }
}

bool PLYIsInteger(PLYType t)
{
  return t != PLYType::None && t != PLYType::Float32 && t != PLYType::Float64;
}

// The values an integer type holds (ASCII values are checked against them).
void PLYRange(PLYType t, double& lo, double& hi)
{
  const int bits = 8 * PLYSize(t);
  const bool isSigned = t == PLYType::Int8 || t == PLYType::Int16 || t == PLYType::Int32;
  lo = isSigned ? -std::ldexp(1.0, bits - 1) : 0.0;
  hi = isSigned ? std::ldexp(1.0, bits - 1) - 1.0 : std::ldexp(1.0, bits) - 1.0;
}

struct PLYProperty
{
  std::string Name;
  PLYType Type = PLYType::None;  // the value's, or the list items'
  PLYType Count = PLYType::None; // the list length's; None for a scalar property
};

struct PLYElement
{
  std::string Name;
  long long Count = 0;
  std::vector<PLYProperty> Properties;

  int Find(const char* propertyName, bool list) const
  {
    for (size_t k = 0; k < this->Properties.size(); ++k)
    {
      const PLYProperty& p = this->Properties[k];
      if (p.Name == propertyName && (p.Count != PLYType::None) == list)
      {
        return static_cast<int>(k);
      }
    }
    return -1;
  }
};

enum class PLYFormat
{
  Ascii,
  LittleEndian,
  BigEndian
};

struct PLYHeader
{
  PLYFormat Format = PLYFormat::Ascii;
  std::vector<PLYElement> Elements;
  size_t DataOffset = 0;  // the first byte after the end_header line
  long long DataLine = 0; // the number of the end_header line
  const PLYElement* Vertices = nullptr;
};

// Longer headers (thousands of comment lines) are accepted up to this size.
constexpr size_t MaximumPLYHeader = size_t(16) << 20;

//------------------------------------------------------------------------------
// One "element" or "property" header line, appended to `header`.
void ParsePLYDeclaration(const std::string& name, long long at,
  const std::vector<std::string_view>& words, PLYHeader& header)
{
  if (words[0] == "element")
  {
    PLYElement e;
    if (words.size() != 3 || !ParseInteger(words[2], e.Count) || e.Count < 0)
    {
      Fail(name, at,
        "PLY element line needs a name and a count (a non-negative integer below 2^63)");
    }
    e.Name = std::string(words[1]);
    for (const PLYElement& other : header.Elements)
    {
      if (other.Name == e.Name)
      {
        Fail(name, at, "PLY header declares element '" + e.Name + "' twice");
      }
    }
    header.Elements.push_back(e);
    return;
  }
  if (header.Elements.empty())
  {
    Fail(name, at, "PLY property before any element");
  }
  PLYProperty p;
  const bool list = words.size() == 5 && words[1] == "list";
  if (list)
  {
    p.Count = PLYTypeNamed(words[2]);
    p.Type = PLYTypeNamed(words[3]);
    if (!PLYIsInteger(p.Count) || p.Type == PLYType::None)
    {
      Fail(name, at, "PLY list property needs an integer count type and a known item type");
    }
  }
  else if (words.size() == 3)
  {
    p.Type = PLYTypeNamed(words[1]);
    if (p.Type == PLYType::None)
    {
      Fail(name, at, "unknown PLY property type " + Quote(words[1]));
    }
  }
  else
  {
    Fail(name, at, "PLY property line needs a type and a name (or list, two types, a name)");
  }
  p.Name = std::string(words.back());
  PLYElement& e = header.Elements.back();
  for (const PLYProperty& other : e.Properties)
  {
    if (other.Name == p.Name)
    {
      Fail(name, at, "PLY element '" + e.Name + "' declares property '" + p.Name + "' twice");
    }
  }
  e.Properties.push_back(p);
}

//------------------------------------------------------------------------------
PLYHeader ParsePLYHeader(const std::string& name, std::string_view content)
{
  PLYHeader header;
  LineCursor cursor(content);
  std::string_view line;
  std::vector<std::string_view> words;
  if (cursor.Next(line))
  {
    Tokenize(line, false, words);
  }
  if (words.size() != 1 || words[0] != "ply")
  {
    Fail(name, 0, "not a PLY file (its first line is not 'ply')");
  }
  bool format = false;
  while (true)
  {
    if (cursor.Offset() > MaximumPLYHeader)
    {
      Fail(name, 0, "PLY header has no end_header line in its first 16 MiB (the longest "
                    "header accepted): truncated or not a PLY file");
    }
    if (!cursor.Next(line))
    {
      Fail(name, 0, "PLY header has no end_header line (truncated or not a PLY file)");
    }
    Tokenize(line, false, words);
    const long long at = cursor.LineNumber();
    if (words.empty() || words[0] == "comment" || words[0] == "obj_info")
    {
      continue;
    }
    if (words[0] == "end_header")
    {
      break;
    }
    if (words[0] == "format")
    {
      const std::string_view f = words.size() == 3 ? words[1] : std::string_view();
      if (f != "ascii" && f != "binary_little_endian" && f != "binary_big_endian")
      {
        Fail(name, at,
          "PLY format line needs ascii, binary_little_endian or binary_big_endian and a version");
      }
      header.Format = f == "ascii"   ? PLYFormat::Ascii
        : f == "binary_little_endian" ? PLYFormat::LittleEndian
                                      : PLYFormat::BigEndian;
      format = true;
    }
    else if (words[0] == "element" || words[0] == "property")
    {
      ParsePLYDeclaration(name, at, words, header);
    }
    else
    {
      Fail(name, at, "not a PLY header line (unknown keyword " + Quote(words[0]) + ")");
    }
  }
  header.DataOffset = cursor.Offset();
  header.DataLine = cursor.LineNumber();
  if (!format)
  {
    Fail(name, 0, "PLY header has no format line");
  }
  for (const PLYElement& e : header.Elements)
  {
    header.Vertices = e.Name == "vertex" ? &e : header.Vertices;
  }
  const PLYElement* v = header.Vertices;
  if (!v)
  {
    Fail(name, 0, "PLY header has no vertex element");
  }
  if (v->Find("x", false) < 0 || v->Find("y", false) < 0 || v->Find("z", false) < 0)
  {
    Fail(name, 0, "the PLY vertex element lacks the scalar properties x, y and z");
  }
  return header;
}

//------------------------------------------------------------------------------
// Every declared count against the bytes after the header, without overflow: a binary row
// takes at least its scalars' and list lengths' bytes, an ASCII row two bytes a property.
void CheckPLYCounts(const std::string& name, const PLYHeader& header, size_t available)
{
  unsigned long long left = available;
  for (const PLYElement& e : header.Elements)
  {
    unsigned long long row = 0;
    for (const PLYProperty& p : e.Properties)
    {
      row += header.Format == PLYFormat::Ascii ? 2
        : PLYSize(p.Count != PLYType::None ? p.Count : p.Type);
    }
    if (row == 0 || e.Count == 0)
    {
      continue;
    }
    const unsigned long long count = static_cast<unsigned long long>(e.Count);
    if (count > (left + 1) / row)
    {
      Fail(name, 0,
        "PLY header declares " + std::to_string(e.Count) + " '" + e.Name +
          "' elements of at least " + std::to_string(row) + " bytes each, more than the " +
          std::to_string(available) + " bytes after the header hold (truncated file or "
                                      "corrupt count)");
    }
    left -= std::min(left, count * row);
  }
}

//------------------------------------------------------------------------------
// The values of a PLY body in file order, from ASCII lines (one element a line) or
// binary bytes (either byte order), each checked against its declared type.
class PLYValues
{
public:
  PLYValues(const std::string& name, const PLYHeader& header, std::string_view content)
    : Name(name)
    , Data(content)
    , Position(header.DataOffset)
    , Format(header.Format)
    , Lines(content, header.DataOffset)
    , LineOffset(header.DataLine)
  {
  }

  /// Starts row `row` of `e` (ASCII: the next non-blank line).
  void BeginRow(const PLYElement& e, long long row)
  {
    this->Element = &e;
    this->Row = row;
    if (this->Format != PLYFormat::Ascii)
    {
      return;
    }
    std::string_view line;
    do
    {
      if (!this->Lines.Next(line))
      {
        this->Truncated();
      }
      Tokenize(line, false, this->Tokens);
    } while (this->Tokens.empty());
    this->Token = 0;
  }

  /// One value of `type`, for property `p` of the current element.
  double Next(PLYType type, const PLYProperty& p)
  {
    return this->Format == PLYFormat::Ascii ? this->NextText(type, p) : this->NextBinary(type);
  }

  /// A list length: a non-negative integer.
  long long NextCount(const PLYProperty& p)
  {
    const double count = this->Next(p.Count, p);
    if (count < 0.0)
    {
      this->Fail("list '" + p.Name + "' has a negative length " + Show(count));
    }
    return static_cast<long long>(count);
  }

  /// Ends the row: an ASCII line must hold nothing more.
  void EndRow()
  {
    if (this->Format == PLYFormat::Ascii && this->Token != this->Tokens.size())
    {
      this->Fail("the line holds " + std::to_string(this->Tokens.size()) +
        " values, more than the properties of element '" + this->Element->Name + "' take");
    }
  }

  /// Fails when data follows the declared elements (the header's counts are wrong).
  void CheckEnd()
  {
    std::string_view rest = this->Data.substr(
      this->Format == PLYFormat::Ascii ? this->Lines.Offset() : this->Position);
    if (rest.find_first_not_of(" \t\r\n\v\f") == std::string_view::npos)
    {
      return;
    }
    solt_cli::Fail(this->Name, 0,
      "PLY data continues after the declared elements (" + std::to_string(rest.size()) +
        " more bytes): the header's element counts do not match the data");
  }

  [[noreturn]] void Fail(const std::string& what) const
  {
    const std::string where = "element '" + this->Element->Name + "' row " +
      std::to_string(this->Row + 1) + " of " + std::to_string(this->Element->Count);
    if (this->Format == PLYFormat::Ascii)
    {
      solt_cli::Fail(this->Name, this->LineOffset + this->Lines.LineNumber(),
        "PLY " + where + ": " + what);
    }
    solt_cli::Fail(this->Name, 0,
      "PLY " + where + " (byte " + std::to_string(this->Position) + "): " + what);
  }

private:
  [[noreturn]] void Truncated() const
  {
    solt_cli::Fail(this->Name, 0,
      "truncated PLY data: the file ends in element '" + this->Element->Name + "' (" +
        std::to_string(this->Row) + " of " + std::to_string(this->Element->Count) + " read)");
  }

  static std::string Show(double v)
  {
    std::ostringstream s;
    s << v;
    return s.str();
  }

  double NextText(PLYType type, const PLYProperty& p)
  {
    if (this->Token >= this->Tokens.size())
    {
      this->Fail("the line holds " + std::to_string(this->Tokens.size()) +
        " values, too few for the properties of element '" + this->Element->Name + "'");
    }
    const std::string_view token = this->Tokens[this->Token++];
    double v = 0.0;
    if (ParseNumber(token, v) != Number::Ok)
    {
      this->Fail(NumberProblem(token) + " (property '" + p.Name + "')");
    }
    if (PLYIsInteger(type))
    {
      double lo, hi;
      PLYRange(type, lo, hi);
      if (!(v >= lo && v <= hi && v == std::floor(v)))
      {
        this->Fail(Quote(token) + " is not an integer in " + Show(lo) + ".." + Show(hi) +
          " (property '" + p.Name + "')");
      }
    }
    return v;
  }

  double NextBinary(PLYType type)
  {
    const size_t size = static_cast<size_t>(PLYSize(type));
    if (this->Data.size() - this->Position < size)
    {
      this->Truncated();
    }
    unsigned char b[8] = {};
    std::memcpy(b, this->Data.data() + this->Position, size);
    this->Position += size;
    if (this->Format == PLYFormat::BigEndian) // the host is little endian (x86-64, arm64)
    {
      std::reverse(b, b + size);
    }
    switch (type)
    {
      case PLYType::Int8:
        return static_cast<double>(static_cast<int8_t>(b[0]));
      case PLYType::UInt8:
        return static_cast<double>(b[0]);
      case PLYType::Int16:
        return static_cast<double>(FromBytes<int16_t>(b));
      case PLYType::UInt16:
        return static_cast<double>(FromBytes<uint16_t>(b));
      case PLYType::Int32:
        return static_cast<double>(FromBytes<int32_t>(b));
      case PLYType::UInt32:
        return static_cast<double>(FromBytes<uint32_t>(b));
      case PLYType::Float32:
        return static_cast<double>(FromBytes<float>(b));
      default:
        return FromBytes<double>(b);
    }
  }

  template <typename T>
  static T FromBytes(const unsigned char* b)
  {
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }

  const std::string& Name;
  std::string_view Data;
  size_t Position; // binary: the next byte
  PLYFormat Format;
  LineCursor Lines; // ASCII: the next line
  long long LineOffset;
  std::vector<std::string_view> Tokens;
  size_t Token = 0;
  const PLYElement* Element = nullptr;
  long long Row = 0;
};

//------------------------------------------------------------------------------
// Where the vertex properties go: points, Normals, Colors, TCoords, other float arrays.
struct PLYVertexLayout
{
  int Position[3] = { -1, -1, -1 };
  int Normal[3] = { -1, -1, -1 };
  int Color[4] = { -1, -1, -1, -1 };
  int TCoord[2] = { -1, -1 };
  std::vector<std::pair<int, std::string>> Extra; // property, array name
  bool DoublePoints = true;

  explicit PLYVertexLayout(const PLYHeader& header)
  {
    const PLYElement& e = *header.Vertices;
    auto all = [&](int* slots, std::initializer_list<const char*> names) {
      int k = 0;
      for (const char* n : names)
      {
        slots[k++] = e.Find(n, false);
      }
      return std::all_of(slots, slots + names.size(), [](int s) { return s >= 0; });
    };
    all(this->Position, { "x", "y", "z" });
    if (!all(this->Normal, { "nx", "ny", "nz" }))
    {
      std::fill(this->Normal, this->Normal + 3, -1);
    }
    const bool rgb = all(this->Color, { "red", "green", "blue", "alpha" }) ||
      (this->Color[0] >= 0 && this->Color[1] >= 0 && this->Color[2] >= 0);
    bool uchar = rgb;
    for (int k = 0; k < 4 && uchar; ++k)
    {
      uchar = this->Color[k] < 0 || e.Properties[this->Color[k]].Type == PLYType::UInt8;
    }
    if (!uchar)
    {
      std::fill(this->Color, this->Color + 4, -1); // not 0..255 colours: plain arrays
    }
    if (!all(this->TCoord, { "u", "v" }) && !all(this->TCoord, { "s", "t" }) &&
      !all(this->TCoord, { "texture_u", "texture_v" }))
    {
      std::fill(this->TCoord, this->TCoord + 2, -1);
    }
    this->DoublePoints = header.Format == PLYFormat::Ascii;
    for (int c : this->Position)
    {
      const PLYType t = e.Properties[c].Type;
      this->DoublePoints = this->DoublePoints || t == PLYType::Float64 ||
        t == PLYType::Int32 || t == PLYType::UInt32;
    }
    for (int k = 0; k < static_cast<int>(e.Properties.size()); ++k)
    {
      auto used = [k](const int* slots, int n) {
        return std::find(slots, slots + n, k) != slots + n;
      };
      const PLYProperty& p = e.Properties[k];
      if (p.Count == PLYType::None && !used(this->Position, 3) && !used(this->Normal, 3) &&
        !used(this->Color, 4) && !used(this->TCoord, 2))
      {
        this->Extra.emplace_back(k, p.Name == "intensity" ? std::string("Intensity") : p.Name);
      }
    }
  }
};

//------------------------------------------------------------------------------
// The vertices and faces read so far.
struct PLYMesh
{
  std::vector<double> Points;
  std::vector<float> Normals, TCoords;
  std::vector<unsigned char> Colors;
  std::vector<std::vector<float>> Extra;
  std::vector<vtkIdType> Offsets{ 0 }, Connectivity;
};

//------------------------------------------------------------------------------
void ReadPLYVertices(const PLYElement& e, const PLYVertexLayout& layout, PLYValues& values,
  PLYMesh& mesh)
{
  const size_t n = static_cast<size_t>(e.Count); // CheckPLYCounts bounded it by the file size
  const int colors = layout.Color[0] < 0 ? 0 : layout.Color[3] < 0 ? 3 : 4;
  mesh.Points.reserve(3 * n);
  mesh.Extra.assign(layout.Extra.size(), std::vector<float>());
  std::vector<double> row(e.Properties.size());
  for (long long i = 0; i < e.Count; ++i)
  {
    values.BeginRow(e, i);
    for (size_t k = 0; k < e.Properties.size(); ++k)
    {
      const PLYProperty& p = e.Properties[k];
      if (p.Count == PLYType::None)
      {
        row[k] = values.Next(p.Type, p);
        continue;
      }
      for (long long c = values.NextCount(p); c > 0; --c) // a vertex list: not kept
      {
        values.Next(p.Type, p);
      }
    }
    values.EndRow();
    for (int c : layout.Position)
    {
      mesh.Points.push_back(row[c]);
    }
    if (layout.Normal[0] >= 0)
    {
      const double n[3] = { row[layout.Normal[0]], row[layout.Normal[1]], row[layout.Normal[2]] };
      PushFloatNormal(mesh.Normals, n);
    }
    for (int c = 0; c < colors; ++c)
    {
      mesh.Colors.push_back(ColorChannel(row[layout.Color[c]]));
    }
    for (int c = 0; c < 2 && layout.TCoord[0] >= 0; ++c)
    {
      mesh.TCoords.push_back(SaturatedFloat(row[layout.TCoord[c]]));
    }
    for (size_t x = 0; x < layout.Extra.size(); ++x)
    {
      mesh.Extra[x].push_back(SaturatedFloat(row[layout.Extra[x].first]));
    }
  }
}

//------------------------------------------------------------------------------
// Face lists: every index names one of the `vertices` vertices; faces with fewer than 3
// corners are not kept (counted in `skipped`); other face properties are read and dropped.
void ReadPLYFaces(const std::string& name, const PLYElement& e, long long vertices,
  PLYValues& values, PLYMesh& mesh, long long& skipped)
{
  int indices = e.Find("vertex_indices", true);
  indices = indices >= 0 ? indices : e.Find("vertex_index", true);
  if (indices < 0 && e.Count > 0)
  {
    solt_cli::Fail(name, 0, "the PLY face element has no 'vertex_indices' list");
  }
  for (long long i = 0; i < e.Count; ++i)
  {
    values.BeginRow(e, i);
    for (size_t k = 0; k < e.Properties.size(); ++k)
    {
      const PLYProperty& p = e.Properties[k];
      if (p.Count == PLYType::None)
      {
        values.Next(p.Type, p);
        continue;
      }
      const long long count = values.NextCount(p);
      for (long long c = 0; c < count; ++c)
      {
        const double id = values.Next(p.Type, p);
        if (static_cast<int>(k) != indices)
        {
          continue;
        }
        if (!(id >= 0.0 && id < static_cast<double>(vertices) && id == std::floor(id)))
        {
          std::ostringstream shown;
          shown << std::setprecision(17) << id;
          values.Fail("refers to vertex " + shown.str() + "; the file has " +
            std::to_string(vertices) + " vertices (0.." + std::to_string(vertices - 1) + ")");
        }
        mesh.Connectivity.push_back(static_cast<vtkIdType>(id));
      }
      if (static_cast<int>(k) == indices && count < 3)
      {
        mesh.Connectivity.resize(mesh.Connectivity.size() - count);
        ++skipped;
      }
      else if (static_cast<int>(k) == indices)
      {
        mesh.Offsets.push_back(static_cast<vtkIdType>(mesh.Connectivity.size()));
      }
    }
    values.EndRow();
  }
}

//------------------------------------------------------------------------------
void SkipPLYElement(const PLYElement& e, PLYValues& values)
{
  for (long long i = 0; i < e.Count && !e.Properties.empty(); ++i)
  {
    values.BeginRow(e, i);
    for (const PLYProperty& p : e.Properties)
    {
      for (long long c = p.Count == PLYType::None ? 1 : values.NextCount(p); c > 0; --c)
      {
        values.Next(p.Type, p);
      }
    }
    values.EndRow();
  }
}

//------------------------------------------------------------------------------
template <typename ArrayT, typename T>
void AddPointArray(vtkPolyData* mesh, const char* name, int components, const std::vector<T>& v)
{
  if (v.empty())
  {
    return;
  }
  vtkNew<ArrayT> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size() / components));
  std::copy(v.begin(), v.end(), a->GetPointer(0));
  mesh->GetPointData()->AddArray(a);
}

// Points (float or double), point arrays and polygons as a vtkPolyData.
vtkSmartPointer<vtkPolyData> MakeMesh(const PLYMesh& m, bool doublePoints,
  const std::vector<std::pair<int, std::string>>& extraNames = {})
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(doublePoints ? VTK_DOUBLE : VTK_FLOAT);
  const vtkIdType n = static_cast<vtkIdType>(m.Points.size() / 3);
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, m.Points.data() + 3 * i);
  }
  mesh->SetPoints(points);
  AddPointArray<vtkFloatArray>(mesh, "Normals", 3, m.Normals);
  const int colors = m.Colors.size() == 4 * static_cast<size_t>(n) ? 4 : 3;
  AddPointArray<vtkUnsignedCharArray>(mesh, "Colors", colors, m.Colors);
  AddPointArray<vtkFloatArray>(mesh, "TCoords", 2, m.TCoords);
  for (size_t x = 0; x < extraNames.size(); ++x)
  {
    if (!mesh->GetPointData()->HasArray(extraNames[x].second.c_str()))
    {
      AddPointArray<vtkFloatArray>(mesh, extraNames[x].second.c_str(), 1, m.Extra[x]);
    }
  }
  vtkPointData* pd = mesh->GetPointData();
  pd->SetNormals(pd->GetArray("Normals"));
  pd->SetScalars(pd->GetArray("Colors"));
  pd->SetTCoords(pd->GetArray("TCoords"));
  if (m.Offsets.size() > 1)
  {
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->SetNumberOfValues(static_cast<vtkIdType>(m.Offsets.size()));
    std::copy(m.Offsets.begin(), m.Offsets.end(), offsets->GetPointer(0));
    connectivity->SetNumberOfValues(static_cast<vtkIdType>(m.Connectivity.size()));
    std::copy(m.Connectivity.begin(), m.Connectivity.end(), connectivity->GetPointer(0));
    vtkNew<vtkCellArray> polys;
    polys->SetData(offsets, connectivity);
    mesh->SetPolys(polys);
  }
  return mesh;
}
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> ParsePLY(
  const std::string& name, std::string_view content, long long& skippedFaces)
{
  if (content.empty())
  {
    Fail(name, 0, "is empty");
  }
  const PLYHeader header = ParsePLYHeader(name, content);
  CheckPLYCounts(name, header, content.size() - header.DataOffset);
  const PLYVertexLayout layout(header);
  PLYValues values(name, header, content);
  PLYMesh mesh;
  skippedFaces = 0;
  for (const PLYElement& e : header.Elements)
  {
    if (&e == header.Vertices)
    {
      ReadPLYVertices(e, layout, values, mesh);
    }
    else if (e.Name == "face")
    {
      ReadPLYFaces(name, e, header.Vertices->Count, values, mesh, skippedFaces);
    }
    else
    {
      SkipPLYElement(e, values);
    }
  }
  values.CheckEnd();
  if (mesh.Points.empty())
  {
    Fail(name, 0, "contains no points (its vertex element is empty)");
  }
  return MakeMesh(mesh, layout.DoublePoints, layout.Extra);
}

//------------------------------------------------------------------------------
namespace
{
// The vertex part of an OBJ face corner (`v`, `v/vt`, `v//vn`, `v/vt/vn`) as a 0-based
// index; negative references count back from the `defined` vertices read so far. An
// index beyond them is returned as is, for the caller to check against the final count.
long long OBJCorner(
  const std::string& name, long long line, std::string_view corner, long long defined)
{
  const std::string_view part = corner.substr(0, corner.find('/'));
  long long index = 0;
  if (!ParseInteger(part, index))
  {
    const bool digits = !part.empty() &&
      part.find_first_not_of("+-0123456789") == std::string_view::npos;
    Fail(name, line,
      digits ? "vertex index " + Quote(part) + " is out of range"
             : Quote(corner) + " is not a face corner (v, v/vt, v//vn or v/vt/vn)");
  }
  if (index == 0)
  {
    Fail(name, line, "vertex index 0 in " + Quote(corner) + " (OBJ indices start at 1)");
  }
  if (index < 0)
  {
    if (-index > defined)
    {
      Fail(name, line,
        "relative vertex index " + std::to_string(index) + " reaches before the first vertex (" +
          std::to_string(defined) + " vertices are defined before this line)");
    }
    return defined + index;
  }
  return index - 1;
}
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> ParseOBJ(
  const std::string& name, std::string_view content, long long& skippedFaces)
{
  if (content.empty())
  {
    Fail(name, 0, "is empty");
  }
  PLYMesh mesh;
  std::vector<std::pair<long long, long long>> ahead; // line, index beyond the vertices so far
  std::vector<std::string_view> tokens;
  LineCursor cursor(content);
  std::string_view line;
  skippedFaces = 0;
  while (cursor.Next(line))
  {
    Tokenize(line, false, tokens);
    if (tokens.empty() || (tokens[0] != "v" && tokens[0] != "f"))
    {
      continue; // comments, vt, vn, g, o, s, usemtl, mtllib, l, p, ...
    }
    const long long at = cursor.LineNumber();
    const long long defined = static_cast<long long>(mesh.Points.size() / 3);
    if (tokens[0] == "v")
    {
      if (tokens.size() < 4 || tokens.size() > 8)
      {
        Fail(name, at,
          "a vertex needs x y z (and at most 4 more values), found " +
            std::to_string(tokens.size() - 1) + " values");
      }
      for (size_t k = 1; k < tokens.size(); ++k)
      {
        double v = 0.0;
        if (ParseNumber(tokens[k], v) != Number::Ok)
        {
          Fail(name, at, NumberProblem(tokens[k]));
        }
        if (k <= 3)
        {
          mesh.Points.push_back(v);
        }
      }
      continue;
    }
    for (size_t k = 1; k < tokens.size(); ++k)
    {
      const long long index = OBJCorner(name, at, tokens[k], defined);
      if (index >= defined)
      {
        ahead.emplace_back(at, index);
      }
      mesh.Connectivity.push_back(static_cast<vtkIdType>(index));
    }
    if (tokens.size() < 4)
    {
      mesh.Connectivity.resize(mesh.Connectivity.size() - (tokens.size() - 1));
      ++skippedFaces;
      continue;
    }
    mesh.Offsets.push_back(static_cast<vtkIdType>(mesh.Connectivity.size()));
  }
  const long long vertices = static_cast<long long>(mesh.Points.size() / 3);
  for (const auto& reference : ahead)
  {
    if (reference.second >= vertices)
    {
      Fail(name, reference.first,
        "a face refers to vertex " + std::to_string(reference.second + 1) + "; the file has " +
          std::to_string(vertices) + " vertices (1.." + std::to_string(vertices) + ")");
    }
  }
  if (vertices == 0)
  {
    Fail(name, 0, "contains no points (no 'v' lines)");
  }
  return MakeMesh(mesh, true);
}
}
