// SPDX-License-Identifier: BSD-3-Clause
// LAS writing (ASPRS LAS 1.4 R15): header, the Extra Bytes VLR, point formats 0-10.
#include "LASFormat.h"

#include "LASBytes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <ostream>
#include <set>

namespace solt
{
namespace
{
using las_bytes::Put;
using las_bytes::PutString;
using las_bytes::WriteValue;

template <typename T>
T At(const std::vector<T>& v, std::size_t i)
{
  return i < v.size() ? v[i] : T(0);
}

//------------------------------------------------------------------------------
void EncodeHeader(const LASHeader& h, unsigned char* b)
{
  std::memcpy(b, "LASF", 4);
  Put<std::uint16_t>(b + 4, h.FileSourceId);
  Put<std::uint16_t>(b + 6, h.GlobalEncoding);
  std::memcpy(b + 8, h.ProjectGuid, 16);
  b[24] = h.VersionMajor;
  b[25] = h.VersionMinor;
  PutString(b + 26, h.SystemIdentifier, 32);
  PutString(b + 58, h.GeneratingSoftware, 32);
  Put<std::uint16_t>(b + 90, h.CreationDay);
  Put<std::uint16_t>(b + 92, h.CreationYear);
  Put<std::uint16_t>(b + 94, h.HeaderSize);
  Put<std::uint32_t>(b + 96, h.OffsetToPointData);
  Put<std::uint32_t>(b + 100, h.NumberOfVLRs);
  b[104] = h.PointFormat;
  Put<std::uint16_t>(b + 105, h.RecordLength);
  Put<std::uint32_t>(b + 107, h.LegacyPointCount);
  for (int r = 0; r < 5; ++r)
  {
    Put<std::uint32_t>(b + 111 + 4 * r, h.LegacyPointsByReturn[r]);
  }
  for (int a = 0; a < 3; ++a)
  {
    Put<double>(b + 131 + 8 * a, h.Scale[a]);
    Put<double>(b + 155 + 8 * a, h.Offset[a]);
    Put<double>(b + 179 + 16 * a, h.Max[a]);
    Put<double>(b + 187 + 16 * a, h.Min[a]);
  }
  if (h.VersionMinor >= 3)
  {
    Put<std::uint64_t>(b + 227, h.WaveformDataStart);
  }
  if (h.VersionMinor >= 4)
  {
    Put<std::uint64_t>(b + 235, h.FirstEVLR);
    Put<std::uint32_t>(b + 243, h.NumberOfEVLRs);
    Put<std::uint64_t>(b + 247, h.PointCount);
    for (int r = 0; r < 15; ++r)
    {
      Put<std::uint64_t>(b + 255 + 8 * r, h.PointsByReturn[r]);
    }
  }
}

bool CheckExtraColumns(const LASPoints& p,
  std::vector<LASExtraBytesDescriptor>& out,
  std::string& error)
{
  std::set<std::string> names;
  for (const LASExtraColumn& c : p.Extra)
  {
    if (c.Name().empty() || c.Name().size() > 32 || !names.insert(c.Name()).second)
    {
      error = "LAS extra-bytes dimension name \"" + c.Name() +
        "\" is empty, longer than 32 characters or used twice";
      return false;
    }
    if (c.Components < 1 || c.Components > 3 || LASValueSize(c.Type) == 0 ||
      c.Values.size() != p.Count * c.Components * LASValueSize(c.Type))
    {
      error = "LAS extra-bytes dimension \"" + c.Name() + "\" has a bad type or size";
      return false;
    }
    LASExtraBytesDescriptor d = c.Descriptor;
    if (d.DataType == 0 || d.Components() != c.Components)
    {
      // Stored as the values' own type, no scale or offset.
      d = LASExtraBytesDescriptor();
      d.Name = c.Name();
      d.Description = c.Descriptor.Description;
      d.DataType = static_cast<std::uint8_t>(int(c.Type) + 10 * (c.Components - 1));
    }
    out.push_back(d);
  }
  return true;
}
}

//------------------------------------------------------------------------------
double LASChooseScale(double extent)
{
  extent = std::isfinite(extent) ? std::max(extent, 0.0) : 0.0;
  const double resolution = extent > 0 ? std::min(1e-4, 1e-7 * extent) : 1e-4;
  double scale = std::pow(10.0, std::floor(std::log10(resolution) + 1e-9));
  const double fit = extent / 2e9;
  if (fit > scale)
  {
    scale = std::pow(10.0, std::ceil(std::log10(fit) - 1e-9));
  }
  return std::max(scale, 1e-9);
}

double LASChooseOffset(double minimum, double maximum, double scale)
{
  const double centre = 0.5 * (minimum + maximum);
  const double unit = std::max(1.0, scale);
  return std::round(centre / unit) * unit;
}

//------------------------------------------------------------------------------
// The integer coordinates, and the header bounds as a reader reads them back (from the
// integers, not the input doubles).
bool LASWriter::RoundCoordinates(const LASPoints& p, std::string& error)
{
  LASHeader& h = this->Head;
  this->Integer.assign(3 * p.Count, 0);
  std::fill(h.Min, h.Min + 3, std::numeric_limits<double>::infinity());
  std::fill(h.Max, h.Max + 3, -std::numeric_limits<double>::infinity());
  for (int a = 0; a < 3; ++a)
  {
    const double shift = p.Origin[a] - h.Offset[a];
    std::int32_t imin = std::numeric_limits<std::int32_t>::max(),
                 imax = std::numeric_limits<std::int32_t>::min();
    for (std::size_t i = 0; i < p.Count; ++i)
    {
      const double q = std::round((p.XYZ[3 * i + a] + shift) / h.Scale[a]);
      if (!(q >= -2147483648.0 && q <= 2147483647.0))
      {
        error = std::string("LAS coordinates do not fit 32-bit integers on ") + "XYZ"[a] +
          " with scale " + std::to_string(h.Scale[a]) + " and offset " +
          std::to_string(h.Offset[a]);
        return false;
      }
      const auto v = static_cast<std::int32_t>(q);
      this->Integer[3 * i + a] = v;
      imin = std::min(imin, v);
      imax = std::max(imax, v);
    }
    h.Min[a] = imin * h.Scale[a] + h.Offset[a];
    h.Max[a] = imax * h.Scale[a] + h.Offset[a];
  }
  return true;
}

//------------------------------------------------------------------------------
bool LASWriter::Prepare(const LASPoints& p, const LASWriteOptions& o, std::string& error)
{
  this->Points = nullptr;
  const int format = o.PointFormat;
  if (o.VersionMinor < 2 || o.VersionMinor > 4 || !LASFormatInfo(format, this->Info) ||
    LASMinimumMinorVersion(format) > o.VersionMinor)
  {
    error = "LAS 1." + std::to_string(o.VersionMinor) + " cannot hold point format " +
      std::to_string(format) + " (1.2-1.4 with formats 0-3, 1.3 adds 4-5, 1.4 adds 6-10)";
    return false;
  }
  if (p.Count == 0 || p.XYZ.size() != 3 * p.Count)
  {
    error = "no points to write";
    return false;
  }
  if (p.Count > std::numeric_limits<std::uint32_t>::max() && o.VersionMinor < 4)
  {
    error = "more than 2^32 - 1 points need LAS 1.4";
    return false;
  }
  std::size_t bad = 0;
  double lo[3], hi[3];
  std::fill(lo, lo + 3, std::numeric_limits<double>::infinity());
  std::fill(hi, hi + 3, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < p.Count; ++i)
  {
    const double* x = &p.XYZ[3 * i];
    if (!(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])))
    {
      ++bad;
      continue;
    }
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], x[a] + p.Origin[a]);
      hi[a] = std::max(hi[a], x[a] + p.Origin[a]);
    }
  }
  if (bad > 0)
  {
    error = "refusing to write " + std::to_string(bad) + " NaN/Inf point coordinates";
    return false;
  }
  this->ExtraDescriptors.clear();
  if (!CheckExtraColumns(p, this->ExtraDescriptors, error))
  {
    return false;
  }
  LASHeader& h = this->Head;
  h = LASHeader();
  h.VersionMinor = static_cast<std::uint8_t>(o.VersionMinor);
  h.PointFormat = static_cast<std::uint8_t>(format);
  for (int a = 0; a < 3; ++a)
  {
    h.Scale[a] =
      o.Scale[a] > 0 && std::isfinite(o.Scale[a]) ? o.Scale[a] : LASChooseScale(hi[a] - lo[a]);
    h.Offset[a] = o.HasOffset && std::isfinite(o.Offset[a])
      ? o.Offset[a]
      : LASChooseOffset(lo[a], hi[a], h.Scale[a]);
  }
  if (!this->RoundCoordinates(p, error))
  {
    return false;
  }
  const int maxReturns = this->Info.Extended ? 15 : 5;
  for (std::size_t i = 0; i < p.Count; ++i)
  {
    const int r = At(p.ReturnNumber, i) & (this->Info.Extended ? 0x0f : 0x07);
    if (r >= 1 && r <= maxReturns)
    {
      ++h.PointsByReturn[r - 1];
    }
  }
  h.PointCount = p.Count;
  const bool legacy = format < 6 && p.Count <= std::numeric_limits<std::uint32_t>::max();
  h.LegacyPointCount = legacy ? static_cast<std::uint32_t>(p.Count) : 0;
  for (int r = 0; r < 5; ++r)
  {
    h.LegacyPointsByReturn[r] = legacy ? static_cast<std::uint32_t>(h.PointsByReturn[r]) : 0;
  }
  h.FileSourceId = o.FileSourceId;
  h.GlobalEncoding = o.GlobalEncoding & 0x0007;
  if (this->Info.WaveOffset >= 0 && !(h.GlobalEncoding & 0x0006))
  {
    h.GlobalEncoding |= 0x0004; // waveform packets in an external file (none written here)
  }
  const bool hasWKT = std::any_of(o.Records.begin(), o.Records.end(),
    [](const LASVariableRecord& r) { return r.UserId == "LASF_Projection" && r.RecordId == 2112; });
  if (format >= 6 || hasWKT)
  {
    h.GlobalEncoding |= 0x0010; // WKT, required for formats 6-10
  }
  h.SystemIdentifier = o.SystemIdentifier;
  h.GeneratingSoftware = o.GeneratingSoftware;
  h.CreationDay = o.CreationDay;
  h.CreationYear = o.CreationYear;
  h.HeaderSize =
    static_cast<std::uint16_t>(o.VersionMinor >= 4 ? 375 : (o.VersionMinor == 3 ? 235 : 227));
  if (!this->LayOut(o, error))
  {
    return false;
  }
  this->Points = &p;
  return true;
}

//------------------------------------------------------------------------------
// The record length (the extra bytes' offsets), the VLRs, the offset to point data.
bool LASWriter::LayOut(const LASWriteOptions& o, std::string& error)
{
  LASHeader& h = this->Head;
  this->ExtraOffsets.clear();
  int length = this->Info.Length;
  for (const LASExtraBytesDescriptor& d : this->ExtraDescriptors)
  {
    this->ExtraOffsets.push_back(length);
    length += d.Size();
  }
  if (length > 65535 || this->ExtraDescriptors.size() * 192 > 65535)
  {
    error = "LAS point records with these extra bytes would exceed 65535 bytes";
    return false;
  }
  h.RecordLength = static_cast<std::uint16_t>(length);
  std::uint64_t offset =
    h.HeaderSize + (this->ExtraDescriptors.empty() ? 0 : 54 + 192 * this->ExtraDescriptors.size());
  for (const LASVariableRecord& r : o.Records)
  {
    if (r.Data.size() > 65535)
    {
      error = "a LAS VLR (" + r.UserId + " " + std::to_string(r.RecordId) + ") of " +
        std::to_string(r.Data.size()) + " bytes exceeds the 65535 a VLR can hold";
      return false;
    }
    offset += 54 + r.Data.size();
  }
  if (offset > std::numeric_limits<std::uint32_t>::max())
  {
    error = "the LAS VLRs do not fit before the point records";
    return false;
  }
  this->Records = o.Records;
  h.NumberOfVLRs = static_cast<std::uint32_t>(
    (this->ExtraDescriptors.empty() ? 0 : 1) + this->Records.size());
  h.OffsetToPointData = static_cast<std::uint32_t>(offset);
  return true;
}

//------------------------------------------------------------------------------
void LASWriter::EncodeRecord(std::size_t i, unsigned char* r) const
{
  const LASPoints& p = *this->Points;
  std::memset(r, 0, this->Head.RecordLength);
  for (int a = 0; a < 3; ++a)
  {
    Put<std::int32_t>(r + 4 * a, this->Integer[3 * i + a]);
  }
  Put<std::uint16_t>(r + 12, At(p.Intensity, i));
  const unsigned scanDir = At(p.ScanDirectionFlag, i) & 1u, edge = At(p.EdgeOfFlightLine, i) & 1u;
  const float angle = At(p.ScanAngle, i);
  if (this->Info.Extended)
  {
    r[14] =
      static_cast<std::uint8_t>((At(p.ReturnNumber, i) & 0x0f) | (At(p.NumberOfReturns, i) << 4));
    r[15] = static_cast<std::uint8_t>((At(p.ClassificationFlags, i) & 0x0f) |
      ((At(p.ScannerChannel, i) & 0x03) << 4) | (scanDir << 6) | (edge << 7));
    r[16] = At(p.Classification, i);
    r[17] = At(p.UserData, i);
    las_bytes::PutRounded<std::int16_t>(r + 18, std::isfinite(angle) ? angle / 0.006 : 0.0);
    Put<std::uint16_t>(r + 20, At(p.PointSourceId, i));
  }
  else
  {
    r[14] = static_cast<std::uint8_t>((At(p.ReturnNumber, i) & 0x07) |
      ((At(p.NumberOfReturns, i) & 0x07) << 3) | (scanDir << 6) | (edge << 7));
    r[15] = static_cast<std::uint8_t>(
      (At(p.Classification, i) & 0x1f) | ((At(p.ClassificationFlags, i) & 0x07) << 5));
    las_bytes::PutRounded<std::int8_t>(r + 16, angle);
    r[17] = At(p.UserData, i);
    Put<std::uint16_t>(r + 18, At(p.PointSourceId, i));
  }
  if (this->Info.GpsOffset >= 0)
  {
    Put<double>(r + this->Info.GpsOffset, At(p.GpsTime, i));
  }
  for (int c = 0; c < 3 && this->Info.RgbOffset >= 0; ++c)
  {
    Put<std::uint16_t>(r + this->Info.RgbOffset + 2 * c, At(p.Colors, 3 * i + c));
  }
  if (this->Info.NirOffset >= 0)
  {
    Put<std::uint16_t>(r + this->Info.NirOffset, At(p.NIR, i));
  }
  if (this->Info.WaveOffset >= 0)
  {
    unsigned char* w = r + this->Info.WaveOffset;
    w[0] = At(p.WavePacketIndex, i);
    Put<std::uint64_t>(w + 1, At(p.WaveformOffset, i));
    Put<std::uint32_t>(w + 9, At(p.WaveformSize, i));
    Put<float>(w + 13, At(p.WaveformLocation, i));
    for (int c = 0; c < 3; ++c)
    {
      Put<float>(w + 17 + 4 * c, At(p.WaveformXYZ, 3 * i + c));
    }
  }
  for (std::size_t e = 0; e < p.Extra.size(); ++e)
  {
    const LASExtraColumn& c = p.Extra[e];
    const LASExtraBytesDescriptor& d = this->ExtraDescriptors[e];
    unsigned char* dst = r + this->ExtraOffsets[e];
    const int esize = LASValueSize(d.ElementType());
    for (int k = 0; k < c.Components; ++k)
    {
      const std::size_t flat = i * c.Components + k;
      if (d.HasScaleOrOffset())
      {
        double v = c.Get(flat);
        v =
          (v - ((d.Options & 0x10) ? d.Offset[k] : 0.0)) / ((d.Options & 0x08) ? d.Scale[k] : 1.0);
        WriteValue(d.ElementType(), dst + k * esize, v);
      }
      else if (d.ElementType() == c.Type)
      {
        las_bytes::CopyLittleEndian(dst + k * esize, c.Values.data() + flat * esize, esize, 1);
      }
      else
      {
        WriteValue(d.ElementType(), dst + k * esize, c.Get(flat));
      }
    }
  }
}

bool LASWriter::Write(std::ostream& out, const std::function<void(double)>& progress,
  const std::function<bool()>& abortRequested) const
{
  if (!this->Points)
  {
    return false;
  }
  std::vector<unsigned char> head(this->Head.OffsetToPointData, 0);
  EncodeHeader(this->Head, head.data());
  if (!this->ExtraDescriptors.empty())
  {
    unsigned char* v = head.data() + this->Head.HeaderSize;
    PutString(v + 2, "LASF_Spec", 16);
    Put<std::uint16_t>(v + 18, 4);
    Put<std::uint16_t>(v + 20, static_cast<std::uint16_t>(192 * this->ExtraDescriptors.size()));
    PutString(v + 22, "Extra Bytes", 32);
    const std::vector<unsigned char> payload = EncodeExtraBytes(this->ExtraDescriptors);
    std::memcpy(v + 54, payload.data(), payload.size());
  }
  unsigned char* v = head.data() + this->Head.HeaderSize +
    (this->ExtraDescriptors.empty() ? 0 : 54 + 192 * this->ExtraDescriptors.size());
  for (const LASVariableRecord& r : this->Records)
  {
    PutString(v + 2, r.UserId, 16);
    Put<std::uint16_t>(v + 18, r.RecordId);
    Put<std::uint16_t>(v + 20, static_cast<std::uint16_t>(r.Data.size()));
    PutString(v + 22, r.Description, 32);
    if (!r.Data.empty())
    {
      std::memcpy(v + 54, r.Data.data(), r.Data.size());
    }
    v += 54 + r.Data.size();
  }
  out.write(reinterpret_cast<const char*>(head.data()), static_cast<std::streamsize>(head.size()));
  const std::size_t count = this->Points->Count;
  const std::size_t len = this->Head.RecordLength;
  const std::size_t perBlock = std::max<std::size_t>(1, (std::size_t(4) << 20) / len);
  std::vector<unsigned char> block(std::min(perBlock, count) * len);
  for (std::size_t first = 0; first < count && out; first += perBlock)
  {
    const std::size_t n = std::min(perBlock, count - first);
    for (std::size_t k = 0; k < n; ++k)
    {
      this->EncodeRecord(first + k, block.data() + k * len);
    }
    out.write(reinterpret_cast<const char*>(block.data()), static_cast<std::streamsize>(n * len));
    if (progress)
    {
      progress(double(first + n) / double(count));
    }
    if (abortRequested && abortRequested())
    {
      return false;
    }
  }
  out.flush();
  return static_cast<bool>(out);
}

}
