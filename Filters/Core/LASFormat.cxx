// SPDX-License-Identifier: BSD-3-Clause
// LAS reading (ASPRS LAS 1.4 R15, sections 2.4-2.9): header, variable-length records,
// point formats 0-10 and extra bytes. Writing is in LASWriter.cxx.
#include "LASFormat.h"

#include "LASBytes.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <new>

namespace solt
{
namespace
{
using las_bytes::FixedString;
using las_bytes::Get;
using las_bytes::ReadValue;

//------------------------------------------------------------------------------
// Where the bytes come from: a memory buffer or a file read on demand.
struct ByteSource
{
  virtual ~ByteSource() = default;
  virtual std::uint64_t Size() const = 0;
  /// Reads n bytes at offset into dst; false when they are not all there.
  virtual bool Read(std::uint64_t offset, std::size_t n, unsigned char* dst) = 0;
};

struct MemorySource : ByteSource
{
  const unsigned char* Data;
  std::size_t Length;
  MemorySource(const unsigned char* d, std::size_t n)
    : Data(d)
    , Length(n)
  {
  }
  std::uint64_t Size() const override { return this->Length; }
  bool Read(std::uint64_t offset, std::size_t n, unsigned char* dst) override
  {
    if (offset > this->Length || n > this->Length - offset)
    {
      return false;
    }
    if (n == 0)
    {
      return true; // an empty record: dst and Data may be null
    }
    std::memcpy(dst, this->Data + offset, n);
    return true;
  }
};

struct FileSource : ByteSource
{
  std::FILE* File = nullptr;
  std::uint64_t Length = 0;
  explicit FileSource(const std::string& path)
  {
    this->File = std::fopen(path.c_str(), "rb");
    if (this->File && std::fseek(this->File, 0, SEEK_END) == 0)
    {
      const long long end = ftello(this->File);
      this->Length = end > 0 ? static_cast<std::uint64_t>(end) : 0;
    }
  }
  ~FileSource() override
  {
    if (this->File)
    {
      std::fclose(this->File);
    }
  }
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;
  std::uint64_t Size() const override { return this->Length; }
  bool Read(std::uint64_t offset, std::size_t n, unsigned char* dst) override
  {
    if (offset > this->Length || n > this->Length - offset)
    {
      return false;
    }
    if (n == 0)
    {
      return true;
    }
    if (fseeko(this->File, static_cast<off_t>(offset), SEEK_SET) != 0)
    {
      return false;
    }
    return std::fread(dst, 1, n, this->File) == n;
  }
};

std::string Number(std::uint64_t v)
{
  return std::to_string(v);
}

const char* const LAZError = "LAZ (compressed LAS) is not supported: decompress it to LAS first, "
                             "e.g. with `laszip -i f.laz -o f.las` or `pdal translate f.laz f.las`";

int MinimumHeaderSize(int minor)
{
  return minor >= 4 ? 375 : (minor == 3 ? 235 : 227);
}

//------------------------------------------------------------------------------
// The public header block (LAS 1.4 R15 table 3), byte offsets as in the specification.
bool ParseHeader(const unsigned char* h,
  std::size_t n,
  std::uint64_t fileSize,
  LASHeader& head,
  std::string& error)
{
  if (n < 227)
  {
    error = "file too short for a LAS header: " + Number(fileSize) + " bytes, at least 227 needed";
    return false;
  }
  if (std::memcmp(h, "LASF", 4) != 0)
  {
    error = "not a LAS file: no \"LASF\" signature";
    return false;
  }
  head.FileSourceId = Get<std::uint16_t>(h + 4);
  head.GlobalEncoding = Get<std::uint16_t>(h + 6);
  std::memcpy(head.ProjectGuid, h + 8, 16);
  head.VersionMajor = h[24];
  head.VersionMinor = h[25];
  if (head.VersionMajor != 1 || head.VersionMinor > 4)
  {
    error = "unsupported LAS version " + std::to_string(head.VersionMajor) + "." +
      std::to_string(head.VersionMinor) + " (1.0-1.4 are read)";
    return false;
  }
  head.SystemIdentifier = FixedString(h + 26, 32);
  head.GeneratingSoftware = FixedString(h + 58, 32);
  head.CreationDay = Get<std::uint16_t>(h + 90);
  head.CreationYear = Get<std::uint16_t>(h + 92);
  head.HeaderSize = Get<std::uint16_t>(h + 94);
  head.OffsetToPointData = Get<std::uint32_t>(h + 96);
  head.NumberOfVLRs = Get<std::uint32_t>(h + 100);
  const std::uint8_t formatByte = h[104];
  head.PointFormat = formatByte & 0x3f;
  head.RecordLength = Get<std::uint16_t>(h + 105);
  head.LegacyPointCount = Get<std::uint32_t>(h + 107);
  for (int r = 0; r < 5; ++r)
  {
    head.LegacyPointsByReturn[r] = Get<std::uint32_t>(h + 111 + 4 * r);
  }
  for (int a = 0; a < 3; ++a)
  {
    head.Scale[a] = Get<double>(h + 131 + 8 * a);
    head.Offset[a] = Get<double>(h + 155 + 8 * a);
    head.Max[a] = Get<double>(h + 179 + 16 * a);
    head.Min[a] = Get<double>(h + 187 + 16 * a);
  }
  if (formatByte & 0xc0)
  {
    error = LAZError;
    return false;
  }
  const int minimum = MinimumHeaderSize(head.VersionMinor);
  if (head.HeaderSize < minimum || head.HeaderSize > fileSize)
  {
    error = "bad LAS header size " + Number(head.HeaderSize) + " for version 1." +
      std::to_string(head.VersionMinor) + " (at least " + std::to_string(minimum) +
      ", and within the " + Number(fileSize) + "-byte file)";
    return false;
  }
  if (head.VersionMinor >= 3)
  {
    head.WaveformDataStart = Get<std::uint64_t>(h + 227);
  }
  head.PointCount = head.LegacyPointCount;
  for (int r = 0; r < 5; ++r)
  {
    head.PointsByReturn[r] = head.LegacyPointsByReturn[r];
  }
  if (head.VersionMinor >= 4)
  {
    head.FirstEVLR = Get<std::uint64_t>(h + 235);
    head.NumberOfEVLRs = Get<std::uint32_t>(h + 243);
    const std::uint64_t count = Get<std::uint64_t>(h + 247);
    // A 1.4 writer may leave the 64-bit count at 0 for legacy formats: take the legacy one.
    if (count != 0 || head.PointFormat >= 6)
    {
      head.PointCount = count;
      for (int r = 0; r < 15; ++r)
      {
        head.PointsByReturn[r] = Get<std::uint64_t>(h + 255 + 8 * r);
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// Checks of the header against the format and the file size.
bool CheckHeader(const LASHeader& head,
  std::uint64_t fileSize,
  std::size_t maxPoints,
  LASPointFormatInfo& info,
  std::string& error)
{
  if (!LASFormatInfo(head.PointFormat, info))
  {
    error = "unsupported LAS point format " + std::to_string(head.PointFormat) +
      " (formats 0-10 are read)";
    return false;
  }
  if (head.RecordLength < info.Length)
  {
    error = "LAS point record length " + Number(head.RecordLength) +
      " is shorter than point format " + std::to_string(head.PointFormat) + " needs (" +
      std::to_string(info.Length) + " bytes)";
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!(std::isfinite(head.Scale[a]) && head.Scale[a] != 0.0) || !std::isfinite(head.Offset[a]))
    {
      error = std::string("bad LAS scale factor or offset on ") + "XYZ"[a] + " (" +
        std::to_string(head.Scale[a]) + ", " + std::to_string(head.Offset[a]) +
        "): the scale must be finite and non-zero";
      return false;
    }
  }
  if (head.PointCount > maxPoints)
  {
    error = "LAS header claims " + Number(head.PointCount) + " points, more than the " +
      Number(maxPoints) + " this reader accepts";
    return false;
  }
  if (head.OffsetToPointData < head.HeaderSize)
  {
    error = "LAS offset to point data " + Number(head.OffsetToPointData) +
      " lies inside the header (" + Number(head.HeaderSize) + " bytes)";
    return false;
  }
  const std::uint64_t end =
    std::uint64_t(head.OffsetToPointData) + head.PointCount * std::uint64_t(head.RecordLength);
  if (end > fileSize)
  {
    error = "LAS header claims " + Number(head.PointCount) + " points of " +
      Number(head.RecordLength) + " bytes from offset " + Number(head.OffsetToPointData) + " (" +
      Number(end) + " bytes), but the file has " + Number(fileSize) + " bytes";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
// VLRs (54-byte headers) between the header and the points; EVLRs (60-byte headers)
// after them. A record that overruns its region ends the list with a warning. EVLR
// payloads over 16 MB (waveform data) are not kept.
void ReadRecords(ByteSource& src,
  const LASHeader& head,
  std::vector<LASVariableRecord>& out,
  const std::function<void(const std::string&)>& warn)
{
  std::vector<unsigned char> region(head.OffsetToPointData - head.HeaderSize);
  if (!region.empty() && !src.Read(head.HeaderSize, region.size(), region.data()))
  {
    return;
  }
  std::size_t pos = 0;
  for (std::uint32_t i = 0; i < head.NumberOfVLRs; ++i)
  {
    if (region.size() - pos < 54 ||
      region.size() - pos - 54 < Get<std::uint16_t>(region.data() + pos + 20))
    {
      if (warn)
      {
        warn("LAS VLR " + Number(i) + " of " + Number(head.NumberOfVLRs) +
          " overruns the point data offset; it and the following VLRs are ignored");
      }
      break;
    }
    const unsigned char* r = region.data() + pos;
    LASVariableRecord rec;
    rec.UserId = FixedString(r + 2, 16);
    rec.RecordId = Get<std::uint16_t>(r + 18);
    rec.Description = FixedString(r + 22, 32);
    const std::uint16_t length = Get<std::uint16_t>(r + 20);
    rec.Data.assign(r + 54, r + 54 + length);
    out.push_back(std::move(rec));
    pos += 54 + length;
  }
  std::uint64_t at = head.FirstEVLR;
  for (std::uint32_t i = 0; i < head.NumberOfEVLRs && head.VersionMinor >= 4; ++i)
  {
    unsigned char r[60];
    if (at < head.OffsetToPointData || !src.Read(at, 60, r))
    {
      if (warn)
      {
        warn("LAS EVLR " + Number(i) + " lies outside the file; the EVLRs are ignored");
      }
      break;
    }
    LASVariableRecord rec;
    rec.Extended = true;
    rec.UserId = FixedString(r + 2, 16);
    rec.RecordId = Get<std::uint16_t>(r + 18);
    rec.Description = FixedString(r + 28, 32);
    const std::uint64_t length = Get<std::uint64_t>(r + 20);
    if (length > src.Size() - at - 60)
    {
      if (warn)
      {
        warn("LAS EVLR " + Number(i) + " overruns the file; it and the following are ignored");
      }
      break;
    }
    if (length <= (std::uint64_t(1) << 24))
    {
      rec.Data.resize(length);
      src.Read(at + 60, length, rec.Data.data());
    }
    out.push_back(std::move(rec));
    at += 60 + length;
  }
}

//------------------------------------------------------------------------------
// The extra-bytes dimensions: descriptors placed one after the other after the standard
// fields. Returns the decodable columns with their byte offsets in the record.
struct ExtraLayout
{
  std::vector<int> Offsets;
};

void SetupExtra(const LASFile& file,
  const LASPointFormatInfo& info,
  LASPoints& points,
  ExtraLayout& layout,
  const std::function<void(const std::string&)>& warn)
{
  std::vector<LASExtraBytesDescriptor> descriptors;
  for (const LASVariableRecord& rec : file.Records)
  {
    if (rec.UserId == "LASF_Spec" && rec.RecordId == 4)
    {
      descriptors = ParseExtraBytes(rec.Data);
    }
  }
  const int available = file.Header.RecordLength - info.Length;
  int offset = info.Length;
  std::string skipped;
  for (const LASExtraBytesDescriptor& d : descriptors)
  {
    const int size = d.Size();
    if (size <= 0 || offset + size > file.Header.RecordLength)
    {
      skipped += (skipped.empty() ? "" : ", ") + d.Name + " (does not fit the record)";
      break;
    }
    if (d.DataType == 0 || d.Components() == 0)
    {
      skipped +=
        (skipped.empty() ? "" : ", ") + d.Name + " (data type " + std::to_string(d.DataType) + ")";
    }
    else
    {
      LASExtraColumn column;
      column.Descriptor = d;
      column.Components = d.Components();
      column.Type = d.HasScaleOrOffset() ? LASValueType::Double : d.ElementType();
      points.Extra.push_back(std::move(column));
      layout.Offsets.push_back(offset);
    }
    offset += size;
  }
  const int undescribed = info.Length + available - offset;
  if (undescribed > 0)
  {
    skipped += (skipped.empty() ? "" : ", ") + std::to_string(undescribed) +
      " undescribed extra bytes per record";
  }
  if (!skipped.empty() && warn)
  {
    warn("LAS extra bytes skipped: " + skipped);
  }
}

//------------------------------------------------------------------------------
// Decodes records [first, first + n) of the block (LAS 1.4 R15 tables 7-17).
struct Decoder
{
  LASPointFormatInfo Info;
  int Format = 0;
  std::size_t RecordLength = 0;
  double Scale[3] = {}, Shift[3] = {}; // coordinate = integer * Scale + Shift
  ExtraLayout Extra;

  void DecodeExtra(const unsigned char* r, std::size_t i, LASPoints& p) const
  {
    for (std::size_t e = 0; e < p.Extra.size(); ++e)
    {
      LASExtraColumn& c = p.Extra[e];
      const unsigned char* src = r + this->Extra.Offsets[e];
      const int esize = LASValueSize(c.Descriptor.ElementType());
      if (c.Type == LASValueType::Double && c.Descriptor.HasScaleOrOffset())
      {
        for (int k = 0; k < c.Components; ++k)
        {
          double v = ReadValue(c.Descriptor.ElementType(), src + k * esize);
          if (c.Descriptor.Options & 0x08)
          {
            v *= c.Descriptor.Scale[k];
          }
          if (c.Descriptor.Options & 0x10)
          {
            v += c.Descriptor.Offset[k];
          }
          std::memcpy(c.Values.data() + (i * c.Components + k) * 8, &v, 8);
        }
      }
      else
      {
        const std::size_t bytes = std::size_t(esize) * c.Components;
        las_bytes::CopyLittleEndian(c.Values.data() + i * bytes, src, esize, c.Components);
      }
    }
  }

  void operator()(const unsigned char* block, std::size_t first, std::size_t n, LASPoints& p) const
  {
    const bool ext = this->Info.Extended;
    for (std::size_t k = 0; k < n; ++k)
    {
      const unsigned char* r = block + k * this->RecordLength;
      const std::size_t i = first + k;
      for (int a = 0; a < 3; ++a)
      {
        p.XYZ[3 * i + a] = Get<std::int32_t>(r + 4 * a) * this->Scale[a] + this->Shift[a];
      }
      p.Intensity[i] = Get<std::uint16_t>(r + 12);
      const std::uint8_t b14 = r[14], b15 = r[15];
      if (ext)
      {
        p.ReturnNumber[i] = b14 & 0x0f;
        p.NumberOfReturns[i] = b14 >> 4;
        p.ClassificationFlags[i] = b15 & 0x0f;
        p.ScannerChannel[i] = (b15 >> 4) & 0x03;
        p.ScanDirectionFlag[i] = (b15 >> 6) & 1;
        p.EdgeOfFlightLine[i] = b15 >> 7;
        p.Classification[i] = r[16];
        p.UserData[i] = r[17];
        p.ScanAngle[i] = static_cast<float>(Get<std::int16_t>(r + 18) * 0.006);
        p.PointSourceId[i] = Get<std::uint16_t>(r + 20);
      }
      else
      {
        p.ReturnNumber[i] = b14 & 0x07;
        p.NumberOfReturns[i] = (b14 >> 3) & 0x07;
        p.ScanDirectionFlag[i] = (b14 >> 6) & 1;
        p.EdgeOfFlightLine[i] = b14 >> 7;
        p.Classification[i] = b15 & 0x1f;
        p.ClassificationFlags[i] = b15 >> 5;
        p.ScanAngle[i] = static_cast<float>(static_cast<std::int8_t>(r[16]));
        p.UserData[i] = r[17];
        p.PointSourceId[i] = Get<std::uint16_t>(r + 18);
      }
      if (this->Info.GpsOffset >= 0)
      {
        p.GpsTime[i] = Get<double>(r + this->Info.GpsOffset);
      }
      if (this->Info.RgbOffset >= 0)
      {
        for (int c = 0; c < 3; ++c)
        {
          p.Colors[3 * i + c] = Get<std::uint16_t>(r + this->Info.RgbOffset + 2 * c);
        }
      }
      if (this->Info.NirOffset >= 0)
      {
        p.NIR[i] = Get<std::uint16_t>(r + this->Info.NirOffset);
      }
      if (this->Info.WaveOffset >= 0)
      {
        const unsigned char* w = r + this->Info.WaveOffset;
        p.WavePacketIndex[i] = w[0];
        p.WaveformOffset[i] = Get<std::uint64_t>(w + 1);
        p.WaveformSize[i] = Get<std::uint32_t>(w + 9);
        p.WaveformLocation[i] = Get<float>(w + 13);
        for (int c = 0; c < 3; ++c)
        {
          p.WaveformXYZ[3 * i + c] = Get<float>(w + 17 + 4 * c);
        }
      }
      this->DecodeExtra(r, i, p);
    }
  }
};

//------------------------------------------------------------------------------
bool HeaderAndRecords(ByteSource& src,
  LASFile& file,
  LASPointFormatInfo& info,
  std::size_t maxPoints,
  const std::function<void(const std::string&)>& warn,
  std::string& error)
{
  unsigned char h[375] = {};
  const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(375, src.Size()));
  if (!src.Read(0, n, h))
  {
    error = "cannot read the LAS header";
    return false;
  }
  if (!ParseHeader(h, n, src.Size(), file.Header, error) ||
    !CheckHeader(file.Header, src.Size(), maxPoints, info, error))
  {
    return false;
  }
  ReadRecords(src, file.Header, file.Records, warn);
  for (const LASVariableRecord& rec : file.Records)
  {
    if (rec.UserId == "laszip encoded")
    {
      error = LAZError;
      return false;
    }
  }
  return true;
}

bool ReadFrom(ByteSource& src, const LASReadOptions& options, LASFile& file, std::string& error)
{
  file = LASFile();
  LASPointFormatInfo info;
  if (!HeaderAndRecords(src, file, info, options.MaxPoints, options.Warn, error))
  {
    file = LASFile();
    return false;
  }
  const LASHeader& head = file.Header;
  LASPoints& points = file.Points;
  Decoder decode;
  decode.Info = info;
  decode.Format = head.PointFormat;
  decode.RecordLength = head.RecordLength;
  for (int a = 0; a < 3; ++a)
  {
    points.Origin[a] = options.Origin == LASReadOptions::OriginMode::HeaderOffset
      ? head.Offset[a]
      : (options.Origin == LASReadOptions::OriginMode::BoundsCenter
            ? 0.5 * (head.Min[a] + head.Max[a])
            : options.CustomOrigin[a]);
    if (!std::isfinite(points.Origin[a]))
    {
      points.Origin[a] = head.Offset[a];
    }
    decode.Scale[a] = head.Scale[a];
    decode.Shift[a] = head.Offset[a] - points.Origin[a];
  }
  SetupExtra(file, info, points, decode.Extra, options.Warn);
  const std::size_t count = static_cast<std::size_t>(head.PointCount);
  std::vector<unsigned char> block;
  const std::size_t perBlock = std::max<std::size_t>(1, (std::size_t(4) << 20) / head.RecordLength);
  try
  {
    points.Resize(count, head.PointFormat);
    for (LASExtraColumn& c : points.Extra)
    {
      c.Values.assign(count * c.Components * LASValueSize(c.Type), 0);
    }
    block.resize(std::min(perBlock, std::max<std::size_t>(count, 1)) * head.RecordLength);
  }
  catch (const std::bad_alloc&)
  {
    file = LASFile();
    error = "not enough memory for " + Number(count) + " LAS points";
    return false;
  }
  for (std::size_t first = 0; first < count; first += perBlock)
  {
    const std::size_t n = std::min(perBlock, count - first);
    if (!src.Read(head.OffsetToPointData + std::uint64_t(first) * head.RecordLength,
          n * head.RecordLength,
          block.data()))
    {
      file = LASFile();
      error = "cannot read the LAS point records";
      return false;
    }
    decode(block.data(), first, n, points);
    if (options.Progress)
    {
      options.Progress(double(first + n) / double(count));
    }
    if (options.AbortRequested && options.AbortRequested())
    {
      file = LASFile();
      error = "aborted";
      return false;
    }
  }
  const auto finite = [](double t) { return std::isfinite(t); };
  const auto first = std::find_if_not(points.GpsTime.begin(), points.GpsTime.end(), finite);
  if (first != points.GpsTime.end())
  {
    const std::size_t bad = static_cast<std::size_t>(
      std::count_if(first, points.GpsTime.end(), [](double t) { return !std::isfinite(t); }));
    error = "LAS file has " + Number(bad) + " NaN/Inf GPS times (the first at point " +
      Number(static_cast<std::size_t>(first - points.GpsTime.begin())) +
      "): a GPS time must be a finite number of seconds; set them to a number (0 when "
      "unknown) with the tool that wrote the file";
    file = LASFile();
    return false;
  }
  return true;
}
}

bool LASFormatInfo(int format, LASPointFormatInfo& info)
{
  // Record lengths and field offsets of LAS 1.4 R15 tables 7-17.
  static const LASPointFormatInfo table[11] = { { 20, -1, -1, -1, -1, false },
    { 28, 20, -1, -1, -1, false },
    { 26, -1, 20, -1, -1, false },
    { 34, 20, 28, -1, -1, false },
    { 57, 20, -1, -1, 28, false },
    { 63, 20, 28, -1, 34, false },
    { 30, 22, -1, -1, -1, true },
    { 36, 22, 30, -1, -1, true },
    { 38, 22, 30, 36, -1, true },
    { 59, 22, -1, -1, 30, true },
    { 67, 22, 30, 36, 38, true } };
  if (format < 0 || format > 10)
  {
    return false;
  }
  info = table[format];
  return true;
}

int LASMinimumMinorVersion(int format)
{
  return format <= 1 ? 0 : (format <= 3 ? 2 : (format <= 5 ? 3 : 4));
}

void LASPoints::Resize(std::size_t count, int format)
{
  LASPointFormatInfo info;
  LASFormatInfo(format, info);
  this->Count = count;
  this->XYZ.assign(3 * count, 0.0);
  this->Intensity.assign(count, 0);
  for (auto* v : { &this->ReturnNumber,
         &this->NumberOfReturns,
         &this->ScanDirectionFlag,
         &this->EdgeOfFlightLine,
         &this->Classification,
         &this->ClassificationFlags,
         &this->UserData })
  {
    v->assign(count, 0);
  }
  this->ScannerChannel.assign(info.Extended ? count : 0, 0);
  this->ScanAngle.assign(count, 0.0f);
  this->PointSourceId.assign(count, 0);
  this->GpsTime.assign(info.GpsOffset >= 0 ? count : 0, 0.0);
  this->Colors.assign(info.RgbOffset >= 0 ? 3 * count : 0, 0);
  this->NIR.assign(info.NirOffset >= 0 ? count : 0, 0);
  const std::size_t w = info.WaveOffset >= 0 ? count : 0;
  this->WavePacketIndex.assign(w, 0);
  this->WaveformOffset.assign(w, 0);
  this->WaveformSize.assign(w, 0);
  this->WaveformLocation.assign(w, 0.0f);
  this->WaveformXYZ.assign(3 * w, 0.0f);
}

//------------------------------------------------------------------------------
bool ReadLAS(const unsigned char* data,
  std::size_t size,
  const LASReadOptions& options,
  LASFile& file,
  std::string& error)
{
  MemorySource src(data, size);
  return ReadFrom(src, options, file, error);
}

bool ReadLASHeader(const unsigned char* data, std::size_t size, LASFile& file, std::string& error)
{
  MemorySource src(data, size);
  file = LASFile();
  LASPointFormatInfo info;
  return HeaderAndRecords(src, file, info, std::numeric_limits<std::size_t>::max(), {}, error);
}

bool ReadLASFile(const std::string& path,
  const LASReadOptions& options,
  LASFile& file,
  std::string& error)
{
  file = LASFile();
  if (path.size() >= 4)
  {
    std::string ext = path.substr(path.size() - 4);
    std::transform(
      ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".laz")
    {
      error = LAZError;
      return false;
    }
  }
  FileSource src(path);
  if (!src.File)
  {
    error = "cannot open LAS file " + path;
    return false;
  }
  return ReadFrom(src, options, file, error);
}
}
