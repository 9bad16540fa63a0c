// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of the SOLT stage (vtkSOLTSurface): wall time per stage and peak memory, for
// each thread count, on the vertices of PLY files given on the command line.
//   BenchmarkSOLTSurface [--threads 1,2] [--repeat 3] FILE.ply...
// Prints one line per (file, threads): median seconds of each stage over the repeats, and
// the peak resident memory added by the SOLT stage (Linux VmHWM, reset before each run
// through /proc/self/clear_refs, minus VmRSS before the run; the largest over the
// repeats) in bytes per input point. A program, not a test.
#include "vtkSOLTSurface.h"

#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
long ReadStatusKiB(const char* key)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.rfind(key, 0) == 0)
    {
      return std::atol(line.c_str() + std::string(key).size());
    }
  }
  return -1;
}

void ResetPeak()
{
  std::ofstream("/proc/self/clear_refs") << "5";
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}

int main(int argc, char* argv[])
{
  std::vector<int> threads = { 1, 2 };
  int repeat = 3;
  std::vector<std::string> files;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--threads" && a + 1 < argc)
    {
      threads.clear();
      std::stringstream ss(argv[++a]);
      std::string t;
      while (std::getline(ss, t, ','))
      {
        threads.push_back(std::atoi(t.c_str()));
      }
    }
    else if (arg == "--repeat" && a + 1 < argc)
    {
      repeat = std::max(1, std::atoi(argv[++a]));
    }
    else
    {
      files.push_back(arg);
    }
  }
  if (files.empty())
  {
    std::fprintf(stderr, "usage: BenchmarkSOLTSurface [--threads 1,2] [--repeat 3] FILE.ply...\n");
    return 2;
  }
  // ParaView's VTK defaults to the sequential backend; use threads where available.
  vtkSMPTools::SetBackend("STDThread");
  std::printf("backend %s\n", vtkSMPTools::GetBackend());
  std::printf("%-28s %9s %3s %8s %8s %8s %8s %8s %8s %9s %8s\n", "file", "points", "thr",
    "total_s", "nbrs_s", "pca_s", "fans_s", "merge_s", "orient_s", "triangles", "peak_B/pt");
  for (const auto& file : files)
  {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkNew<vtkPolyData> cloud;
    cloud->SetPoints(reader->GetOutput()->GetPoints());
    const vtkIdType n = cloud->GetNumberOfPoints();
    if (n == 0)
    {
      std::fprintf(stderr, "%s: no points\n", file.c_str());
      return 1;
    }
    std::string name = file.substr(file.find_last_of('/') + 1);
    for (int t : threads)
    {
      vtkSMPTools::Initialize(t);
      std::vector<double> total, nb, pca, fans, merge, orient, peak;
      vtkIdType tris = 0;
      for (int r = 0; r < repeat; ++r)
      {
        vtkNew<vtkSOLTSurface> solt;
        solt->SetInputData(cloud);
        ResetPeak();
        const long before = ReadStatusKiB("VmRSS:");
        const auto t0 = std::chrono::steady_clock::now();
        solt->Update();
        total.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        peak.push_back(1024.0 * (ReadStatusKiB("VmHWM:") - before) / n);
        nb.push_back(solt->GetNeighborsTime());
        pca.push_back(solt->GetTangentPlaneTime());
        fans.push_back(solt->GetFanTime());
        merge.push_back(solt->GetMergeTime());
        orient.push_back(solt->GetOrientationTime());
        tris = solt->GetOutput()->GetNumberOfCells();
      }
      std::printf("%-28s %9lld %3d %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %9lld %8.0f\n",
        name.c_str(), static_cast<long long>(n), t, Median(total), Median(nb), Median(pca),
        Median(fans), Median(merge), Median(orient), static_cast<long long>(tris), Median(peak));
      std::fflush(stdout);
    }
  }
  return 0;
}
