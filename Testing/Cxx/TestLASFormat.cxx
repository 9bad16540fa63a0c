// SPDX-License-Identifier: BSD-3-Clause
// The VTK-free LAS reader and writer (Filters/Core/LASFormat.h): round trips of every
// point format and version, header bytes at the specification's offsets, bad input.
#include "LASFormat.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>

namespace
{
using Bytes = std::vector<unsigned char>;

template <typename T>
T Field(const Bytes& b, std::size_t offset)
{
  T v;
  std::memcpy(&v, b.data() + offset, sizeof(T));
  return v;
}

template <typename T>
void SetField(Bytes& b, std::size_t offset, T v)
{
  std::memcpy(b.data() + offset, &v, sizeof(T));
}

// Random records with every field of the format set (within what the format can hold).
solt::LASPoints RandomPoints(int format, std::size_t n, unsigned seed, bool extra)
{
  std::mt19937_64 rng(seed);
  auto uni = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  solt::LASPoints p;
  p.Resize(n, format);
  p.Origin[0] = 640000.0;
  p.Origin[1] = 5100000.0;
  p.Origin[2] = 100.0;
  const bool ext = format >= 6;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      p.XYZ[3 * i + a] = uni(-500000, 500000) * 1e-3 + 0.0001 * uni(-4, 4);
    }
    p.Intensity[i] = static_cast<std::uint16_t>(uni(0, 65535));
    p.ReturnNumber[i] = static_cast<std::uint8_t>(uni(0, ext ? 15 : 7));
    p.NumberOfReturns[i] = static_cast<std::uint8_t>(uni(0, ext ? 15 : 7));
    p.ScanDirectionFlag[i] = static_cast<std::uint8_t>(uni(0, 1));
    p.EdgeOfFlightLine[i] = static_cast<std::uint8_t>(uni(0, 1));
    p.Classification[i] = static_cast<std::uint8_t>(uni(0, ext ? 255 : 31));
    p.ClassificationFlags[i] = static_cast<std::uint8_t>(uni(0, ext ? 15 : 7));
    if (ext)
    {
      p.ScannerChannel[i] = static_cast<std::uint8_t>(uni(0, 3));
      p.ScanAngle[i] = static_cast<float>(uni(-30000, 30000) * 0.006);
    }
    else
    {
      p.ScanAngle[i] = static_cast<float>(uni(-90, 90));
    }
    p.UserData[i] = static_cast<std::uint8_t>(uni(0, 255));
    p.PointSourceId[i] = static_cast<std::uint16_t>(uni(0, 65535));
    if (!p.GpsTime.empty())
    {
      p.GpsTime[i] = std::uniform_real_distribution<double>(0, 1e9)(rng);
    }
    for (std::size_t c = 0; c < 3 && !p.Colors.empty(); ++c)
    {
      p.Colors[3 * i + c] = static_cast<std::uint16_t>(uni(0, 65535));
    }
    if (!p.NIR.empty())
    {
      p.NIR[i] = static_cast<std::uint16_t>(uni(0, 65535));
    }
    if (!p.WavePacketIndex.empty())
    {
      p.WavePacketIndex[i] = static_cast<std::uint8_t>(uni(0, 255));
      p.WaveformOffset[i] = rng();
      p.WaveformSize[i] = static_cast<std::uint32_t>(rng());
      p.WaveformLocation[i] = static_cast<float>(uni(0, 100000)) * 0.25f;
      for (int c = 0; c < 3; ++c)
      {
        p.WaveformXYZ[3 * i + c] = static_cast<float>(uni(-1000, 1000)) * 1e-3f;
      }
    }
  }
  if (extra)
  {
    for (int t = 1; t <= 10; ++t)
    {
      solt::LASExtraColumn c;
      c.Descriptor.Name = "extra" + std::to_string(t);
      c.Type = static_cast<solt::LASValueType>(t);
      c.Values.assign(n * solt::LASValueSize(c.Type), 0);
      for (std::size_t i = 0; i < n; ++i)
      {
        c.Set(i, t >= 9 ? uni(-1000, 1000) * 0.5 : uni(0, 100) + (t % 2 == 0 ? -50 : 0));
      }
      p.Extra.push_back(c);
    }
    solt::LASExtraColumn scaled; // int32 stored, 0.01 scale: values read back as doubles
    scaled.Descriptor.Name = "scaled";
    scaled.Descriptor.DataType = 6;
    scaled.Descriptor.Options = 0x18;
    scaled.Descriptor.Scale[0] = 0.01;
    scaled.Descriptor.Offset[0] = 5.0;
    scaled.Type = solt::LASValueType::Double;
    scaled.Values.assign(n * 8, 0);
    solt::LASExtraColumn triple; // a 3-element uint16 array (deprecated type 23)
    triple.Descriptor.Name = "triple";
    triple.Type = solt::LASValueType::UInt16;
    triple.Components = 3;
    triple.Values.assign(n * 6, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
      scaled.Set(i, uni(-100000, 100000) * 0.01 + 5.0);
      for (int k = 0; k < 3; ++k)
      {
        triple.Set(3 * i + k, uni(0, 65535));
      }
    }
    p.Extra.push_back(scaled);
    p.Extra.push_back(triple);
  }
  return p;
}

Bytes Write(const solt::LASPoints& p, const solt::LASWriteOptions& o)
{
  solt::LASWriter writer;
  std::string error;
  EXPECT_TRUE(writer.Prepare(p, o, error)) << error;
  std::ostringstream out;
  EXPECT_TRUE(writer.Write(out));
  const std::string s = out.str();
  return Bytes(s.begin(), s.end());
}

bool Read(const Bytes& b,
  solt::LASFile& file,
  std::string& error,
  std::vector<std::string>* warnings = nullptr)
{
  solt::LASReadOptions options;
  options.Warn = [warnings](const std::string& w)
  {
    if (warnings)
    {
      warnings->push_back(w);
    }
  };
  return solt::ReadLAS(b.data(), b.size(), options, file, error);
}

void ExpectSameDimensions(const solt::LASPoints& a, const solt::LASPoints& b, int format)
{
  ASSERT_EQ(a.Count, b.Count);
  EXPECT_EQ(a.Intensity, b.Intensity);
  const int returnMask = format >= 6 ? 0x0f : 0x07;
  for (std::size_t i = 0; i < a.Count; ++i)
  {
    ASSERT_EQ(a.ReturnNumber[i] & returnMask, b.ReturnNumber[i]) << i;
  }
  EXPECT_EQ(a.NumberOfReturns, b.NumberOfReturns);
  EXPECT_EQ(a.ScanDirectionFlag, b.ScanDirectionFlag);
  EXPECT_EQ(a.EdgeOfFlightLine, b.EdgeOfFlightLine);
  EXPECT_EQ(a.Classification, b.Classification);
  EXPECT_EQ(a.ClassificationFlags, b.ClassificationFlags);
  EXPECT_EQ(a.ScannerChannel, b.ScannerChannel);
  EXPECT_EQ(a.ScanAngle, b.ScanAngle);
  EXPECT_EQ(a.UserData, b.UserData);
  EXPECT_EQ(a.PointSourceId, b.PointSourceId);
  EXPECT_EQ(a.GpsTime, b.GpsTime);
  EXPECT_EQ(a.Colors, b.Colors);
  EXPECT_EQ(a.NIR, b.NIR);
  EXPECT_EQ(a.WavePacketIndex, b.WavePacketIndex);
  EXPECT_EQ(a.WaveformOffset, b.WaveformOffset);
  EXPECT_EQ(a.WaveformSize, b.WaveformSize);
  EXPECT_EQ(a.WaveformLocation, b.WaveformLocation);
  EXPECT_EQ(a.WaveformXYZ, b.WaveformXYZ);
  ASSERT_EQ(a.Extra.size(), b.Extra.size());
  for (std::size_t e = 0; e < a.Extra.size(); ++e)
  {
    EXPECT_EQ(a.Extra[e].Name(), b.Extra[e].Name());
    EXPECT_EQ(a.Extra[e].Type, b.Extra[e].Type) << a.Extra[e].Name();
    EXPECT_EQ(a.Extra[e].Components, b.Extra[e].Components);
    EXPECT_EQ(a.Extra[e].Values, b.Extra[e].Values) << a.Extra[e].Name();
  }
}

struct FormatVersion
{
  int Format, Minor;
};

class LASRoundTrip : public ::testing::TestWithParam<FormatVersion>
{
};

TEST_P(LASRoundTrip, EveryFieldSurvivesAndRewritingGivesTheSameBytes)
{
  const FormatVersion fv = GetParam();
  const solt::LASPoints p = RandomPoints(fv.Format, 3000, 17u + fv.Format, true);
  solt::LASWriteOptions o;
  o.VersionMinor = fv.Minor;
  o.PointFormat = fv.Format;
  o.Scale[0] = o.Scale[1] = o.Scale[2] = 0.001;
  const Bytes first = Write(p, o);
  solt::LASFile file;
  std::string error;
  ASSERT_TRUE(Read(first, file, error)) << error;
  EXPECT_EQ(file.Header.VersionMinor, fv.Minor);
  EXPECT_EQ(file.Header.PointFormat, fv.Format);
  ExpectSameDimensions(p, file.Points, fv.Format);
  double worst = 0;
  for (std::size_t i = 0; i < 3 * p.Count; ++i)
  {
    const double written = p.XYZ[i] + p.Origin[i % 3];
    const double read = file.Points.XYZ[i] + file.Points.Origin[i % 3];
    worst = std::max(worst, std::abs(written - read));
  }
  EXPECT_LE(worst, 0.5 * 0.001 * (1 + 1e-9));
  EXPECT_GT(worst, 0.0); // the 0.1 mm jitter is rounded away: the check can fail

  solt::LASWriteOptions again = o;
  again.HasOffset = true;
  for (int a = 0; a < 3; ++a)
  {
    again.Scale[a] = file.Header.Scale[a];
    again.Offset[a] = file.Header.Offset[a];
  }
  again.GlobalEncoding = file.Header.GlobalEncoding;
  EXPECT_EQ(first, Write(file.Points, again));
}

std::vector<FormatVersion> AllFormatVersions()
{
  std::vector<FormatVersion> all;
  for (int f = 0; f <= 10; ++f)
  {
    for (int minor = solt::LASMinimumMinorVersion(f) < 2 ? 2 : solt::LASMinimumMinorVersion(f);
         minor <= 4;
         ++minor)
    {
      all.push_back({ f, minor });
    }
  }
  return all;
}

INSTANTIATE_TEST_SUITE_P(AllFormats,
  LASRoundTrip,
  ::testing::ValuesIn(AllFormatVersions()),
  [](const ::testing::TestParamInfo<FormatVersion>& info) {
    return "Format" + std::to_string(info.param.Format) + "_1" + std::to_string(info.param.Minor);
  });

//------------------------------------------------------------------------------
TEST(LASFormat, HeaderBytesFollowTheSpecification)
{
  for (int format : { 1, 6, 7, 8 })
  {
    const solt::LASPoints p = RandomPoints(format, 1234, 5u, format == 7);
    solt::LASWriteOptions o;
    o.PointFormat = format;
    const Bytes b = Write(p, o);
    ASSERT_GE(b.size(), 375u);
    EXPECT_EQ(0, std::memcmp(b.data(), "LASF", 4));
    EXPECT_EQ(b[24], 1);
    EXPECT_EQ(b[25], 4);
    EXPECT_EQ(Field<std::uint16_t>(b, 94), 375);
    const std::uint32_t offset = Field<std::uint32_t>(b, 96);
    const std::uint32_t vlrs = Field<std::uint32_t>(b, 100);
    EXPECT_EQ(b[104], format);
    const std::uint16_t length = Field<std::uint16_t>(b, 105);
    solt::LASPointFormatInfo info;
    solt::LASFormatInfo(format, info);
    const std::size_t extraBytes = format == 7 ? 3 * 8 + 3 * 4 + 2 * 2 + 2 * 1 + 4 + 6 : 0;
    EXPECT_EQ(length, info.Length + extraBytes);
    EXPECT_EQ(vlrs, format == 7 ? 1u : 0u);
    EXPECT_EQ(offset, 375u + (format == 7 ? 54u + 192u * 12u : 0u));
    EXPECT_EQ(Field<std::uint64_t>(b, 247), 1234u);
    EXPECT_EQ(b.size(), offset + 1234u * length);
    EXPECT_EQ(Field<std::uint32_t>(b, 107), format >= 6 ? 0u : 1234u);
    std::uint64_t byReturn = 0, returned = 0;
    for (int r = 0; r < 15; ++r)
    {
      byReturn += Field<std::uint64_t>(b, 255 + 8 * r);
    }
    for (std::size_t i = 0; i < p.Count; ++i)
    {
      // return 0 (and 6-7 in formats 0-5) is outside the counts
      returned += p.ReturnNumber[i] >= 1 && p.ReturnNumber[i] <= (format >= 6 ? 15 : 5) ? 1 : 0;
    }
    EXPECT_EQ(byReturn, returned);
    EXPECT_EQ(Field<std::uint16_t>(b, 6) & 0x10, format >= 6 ? 0x10 : 0);
    solt::LASFile file;
    std::string error;
    ASSERT_TRUE(Read(b, file, error)) << error;
    for (int a = 0; a < 3; ++a)
    {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (std::size_t i = 0; i < p.Count; ++i)
      {
        const double x = file.Points.XYZ[3 * i + a] + file.Points.Origin[a];
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
      EXPECT_DOUBLE_EQ(Field<double>(b, 187 + 16 * a), lo);
      EXPECT_DOUBLE_EQ(Field<double>(b, 179 + 16 * a), hi);
    }
  }
}

TEST(LASFormat, ChosenScaleKeepsResolutionAndFitsInt32)
{
  EXPECT_DOUBLE_EQ(solt::LASChooseScale(1000.0), 1e-4); // 0.1 mm
  EXPECT_DOUBLE_EQ(solt::LASChooseScale(1.0), 1e-7);    // 1e-7 of the extent
  EXPECT_DOUBLE_EQ(solt::LASChooseScale(0.0), 1e-4);
  EXPECT_DOUBLE_EQ(solt::LASChooseScale(1e7), 1e-2); // coarser: must fit int32
  for (double e : { 3e-3, 0.7, 42.0, 9e4, 5e5, 3e6, 1e9 })
  {
    const double s = solt::LASChooseScale(e);
    EXPECT_LE(e / s, 2e9) << e;
    if (s > std::min(1e-4, 1e-7 * e) && s > 1e-9) // 1e-9: the finest scale
    {
      EXPECT_GT(e / (s / 10), 2e9) << e; // coarser than the resolution only to fit
    }
  }
  // Automatic scale and offset: UTM-sized coordinates come back within half the scale.
  solt::LASPoints p = RandomPoints(6, 500, 3u, false);
  solt::LASWriteOptions o;
  const Bytes b = Write(p, o);
  solt::LASFile file;
  std::string error;
  ASSERT_TRUE(Read(b, file, error)) << error;
  for (std::size_t i = 0; i < 3 * p.Count; ++i)
  {
    const double scale = file.Header.Scale[i % 3];
    ASSERT_LE(scale, 1e-4);
    ASSERT_NEAR(p.XYZ[i] + p.Origin[i % 3],
      file.Points.XYZ[i] + file.Points.Origin[i % 3],
      0.5 * scale * (1 + 1e-6));
  }
}

//------------------------------------------------------------------------------
Bytes ValidFile(int format = 6)
{
  solt::LASWriteOptions o;
  o.PointFormat = format;
  return Write(RandomPoints(format, 50, 9u, false), o);
}

void ExpectRefused(const Bytes& b, const std::string& fragment)
{
  solt::LASFile file;
  std::string error;
  EXPECT_FALSE(Read(b, file, error));
  EXPECT_NE(error.find(fragment), std::string::npos) << error;
  EXPECT_EQ(file.Points.Count, 0u);
  EXPECT_TRUE(file.Points.XYZ.empty());
}

TEST(LASFormat, BadInputIsRefusedWithOneClearError)
{
  const Bytes good = ValidFile();
  ExpectRefused(Bytes(good.begin(), good.begin() + 100), "too short");
  ExpectRefused(Bytes(good.begin(), good.end() - 1), "but the file has");
  Bytes b = good;
  b[0] = 'X';
  ExpectRefused(b, "LASF");
  b = good;
  b[104] = 11;
  ExpectRefused(b, "unsupported LAS point format 11");
  b = good;
  b[25] = 5;
  ExpectRefused(b, "unsupported LAS version 1.5");
  b = good;
  b[104] = 6 | 0x80;
  ExpectRefused(b, "LAZ (compressed LAS) is not supported");
  b = good;
  SetField<std::uint16_t>(b, 105, 29);
  ExpectRefused(b, "shorter than point format 6 needs");
  b = good;
  SetField<double>(b, 139, 0.0);
  ExpectRefused(b, "scale");
  b = good;
  SetField<double>(b, 147, std::numeric_limits<double>::quiet_NaN());
  ExpectRefused(b, "scale");
  b = good;
  SetField<double>(b, 163, std::numeric_limits<double>::infinity()); // the Y offset
  ExpectRefused(b, "or offset on Y");
  b = good;
  SetField<std::uint64_t>(b, 247, (std::uint64_t(1) << 31) + 1);
  ExpectRefused(b, "more than the");
  b = good;
  SetField<std::uint64_t>(b, 247, std::numeric_limits<std::uint64_t>::max());
  ExpectRefused(b, "more than the");
  b = good;
  SetField<std::uint16_t>(b, 94, 300);
  ExpectRefused(b, "header size");
  // A laszip VLR (user id "laszip encoded") on an otherwise valid header.
  b = good;
  Bytes vlr(54 + 4, 0);
  std::memcpy(vlr.data() + 2, "laszip encoded", 14);
  SetField<std::uint16_t>(vlr, 18, 22204);
  SetField<std::uint16_t>(vlr, 20, 4);
  b.insert(b.begin() + 375, vlr.begin(), vlr.end());
  SetField<std::uint32_t>(b, 96, 375 + 58);
  SetField<std::uint32_t>(b, 100, 1);
  ExpectRefused(b, "LAZ (compressed LAS) is not supported");
  // .laz by extension (never opened).
  solt::LASFile file;
  std::string error;
  EXPECT_FALSE(solt::ReadLASFile("/nonexistent/f.LAZ", {}, file, error));
  EXPECT_NE(error.find("laszip -i f.laz -o f.las"), std::string::npos) << error;
}

TEST(LASFormat, LargerHeadersAreRead)
{
  // A 1.4 header of 400 bytes (25 bytes past the specification's fields, before the
  // points): the points are found through the offset to point data.
  const Bytes good = ValidFile();
  Bytes b(good.begin(), good.begin() + 375);
  b.insert(b.end(), 25, 0);
  b.insert(b.end(), good.begin() + 375, good.end());
  SetField<std::uint16_t>(b, 94, 400);
  SetField<std::uint32_t>(b, 96, Field<std::uint32_t>(good, 96) + 25);
  solt::LASFile file, reference;
  std::string error;
  ASSERT_TRUE(Read(b, file, error)) << error;
  ASSERT_TRUE(Read(good, reference, error)) << error;
  EXPECT_EQ(file.Points.XYZ, reference.Points.XYZ);
  EXPECT_EQ(file.Points.GpsTime, reference.Points.GpsTime);
}

TEST(LASFormat, ExtraBytesDescriptorsInAnEVLRAreRead)
{
  // The Extra Bytes VLR moved after the points as an EVLR (LAS 1.4), behind an empty EVLR.
  solt::LASPoints p = RandomPoints(6, 30, 6u, false);
  solt::LASExtraColumn value;
  value.Descriptor.Name = "value";
  value.Type = solt::LASValueType::Int16;
  value.Values.assign(30 * 2, 0);
  for (std::size_t i = 0; i < 30; ++i)
  {
    value.Set(i, -100.0 * double(i));
  }
  p.Extra = { value };
  const Bytes vlrFile = Write(p, solt::LASWriteOptions());
  const std::size_t vlrStart = 375, vlrSize = 54 + 192;
  const std::uint16_t length = Field<std::uint16_t>(vlrFile, 105);
  Bytes b(vlrFile.begin(), vlrFile.begin() + vlrStart);
  b.insert(b.end(), vlrFile.begin() + vlrStart + vlrSize, vlrFile.end()); // the points
  SetField<std::uint32_t>(b, 96, 375);
  SetField<std::uint32_t>(b, 100, 0);
  SetField<std::uint64_t>(b, 235, 375 + 30u * length);
  SetField<std::uint32_t>(b, 243, 2);
  Bytes empty(60, 0);
  std::memcpy(empty.data() + 2, "SOLT", 4);
  b.insert(b.end(), empty.begin(), empty.end());
  Bytes evlr(60, 0);
  std::memcpy(evlr.data() + 2, "LASF_Spec", 9);
  SetField<std::uint16_t>(evlr, 18, 4);
  SetField<std::uint64_t>(evlr, 20, 192);
  evlr.insert(evlr.end(), vlrFile.begin() + vlrStart + 54, vlrFile.begin() + vlrStart + vlrSize);
  b.insert(b.end(), evlr.begin(), evlr.end());
  solt::LASFile file;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(Read(b, file, error, &warnings)) << error;
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(file.Records.size(), 2u);
  EXPECT_TRUE(file.Records[1].Extended);
  ASSERT_EQ(file.Points.Extra.size(), 1u);
  EXPECT_EQ(file.Points.Extra[0].Name(), "value");
  EXPECT_EQ(file.Points.Extra[0].Get(29), -2900.0);
}

TEST(LASFormat, NaNGpsTimesAreAnErrorWithTheirCount)
{
  solt::LASPoints p = RandomPoints(6, 100, 4u, false);
  p.GpsTime[3] = std::numeric_limits<double>::quiet_NaN();
  p.GpsTime[70] = std::numeric_limits<double>::infinity();
  solt::LASWriteOptions o;
  const Bytes b = Write(p, o);
  solt::LASFile file;
  std::string error;
  std::vector<std::string> warnings;
  EXPECT_FALSE(Read(b, file, error, &warnings));
  EXPECT_TRUE(warnings.empty());
  EXPECT_NE(error.find("2 NaN/Inf GPS times (the first at point 3)"), std::string::npos)
    << error;
  EXPECT_EQ(file.Points.Count, 0u);
}

TEST(LASFormat, WriterRefusesBadPoints)
{
  solt::LASWriter writer;
  std::string error;
  solt::LASWriteOptions o;
  EXPECT_FALSE(writer.Prepare(solt::LASPoints(), o, error));
  EXPECT_NE(error.find("no points"), std::string::npos);
  solt::LASPoints p = RandomPoints(6, 10, 1u, false);
  p.XYZ[4] = std::numeric_limits<double>::quiet_NaN();
  p.XYZ[20] = -std::numeric_limits<double>::infinity();
  EXPECT_FALSE(writer.Prepare(p, o, error));
  EXPECT_NE(error.find("2 NaN/Inf"), std::string::npos) << error;
  p = RandomPoints(6, 10, 1u, false);
  o.Scale[0] = o.Scale[1] = o.Scale[2] = 1e-9;
  EXPECT_FALSE(writer.Prepare(p, o, error));
  EXPECT_NE(error.find("do not fit 32-bit integers"), std::string::npos) << error;
  o = solt::LASWriteOptions();
  o.VersionMinor = 2;
  o.PointFormat = 6;
  EXPECT_FALSE(writer.Prepare(p, o, error));
  EXPECT_NE(error.find("cannot hold point format 6"), std::string::npos) << error;
}

TEST(LASFormat, ExtraBytesDescriptorsOfOtherTypesAreSkippedWithAWarning)
{
  // Format 6 with 7 undocumented extra bytes then a described uint16: the undocumented
  // dimension is skipped, the uint16 is read at its offset.
  solt::LASPoints p = RandomPoints(6, 20, 2u, false);
  solt::LASExtraColumn pad, value;
  pad.Descriptor.Name = "pad";
  pad.Type = solt::LASValueType::UInt8;
  pad.Components = 3;
  pad.Values.assign(20 * 3, 0xab);
  value.Descriptor.Name = "value";
  value.Type = solt::LASValueType::UInt16;
  value.Values.assign(20 * 2, 0);
  for (std::size_t i = 0; i < 20; ++i)
  {
    value.Set(i, 1000 + double(i));
  }
  p.Extra = { pad, value };
  Bytes b = Write(p, solt::LASWriteOptions());
  // Turn "pad" into undocumented extra bytes (data type 0, options = 3 bytes).
  const std::size_t descriptor = 375 + 54;
  b[descriptor + 2] = 0;
  b[descriptor + 3] = 3;
  solt::LASFile file;
  std::string error;
  std::vector<std::string> warnings;
  ASSERT_TRUE(Read(b, file, error, &warnings)) << error;
  ASSERT_EQ(file.Points.Extra.size(), 1u);
  EXPECT_EQ(file.Points.Extra[0].Name(), "value");
  EXPECT_EQ(file.Points.Extra[0].Get(7), 1007.0);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("pad (data type 0)"), std::string::npos) << warnings[0];
}
}
