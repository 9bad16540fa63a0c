// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of vtkSOLTRemesher on blue-noise resamplings of meshes: topology of the input
// mesh and of the remesh (genus, boundary loops, components, non-manifold edges and
// vertices), points used, triangle quality, remesh wall time.
//   BenchmarkRemesh [--points 20000] [--relax 10] [--seed 0] [--guard G] [--max-hole M]
//                   [--min-mult M] [--gap-edges E] [--no-normals] FILE.ply...
// (the last four: vtkSOLTRemesher's TriangleGuard, MaximumHoleEdges, MinimumMultiplicity,
// GapEdges; their defaults when not given; --no-normals: the resampled points without
// their Normals)
// Each FILE's triangles are resampled by vtkBlueNoiseResampler (the points and relaxation
// given), then remeshed; the remesh is timed alone (median of 3 runs). Prints one
// Markdown table row per file. A program, not a test.
#include "OrientedMesh.h"
#include "vtkBlueNoiseResampler.h"
#include "vtkSOLTRemesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
// The topology of a vtkPolyData's triangles (the core's counters).
solt::MeshTopology TopologyOf(vtkPolyData* mesh)
{
  std::vector<solt::Index> tris;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    for (vtkIdType k = 2; k < npts; ++k) // fan of a polygon
    {
      tris.insert(tris.end(), { static_cast<solt::Index>(ids[0]),
                                static_cast<solt::Index>(ids[k - 1]),
                                static_cast<solt::Index>(ids[k]) });
    }
  }
  return solt::ComputeMeshTopology(tris, static_cast<solt::Index>(mesh->GetNumberOfPoints()));
}

double Field(vtkPolyData* mesh, const char* name)
{
  vtkDataArray* a = mesh->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : -1.0;
}

struct Knobs
{
  double Guard = -1.0;
  int MaxHole = -1, MinMult = -1, GapEdges = -1;
  bool DropNormals = false; // --no-normals: remesh the points alone
};

void Row(const std::string& path, vtkIdType points, int relax, int seed, const Knobs& knobs)
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* input = reader->GetOutput();
  const solt::MeshTopology truth = TopologyOf(input);
  vtkNew<vtkBlueNoiseResampler> resampler;
  resampler->SetInputData(input);
  resampler->SetTargetNumberOfPoints(points);
  resampler->SetRelaxationIterations(relax);
  resampler->SetSeed(seed);
  resampler->Update();
  vtkNew<vtkPolyData> cloud;
  cloud->ShallowCopy(resampler->GetOutput());
  if (knobs.DropNormals)
  {
    vtkNew<vtkPolyData> bare;
    bare->SetPoints(cloud->GetPoints());
    cloud->ShallowCopy(bare);
  }
  std::vector<double> seconds;
  vtkNew<vtkSOLTRemesher> remesher;
  remesher->SetInputData(cloud);
  if (knobs.Guard >= 0.0)
  {
    remesher->SetTriangleGuard(knobs.Guard);
  }
  if (knobs.MaxHole >= 0)
  {
    remesher->SetMaximumHoleEdges(knobs.MaxHole);
  }
  if (knobs.MinMult >= 0)
  {
    remesher->SetMinimumMultiplicity(knobs.MinMult);
  }
  if (knobs.GapEdges >= 0)
  {
    remesher->SetGapEdges(knobs.GapEdges);
  }
  for (int run = 0; run < 3; ++run)
  {
    remesher->Modified();
    const auto t0 = std::chrono::steady_clock::now();
    remesher->Update();
    seconds.push_back(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(seconds.begin(), seconds.end());
  std::fprintf(stderr,
    "%s: last run: candidates %.3f s, selection %.3f s, repairs %.3f s, finish %.3f s\n",
    path.c_str(), remesher->GetCandidateTime(), remesher->GetSelectionTime(),
    remesher->GetRepairTime(), remesher->GetFinishTime());
  vtkPolyData* mesh = remesher->GetOutput();
  const solt::MeshTopology topo = TopologyOf(mesh);
  vtkDataArray* angles = mesh->GetCellData()->GetArray("MinimumAngle");
  std::vector<double> a;
  for (vtkIdType t = 0; angles && t < angles->GetNumberOfTuples(); ++t)
  {
    a.push_back(angles->GetTuple1(t));
  }
  std::sort(a.begin(), a.end());
  const double above20 = a.empty()
    ? 0.0
    : 100.0 * static_cast<double>(a.end() - std::upper_bound(a.begin(), a.end(), 20.0)) /
      static_cast<double>(a.size());
  const std::string name = path.substr(path.find_last_of('/') + 1);
  std::printf("| %s | %g / %lld / %lld | %lld | %g | %lld | %lld | %lld / %lld | %lld | %lld | "
              "%lld | %.1f | %.1f | %.3f |\n",
    name.c_str(), truth.Genus, static_cast<long long>(truth.BoundaryLoops),
    static_cast<long long>(truth.Components), static_cast<long long>(cloud->GetNumberOfPoints()),
    topo.Genus, static_cast<long long>(topo.BoundaryLoops),
    static_cast<long long>(topo.Components), static_cast<long long>(topo.NonManifoldEdges),
    static_cast<long long>(topo.NonManifoldVertices),
    static_cast<long long>(cloud->GetNumberOfPoints() - topo.UsedPoints),
    static_cast<long long>(Field(mesh, "HolesFilled")),
    static_cast<long long>(Field(mesh, "InsertedPoints")), a.empty() ? 0.0 : a.front(), above20,
    seconds[1]);
  std::fflush(stdout);
}
} // namespace

int main(int argc, char* argv[])
{
  vtkIdType points = 20000;
  int relax = 10, seed = 0;
  std::vector<std::string> files;
  Knobs knobs;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--no-normals")
    {
      knobs.DropNormals = true;
    }
    else if (arg == "--guard" && i + 1 < argc)
    {
      knobs.Guard = std::atof(argv[++i]);
    }
    else if ((arg == "--max-hole" || arg == "--min-mult" || arg == "--gap-edges") && i + 1 < argc)
    {
      const int v = std::atoi(argv[++i]);
      int& knob = arg == "--max-hole" ? knobs.MaxHole
        : arg == "--min-mult"         ? knobs.MinMult
                                      : knobs.GapEdges;
      knob = v;
    }
    else if ((arg == "--points" || arg == "--relax" || arg == "--seed") && i + 1 < argc)
    {
      const long long v = std::atoll(argv[++i]);
      if (arg == "--points")
      {
        points = static_cast<vtkIdType>(v);
      }
      else
      {
        (arg == "--relax" ? relax : seed) = static_cast<int>(v);
      }
    }
    else
    {
      files.push_back(arg);
    }
  }
  if (files.empty())
  {
    std::fprintf(stderr,
      "usage: BenchmarkRemesh [--points N] [--relax N] [--seed N] [--guard G] [--max-hole M] "
      "[--min-mult M] [--gap-edges E] [--no-normals] FILE.ply...\n");
    return 2;
  }
  std::printf("| mesh (genus / loops / components) | points | genus | loops | components | "
              "non-manifold edges / vertices | unused | holes filled | inserted | min angle | "
              "%% above 20 deg | remesh s |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& f : files)
  {
    Row(f, points, relax, seed, knobs);
  }
  return 0;
}
