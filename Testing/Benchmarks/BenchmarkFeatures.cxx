// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of the feature stages on the SOLT of a PLY file's vertices:
//   BenchmarkFeatures [--threads 1,2] [--target N] FILE.ply
// Prints, per thread count: the SOLT time, vtkFeatureDistanceField (detection, polylines,
// distance field) time with the feature point and polyline counts, and the time of
// vtkBlueNoiseResampler at N points (default: the input's count) without and with
// FeatureAware. A program, not a test.
#include "vtkBlueNoiseResampler.h"
#include "vtkFeatureDistanceField.h"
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
double Since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}

int main(int argc, char* argv[])
{
  std::vector<int> threads = { 1, 2 };
  long long target = 0;
  std::string file;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--threads" && a + 1 < argc)
    {
      threads.clear();
      std::stringstream ss(argv[++a]);
      std::string item;
      while (std::getline(ss, item, ','))
      {
        threads.push_back(std::atoi(item.c_str()));
      }
    }
    else if (arg == "--target" && a + 1 < argc)
    {
      target = std::atoll(argv[++a]);
    }
    else
    {
      file = arg;
    }
  }
  if (file.empty())
  {
    std::fprintf(stderr, "usage: BenchmarkFeatures [--threads 1,2] [--target N] FILE.ply\n");
    return 2;
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(reader->GetOutput()->GetPoints());
  if (!cloud->GetPoints() || cloud->GetNumberOfPoints() == 0)
  {
    std::fprintf(stderr, "error: no points in %s\n", file.c_str());
    return 1;
  }
  if (target <= 0)
  {
    target = cloud->GetNumberOfPoints();
  }
  std::printf("%s: %lld points, target %lld\n", file.c_str(),
    static_cast<long long>(cloud->GetNumberOfPoints()), target);
  for (const int t : threads)
  {
    vtkSMPTools::Initialize(t);
    auto t0 = std::chrono::steady_clock::now();
    vtkNew<vtkSOLTSurface> solt;
    solt->SetInputData(cloud);
    solt->Update();
    const double soltTime = Since(t0);
    t0 = std::chrono::steady_clock::now();
    vtkNew<vtkFeatureDistanceField> features;
    features->SetInputConnection(solt->GetOutputPort());
    features->Update();
    const double featureTime = Since(t0);
    double resampleTime[2], candidateTime[2], eliminationTime[2];
    for (int aware = 0; aware < 2; ++aware)
    {
      t0 = std::chrono::steady_clock::now();
      vtkNew<vtkBlueNoiseResampler> resampler;
      resampler->SetInputConnection(solt->GetOutputPort());
      resampler->SetTargetNumberOfPoints(target);
      resampler->SetFeatureAware(aware == 1);
      resampler->Update();
      resampleTime[aware] = Since(t0);
      candidateTime[aware] = resampler->GetCandidateTime();
      eliminationTime[aware] = resampler->GetEliminationTime();
    }
    std::printf("threads %d: SOLT %.3f s; features %.3f s (%lld feature points, %lld polylines); "
                "blue noise %.3f s (candidates %.3f, elimination %.3f), feature-aware %.3f s "
                "(detection, distance and candidates %.3f, elimination %.3f)\n",
      t, soltTime, featureTime, static_cast<long long>(features->GetNumberOfFeaturePoints()),
      static_cast<long long>(features->GetNumberOfPolylines()), resampleTime[0], candidateTime[0],
      eliminationTime[0], resampleTime[1], candidateTime[1], eliminationTime[1]);
  }
  return 0;
}
