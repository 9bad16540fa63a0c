// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of vtkBlueNoiseResampler on the SOLT of a PLY file's vertices, or on a surface
// saved as .vtp (solt-resample --surface FILE.vtp: a large SOLT built once).
//   BenchmarkBlueNoise [--threads 1,2] [--targets 200000,1000000] [--relax 0,5]
//                      [--refine I,..] [--modes count,farthest] FILE.ply|FILE.vtp
// Prints one line per (threads, target, relaxation, mode): seconds per stage (candidates,
// elimination or selection, refinement, relaxation, attributes), setup (the rest of the
// filter's time: gathering the soup, the area CDF), total, the process CPU seconds of the
// run (all threads), the achieved point count and the mode (count: BLUE_NOISE_COUNT,
// farthest: FARTHEST_POINT). A second line per run splits the CPU seconds at the filter's
// progress marks (0.2 after the candidates, 0.6 after the elimination, 0.7 after the
// refinement): setup + candidates, elimination (neighbour lists included), refinement,
// the rest (relaxation, attributes, output); on a loaded machine these are the figures
// to compare. A program, not a test.
#include "vtkBlueNoiseResampler.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkSOLTSurface.h"

#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkXMLPolyDataReader.h"

#include <chrono>
#include <ctime>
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

double CpuSeconds()
{
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The process CPU time when the filter's progress first reached each mark.
struct ProgressMarks
{
  double Marks[3] = { 0.2, 0.6, 0.7 };
  double Cpu[3] = { -1.0, -1.0, -1.0 };
  static void Record(vtkObject*, unsigned long, void* self, void* data)
  {
    auto* marks = static_cast<ProgressMarks*>(self);
    const double progress = *static_cast<double*>(data);
    for (int k = 0; k < 3; ++k)
    {
      if (marks->Cpu[k] < 0.0 && progress >= marks->Marks[k])
      {
        marks->Cpu[k] = CpuSeconds();
      }
    }
  }
};
}

int main(int argc, char* argv[])
{
  std::vector<long long> threads = { 1, 2 }, targets = { 200000, 1000000 }, relax = { 0, 5 };
  std::vector<long long> refine = { -1 }; // -1: the filter's default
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
    else if (arg == "--refine" && a + 1 < argc)
    {
      refine = List(argv[++a]);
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
  const bool saved = file.size() > 4 && file.compare(file.size() - 4, 4, ".vtp") == 0;
  vtkNew<vtkPolyData> surface;
  if (saved)
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    surface->ShallowCopy(reader->GetOutput());
  }
  else
  {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkNew<vtkPolyData> cloud;
    cloud->SetPoints(reader->GetOutput()->GetPoints());
    vtkNew<vtkSOLTSurface> solt;
    solt->SetInputData(cloud);
    solt->Update();
    surface->ShallowCopy(solt->GetOutput());
  }
  std::printf("%s: %lld points, %s %lld triangles\n", file.c_str(),
    static_cast<long long>(surface->GetNumberOfPoints()), saved ? "surface" : "SOLT",
    static_cast<long long>(surface->GetNumberOfCells()));
  // total_s stays the 4th column (scripts/benchmark-bluenoise.sh reads it).
  std::printf("%3s %9s %5s %8s %8s %8s %8s %8s %8s %8s %8s %6s %9s %s\n", "thr", "target",
    "relax", "total_s", "cpu_s", "setup_s", "cand_s", "elim_s", "refine_s", "relax_s", "attr_s",
    "refine", "points", "mode");
  for (long long t : threads)
  {
    vtkSMPTools::Initialize(static_cast<int>(t));
    for (long long n : targets)
    {
      for (long long r : relax)
      for (long long f : refine)
      for (const std::string& mode : modes)
      {
        vtkNew<vtkBlueNoiseResampler> resampler;
        resampler->SetSamplingMode(mode == "farthest" ? vtkBlueNoiseResampler::FARTHEST_POINT
                                                      : vtkBlueNoiseResampler::BLUE_NOISE_COUNT);
        resampler->SetInputData(surface);
        resampler->SetTargetNumberOfPoints(n);
        resampler->SetRelaxationIterations(static_cast<int>(r));
        if (f >= 0)
        {
          resampler->SetRefinementIterations(static_cast<int>(f));
        }
        ProgressMarks marks;
        vtkNew<vtkCallbackCommand> observer;
        observer->SetClientData(&marks);
        observer->SetCallback(&ProgressMarks::Record);
        resampler->AddObserver(vtkCommand::ProgressEvent, observer);
        const double c0 = CpuSeconds();
        const auto t0 = std::chrono::steady_clock::now();
        resampler->Update();
        const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double cpu = CpuSeconds() - c0;
        const double stages = resampler->GetCandidateTime() + resampler->GetEliminationTime() +
          resampler->GetRefinementTime() + resampler->GetRelaxationTime() +
          resampler->GetAttributeTime();
        std::printf("%3lld %9lld %5lld %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %6d "
                    "%9lld %s\n",
          t, n, r, total, cpu, total - stages, resampler->GetCandidateTime(),
          resampler->GetEliminationTime(), resampler->GetRefinementTime(),
          resampler->GetRelaxationTime(), resampler->GetAttributeTime(),
          resampler->GetRefinementIterations(),
          static_cast<long long>(resampler->GetOutput()->GetNumberOfPoints()), mode.c_str());
        double at[5] = { c0, marks.Cpu[0], marks.Cpu[1], marks.Cpu[2], c0 + cpu };
        for (int k = 3; k > 0; --k)
        {
          at[k] = at[k] < 0.0 ? at[k + 1] : at[k]; // a mark not reached (e.g. no refinement)
        }
        std::printf(
          "    cpu_s: setup+candidates %.3f, elimination %.3f, refinement %.3f, rest %.3f\n",
          at[1] - at[0], at[2] - at[1], at[3] - at[2], at[4] - at[3]);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
