// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of the feature stages and of the metrics' volume step on the SOLT of a PLY
// file's vertices:
//   BenchmarkFeatures [--threads 1,2] [--target N] [--repeat R] [--cpu] FILE.ply
// Prints, per thread count (each figure the median of R runs, default 1; wall-clock
// seconds, or with --cpu the process's CPU seconds):
//  - the SOLT time of the file's vertices;
//  - vtkFeatureDistanceField detection (ComputeDistance off) with TRIANGLE_NORMALS and
//    with PLANE_PAIRS, their feature point and polyline counts, and the full filter
//    (triangle normals with the distance field);
//  - vtkBlueNoiseResampler at N points (default: the input's count) without and with
//    FeatureAware, per stage;
//  - vtkResamplingMetrics of the plain result against the file (its triangles when it has
//    any, else its points) with and without ComputeVolume: the difference is the volume
//    step (both volumes, the result's SOLT reconstruction included), shown next to a
//    default vtkSOLTSurface of the same result cloud;
//  - the three ratios: feature-aware / plain resampling, plane pairs / triangle normals
//    detection, volume step / SOLT of the result cloud (and / SOLT of the input).
// It uses only the filters' long-standing API, so it runs against an older build of the
// library too (LD_LIBRARY_PATH) for before/after figures.
// A program, not a test.
#include "vtkBlueNoiseResampler.h"
#include "vtkFeatureDistanceField.h"
#include "vtkResamplingMetrics.h"
#include "vtkSOLTSurface.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace
{
// --cpu: the process's CPU seconds (all threads) instead of wall-clock seconds, for A/B
// comparisons on a machine shared with other jobs (waiting for a core is not counted).
bool UseCpuTime = false;

struct Clock
{
  static double Now()
  {
    if (UseCpuTime)
    {
      timespec ts;
      clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
      return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
  }
};

double Since(double t0)
{
  return Clock::Now() - t0;
}

// The median over `repeat` runs of each figure `run` writes into its vector.
std::vector<double> Median(int repeat, const std::function<std::vector<double>()>& run)
{
  std::vector<std::vector<double>> all;
  for (int r = 0; r < repeat; ++r)
  {
    all.push_back(run());
  }
  std::vector<double> out(all[0].size());
  for (std::size_t k = 0; k < out.size(); ++k)
  {
    std::vector<double> v;
    for (const auto& a : all)
    {
      v.push_back(a[k]);
    }
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    out[k] = v[v.size() / 2];
  }
  return out;
}

vtkSmartPointer<vtkPolyData> Surface(vtkPolyData* cloud, double* seconds)
{
  const double t0 = Clock::Now();
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(cloud);
  solt->Update();
  *seconds = Since(t0);
  return solt->GetOutput();
}

// Detection only: seconds, feature points, polylines.
std::vector<double> Detection(vtkPolyData* surface, int method, bool distance)
{
  const double t0 = Clock::Now();
  vtkNew<vtkFeatureDistanceField> features;
  features->SetInputData(surface);
  features->SetDetectionMethod(method);
  features->SetComputeDistance(distance);
  features->Update();
  return { Since(t0), static_cast<double>(features->GetNumberOfFeaturePoints()),
    static_cast<double>(features->GetNumberOfPolylines()) };
}

// Seconds, candidate and elimination seconds; the output into *out when given.
std::vector<double> Resample(
  vtkPolyData* surface, long long target, bool aware, vtkSmartPointer<vtkPolyData>* out)
{
  const double t0 = Clock::Now();
  vtkNew<vtkBlueNoiseResampler> resampler;
  resampler->SetInputData(surface);
  resampler->SetTargetNumberOfPoints(target);
  resampler->SetFeatureAware(aware);
  resampler->Update();
  const double seconds = Since(t0);
  if (out)
  {
    *out = resampler->GetOutput();
  }
  return { seconds, resampler->GetCandidateTime(), resampler->GetEliminationTime() };
}

// Metrics of `result` against `reference`: seconds with and without the volume step.
std::vector<double> Metrics(vtkPolyData* reference, vtkPolyData* result)
{
  std::vector<double> seconds;
  for (const bool volume : { true, false })
  {
    const double t0 = Clock::Now();
    vtkNew<vtkResamplingMetrics> metrics;
    metrics->SetReferenceData(reference);
    metrics->SetResultData(result);
    metrics->SetComputeVolume(volume);
    metrics->Update();
    seconds.push_back(Since(t0));
  }
  return seconds;
}

std::vector<int> ParseList(const char* text)
{
  std::vector<int> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    values.push_back(std::atoi(item.c_str()));
  }
  return values;
}

void Run(vtkPolyData* file, vtkPolyData* cloud, long long target, int repeat, int t)
{
  vtkSMPTools::Initialize(t);
  double soltTime = 0.0;
  vtkSmartPointer<vtkPolyData> surface;
  soltTime = Median(repeat, [&] {
    double s;
    surface = Surface(cloud, &s);
    return std::vector<double>{ s };
  })[0];
  using TN = std::vector<double>;
  const TN tn = Median(repeat, [&] { return Detection(surface, 0, false); });
  const TN pp = Median(repeat, [&] { return Detection(surface, 1, false); });
  const TN full = Median(repeat, [&] { return Detection(surface, 0, true); });
  vtkSmartPointer<vtkPolyData> plainOut;
  const TN plain = Median(repeat, [&] { return Resample(surface, target, false, &plainOut); });
  const TN aware = Median(repeat, [&] { return Resample(surface, target, true, nullptr); });
  vtkNew<vtkPolyData> resultCloud;
  resultCloud->SetPoints(plainOut->GetPoints());
  const TN resultSolt = Median(repeat, [&] {
    double s;
    Surface(resultCloud, &s);
    return std::vector<double>{ s };
  });
  const bool meshReference = file->GetNumberOfPolys() > 0;
  const TN metrics =
    Median(repeat, [&] { return Metrics(meshReference ? file : cloud, resultCloud); });
  std::printf("threads %d: SOLT %.3f s\n", t, soltTime);
  std::printf("  detection: triangle normals %.3f s (%.0f feature points, %.0f polylines), "
              "plane pairs %.3f s (%.0f, %.0f); with the distance field %.3f s\n",
    tn[0], tn[1], tn[2], pp[0], pp[1], pp[2], full[0]);
  std::printf("  blue noise %lld: plain %.3f s (candidates %.3f, elimination %.3f), "
              "feature-aware %.3f s (detection, distance and candidates %.3f, elimination %.3f)\n",
    target, plain[0], plain[1], plain[2], aware[0], aware[1], aware[2]);
  const double volumeStep = metrics[0] - metrics[1];
  std::printf("  metrics of the plain result against the %s: %.3f s, without the volume %.3f s: "
              "volume step %.3f s; SOLT of the result cloud %.3f s\n",
    meshReference ? "mesh" : "cloud", metrics[0], metrics[1], volumeStep, resultSolt[0]);
  std::printf("  ratios: feature-aware / plain %.2f, plane pairs / triangle normals %.2f, "
              "volume step / SOLT of the result cloud %.2f (/ SOLT of the input %.2f)\n",
    aware[0] / plain[0], pp[0] / tn[0], volumeStep / resultSolt[0], volumeStep / soltTime);
}
} // namespace

int main(int argc, char* argv[])
{
  std::vector<int> threads = { 1, 2 };
  long long target = 0;
  int repeat = 1;
  std::string file;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--threads" && a + 1 < argc)
    {
      threads = ParseList(argv[++a]);
    }
    else if (arg == "--target" && a + 1 < argc)
    {
      target = std::atoll(argv[++a]);
    }
    else if (arg == "--cpu")
    {
      UseCpuTime = true;
    }
    else if (arg == "--repeat" && a + 1 < argc)
    {
      repeat = std::max(1, std::atoi(argv[++a]));
    }
    else
    {
      file = arg;
    }
  }
  if (file.empty())
  {
    std::fprintf(stderr,
      "usage: BenchmarkFeatures [--threads 1,2] [--target N] [--repeat R] [--cpu] FILE.ply\n");
    return 2;
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* mesh = reader->GetOutput();
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(mesh->GetPoints());
  if (!cloud->GetPoints() || cloud->GetNumberOfPoints() == 0)
  {
    std::fprintf(stderr, "error: no points in %s\n", file.c_str());
    return 1;
  }
  if (target <= 0)
  {
    target = cloud->GetNumberOfPoints();
  }
  std::printf("%s: %lld points, %lld triangles, target %lld, medians of %d, %s seconds\n",
    file.c_str(), static_cast<long long>(cloud->GetNumberOfPoints()),
    static_cast<long long>(mesh->GetNumberOfPolys()), target, repeat,
    UseCpuTime ? "CPU" : "wall-clock");
  for (const int t : threads)
  {
    Run(mesh, cloud, target, repeat, t);
  }
  return 0;
}
