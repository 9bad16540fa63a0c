// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of vtkSOLTRemesher on blue-noise resamplings of meshes: topology of the input
// mesh and of the remesh (genus, boundary loops, components, non-manifold edges and
// vertices), points used, triangle quality, remesh wall time.
//   BenchmarkRemesh [--points 20000] [--relax 10] [--seed 0] [--guard G] [--max-hole M]
//                   [--min-mult M] [--gap-edges E] [--neighbors K] [--no-normals] [--cpu]
//                   [--runs R] FILE.ply...
// (the last five: vtkSOLTRemesher's TriangleGuard, MaximumHoleEdges, MinimumMultiplicity,
// GapEdges, NumberOfNeighbors; their defaults when not given; --no-normals: the resampled points without
// their Normals; --cpu: a last column with the remesh's process CPU seconds, all threads,
// median of the runs; --runs R: R timed runs instead of 3)
// Each FILE's triangles are resampled by vtkBlueNoiseResampler (the points and relaxation
// given), then remeshed; the remesh is timed alone (median of 3 runs; stderr also gives
// the fastest). Prints one
// Markdown table row per file, with the two-sided Hausdorff distance between the remesh
// and FILE in output spacings h (the resampled points' mean nearest-neighbour distance):
// the largest distance from either surface (its vertices and 100,000 stratified
// area-uniform samples) to the other (exact point-triangle distances). A program, not a
// test.
//   --save DIR: also writes DIR/NAME-points.ply (the resampled points with their Normals,
//     the peers' input) and DIR/NAME-ours.ply (the remesh);
//   --json FILE: appends one JSON object per row to FILE (the remesh benchmark's driver,
//     Testing/Benchmarks/Remesh/remesh_benchmark.py, reads it);
//   --measure REFERENCE.ply MESH.ply POINTS.ply [--seconds S] [--method NAME]: instead,
//     the same counters of any MESH (a peer's) against REFERENCE, h from POINTS.
#include "OrientedMesh.h"
#include "SurfaceSampler.h"
#include "TriangleGrid.h"
#include "vtkBlueNoiseResampler.h"
#include "vtkSOLTRemesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace
{
// The process's CPU time (all threads), seconds.
double CpuSeconds()
{
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string Fixed(double x)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", x);
  return text;
}

// A vtkPolyData's polygons as a triangle list (fans of polygons), and its points.
std::vector<solt::Index> TriangleList(vtkPolyData* mesh)
{
  std::vector<solt::Index> tris;
  vtkCellArray* polys = mesh->GetPolys();
  if (!polys) // an unreadable or empty peer mesh
  {
    return tris;
  }
  vtkIdType npts;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    for (vtkIdType k = 2; k < npts; ++k)
    {
      tris.insert(tris.end(), { static_cast<solt::Index>(ids[0]),
                                static_cast<solt::Index>(ids[k - 1]),
                                static_cast<solt::Index>(ids[k]) });
    }
  }
  return tris;
}

std::vector<double> PointList(vtkPolyData* mesh)
{
  std::vector<double> xyz(3 * static_cast<std::size_t>(mesh->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    mesh->GetPoint(i, xyz.data() + 3 * i);
  }
  return xyz;
}

// The topology of a vtkPolyData's triangles (the core's counters).
solt::MeshTopology TopologyOf(vtkPolyData* mesh)
{
  return solt::ComputeMeshTopology(
    TriangleList(mesh), static_cast<solt::Index>(mesh->GetNumberOfPoints()));
}

double Field(vtkPolyData* mesh, const char* name)
{
  vtkDataArray* a = mesh->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : -1.0;
}

// The mean distance from each point to its nearest other point.
double MeanSpacing(vtkPolyData* cloud)
{
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  const vtkIdType n = cloud->GetNumberOfPoints();
  std::vector<double> d(static_cast<std::size_t>(n), 0.0);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    vtkNew<vtkIdList> ids;
    for (vtkIdType i = begin; i < end; ++i)
    {
      double x[3], y[3];
      cloud->GetPoint(i, x);
      locator->FindClosestNPoints(2, x, ids);
      cloud->GetPoint(ids->GetId(ids->GetNumberOfIds() - 1), y);
      d[i] = std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
    }
  });
  double sum = 0.0;
  for (double v : d)
  {
    sum += v;
  }
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

// The largest distance from surface A (its vertices and `samples` stratified area-uniform
// points) to surface B (exact point-triangle distances); infinity when B has no triangle.
double DirectedHausdorff(const std::vector<double>& pa, const std::vector<solt::Index>& ta,
  const std::vector<double>& pb, const std::vector<solt::Index>& tb, std::int64_t samples)
{
  if (tb.empty())
  {
    return std::numeric_limits<double>::infinity();
  }
  const solt::TriangleGrid grid(pb.data(), tb.data(), static_cast<std::int64_t>(tb.size() / 3));
  const solt::SurfaceSampler sampler(
    pa.data(), ta.data(), static_cast<std::int64_t>(ta.size() / 3));
  std::vector<char> used(pa.size() / 3, 0);
  for (solt::Index v : ta)
  {
    used[v] = 1;
  }
  const std::int64_t nv = static_cast<std::int64_t>(used.size());
  const std::int64_t ns = sampler.GetNumberOfUsableTriangles() > 0 ? samples : 0;
  std::vector<double> d(static_cast<std::size_t>(nv + ns), 0.0);
  vtkSMPTools::For(0, nv + ns, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t i = begin; i < end; ++i)
    {
      double x[3], bary[3];
      std::int64_t t;
      if (i < nv)
      {
        if (!used[i])
        {
          continue; // a point in no triangle is not on surface A
        }
        std::copy_n(pa.data() + 3 * i, 3, x);
      }
      else
      {
        sampler.SampleStratified(7, i - nv, ns, &t, bary, x);
      }
      d[i] = std::sqrt(grid.Closest(x));
    }
  });
  return d.empty() ? 0.0 : *std::max_element(d.begin(), d.end());
}

// Everything a row reports about one mesh.
struct Measures
{
  solt::MeshTopology Topology;
  double HausdorffToMesh = 0.0, HausdorffFromMesh = 0.0; // in data units
  double MinAngle = 0.0, Above20 = 0.0, Above30 = 0.0;
  vtkIdType Triangles = 0;
};

Measures Measure(vtkPolyData* mesh, vtkPolyData* reference)
{
  Measures m;
  const std::vector<solt::Index> tris = TriangleList(mesh);
  const std::vector<double> xyz = PointList(mesh);
  m.Topology =
    solt::ComputeMeshTopology(tris, static_cast<solt::Index>(mesh->GetNumberOfPoints()));
  m.Triangles = static_cast<vtkIdType>(tris.size() / 3);
  std::vector<double> a;
  for (std::size_t t = 0; t < tris.size(); t += 3)
  {
    a.push_back(solt::MinimumAngleDegrees(xyz.data() + 3 * static_cast<std::size_t>(tris[t]),
      xyz.data() + 3 * static_cast<std::size_t>(tris[t + 1]),
      xyz.data() + 3 * static_cast<std::size_t>(tris[t + 2])));
  }
  std::sort(a.begin(), a.end());
  auto above = [&a](double limit) {
    const auto count = a.end() - std::upper_bound(a.begin(), a.end(), limit);
    return a.empty() ? 0.0 : 100.0 * static_cast<double>(count) / static_cast<double>(a.size());
  };
  m.MinAngle = a.empty() ? 0.0 : a.front();
  m.Above20 = above(20.0);
  m.Above30 = above(30.0);
  const std::vector<solt::Index> refTris = TriangleList(reference);
  const std::vector<double> refXYZ = PointList(reference);
  m.HausdorffToMesh = DirectedHausdorff(refXYZ, refTris, xyz, tris, 100000);
  m.HausdorffFromMesh = DirectedHausdorff(xyz, tris, refXYZ, refTris, 100000);
  return m;
}

// Binary little-endian PLY: float x y z [nx ny nz] per point, int triangles.
void WritePLY(const std::string& path, vtkPolyData* data, bool withNormals, bool withFaces)
{
  vtkDataArray* normals = withNormals ? data->GetPointData()->GetNormals() : nullptr;
  if (withNormals && !normals)
  {
    normals = data->GetPointData()->GetArray("Normals");
  }
  const std::vector<solt::Index> tris =
    withFaces ? TriangleList(data) : std::vector<solt::Index>();
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << data->GetNumberOfPoints()
      << "\nproperty float x\nproperty float y\nproperty float z\n"
      << (normals ? "property float nx\nproperty float ny\nproperty float nz\n" : "")
      << "element face " << tris.size() / 3 << "\nproperty list uchar int vertex_indices\n"
      << "end_header\n";
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double x[6] = { 0, 0, 0, 0, 0, 0 };
    data->GetPoint(i, x);
    if (normals)
    {
      normals->GetTuple(i, x + 3);
    }
    for (int c = 0; c < (normals ? 6 : 3); ++c)
    {
      const float v = static_cast<float>(x[c]);
      out.write(reinterpret_cast<const char*>(&v), sizeof(v));
    }
  }
  for (std::size_t t = 0; t < tris.size(); t += 3)
  {
    const unsigned char three = 3;
    out.write(reinterpret_cast<const char*>(&three), 1);
    out.write(reinterpret_cast<const char*>(tris.data() + t), 3 * sizeof(solt::Index));
  }
  if (!out)
  {
    std::fprintf(stderr, "BenchmarkRemesh: could not write %s\n", path.c_str());
    std::exit(1);
  }
}

vtkSmartPointer<vtkPolyData> ReadPLY(const std::string& path)
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> data = reader->GetOutput();
  if (!data || data->GetNumberOfPoints() == 0)
  {
    std::fprintf(stderr, "BenchmarkRemesh: %s: no points (unreadable or empty)\n", path.c_str());
    std::exit(1);
  }
  return data;
}

std::string BaseName(const std::string& path)
{
  const std::string name = path.substr(path.find_last_of('/') + 1);
  return name.substr(0, name.find_last_of('.'));
}

// One JSON object (a line) of a row's figures.
void AppendJson(const std::string& file, const std::string& dataset, const std::string& method,
  vtkIdType points, double h, double seconds, const solt::MeshTopology& truth, const Measures& m)
{
  if (file.empty())
  {
    return;
  }
  std::ofstream out(file, std::ios::app);
  auto number = [](double v) { // JSON has no infinity (a peer's empty mesh) nor NaN
    char text[32];
    std::snprintf(text, sizeof(text), "%.6g", v);
    return std::isfinite(v) ? std::string(text) : std::string("null");
  };
  char line[1024];
  std::snprintf(line, sizeof(line),
    "{\"dataset\": \"%s\", \"method\": \"%s\", \"points\": %lld, \"spacing\": %.9g, "
    "\"seconds\": %.6f, \"truth\": {\"genus\": %g, \"loops\": %lld, \"components\": %lld}, "
    "\"triangles\": %lld, \"genus\": %g, \"loops\": %lld, \"components\": %lld, "
    "\"non_manifold_edges\": %lld, \"non_manifold_vertices\": %lld, \"unused\": %lld, "
    "\"hausdorff_h\": %s, \"hausdorff_to_mesh_h\": %s, \"hausdorff_from_mesh_h\": %s, "
    "\"min_angle\": %.4g, \"above20\": %.4g, \"above30\": %.4g}\n",
    dataset.c_str(), method.c_str(), static_cast<long long>(points), h, seconds, truth.Genus,
    static_cast<long long>(truth.BoundaryLoops), static_cast<long long>(truth.Components),
    static_cast<long long>(m.Triangles), m.Topology.Genus,
    static_cast<long long>(m.Topology.BoundaryLoops), static_cast<long long>(m.Topology.Components),
    static_cast<long long>(m.Topology.NonManifoldEdges),
    static_cast<long long>(m.Topology.NonManifoldVertices),
    static_cast<long long>(points - m.Topology.UsedPoints),
    number(std::max(m.HausdorffToMesh, m.HausdorffFromMesh) / h).c_str(),
    number(m.HausdorffToMesh / h).c_str(), number(m.HausdorffFromMesh / h).c_str(), m.MinAngle,
    m.Above20, m.Above30);
  out << line;
}

struct Knobs
{
  double Guard = -1.0;
  int MaxHole = -1, MinMult = -1, GapEdges = -1, Neighbors = -1;
  bool DropNormals = false; // --no-normals: remesh the points alone
  bool Cpu = false;          // --cpu: also the remesh's process CPU time (all threads)
  int Runs = 3;              // --runs R: remesh runs timed (the median is reported)
  std::string SaveDir, JsonFile;
};

void Configure(vtkSOLTRemesher* remesher, const Knobs& knobs)
{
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
  if (knobs.Neighbors >= 0)
  {
    remesher->SetNumberOfNeighbors(knobs.Neighbors);
  }
}

void Row(const std::string& path, vtkIdType points, int relax, int seed, const Knobs& knobs)
{
  vtkSmartPointer<vtkPolyData> input = ReadPLY(path);
  const solt::MeshTopology truth = TopologyOf(input);
  vtkNew<vtkBlueNoiseResampler> resampler;
  resampler->SetInputData(input);
  resampler->SetTargetNumberOfPoints(points);
  resampler->SetRelaxationIterations(relax);
  resampler->SetSeed(seed);
  resampler->Update();
  vtkNew<vtkPolyData> cloud;
  cloud->ShallowCopy(resampler->GetOutput());
  const std::string name = BaseName(path);
  if (!knobs.SaveDir.empty())
  {
    WritePLY(knobs.SaveDir + "/" + name + "-points.ply", cloud, true, false);
  }
  if (knobs.DropNormals)
  {
    vtkNew<vtkPolyData> bare;
    bare->SetPoints(cloud->GetPoints());
    cloud->ShallowCopy(bare);
  }
  std::vector<double> seconds, cpu;
  vtkNew<vtkSOLTRemesher> remesher;
  remesher->SetInputData(cloud);
  Configure(remesher, knobs);
  for (int run = 0; run < knobs.Runs; ++run)
  {
    remesher->Modified();
    const double c0 = CpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    remesher->Update();
    seconds.push_back(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    cpu.push_back(CpuSeconds() - c0);
  }
  std::sort(seconds.begin(), seconds.end());
  std::sort(cpu.begin(), cpu.end());
  const double wall = seconds[seconds.size() / 2], cpuMedian = cpu[cpu.size() / 2];
  std::fprintf(stderr, "%s: remesh wall min %.4f median %.4f s, CPU min %.4f median %.4f s\n",
    path.c_str(), seconds.front(), wall, cpu.front(), cpuMedian);
  std::fprintf(stderr,
    "%s: last run: candidates %.3f s, selection %.3f s, repairs %.3f s, finish %.3f s\n",
    path.c_str(), remesher->GetCandidateTime(), remesher->GetSelectionTime(),
    remesher->GetRepairTime(), remesher->GetFinishTime());
  vtkPolyData* mesh = remesher->GetOutput();
  if (!knobs.SaveDir.empty())
  {
    WritePLY(knobs.SaveDir + "/" + name + "-ours.ply", mesh, false, true);
  }
  const Measures m = Measure(mesh, input);
  const double h = MeanSpacing(cloud);
  const solt::MeshTopology& topo = m.Topology;
  std::printf("| %s | %g / %lld / %lld | %lld | %g | %lld | %lld | %lld / %lld | %lld | %lld | "
              "%lld | %.2f | %.1f | %.1f | %.1f | %.3f |%s\n",
    path.substr(path.find_last_of('/') + 1).c_str(), truth.Genus,
    static_cast<long long>(truth.BoundaryLoops), static_cast<long long>(truth.Components),
    static_cast<long long>(cloud->GetNumberOfPoints()), topo.Genus,
    static_cast<long long>(topo.BoundaryLoops), static_cast<long long>(topo.Components),
    static_cast<long long>(topo.NonManifoldEdges), static_cast<long long>(topo.NonManifoldVertices),
    static_cast<long long>(cloud->GetNumberOfPoints() - topo.UsedPoints),
    static_cast<long long>(Field(mesh, "HolesFilled")),
    static_cast<long long>(Field(mesh, "InsertedPoints")),
    std::max(m.HausdorffToMesh, m.HausdorffFromMesh) / h, m.MinAngle, m.Above20, m.Above30,
    wall, knobs.Cpu ? (" " + Fixed(cpuMedian) + " |").c_str() : "");
  std::fflush(stdout);
  AppendJson(knobs.JsonFile, name, "ours", cloud->GetNumberOfPoints(), h, wall, truth, m);
}

// --measure: the same figures for a peer's mesh.
int MeasureOnly(const std::string& referencePath, const std::string& meshPath,
  const std::string& pointsPath, const std::string& method, double seconds, const Knobs& knobs)
{
  vtkSmartPointer<vtkPolyData> reference = ReadPLY(referencePath);
  vtkSmartPointer<vtkPolyData> points = ReadPLY(pointsPath);
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(meshPath.c_str());
  reader->Update();
  vtkPolyData* mesh = reader->GetOutput();
  const double h = MeanSpacing(points);
  const Measures m = Measure(mesh, reference);
  std::printf("%s %s: %lld triangles, genus %g, %lld loops, %lld components, %lld / %lld "
              "non-manifold edges / vertices, Hausdorff %.2f h, min angle %.1f, %.1f%% above 20\n",
    BaseName(referencePath).c_str(), method.c_str(), static_cast<long long>(m.Triangles),
    m.Topology.Genus, static_cast<long long>(m.Topology.BoundaryLoops),
    static_cast<long long>(m.Topology.Components),
    static_cast<long long>(m.Topology.NonManifoldEdges),
    static_cast<long long>(m.Topology.NonManifoldVertices),
    std::max(m.HausdorffToMesh, m.HausdorffFromMesh) / h, m.MinAngle, m.Above20);
  AppendJson(knobs.JsonFile, BaseName(referencePath), method, mesh->GetNumberOfPoints(), h,
    seconds, TopologyOf(reference), m);
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  vtkIdType points = 20000;
  int relax = 10, seed = 0;
  std::vector<std::string> files, measure;
  std::string method = "peer";
  double seconds = 0.0;
  Knobs knobs;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--no-normals")
    {
      knobs.DropNormals = true;
    }
    else if (arg == "--cpu")
    {
      knobs.Cpu = true;
    }
    else if (arg == "--runs" && i + 1 < argc)
    {
      knobs.Runs = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--guard" && i + 1 < argc)
    {
      knobs.Guard = std::atof(argv[++i]);
    }
    else if ((arg == "--max-hole" || arg == "--min-mult" || arg == "--gap-edges" ||
               arg == "--neighbors") &&
      i + 1 < argc)
    {
      const int v = std::atoi(argv[++i]);
      int& knob = arg == "--max-hole" ? knobs.MaxHole
        : arg == "--min-mult"         ? knobs.MinMult
        : arg == "--neighbors"        ? knobs.Neighbors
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
    else if ((arg == "--save" || arg == "--json" || arg == "--method") && i + 1 < argc)
    {
      (arg == "--save" ? knobs.SaveDir : arg == "--json" ? knobs.JsonFile : method) = argv[++i];
    }
    else if (arg == "--seconds" && i + 1 < argc)
    {
      seconds = std::atof(argv[++i]);
    }
    else if (arg == "--measure" && i + 3 < argc)
    {
      measure.assign(argv + i + 1, argv + i + 4);
      i += 3;
    }
    else
    {
      files.push_back(arg);
    }
  }
  if (measure.size() == 3)
  {
    return MeasureOnly(measure[0], measure[1], measure[2], method, seconds, knobs);
  }
  if (files.empty())
  {
    std::fprintf(stderr,
      "usage: BenchmarkRemesh [--points N] [--relax N] [--seed N] [--guard G] [--max-hole M] "
      "[--min-mult M] [--gap-edges E] [--neighbors K] [--no-normals] [--cpu] "
      "[--runs R] [--save DIR] "
      "[--json FILE] FILE.ply...\n"
      "       BenchmarkRemesh --measure REFERENCE.ply MESH.ply POINTS.ply [--method NAME] "
      "[--seconds S] [--json FILE]\n");
    return 2;
  }
  std::printf("| mesh (genus / loops / components) | points | genus | loops | components | "
              "non-manifold edges / vertices | unused | holes filled | inserted | Hausdorff h | "
              "min angle | %% above 20 deg | %% above 30 deg | remesh s |%s\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|%s\n",
    knobs.Cpu ? " remesh CPU s |" : "", knobs.Cpu ? "---|" : "");
  for (const std::string& f : files)
  {
    Row(f, points, relax, seed, knobs);
  }
  return 0;
}
