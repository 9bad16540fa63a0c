// SPDX-License-Identifier: BSD-3-Clause
// LAS read and write speed: writes a synthetic cloud (every field of the point format
// set) and times the first and the best of R runs, on the warm page cache: fread of the whole file
// (the I/O ceiling), the core reader (solt::ReadLASFile), vtkSOLTLASReader (core + VTK arrays), the
// core writer and vtkSOLTLASWriter.
//   BenchmarkLAS [points=500000] [format=7] [runs=5] [file=/tmp/solt-benchmark.las]
#include "LASFormat.h"
#include "Stopwatch.h"
#include "vtkSOLTLASReader.h"
#include "vtkSOLTLASWriter.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace
{
solt::LASPoints Cloud(std::size_t n, int format)
{
  std::mt19937_64 rng(1);
  solt::LASPoints p;
  p.Resize(n, format);
  p.Origin[0] = 640000;
  p.Origin[1] = 5100000;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      p.XYZ[3 * i + a] = std::uniform_real_distribution<double>(0, 1000)(rng);
    }
    p.Intensity[i] = static_cast<std::uint16_t>(rng());
    p.ReturnNumber[i] = 1 + rng() % 3;
    p.NumberOfReturns[i] = 3;
    p.Classification[i] = rng() % 20;
    p.ScanAngle[i] = static_cast<float>(rng() % 60) - 30.0f;
    if (!p.GpsTime.empty())
    {
      p.GpsTime[i] = 1e8 + 1e-5 * double(i);
    }
    for (std::size_t c = 0; c < 3 && !p.Colors.empty(); ++c)
    {
      p.Colors[3 * i + c] = static_cast<std::uint16_t>(rng());
    }
  }
  return p;
}

// First and best of runs: the first run pays the page faults of memory the process never
// had (what reading one file costs), later ones may reuse the heap of the previous run.
struct Timing
{
  double First = 0, Best = 1e300;
};

Timing Time(int runs, const std::function<void()>& f)
{
  Timing t;
  for (int r = 0; r < runs; ++r)
  {
    solt::Stopwatch clock;
    f();
    const double s = clock.Seconds();
    t.First = r == 0 ? s : t.First;
    t.Best = std::min(t.Best, s);
  }
  return t;
}

void Print(const char* what, const Timing& t, double mb, std::size_t n)
{
  std::printf("%-22s first %7.3f s %6.0f MB/s | best %7.3f s %6.0f MB/s %6.1f Mpoints/s\n",
    what,
    t.First,
    mb / t.First,
    t.Best,
    mb / t.Best,
    double(n) / t.Best / 1e6);
}
}

int main(int argc, char* argv[])
{
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 500000;
  const int format = argc > 2 ? std::atoi(argv[2]) : 7;
  const int runs = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
  const std::string path = argc > 4 ? argv[4] : "/tmp/solt-benchmark.las";
  const solt::LASPoints cloud = Cloud(n, format);
  solt::LASWriteOptions options;
  options.PointFormat = format;
  solt::LASWriter writer;
  std::string error;
  if (!writer.Prepare(cloud, options, error))
  {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const Timing coreWrite = Time(runs,
    [&]()
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      writer.Write(out);
    });
  std::ifstream probe(path, std::ios::binary | std::ios::ate);
  const double mb = static_cast<double>(probe.tellg()) / 1e6;
  std::vector<char> buffer(static_cast<std::size_t>(mb * 1e6) + 1);
  const Timing freadTime = Time(runs,
    [&]()
    {
      FILE* f = std::fopen(path.c_str(), "rb");
      if (f)
      {
        const std::size_t got = std::fread(buffer.data(), 1, buffer.size(), f);
        std::fclose(f);
        (void)got;
      }
    });
  solt::LASFile file;
  const Timing coreRead = Time(runs,
    [&]()
    {
      // The previous result is freed after the new read (as the VTK reader's output is).
      solt::LASFile next;
      solt::ReadLASFile(path, {}, next, error);
      file = std::move(next);
    });
  vtkIdType vtkPoints = 0;
  vtkSmartPointer<vtkPolyData> read;
  const Timing vtkRead = Time(runs,
    [&]()
    {
      vtkNew<vtkSOLTLASReader> reader;
      reader->SetFileName(path.c_str());
      reader->Update();
      vtkPoints = reader->GetOutput()->GetNumberOfPoints();
      read = reader->GetOutput();
    });
  const std::string copy = path + ".copy.las";
  const Timing vtkWrite = Time(runs,
    [&]()
    {
      vtkNew<vtkSOLTLASWriter> w;
      w->SetInputData(read);
      w->SetFileName(copy.c_str());
      w->Write();
    });
  std::remove(copy.c_str());
  std::printf("LAS format %d, %zu points, %.1f MB (%s), %d runs, warm page cache\n",
    format,
    n,
    mb,
    path.c_str(),
    runs);
  Print("fread (I/O ceiling)", freadTime, mb, n);
  Print("solt::ReadLASFile", coreRead, mb, n);
  Print("vtkSOLTLASReader", vtkRead, mb, n);
  Print("solt::LASWriter", coreWrite, mb, n);
  Print("vtkSOLTLASWriter", vtkWrite, mb, n);
  std::remove(path.c_str());
  return vtkPoints == static_cast<vtkIdType>(n) ? 0 : 1;
}
