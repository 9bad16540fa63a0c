// SPDX-License-Identifier: BSD-3-Clause
// vtkSOLTLASReader and vtkSOLTLASWriter: the shared PDAL sample files, round trips through
// the pipeline classes, UTM-sized coordinates, bad input, progress and abort.
#include "vtkSOLTLASReader.h"
#include "vtkSOLTLASWriter.h"

#include "MessageCounter.h"
#include "ProgressRecorder.h"
#include "TestData.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using Bytes = std::string;

vtkSmartPointer<vtkPolyData> ReadLAS(const std::string& path,
  int* errors = nullptr,
  int* warnings = nullptr)
{
  vtkNew<vtkSOLTLASReader> reader;
  solt_test::MessageCounter messages(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  if (errors)
  {
    *errors = messages.Errors;
  }
  if (warnings)
  {
    *warnings = messages.Warnings;
  }
  vtkSmartPointer<vtkPolyData> out = reader->GetOutput();
  return out;
}

Bytes WriteLAS(vtkPointSet* input, int* errors = nullptr, int format = -1)
{
  vtkNew<vtkSOLTLASWriter> writer;
  solt_test::MessageCounter messages(writer);
  writer->SetInputData(input);
  writer->SetPointFormat(format);
  writer->WriteToOutputStringOn();
  writer->Write();
  if (errors)
  {
    *errors = messages.Errors;
  }
  return writer->GetOutputString();
}

// The first offset where two byte strings differ (their common length when one is a
// prefix of the other, npos when they are equal): readable failure messages.
std::size_t FirstDifference(const Bytes& a, const Bytes& b)
{
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i)
  {
    if (a[i] != b[i])
    {
      return i;
    }
  }
  return a.size() == b.size() ? std::string::npos : n;
}

void SaveBytes(const std::string& path, const Bytes& b)
{
  std::ofstream(path, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
}

Bytes LoadBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A cloud with every LAS array set, in the ranges of a format 6-10 record.
vtkSmartPointer<vtkPolyData> RandomCloud(vtkIdType n, unsigned seed)
{
  std::mt19937 rng(seed);
  auto uni = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->InsertNextPoint(uni(0, 100000) * 1e-3, uni(0, 100000) * 1e-3, uni(0, 5000) * 1e-3);
  }
  cloud->SetPoints(points);
  struct Spec
  {
    const char* Name;
    int Type, Components, Lo, Hi;
  };
  const Spec specs[] = { { "Intensity", VTK_UNSIGNED_SHORT, 1, 0, 65535 },
    { "ReturnNumber", VTK_UNSIGNED_CHAR, 1, 0, 15 },
    { "NumberOfReturns", VTK_UNSIGNED_CHAR, 1, 0, 15 },
    { "Classification", VTK_UNSIGNED_CHAR, 1, 0, 255 },
    { "ClassificationFlags", VTK_UNSIGNED_CHAR, 1, 0, 15 },
    { "ScanDirectionFlag", VTK_UNSIGNED_CHAR, 1, 0, 1 },
    { "EdgeOfFlightLine", VTK_UNSIGNED_CHAR, 1, 0, 1 },
    { "UserData", VTK_UNSIGNED_CHAR, 1, 0, 255 },
    { "PointSourceId", VTK_UNSIGNED_SHORT, 1, 0, 65535 },
    { "ScannerChannel", VTK_UNSIGNED_CHAR, 1, 0, 3 },
    { "Colors", VTK_UNSIGNED_SHORT, 3, 0, 65535 },
    { "NIR", VTK_UNSIGNED_SHORT, 1, 0, 65535 },
    { "Height", VTK_FLOAT, 1, -1000, 1000 },
    { "Segment", VTK_INT, 1, -100000, 100000 } };
  for (const Spec& s : specs)
  {
    vtkSmartPointer<vtkDataArray> a =
      vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(s.Type));
    a->SetName(s.Name);
    a->SetNumberOfComponents(s.Components);
    a->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      for (int k = 0; k < s.Components; ++k)
      {
        a->SetComponent(i, k, uni(s.Lo, s.Hi) * (s.Type == VTK_FLOAT ? 0.25 : 1.0));
      }
    }
    cloud->GetPointData()->AddArray(a);
  }
  vtkNew<vtkFloatArray> angle;
  vtkNew<vtkDoubleArray> time;
  angle->SetName("ScanAngle");
  time->SetName("GpsTime");
  for (vtkIdType i = 0; i < n; ++i)
  {
    angle->InsertNextValue(static_cast<float>(uni(-30000, 30000) * 0.006));
    time->InsertNextValue(std::uniform_real_distribution<double>(0, 1e8)(rng));
  }
  cloud->GetPointData()->AddArray(angle);
  cloud->GetPointData()->AddArray(time);
  return cloud;
}

void ExpectSameArrays(vtkPolyData* a, vtkPolyData* b)
{
  vtkPointData* pa = a->GetPointData();
  for (int i = 0; i < pa->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* x = pa->GetArray(i);
    vtkDataArray* y = b->GetPointData()->GetArray(x->GetName());
    ASSERT_NE(y, nullptr) << x->GetName();
    ASSERT_EQ(x->GetNumberOfTuples(), y->GetNumberOfTuples());
    ASSERT_EQ(x->GetNumberOfComponents(), y->GetNumberOfComponents());
    EXPECT_EQ(x->GetDataType(), y->GetDataType()) << x->GetName();
    for (vtkIdType t = 0; t < x->GetNumberOfTuples(); ++t)
    {
      for (int k = 0; k < x->GetNumberOfComponents(); ++k)
      {
        ASSERT_EQ(x->GetComponent(t, k), y->GetComponent(t, k)) << x->GetName() << " " << t;
      }
    }
  }
}

//------------------------------------------------------------------------------
TEST(LASReaderWriter, SharedSampleFiles)
{
  struct Expected
  {
    const char* File;
    vtkIdType Points;
    int Format, Minor;
  };
  int found = 0;
  for (const Expected& e : { Expected{ "clouds/las/autzen-thin.las", 10653, 3, 2 },
         Expected{ "clouds/las/1.2-with-color.las", 1065, 3, 2 },
         Expected{ "clouds/las/extrabytes.las", 1065, 3, 4 } })
  {
    const std::string path = solt_test::SharedDataPath(e.File);
    if (path.empty())
    {
      continue;
    }
    ++found;
    int errors = 0;
    vtkSmartPointer<vtkPolyData> out = ReadLAS(path, &errors);
    EXPECT_EQ(errors, 0) << path;
    ASSERT_EQ(out->GetNumberOfPoints(), e.Points) << path;
    EXPECT_EQ(out->GetNumberOfVerts(), e.Points);
    vtkFieldData* fd = out->GetFieldData();
    EXPECT_EQ(fd->GetArray("LASPointFormat")->GetComponent(0, 0), e.Format);
    EXPECT_EQ(fd->GetArray("LASVersion")->GetComponent(0, 1), e.Minor);
    vtkDataArray* cls = out->GetPointData()->GetArray("Classification");
    ASSERT_NE(cls, nullptr);
    std::set<int> classes;
    for (vtkIdType i = 0; i < e.Points; ++i)
    {
      classes.insert(static_cast<int>(cls->GetComponent(i, 0)));
    }
    EXPECT_LE(*classes.rbegin(), 31); // legacy formats hold 5 bits; ASPRS classes 0-18
    EXPECT_TRUE(classes.count(2) || classes.count(1)) << path; // ground or unclassified
    vtkDataArray* colors = out->GetPointData()->GetArray("Colors");
    ASSERT_NE(colors, nullptr);
    EXPECT_GT(colors->GetRange(0)[1], 0.0);
    ASSERT_NE(out->GetPointData()->GetArray("GpsTime"), nullptr);
    // The bounds are those of the header (relative to the origin).
    double bounds[6];
    out->GetBounds(bounds);
    EXPECT_GT(bounds[1] - bounds[0], 1.0);
    if (std::string(e.File).find("extrabytes") != std::string::npos)
    {
      // PDAL's sample repeats standard fields in its extra bytes: check them against those.
      vtkPointData* pd = out->GetPointData();
      vtkDataArray* extraColors = pd->GetArray("ExtraColors");
      vtkDataArray* extraIntensity = pd->GetArray("ExtraIntensity");
      vtkDataArray* time = pd->GetArray("Time");
      ASSERT_TRUE(extraColors && extraIntensity && time && pd->GetArray("Flags"));
      EXPECT_EQ(extraColors->GetNumberOfComponents(), 3);
      EXPECT_EQ(extraIntensity->GetDataType(), VTK_UNSIGNED_INT);
      EXPECT_EQ(time->GetDataType(), VTK_TYPE_UINT64);
      EXPECT_EQ(pd->GetArray("Flags")->GetNumberOfComponents(), 2);
      for (vtkIdType i = 0; i < e.Points; ++i)
      {
        ASSERT_EQ(
          extraIntensity->GetComponent(i, 0), pd->GetArray("Intensity")->GetComponent(i, 0));
        ASSERT_EQ(extraColors->GetComponent(i, 2), colors->GetComponent(i, 2));
        ASSERT_EQ(
          time->GetComponent(i, 0), std::floor(pd->GetArray("GpsTime")->GetComponent(i, 0)));
      }
    }
    // And back out: the written file reads back to the same arrays.
    const Bytes written = WriteLAS(out);
    ASSERT_FALSE(written.empty());
    const std::string copy = solt_test::OutputPath("las-shared-copy.las");
    SaveBytes(copy, written);
    vtkSmartPointer<vtkPolyData> again = ReadLAS(copy);
    ASSERT_EQ(again->GetNumberOfPoints(), e.Points);
    ExpectSameArrays(out, again);
  }
  if (found == 0)
  {
    GTEST_SKIP() << "shared LAS files absent (SOLT_SHARED_DATA_DIR/clouds/las)";
  }
}

TEST(LASReaderWriter, PipelineRoundTripKeepsEveryArrayAndRewritesTheSameBytes)
{
  vtkSmartPointer<vtkPolyData> cloud = RandomCloud(4000, 11u);
  for (int format : { -1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10 })
  {
    int errors = 0;
    const Bytes first = WriteLAS(cloud, &errors, format);
    ASSERT_EQ(errors, 0);
    ASSERT_FALSE(first.empty());
    const std::string path = solt_test::OutputPath("las-roundtrip.las");
    SaveBytes(path, first);
    vtkSmartPointer<vtkPolyData> read = ReadLAS(path, &errors);
    ASSERT_EQ(errors, 0);
    ASSERT_EQ(read->GetNumberOfPoints(), cloud->GetNumberOfPoints());
    EXPECT_EQ(read->GetFieldData()->GetArray("LASPointFormat")->GetComponent(0, 0),
      format < 0 ? 8 : format);
    if (format < 0 || format == 8 || format == 10)
    {
      ExpectSameArrays(cloud, read); // formats 8 and 10 hold every array of the cloud
    }
    const double* origin =
      vtkDoubleArray::SafeDownCast(read->GetFieldData()->GetArray("LASOrigin"))->GetPointer(0);
    const double* scale =
      vtkDoubleArray::SafeDownCast(read->GetFieldData()->GetArray("LASScale"))->GetPointer(0);
    for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
    {
      for (int a = 0; a < 3; ++a)
      {
        ASSERT_NEAR(
          cloud->GetPoint(i)[a], read->GetPoint(i)[a] + origin[a], 0.5 * scale[a] * 1.000001);
      }
    }
    const Bytes second = WriteLAS(read); // write -> read -> write: the same bytes
    EXPECT_EQ(FirstDifference(first, second), std::string::npos)
      << "format " << format << ": " << first.size() << " vs " << second.size() << " bytes";
  }
}

TEST(LASReaderWriter, UTMCoordinatesKeepOneMillimetreInFloat)
{
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> dx(0, 2000), dz(0, 300);
  for (int i = 0; i < 2000; ++i)
  {
    points->InsertNextPoint(640000.0 + dx(rng), 5100000.0 + dx(rng), 100.0 + dz(rng));
  }
  cloud->SetPoints(points);
  vtkNew<vtkDoubleArray> scale;
  scale->SetName("LASScale");
  scale->SetNumberOfComponents(3);
  scale->InsertNextTuple3(0.001, 0.001, 0.001);
  cloud->GetFieldData()->AddArray(scale);
  const std::string path = solt_test::OutputPath("las-utm.las");
  SaveBytes(path, WriteLAS(cloud));
  for (int mode : { vtkSOLTLASReader::HEADER_OFFSET, vtkSOLTLASReader::BOUNDS_CENTER })
  {
    vtkNew<vtkSOLTLASReader> reader;
    reader->SetFileName(path.c_str());
    reader->SetOriginMode(mode);
    reader->Update();
    vtkPolyData* out = reader->GetOutput();
    ASSERT_EQ(out->GetNumberOfPoints(), 2000);
    const double* origin =
      vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("LASOrigin"))->GetPointer(0);
    EXPECT_GT(std::abs(origin[1]), 1e6); // the origin carries the UTM magnitude
    double worst = 0;
    for (vtkIdType i = 0; i < 2000; ++i)
    {
      for (int a = 0; a < 3; ++a)
      {
        const float relative = static_cast<float>(out->GetPoint(i)[a]);
        worst = std::max(worst, std::abs(double(relative) + origin[a] - cloud->GetPoint(i)[a]));
      }
    }
    EXPECT_LT(worst, 1e-3) << "origin mode " << mode;
  }
}

//------------------------------------------------------------------------------
template <typename T>
void SetField(Bytes& b, std::size_t offset, T v)
{
  std::memcpy(&b[offset], &v, sizeof(T));
}

TEST(LASReaderWriter, BadFilesGiveOneErrorAndAnEmptyOutput)
{
  const Bytes good = WriteLAS(RandomCloud(100, 5u));
  ASSERT_GT(good.size(), 375u);
  std::vector<std::pair<std::string, Bytes>> cases;
  cases.emplace_back("short", good.substr(0, 200));
  cases.emplace_back("truncated", good.substr(0, good.size() - 10));
  Bytes b = good;
  b[104] = 12;
  cases.emplace_back("format", b);
  b = good;
  b[25] = 9;
  cases.emplace_back("version", b);
  b = good;
  SetField<std::uint16_t>(b, 105, 20);
  cases.emplace_back("record-length", b);
  b = good;
  b[104] = static_cast<char>(8 | 0x80);
  cases.emplace_back("laz-bit", b);
  b = good;
  SetField<double>(b, 131, 0.0);
  cases.emplace_back("zero-scale", b);
  b = good;
  SetField<double>(b, 139, std::numeric_limits<double>::infinity());
  cases.emplace_back("inf-scale", b);
  b = good;
  SetField<std::uint64_t>(b, 247, std::uint64_t(1) << 40);
  cases.emplace_back("absurd-count", b);
  for (const auto& c : cases)
  {
    const std::string path = solt_test::OutputPath("las-bad-" + c.first + ".las");
    SaveBytes(path, c.second);
    int errors = 0;
    vtkSmartPointer<vtkPolyData> out = ReadLAS(path, &errors);
    EXPECT_EQ(errors, 1) << c.first;
    EXPECT_EQ(out->GetNumberOfPoints(), 0) << c.first;
  }
  const std::string laz = solt_test::OutputPath("las-bad.laz");
  SaveBytes(laz, good);
  int errors = 0;
  EXPECT_EQ(ReadLAS(laz, &errors)->GetNumberOfPoints(), 0);
  EXPECT_EQ(errors, 1);
  EXPECT_EQ(ReadLAS("/nonexistent/cloud.las", &errors)->GetNumberOfPoints(), 0);
  EXPECT_EQ(errors, 1);
}

TEST(LASReaderWriter, AFileWithNoPointsIsAnEmptyOutputWithAWarning)
{
  Bytes b = WriteLAS(RandomCloud(10, 2u));
  std::uint32_t offset = 0;
  std::memcpy(&offset, &b[96], 4);
  b.resize(offset);
  SetField<std::uint64_t>(b, 247, 0);
  for (int r = 0; r < 15; ++r)
  {
    SetField<std::uint64_t>(b, 255 + 8 * r, 0);
  }
  const std::string path = solt_test::OutputPath("las-no-points.las");
  SaveBytes(path, b);
  int errors = 0, warnings = 0;
  EXPECT_EQ(ReadLAS(path, &errors, &warnings)->GetNumberOfPoints(), 0);
  EXPECT_EQ(errors, 0);
  EXPECT_EQ(warnings, 1);
}

TEST(LASReaderWriter, RGBAColorsGiveTheirFirstThreeComponents)
{
  vtkSmartPointer<vtkPolyData> cloud = RandomCloud(50, 12u);
  cloud->GetPointData()->RemoveArray("Colors");
  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetName("Colors");
  rgba->SetNumberOfComponents(4);
  for (int i = 0; i < 50; ++i)
  {
    rgba->InsertNextTuple4(i, 2 * i, 3 * i, 255);
  }
  cloud->GetPointData()->AddArray(rgba);
  vtkNew<vtkIntArray> wrong; // a known name with two components: left out, one warning
  wrong->SetName("Intensity");
  wrong->SetNumberOfComponents(2);
  wrong->SetNumberOfTuples(50);
  wrong->FillValue(7);
  cloud->GetPointData()->RemoveArray("Intensity");
  cloud->GetPointData()->AddArray(wrong);
  vtkNew<vtkSOLTLASWriter> writer;
  solt_test::MessageCounter messages(writer);
  writer->SetInputData(cloud);
  writer->WriteToOutputStringOn();
  writer->Write();
  EXPECT_EQ(messages.Errors, 0);
  EXPECT_EQ(messages.Warnings, 1);
  EXPECT_EQ(writer->GetWrittenPointFormat(), 8);
  const std::string path = solt_test::OutputPath("las-rgba.las");
  SaveBytes(path, writer->GetOutputString());
  vtkSmartPointer<vtkPolyData> read = ReadLAS(path);
  vtkDataArray* colors = read->GetPointData()->GetArray("Colors");
  ASSERT_NE(colors, nullptr);
  EXPECT_EQ(colors->GetNumberOfComponents(), 3);
  for (int i = 0; i < 50; ++i)
  {
    ASSERT_EQ(colors->GetComponent(i, 0), i);
    ASSERT_EQ(colors->GetComponent(i, 2), 3 * i);
  }
  EXPECT_EQ(read->GetPointData()->GetArray("Intensity")->GetRange()[1], 0.0);
}

TEST(LASReaderWriter, NaNGpsTimesAreOneErrorAndAnEmptyOutput)
{
  vtkSmartPointer<vtkPolyData> cloud = RandomCloud(100, 6u);
  vtkDataArray* time = cloud->GetPointData()->GetArray("GpsTime");
  time->SetComponent(10, 0, std::numeric_limits<double>::quiet_NaN());
  const std::string path = solt_test::OutputPath("las-nan-time.las");
  SaveBytes(path, WriteLAS(cloud));
  int errors = 0, warnings = 0;
  EXPECT_EQ(ReadLAS(path, &errors, &warnings)->GetNumberOfPoints(), 0);
  EXPECT_EQ(errors, 1);
  EXPECT_EQ(warnings, 0);
}

TEST(LASReaderWriter, WriterRefusesBadInputAndWritesNothing)
{
  const std::string path = solt_test::OutputPath("las-refused.las");
  auto refuse = [&path](vtkPointSet* input)
  {
    std::remove(path.c_str());
    vtkNew<vtkSOLTLASWriter> writer;
    solt_test::MessageCounter messages(writer);
    writer->SetInputData(input);
    writer->SetFileName(path.c_str());
    writer->Write();
    EXPECT_EQ(messages.Errors, 1);
    EXPECT_FALSE(std::ifstream(path).good());
  };
  vtkNew<vtkPolyData> empty;
  empty->SetPoints(vtkNew<vtkPoints>());
  refuse(empty);
  vtkSmartPointer<vtkPolyData> nan = RandomCloud(50, 7u);
  nan->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  refuse(nan);
  vtkSmartPointer<vtkPolyData> far = RandomCloud(50, 7u);
  far->GetPoints()->SetPoint(3, 1e9, 0, 0);
  vtkNew<vtkDoubleArray> scale;
  scale->SetName("LASScale");
  scale->SetNumberOfComponents(3);
  scale->InsertNextTuple3(0.001, 0.001, 0.001);
  far->GetFieldData()->AddArray(scale);
  refuse(far);
  vtkNew<vtkSOLTLASWriter> writer;
  solt_test::MessageCounter messages(writer);
  writer->SetInputData(RandomCloud(50, 8u));
  writer->SetFileName("/nonexistent-folder/cloud.las");
  writer->Write();
  EXPECT_EQ(messages.Errors, 1);
}

TEST(LASReaderWriter, ReportsProgressAndHonoursAbort)
{
  const std::string path = solt_test::OutputPath("las-progress.las");
  SaveBytes(path, WriteLAS(RandomCloud(400000, 9u))); // ~ 16 MB: four blocks
  vtkNew<vtkSOLTLASReader> reader;
  reader->SetFileName(path.c_str());
  solt_test::ProgressRecorder progress(reader);
  progress.Arm(false);
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 400000);
  EXPECT_GE(progress.Events(), 4);
  EXPECT_TRUE(std::is_sorted(progress.Values.begin(), progress.Values.end()));
  progress.Arm(true, 0.1, 0.5);
  reader->Modified();
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_LE(progress.EventsAfterAbort, 1);
}

// The coordinate-system VLRs of a LAS file (record id, payload), read at the
// specification's offsets.
struct VLR
{
  std::string UserId;
  int RecordId;
  Bytes Data;
};
std::vector<VLR> ReadVLRs(const Bytes& b)
{
  auto u16 = [&b](std::size_t at) { return int(std::uint8_t(b[at])) | int(std::uint8_t(b[at + 1])) << 8; };
  std::size_t at = static_cast<std::size_t>(u16(94));
  const std::size_t count = static_cast<std::size_t>(u16(100)) | std::size_t(u16(102)) << 16;
  std::vector<VLR> out;
  for (std::size_t k = 0; k < count && at + 54 <= b.size(); ++k)
  {
    const std::size_t length = static_cast<std::size_t>(u16(at + 20));
    const std::string id = b.substr(at + 2, 16);
    if (id.substr(0, id.find('\0')) == "LASF_Projection")
    {
      out.push_back({ "LASF_Projection", u16(at + 18), b.substr(at + 54, length) });
    }
    at += 54 + length;
  }
  return out;
}

void AddBytes(vtkPolyData* cloud, const char* name, const Bytes& payload)
{
  vtkNew<vtkUnsignedCharArray> a;
  a->SetName(name);
  for (char c : payload)
  {
    a->InsertNextValue(static_cast<unsigned char>(c));
  }
  cloud->GetFieldData()->AddArray(a);
}

TEST(LASReaderWriter, CoordinateSystemRecordsSurviveARoundTrip)
{
  const std::string wkt = "PROJCS[\"WGS 84 / UTM zone 10N\",GEOGCS[\"WGS 84\"]]";
  const Bytes keys("\x01\x00\x01\x00\x00\x00\x01\x00\x00\x04\x00\x00\x01\x00\x01\x00", 16);
  vtkSmartPointer<vtkPolyData> cloud = RandomCloud(200, 12u);
  AddBytes(cloud, "LASProjection34735", keys);
  AddBytes(cloud, "LASProjection2112", wkt + std::string(1, '\0'));
  int errors = 0;
  const Bytes first = WriteLAS(cloud, &errors);
  ASSERT_EQ(errors, 0);
  const std::vector<VLR> vlrs = ReadVLRs(first);
  ASSERT_EQ(vlrs.size(), 2u);
  EXPECT_EQ(vlrs[0].RecordId, 34735);
  EXPECT_EQ(vlrs[0].Data, keys);
  EXPECT_EQ(vlrs[1].RecordId, 2112);
  EXPECT_EQ(vlrs[1].Data, wkt + std::string(1, '\0'));
  EXPECT_TRUE(std::uint8_t(first[6]) & 0x10) << "the WKT bit of the global encoding";

  const std::string path = solt_test::OutputPath("las-crs.las");
  SaveBytes(path, first);
  vtkSmartPointer<vtkPolyData> read = ReadLAS(path, &errors);
  ASSERT_EQ(errors, 0);
  vtkFieldData* fd = read->GetFieldData();
  auto* wktArray = vtkStringArray::SafeDownCast(fd->GetAbstractArray("LASCoordinateSystemWKT"));
  ASSERT_NE(wktArray, nullptr);
  EXPECT_EQ(wktArray->GetValue(0), wkt);
  ASSERT_NE(fd->GetAbstractArray("LASProjection34735"), nullptr);
  EXPECT_EQ(fd->GetAbstractArray("LASProjection34735")->GetNumberOfValues(), 16);
  EXPECT_EQ(FirstDifference(WriteLAS(read), first), std::string::npos)
    << "write -> read -> write gives the same bytes";
}

TEST(LASReaderWriter, GeoTiffKeysWithAnExtendedFormatAreAWarning)
{
  vtkSmartPointer<vtkPolyData> cloud = RandomCloud(100, 13u);
  AddBytes(cloud, "LASProjection34735", Bytes("\x01\x00\x01\x00\x00\x00\x00\x00", 8));
  AddBytes(cloud, "LASProjectionX", "ignored: not a record id");
  for (const int format : { 6, 3 })
  {
    vtkNew<vtkSOLTLASWriter> writer;
    solt_test::MessageCounter messages(writer);
    writer->SetInputData(cloud);
    writer->SetPointFormat(format);
    writer->WriteToOutputStringOn();
    writer->Write();
    EXPECT_EQ(messages.Errors, 0) << format;
    EXPECT_EQ(messages.Warnings, format >= 6 ? 1 : 0) << format;
    const Bytes b = writer->GetOutputString();
    ASSERT_EQ(ReadVLRs(b).size(), 1u) << format;
    EXPECT_EQ(bool(std::uint8_t(b[6]) & 0x10), format >= 6) << format;
  }
}

TEST(LASReaderWriter, WriterReportsProgressAndAnAbortLeavesNoFile)
{
  const std::string path = solt_test::OutputPath("las-write-abort.las");
  vtkNew<vtkSOLTLASWriter> writer;
  solt_test::MessageCounter messages(writer);
  writer->SetInputData(RandomCloud(400000, 10u)); // ~ 16 MB: four blocks
  writer->SetFileName(path.c_str());
  solt_test::ProgressRecorder progress(writer);
  for (const bool toString : { false, true })
  {
    std::remove(path.c_str());
    writer->SetWriteToOutputString(toString);
    progress.Arm(true, 0.1, 0.5);
    writer->Modified();
    writer->Write();
    EXPECT_GE(progress.EventsAfterAbort, 0) << toString;
    EXPECT_LE(progress.EventsAfterAbort, 1) << toString;
    EXPECT_FALSE(std::ifstream(path).good()) << toString;
    EXPECT_TRUE(writer->GetOutputString().empty()) << toString;
    EXPECT_EQ(writer->GetWrittenPointFormat(), -1) << toString;
    // VTK 9.1's executive clears the flag when a run starts; ParaView 5.11's VTK leaves
    // that to whoever set it.
    writer->SetAbortExecute(0);
    progress.Arm(false);
    writer->Modified();
    writer->Write();
    EXPECT_GE(progress.Events(), 4) << toString;
    EXPECT_TRUE(std::is_sorted(progress.Values.begin(), progress.Values.end())) << toString;
    EXPECT_EQ(std::ifstream(path).good(), !toString);
    EXPECT_EQ(writer->GetOutputString().empty(), !toString);
  }
  EXPECT_EQ(messages.Errors, 0);
}
}
