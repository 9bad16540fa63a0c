// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of vtkBlueNoiseResampler on the SOLT of a PLY file's vertices.
//   BenchmarkBlueNoise [--threads 1,2] [--targets 200000,1000000] [--relax 0,5]
//                      [--modes count,farthest] FILE.ply
// Prints one line per (threads, target, relaxation, mode): seconds per stage (candidates,
// elimination or selection, relaxation, attributes), total, the achieved point count and
// the mode (count: BLUE_NOISE_COUNT, farthest: FARTHEST_POINT). A program, not a test.
#include "vtkBlueNoiseResampler.h"
#include "vtkSOLTSurface.h"

#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace
{
std::vector<long long> List(const char* text)
{
  std::vector<long long> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    v.push_back(std::atoll(item.c_str()));
  }
  return v;
}
}

int main(int argc, char* argv[])
{
  std::vector<long long> threads = { 1, 2 }, targets = { 200000, 1000000 }, relax = { 0, 5 };
  std::vector<std::string> modes = { "count" };
  std::string file;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--threads" && a + 1 < argc)
    {
      threads = List(argv[++a]);
    }
    else if (arg == "--targets" && a + 1 < argc)
    {
      targets = List(argv[++a]);
    }
    else if (arg == "--modes" && a + 1 < argc)
    {
      modes.clear();
      std::stringstream in(argv[++a]);
      for (std::string m; std::getline(in, m, ',');)
      {
        if (m != "count" && m != "farthest")
        {
          std::fprintf(stderr, "unknown mode '%s' (count|farthest)\n", m.c_str());
          return 2;
        }
        modes.push_back(m);
      }
    }
    else if (arg == "--relax" && a + 1 < argc)
    {
      relax = List(argv[++a]);
    }
    else
    {
      file = arg;
    }
  }
  if (file.empty())
  {
    std::fprintf(stderr, "usage: BenchmarkBlueNoise [--threads 1,2] [--targets N,..] [--relax I,..] FILE.ply\n");
    return 2;
  }
  vtkSMPTools::SetBackend("STDThread");
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(reader->GetOutput()->GetPoints());
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(cloud);
  solt->Update();
  std::printf("%s: %lld points, SOLT %lld triangles\n", file.c_str(),
    static_cast<long long>(cloud->GetNumberOfPoints()),
    static_cast<long long>(solt->GetOutput()->GetNumberOfCells()));
  std::printf("%3s %9s %5s %8s %8s %8s %8s %8s %9s %s\n", "thr", "target", "relax", "total_s",
    "cand_s", "elim_s", "relax_s", "attr_s", "points", "mode");
  for (long long t : threads)
  {
    vtkSMPTools::Initialize(static_cast<int>(t));
    for (long long n : targets)
    {
      for (long long r : relax)
      for (const std::string& mode : modes)
      {
        vtkNew<vtkBlueNoiseResampler> resampler;
        resampler->SetSamplingMode(mode == "farthest" ? vtkBlueNoiseResampler::FARTHEST_POINT
                                                      : vtkBlueNoiseResampler::BLUE_NOISE_COUNT);
        resampler->SetInputConnection(solt->GetOutputPort());
        resampler->SetTargetNumberOfPoints(n);
        resampler->SetRelaxationIterations(static_cast<int>(r));
        const auto t0 = std::chrono::steady_clock::now();
        resampler->Update();
        const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("%3lld %9lld %5lld %8.3f %8.3f %8.3f %8.3f %8.3f %9lld %s\n", t, n, r, total,
          resampler->GetCandidateTime(), resampler->GetEliminationTime(),
          resampler->GetRelaxationTime(), resampler->GetAttributeTime(),
          static_cast<long long>(resampler->GetOutput()->GetNumberOfPoints()), mode.c_str());
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
