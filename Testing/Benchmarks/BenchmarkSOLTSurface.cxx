// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of the SOLT stage (vtkSOLTSurface): wall time per stage and peak memory, for
// each thread count, on the vertices of PLY files given on the command line.
//   BenchmarkSOLTSurface [--threads 1,2] [--repeat 3] [--order file,shuffled]
//                        [--sample N] FILE.ply...
// --order: the points in file order and/or shuffled (a fixed random permutation: the
// filter's result does not change, its time shows what the internal spatial order saves).
// --sample N: instead of the vertices, N points drawn uniformly on the file's triangles
// (area-weighted, independent draws: a random order), fixed seed.
// Prints one line per (file, order, threads): median seconds of each stage over the
// repeats, microseconds per point, and the peak resident memory added by the SOLT stage
// (Linux VmHWM, reset before each run through /proc/self/clear_refs, minus VmRSS before
// the run; the largest over the repeats) in bytes per input point. A program, not a test.
#include "vtkSOLTSurface.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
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

// n points drawn uniformly on the triangles of mesh (empty without triangles).
vtkSmartPointer<vtkPoints> SampleSurface(vtkPolyData* mesh, vtkIdType n)
{
  std::vector<vtkIdType> tris;
  std::vector<double> cdf;
  vtkIdType npts;
  const vtkIdType* ids;
  double total = 0.0;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      double a[3], b[3], c[3], u[3], v[3];
      mesh->GetPoint(ids[0], a);
      mesh->GetPoint(ids[k], b);
      mesh->GetPoint(ids[k + 1], c);
      for (int d = 0; d < 3; ++d)
      {
        u[d] = b[d] - a[d];
        v[d] = c[d] - a[d];
      }
      const double cx = u[1] * v[2] - u[2] * v[1], cy = u[2] * v[0] - u[0] * v[2],
                   cz = u[0] * v[1] - u[1] * v[0];
      total += 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
      cdf.push_back(total);
      tris.insert(tris.end(), { ids[0], ids[k], ids[k + 1] });
    }
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  if (cdf.empty())
  {
    return points;
  }
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const std::size_t t = std::lower_bound(cdf.begin(), cdf.end(), unit(rng) * total) - cdf.begin();
    double r1 = unit(rng), r2 = unit(rng);
    if (r1 + r2 > 1.0)
    {
      r1 = 1.0 - r1;
      r2 = 1.0 - r2;
    }
    double a[3], b[3], c[3], x[3];
    mesh->GetPoint(tris[3 * std::min(t, cdf.size() - 1)], a);
    mesh->GetPoint(tris[3 * std::min(t, cdf.size() - 1) + 1], b);
    mesh->GetPoint(tris[3 * std::min(t, cdf.size() - 1) + 2], c);
    for (int d = 0; d < 3; ++d)
    {
      x[d] = a[d] + r1 * (b[d] - a[d]) + r2 * (c[d] - a[d]);
    }
    points->SetPoint(i, x);
  }
  return points;
}

// The points in a fixed random order (Fisher-Yates on a fixed-seed generator).
vtkSmartPointer<vtkPoints> Shuffled(vtkPoints* in)
{
  const vtkIdType n = in->GetNumberOfPoints();
  std::vector<vtkIdType> perm(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    perm[i] = i;
  }
  std::mt19937_64 rng(1);
  for (vtkIdType i = n - 1; i > 0; --i)
  {
    std::swap(perm[i], perm[static_cast<vtkIdType>(rng() % static_cast<std::uint64_t>(i + 1))]);
  }
  auto out = vtkSmartPointer<vtkPoints>::New();
  out->SetDataType(in->GetDataType());
  out->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    out->SetPoint(i, in->GetPoint(perm[i]));
  }
  return out;
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
} // namespace

int main(int argc, char* argv[])
{
  std::vector<int> threads = { 1, 2 };
  int repeat = 3;
  vtkIdType sample = 0;
  std::vector<std::string> orders = { "file" };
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
    else if (arg == "--order" && a + 1 < argc)
    {
      orders.clear();
      std::stringstream ss(argv[++a]);
      std::string o;
      while (std::getline(ss, o, ','))
      {
        orders.push_back(o);
      }
    }
    else if (arg == "--sample" && a + 1 < argc)
    {
      sample = std::atoll(argv[++a]);
    }
    else
    {
      files.push_back(arg);
    }
  }
  if (files.empty())
  {
    std::fprintf(stderr,
      "usage: BenchmarkSOLTSurface [--threads 1,2] [--repeat 3] "
      "[--order file,shuffled] [--sample N] FILE.ply...\n");
    return 2;
  }
  // ParaView's VTK defaults to the sequential backend; use threads where available.
  vtkSMPTools::SetBackend("STDThread");
  std::printf("backend %s\n", vtkSMPTools::GetBackend());
  std::printf("%-28s %9s %-8s %3s %8s %8s %8s %8s %8s %8s %8s %8s %9s %8s %8s\n", "file", "points",
    "order", "thr", "total_s", "order_s", "nbrs_s", "pca_s", "outl_s", "fans_s", "merge_s",
    "orient_s", "triangles", "us/pt", "peak_B/pt");
  for (const auto& file : files)
  {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkSmartPointer<vtkPoints> filePoints = reader->GetOutput()->GetPoints();
    if (sample > 0)
    {
      filePoints = SampleSurface(reader->GetOutput(), sample);
    }
    const vtkIdType n = filePoints ? filePoints->GetNumberOfPoints() : 0;
    if (n == 0)
    {
      std::fprintf(stderr, "%s: no points (or no triangles to sample)\n", file.c_str());
      return 1;
    }
    std::string name = file.substr(file.find_last_of('/') + 1);
    for (const auto& order : orders)
    {
      vtkNew<vtkPolyData> cloud;
      cloud->SetPoints(order == "shuffled" ? Shuffled(filePoints).Get() : filePoints.Get());
      const char* orderName =
        sample > 0 ? (order == "shuffled" ? "shuffled" : "sampled") : order.c_str();
      for (int t : threads)
      {
        vtkSMPTools::Initialize(t);
        std::vector<double> total, ord, nb, pca, outl, fans, merge, orient, peak;
        vtkIdType tris = 0;
        for (int r = 0; r < repeat; ++r)
        {
          vtkNew<vtkSOLTSurface> solt;
          solt->SetInputData(cloud);
          ResetPeak();
          const long before = ReadStatusKiB("VmRSS:");
          const auto t0 = std::chrono::steady_clock::now();
          solt->Update();
          total.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
          peak.push_back(1024.0 * (ReadStatusKiB("VmHWM:") - before) / n);
          ord.push_back(solt->GetOrderTime());
          nb.push_back(solt->GetNeighborsTime());
          pca.push_back(solt->GetTangentPlaneTime());
          outl.push_back(solt->GetOutlierTime());
          fans.push_back(solt->GetFanTime());
          merge.push_back(solt->GetMergeTime());
          orient.push_back(solt->GetOrientationTime());
          tris = solt->GetOutput()->GetNumberOfCells();
        }
        std::printf("%-28s %9lld %-8s %3d %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f "
                    "%9lld %8.2f %8.0f\n",
          name.c_str(), static_cast<long long>(n), orderName, t, Median(total), Median(ord),
          Median(nb), Median(pca), Median(outl), Median(fans), Median(merge), Median(orient),
          static_cast<long long>(tris), 1e6 * Median(total) / n, Median(peak));
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
