// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   FuzzCloudFile.cxx
 * @brief  libFuzzer target: one input format of solt-resample's reader front end
 * (solt_cli::ReadPointCloud, Examples/Cxx/PointCloudFiles.h), the format chosen at compile
 * time by SOLT_FUZZ_FORMAT ("ply", "pcd", "xyz", "pts", "obj" or "stl").
 *
 * The input bytes are written to a file with that extension (ReadPointCloud takes a path:
 * its size and header checks run before VTK's readers see the file) and read back.
 * Promises checked: a failure is a solt_cli::FileError (any other exception is a finding);
 * a success has points, the cloud has the points of the data, every point array has one
 * tuple per point, every cell kept in the data (the metrics' reference surface) names
 * existing points; the text readers (xyz, pts, pcd) keep only finite points and finite
 * normals, and count what they dropped.
 *
 * SOLT_FUZZ_VERBOSE=1 prints the outcome of each input (points read, or the error line).
 */
#include "FuzzCheck.h"

#include "PointCloudFiles.h"
#include "VTKMessageCapture.h"

#include "vtkDataArray.h"
#include "vtkCellArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

#ifndef SOLT_FUZZ_FORMAT
#error "SOLT_FUZZ_FORMAT must name the input format, e.g. \"ply\""
#endif

namespace
{
VTKMessageCapture* Capture = nullptr;
std::string Path;
bool Verbose = false; // SOLT_FUZZ_VERBOSE=1: print the outcome of every input

void RemoveFile()
{
  std::remove(Path.c_str());
}

bool IsTextFormat()
{
  const std::string format = SOLT_FUZZ_FORMAT;
  return format == "xyz" || format == "pts" || format == "pcd";
}

bool WriteInput(const uint8_t* data, size_t size)
{
  FILE* out = std::fopen(Path.c_str(), "wb");
  if (!out)
  {
    return false;
  }
  const bool ok = std::fwrite(data, 1, size, out) == size;
  return std::fclose(out) == 0 && ok;
}

void CheckCloud(const solt_cli::InputCloud& cloud)
{
  SOLT_FUZZ_CHECK(cloud.Data && cloud.Cloud, "a read without error returns its data");
  const vtkIdType n = cloud.Cloud->GetNumberOfPoints();
  SOLT_FUZZ_CHECK(n > 0, "a read without error has points");
  SOLT_FUZZ_CHECK(cloud.Data->GetNumberOfPoints() == n, "cloud %lld vs data %lld points",
    static_cast<long long>(n), static_cast<long long>(cloud.Data->GetNumberOfPoints()));
  SOLT_FUZZ_CHECK(cloud.Format == SOLT_FUZZ_FORMAT, "format '%s'", cloud.Format.c_str());
  SOLT_FUZZ_CHECK(cloud.SkippedNonFinite >= 0, "skipped %lld", cloud.SkippedNonFinite);
  vtkPointData* pd = cloud.Cloud->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = pd->GetAbstractArray(a);
    SOLT_FUZZ_CHECK(array->GetNumberOfTuples() == n, "array '%s' has %lld tuples for %lld points",
      array->GetName() ? array->GetName() : "", static_cast<long long>(array->GetNumberOfTuples()),
      static_cast<long long>(n));
  }
  // The cell arrays as SOLT's filters read them (VTK's generic GetCellPoints crashes on
  // the empty polygon a PLY face list of length 0 gives, a VTK 9.1 quirk no SOLT code meets).
  const vtkIdType dataPoints = cloud.Data->GetNumberOfPoints();
  if (vtkPolyData* polyData = vtkPolyData::SafeDownCast(cloud.Data))
  {
    for (vtkCellArray* cells :
      { polyData->GetVerts(), polyData->GetLines(), polyData->GetPolys(), polyData->GetStrips() })
    {
      vtkIdType npts;
      const vtkIdType* pts;
      for (cells->InitTraversal(); cells->GetNextCell(npts, pts);)
      {
        for (vtkIdType k = 0; k < npts; ++k)
        {
          SOLT_FUZZ_CHECK(pts[k] >= 0 && pts[k] < dataPoints,
            "a cell names point %lld of %lld (solt-resample's metrics read it)",
            static_cast<long long>(pts[k]), static_cast<long long>(dataPoints));
        }
      }
    }
  }
  if (!IsTextFormat())
  {
    return; // VTK's readers make no finiteness promise (a NaN vertex is read as NaN)
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    cloud.Cloud->GetPoint(i, x);
    SOLT_FUZZ_CHECK(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]),
      "point %lld is (%g, %g, %g): the text readers drop non-finite rows",
      static_cast<long long>(i), x[0], x[1], x[2]);
  }
  if (vtkDataArray* normals = pd->GetNormals())
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      for (int c = 0; c < normals->GetNumberOfComponents(); ++c)
      {
        SOLT_FUZZ_CHECK(std::isfinite(normals->GetComponent(i, c)),
          "normal %lld is not finite: NaN/Inf normals become (0,0,0)", static_cast<long long>(i));
      }
    }
  }
}
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  Capture = VTKMessageCapture::Install(); // as solt-resample: VTK's messages are collected
  const char* tmp = std::getenv("TMPDIR");
  Path = std::string(tmp && *tmp ? tmp : "/tmp") + "/solt-fuzz-" + std::to_string(::getpid()) +
    "." SOLT_FUZZ_FORMAT;
  std::atexit(RemoveFile);
  const char* verbose = std::getenv("SOLT_FUZZ_VERBOSE");
  Verbose = verbose && *verbose && *verbose != '0';
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (!WriteInput(data, size))
  {
    std::fprintf(stderr, "cannot write %s\n", Path.c_str());
    std::abort();
  }
  Capture->Clear();
  try
  {
    const solt_cli::InputCloud cloud = solt_cli::ReadPointCloud(Path, Capture);
    if (Verbose)
    {
      std::fprintf(stderr, "read %lld points (%lld non-finite rows skipped)\n",
        static_cast<long long>(cloud.Cloud ? cloud.Cloud->GetNumberOfPoints() : -1),
        cloud.SkippedNonFinite);
    }
    CheckCloud(cloud);
  }
  catch (const solt_cli::FileError& e)
  {
    if (Verbose)
    {
      std::fprintf(stderr, "FileError: %s\n", e.what());
    }
    // The promised way to fail: one line that names the file.
    const std::string what = e.what();
    SOLT_FUZZ_CHECK(what.compare(0, Path.size(), Path) == 0 && what.find('\n') == std::string::npos,
      "a FileError is one line naming the file: '%s'", what.c_str());
  }
  catch (const std::exception& e)
  {
    SOLT_FUZZ_CHECK(false, "ReadPointCloud throws only FileError, not '%s'", e.what());
  }
  return 0;
}
