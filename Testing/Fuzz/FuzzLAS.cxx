// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   FuzzLAS.cxx
 * @brief  libFuzzer target: the LAS reader, the bytes as a LAS file through the core
 * (solt::ReadLAS on the memory buffer, Filters/Core/LASFormat.h) and through
 * vtkSOLTLASReader (the bytes written to a .las file).
 *
 * Promises checked: a failure has one error sentence and no points; a success has every
 * column sized by its point count (the optional ones empty or full), points that fit the
 * file, and the VTK reader returns the same number of points with one tuple per point in
 * every array and one vertex per point, or nothing when the core refused the bytes.
 *
 * SOLT_FUZZ_VERBOSE=1 prints the outcome of each input (points read, or the error line).
 */
#include "FuzzCheck.h"

#include "LASFormat.h"
#include "vtkSOLTLASReader.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace
{
std::string Path;
bool Verbose = false;

void RemoveFile()
{
  std::remove(Path.c_str());
}

template <typename T>
void CheckSize(const std::vector<T>& column, std::size_t n, bool optional, const char* name)
{
  SOLT_FUZZ_CHECK(column.size() == n || (optional && column.empty()),
    "%s: %zu values for %zu",
    name,
    column.size(),
    n);
}

void CheckCore(const solt::LASFile& file, std::size_t size)
{
  const solt::LASPoints& p = file.Points;
  const std::size_t n = p.Count;
  SOLT_FUZZ_CHECK(file.Header.PointCount == n,
    "header %llu vs %zu points",
    static_cast<unsigned long long>(file.Header.PointCount),
    n);
  SOLT_FUZZ_CHECK(file.Header.OffsetToPointData + n * file.Header.RecordLength <= size,
    "%zu points of %u bytes do not fit %zu bytes",
    n,
    file.Header.RecordLength,
    size);
  CheckSize(p.XYZ, 3 * n, false, "XYZ");
  CheckSize(p.Intensity, n, false, "Intensity");
  CheckSize(p.Classification, n, false, "Classification");
  CheckSize(p.ScanAngle, n, false, "ScanAngle");
  CheckSize(p.GpsTime, n, true, "GpsTime");
  CheckSize(p.Colors, 3 * n, true, "Colors");
  CheckSize(p.NIR, n, true, "NIR");
  CheckSize(p.WaveformXYZ, 3 * n, true, "WaveformXYZ");
  for (const solt::LASExtraColumn& c : p.Extra)
  {
    CheckSize(c.Values, n * c.Components * solt::LASValueSize(c.Type), false, "extra");
  }
}
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  Path = "/tmp/solt-fuzz-las-" + std::to_string(getpid()) + ".las";
  std::atexit(RemoveFile);
  Verbose = std::getenv("SOLT_FUZZ_VERBOSE") != nullptr;
  vtkObject::GlobalWarningDisplayOff();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  solt::LASFile file;
  std::string error;
  const bool ok = solt::ReadLAS(data, size, {}, file, error);
  if (ok)
  {
    CheckCore(file, size);
  }
  else
  {
    SOLT_FUZZ_CHECK(!error.empty() && file.Points.Count == 0 && file.Points.XYZ.empty(),
      "a failure has an error and no points ('%s')",
      error.c_str());
  }
  if (Verbose)
  {
    std::fprintf(
      stderr, "%s\n", ok ? (std::to_string(file.Points.Count) + " points").c_str() : error.c_str());
  }
  FILE* out = std::fopen(Path.c_str(), "wb");
  if (!out)
  {
    return 0;
  }
  const bool written = std::fwrite(data, 1, size, out) == size;
  if (std::fclose(out) != 0 || !written)
  {
    return 0;
  }
  vtkNew<vtkSOLTLASReader> reader;
  reader->SetFileName(Path.c_str());
  reader->Update();
  vtkPolyData* cloud = reader->GetOutput();
  const vtkIdType n = cloud->GetNumberOfPoints();
  SOLT_FUZZ_CHECK(n == (ok ? static_cast<vtkIdType>(file.Points.Count) : 0),
    "VTK reader %lld points, core %zu",
    static_cast<long long>(n),
    ok ? file.Points.Count : 0);
  SOLT_FUZZ_CHECK(cloud->GetNumberOfVerts() == n, "one vertex per point");
  vtkPointData* pd = cloud->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    SOLT_FUZZ_CHECK(pd->GetArray(a)->GetNumberOfTuples() == n,
      "array %s: %lld tuples",
      pd->GetArrayName(a),
      static_cast<long long>(pd->GetArray(a)->GetNumberOfTuples()));
  }
  return 0;
}
