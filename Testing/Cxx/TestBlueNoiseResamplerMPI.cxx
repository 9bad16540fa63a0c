// SPDX-License-Identifier: BSD-3-Clause
// vtkBlueNoiseResampler on real MPI ranks (ctest runs it under mpirun -np 2..4): every rank
// holds a piece of the same surface (compact sectors, scattered triangles, all on one
// rank, an empty piece, or the distributed SOLT of a cloud), runs the filter with the
// world controller, and rank 0 compares the union of the ranks' points with a
// one-process run: the exact count, no point twice, the smallest pair distance (across
// borders too) against the one-process one, uniformity and coverage. Exit status 0 on
// every rank when every check passes.
//
// With arguments `cloud.ply target [threads per rank]` it measures instead (no checks):
// SOLT Surface and the resampler on the cloud split over the ranks, against one process on
// rank 0, and prints the figures of docs/design/distributed.md.
#include "AnalyticShapes.h"
#include "TestData.h"
#include "SOLTControllerCommunicator.h"
#include "Stopwatch.h"
#include "vtkBlueNoiseResampler.h"
#include "vtkResamplingMetrics.h"
#include "vtkSOLTSurface.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace
{
int Failures = 0;

void Check(bool ok, const std::string& what)
{
  if (!ok && ++Failures <= 30)
  {
    std::fprintf(stderr, "FAILED: %s\n", what.c_str());
  }
}

// The triangles of `mesh` that `keep(t)` selects, with the points they use.
vtkSmartPointer<vtkPolyData> Piece(const solt_test::Mesh& mesh, const std::function<bool(int)>& keep)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  std::map<int, vtkIdType> id;
  const int nt = static_cast<int>(mesh.Triangles.size() / 3);
  for (int t = 0; t < nt; ++t)
  {
    if (!keep(t))
    {
      continue;
    }
    vtkIdType v[3];
    for (int k = 0; k < 3; ++k)
    {
      const int p = mesh.Triangles[3 * t + k];
      auto it = id.find(p);
      if (it == id.end())
      {
        it = id.emplace(p, points->InsertNextPoint(&mesh.Points[3 * p])).first;
      }
      v[k] = it->second;
    }
    polys->InsertNextCell(3, v);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

struct Figures
{
  std::vector<std::array<double, 3>> Points;
  double Reported = 0.0; // the MinimumDistance field data (the same on every rank)
  double Smallest = 0.0; // brute force over all points
  double Uniformity = 0.0, Coverage = 0.0;
  std::int64_t Duplicates = 0;
};

double SmallestPair(const std::vector<std::array<double, 3>>& p)
{
  // Sorted by x: a sweep that stops once the x gap exceeds the best distance.
  std::vector<std::array<double, 3>> s(p);
  std::sort(s.begin(), s.end());
  double best = HUGE_VAL;
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    for (std::size_t j = i + 1; j < s.size() && s[j][0] - s[i][0] < best; ++j)
    {
      const double dx = s[j][0] - s[i][0], dy = s[j][1] - s[i][1], dz = s[j][2] - s[i][2];
      best = std::min(best, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
  }
  return best;
}

void Measure(vtkPolyData* reference, Figures& f)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& x : f.Points)
  {
    points->InsertNextPoint(x.data());
  }
  pd->SetPoints(points);
  std::vector<std::array<double, 3>> sorted(f.Points);
  std::sort(sorted.begin(), sorted.end());
  f.Duplicates = std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end() ? 0 : 1;
  f.Smallest = SmallestPair(f.Points);
  vtkNew<vtkResamplingMetrics> metrics;
  metrics->SetComputeVolume(false);
  metrics->SetCoverageSamples(100000);
  metrics->SetReferenceData(reference);
  metrics->SetResultData(pd);
  metrics->Update();
  vtkTable* t = vtkTable::SafeDownCast(metrics->GetOutputDataObject(0));
  f.Uniformity = t->GetColumnByName("Uniformity")->GetVariantValue(0).ToDouble();
  f.Coverage = t->GetColumnByName("Coverage")->GetVariantValue(0).ToDouble();
}

solt::Bytes Pack(vtkPolyData* out)
{
  solt::Bytes mine;
  vtkDataArray* md = out->GetFieldData()->GetArray("MinimumDistance");
  const double reported = md ? md->GetTuple1(0) : -1.0;
  solt::AppendBytes(mine, reported);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    solt::AppendBytes(mine, x, 3);
  }
  return mine;
}

Figures Unpack(const std::vector<solt::Bytes>& all)
{
  Figures f;
  f.Reported = -1.0;
  for (const solt::Bytes& b : all)
  {
    solt::ByteReader reader(b);
    const double r = reader.Read<double>();
    f.Reported = std::max(f.Reported, r);
    while (!reader.AtEnd() && reader.Ok())
    {
      std::array<double, 3> x;
      reader.Read(x.data(), 3);
      f.Points.push_back(x);
    }
  }
  return f;
}

// The ranks' outputs together (collective).
Figures Gather(SOLTControllerCommunicator& comm, vtkPolyData* out)
{
  std::vector<solt::Bytes> all;
  comm.AllGather(Pack(out), all);
  return Unpack(all);
}

struct Mode
{
  std::string Name;
  std::function<void(vtkBlueNoiseResampler*)> Apply;
  bool Exact;           // the count is exact
  double Distance = 0.0; // the distance mode's guarantee
};

std::vector<Mode> Modes(double distance)
{
  return {
    { "count", [](vtkBlueNoiseResampler*) {}, true },
    { "count, no refinement", [](vtkBlueNoiseResampler* f) { f->SetRefinementIterations(0); },
      true },
    { "distance",
      [distance](vtkBlueNoiseResampler* f) {
        f->SetSamplingModeToBlueNoiseDistance();
        f->SetMinimumDistance(distance);
      },
      false, distance },
    { "random", [](vtkBlueNoiseResampler* f) { f->SetSamplingModeToRandom(); }, true },
    { "count, relaxed", [](vtkBlueNoiseResampler* f) { f->SetRelaxationIterations(10); }, true },
  };
}

vtkSmartPointer<vtkPolyData> Run(vtkMultiProcessController* controller, vtkPolyData* input,
  const Mode& mode, vtkIdType target, int piece, int pieces)
{
  vtkNew<vtkBlueNoiseResampler> f;
  f->SetController(controller);
  f->SetTargetNumberOfPoints(target);
  mode.Apply(f);
  f->SetInputData(input);
  f->UpdatePiece(piece, pieces, 0);
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(f->GetOutput());
  return out;
}

void CompareOne(SOLTControllerCommunicator& comm, vtkMultiProcessController* controller,
  vtkPolyData* whole, vtkPolyData* piece, const std::string& split, const Mode& mode,
  vtkIdType target, double pairFactor = 0.97)
{
  const int size = comm.GetSize(), me = comm.GetRank();
  const std::string what = split + ", " + mode.Name + ", " + std::to_string(size) + " ranks";
  Figures got = Gather(comm, Run(controller, piece, mode, target, me, size));
  if (me != 0)
  {
    return;
  }
  Figures single = Unpack({ Pack(Run(nullptr, whole, mode, target, 0, 1)) }); // rank 0 alone
  Measure(whole, single);
  Measure(whole, got);
  const auto n = static_cast<std::int64_t>(got.Points.size());
  const auto n1 = static_cast<std::int64_t>(single.Points.size());
  std::printf("%s: %lld points (one process %lld), smallest pair %.5g (%.5g), uniformity %.2f "
              "(%.2f), coverage %.5g (%.5g)\n",
    what.c_str(), static_cast<long long>(n), static_cast<long long>(n1), got.Smallest,
    single.Smallest, got.Uniformity, single.Uniformity, got.Coverage, single.Coverage);
  Check(!mode.Exact || n == target, what + ": the exact global count");
  Check(mode.Exact || std::abs(n - n1) <= n1 / 20, what + ": the count of one process within 5%");
  Check(got.Duplicates == 0, what + ": no point twice");
  Check(std::fabs(got.Reported - got.Smallest) <= 1e-9 * std::max(1.0, got.Smallest),
    what + ": MinimumDistance is the whole output's");
  if (mode.Name == "random")
  {
    return; // independent draws: no spacing to compare
  }
  Check(got.Smallest >= mode.Distance * (1.0 - 1e-12), what + ": no pair closer than the distance");
  // The refinement and the relaxation move the samples with the other ranks' samples as
  // ghosts, across the piece borders onto the neighbours' triangles: the closest pair
  // within 3% of one process's (measured 0-1.3%, scattered triangles included), the
  // elimination's within 0.5% (docs/design/distributed.md).
  const bool refined = mode.Name == "count" || mode.Name == "count, relaxed";
  const double pair = refined ? pairFactor : 0.995;
  Check(got.Smallest >= pair * single.Smallest, what + ": no pair much closer than one process's");
  // Without the refinement the distance elimination's uniformity follows the candidates,
  // which each rank draws over its own piece (measured up to 0.37 points lower).
  Check(got.Uniformity >= single.Uniformity - (refined ? 0.3 : 0.5),
    what + ": uniformity within 0.3 points (0.5 unrefined)");
  Check(got.Coverage <= 1.1 * single.Coverage, what + ": coverage within 10%");
}
} // namespace

namespace
{
vtkSmartPointer<vtkPolyData> CloudPiece(vtkPoints* all, int size, int rank)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (vtkIdType i = rank; i < all->GetNumberOfPoints(); i += size)
  {
    points->InsertNextPoint(all->GetPoint(i));
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

vtkSmartPointer<vtkPolyData> Surface(vtkMultiProcessController* controller, vtkPolyData* cloud,
  int piece, int pieces)
{
  vtkNew<vtkSOLTSurface> solt;
  solt->SetController(controller);
  solt->SetInputData(cloud);
  solt->UpdatePiece(piece, pieces, 0);
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(solt->GetOutput());
  return out;
}

// The checks: analytic meshes split in several ways, and the distributed SOLT of a cloud.
void Checks(SOLTControllerCommunicator& comm, vtkMultiProcessController* controller)
{
  const int size = comm.GetSize(), me = comm.GetRank();
  const solt_test::Mesh sphere = solt_test::GeodesicSphere(5);
  const vtkIdType target = 3000;
  const std::vector<Mode> modes = Modes(0.06);
  auto whole = Piece(sphere, [](int) { return true; });
  if (me == 0)
  {
    // A one-piece request on one rank runs alone (no collective waits for the others).
    auto alone = Run(controller, whole, modes[0], target, 0, 1);
    Check(alone->GetNumberOfPoints() == target, "a one-piece request on one rank runs alone");
  }
  auto sector = [&](int t, int ranks) {
    double c[3] = { 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      for (int j = 0; j < 3; ++j)
      {
        c[j] += sphere.Points[3 * sphere.Triangles[3 * t + k] + j];
      }
    }
    const double a = (std::atan2(c[1], c[0]) + M_PI) / (2.0 * M_PI);
    return std::min(ranks - 1, static_cast<int>(a * ranks));
  };
  auto sectors = Piece(sphere, [&](int t) { return sector(t, size) == me; });
  for (const Mode& mode : modes)
  {
    CompareOne(comm, controller, whole, sectors, "sphere in sectors", mode, target);
  }
  {
    // The relaxation runs distributed: it moves the samples of every rank.
    Figures plain = Gather(comm, Run(controller, sectors, modes[0], target, me, size));
    Figures relaxed = Gather(comm, Run(controller, sectors, modes[4], target, me, size));
    std::vector<std::array<double, 3>> a(plain.Points), b(relaxed.Points), common;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
    Check(common.size() < a.size() / 10, "the relaxation moves the samples of a distributed run");
  }
  auto scattered = Piece(sphere, [&](int t) { return t % size == me; });
  CompareOne(comm, controller, whole, scattered, "scattered triangles", modes[0], target);
  CompareOne(comm, controller, whole, scattered, "scattered triangles", modes[2], target);
  CompareOne(comm, controller, whole, me == 0 ? whole : Piece(sphere, [](int) { return false; }),
    "all on rank 0", modes[0], target);
  auto skipOne = Piece(sphere, [&](int t) {
    const int r = sector(t, size - 1);
    return me != 1 && (r < 1 ? r : r + 1) == me;
  });
  CompareOne(comm, controller, whole, skipOne, "rank 1 empty", modes[0], target);
  CompareOne(comm, controller, whole, skipOne, "rank 1 empty", modes[3], target);
  {
    // No piece has triangles: an error, an empty output on every rank, no hang.
    vtkNew<vtkPolyData> empty;
    auto out = Run(controller, empty, modes[0], target, me, size);
    std::int64_t points = out->GetNumberOfPoints();
    comm.AllReduce(&points, 1, solt::Reduction::Sum);
    Check(points == 0, "all pieces empty: an empty output");
  }
  // The pipeline of a distributed run: SOLT Surface's pieces into the resampler.
  vtkNew<vtkPoints> torus;
  const std::vector<double> xyz = solt_test::Torus(120, 45);
  for (std::size_t i = 0; i < xyz.size(); i += 3)
  {
    torus->InsertNextPoint(&xyz[i]);
  }
  auto mine = Surface(controller, CloudPiece(torus, size, me), me, size);
  auto single = me == 0 ? Surface(nullptr, CloudPiece(torus, 1, 0), 0, 1) : mine;
  CompareOne(comm, controller, single, mine, "distributed SOLT of a torus", modes[0], 4000);
  // The bundled scans' vertices, through the distributed SOLT: count, distance (1.2% of
  // the diagonal) and relaxed count modes.
  for (const char* name : { "kitten", "fandisk" })
  {
    vtkSmartPointer<vtkPolyData> mesh =
      solt_test::ReadPLY(solt_test::DataPath(std::string(name) + ".ply"));
    Check(mesh && mesh->GetNumberOfPoints() > 0, std::string("read ") + name);
    if (!mesh || mesh->GetNumberOfPoints() == 0)
    {
      continue;
    }
    const std::vector<Mode> scan = Modes(0.012 * mesh->GetLength());
    auto piece = Surface(controller, CloudPiece(mesh->GetPoints(), size, me), me, size);
    auto one = me == 0 ? Surface(nullptr, CloudPiece(mesh->GetPoints(), 1, 0), 0, 1) : piece;
    for (int m : { 0, 2, 4 })
    {
      // One process's own closest pair varies by 4% with the seed on these clouds (fandisk,
      // 3000 points, seeds 1-6: 0.02317-0.02411): a 5% bound after refinement.
      CompareOne(comm, controller, one, piece, std::string("distributed SOLT of ") + name,
        scan[m], 3000, 0.95);
    }
  }
}

// This process's peak resident memory (VmHWM), in MB; 0 where /proc is not readable.
double PeakMegabytes()
{
  std::FILE* f = std::fopen("/proc/self/status", "r");
  char line[256];
  double kb = 0.0;
  while (f && std::fgets(line, sizeof(line), f))
  {
    if (std::sscanf(line, "VmHWM: %lf", &kb) == 1)
    {
      break;
    }
  }
  if (f)
  {
    std::fclose(f);
  }
  return kb / 1024.0;
}

// The figures on a real cloud (docs/design/distributed.md, scripts/benchmark-distributed.sh):
// every rank keeps every size-th point, SOLT Surface and the resampler run over all ranks,
// then rank 0 runs both alone for the comparison. Times are the slowest rank's.
void MeasureCloud(SOLTControllerCommunicator& comm, vtkMultiProcessController* controller,
  const char* file, vtkIdType target)
{
  const int size = comm.GetSize(), me = comm.GetRank();
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(file);
  reader->Update();
  vtkPoints* all = reader->GetOutput()->GetPoints();
  if (!all || all->GetNumberOfPoints() == 0)
  {
    Check(false, std::string("no points in ") + file);
    return;
  }
  auto cloud = CloudPiece(all, size, me);
  double together = 0.0; // the ranks start the clock together
  comm.AllReduce(&together, 1, solt::Reduction::Max);
  solt::Stopwatch clock;
  vtkNew<vtkSOLTSurface> solt;
  solt->SetController(controller);
  solt->SetInputData(cloud);
  solt->UpdatePiece(me, size, 0);
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->ShallowCopy(solt->GetOutput());
  const double soltSeconds = clock.Seconds();
  clock = solt::Stopwatch();
  vtkNew<vtkBlueNoiseResampler> resampler;
  resampler->SetController(controller);
  resampler->SetTargetNumberOfPoints(target);
  resampler->SetInputData(surface);
  resampler->UpdatePiece(me, size, 0);
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(resampler->GetOutput());
  const double resampleSeconds = clock.Seconds();
  double slowest[] = { soltSeconds, solt->GetPartitionTime(), solt->GetHaloTime(),
    resampleSeconds, resampler->GetCandidateTime(), resampler->GetEliminationTime(),
    resampler->GetRefinementTime(), PeakMegabytes() };
  std::int64_t counts[] = { solt->GetNumberOfOwnedPoints(), solt->GetNumberOfHaloPoints() };
  comm.AllReduce(slowest, 8, solt::Reduction::Max);
  comm.AllReduce(counts, 2, solt::Reduction::Sum);
  Figures got = Gather(comm, out);
  if (me != 0)
  {
    return;
  }
  auto single = Surface(nullptr, CloudPiece(all, 1, 0), 0, 1);
  Figures one = Unpack({ Pack(Run(nullptr, single, Modes(0.0)[0], target, 0, 1)) });
  Measure(single, one);
  Measure(single, got);
  std::vector<std::array<double, 3>> a(one.Points), b(got.Points), common;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  std::printf("%d ranks: %zu points (one process %zu), %zu identical; smallest pair %.5g "
              "(%.5g), uniformity %.2f%% (%.2f%%), coverage %.5g (%.5g); MinimumDistance field "
              "%.5g, duplicates %lld; SOLT %.2f s, resampler %.2f s\n",
    size, got.Points.size(), one.Points.size(), common.size(), got.Smallest, one.Smallest,
    got.Uniformity, one.Uniformity, got.Coverage, one.Coverage, got.Reported,
    static_cast<long long>(got.Duplicates), soltSeconds, resampleSeconds);
  // One line for scripts/benchmark-distributed.sh (the slowest rank's figures).
  std::printf("figures ranks=%d solt_s=%.3f partition_s=%.3f halo_s=%.3f owned=%lld "
              "halo_points=%lld resample_s=%.3f candidates_s=%.3f elimination_s=%.3f "
              "refinement_s=%.3f peak_mb=%.0f identical=%zu points=%zu uniformity=%.2f "
              "uniformity_one=%.2f\n",
    size, slowest[0], slowest[1], slowest[2], static_cast<long long>(counts[0]),
    static_cast<long long>(counts[1]), slowest[3], slowest[4], slowest[5], slowest[6],
    slowest[7], common.size(), got.Points.size(), got.Uniformity, one.Uniformity);
}
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  {
    SOLTControllerCommunicator comm(controller);
    if (argc >= 3)
    {
      if (argc >= 4)
      {
        vtkSMPTools::Initialize(std::atoi(argv[3])); // threads per rank
      }
      MeasureCloud(comm, controller, argv[1], std::atoll(argv[2]));
    }
    else
    {
      Checks(comm, controller);
    }
    std::int64_t failures = Failures;
    comm.AllReduce(&failures, 1, solt::Reduction::Sum);
    Failures = static_cast<int>(failures);
  }
  controller->Finalize();
  return Failures == 0 ? 0 : 1;
}
