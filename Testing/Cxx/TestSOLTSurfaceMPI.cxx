// SPDX-License-Identifier: BSD-3-Clause
// vtkSOLTSurface on real MPI ranks (ctest runs it under mpirun -np 1..4): every rank holds
// a scattered piece of the same clouds (every size-th point, so no piece is compact),
// runs the filter with the world controller, and rank 0 compares the union of the
// ranks' triangles (as global ids) and their owned points' arrays with a one-process run
// on the whole cloud. Exit status 0 on every rank when every check passes on all ranks.
#include "AnalyticShapes.h"
#include "TestData.h"
#include "SOLTControllerCommunicator.h"
#include "SpatialOrder.h"
#include "vtkSOLTSurface.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace
{
int Failures = 0;

void Check(bool ok, const std::string& what)
{
  if (!ok && ++Failures <= 20)
  {
    std::fprintf(stderr, "FAILED: %s\n", what.c_str());
  }
}

struct Cloud
{
  std::string Name;
  std::vector<double> XYZ;
};

// A torus with scanner-like faults (Gaussian noise, strays in its box, a ghost cluster),
// a cube's surface (sharp edges), the kitten and fandisk of Testing/Data.
std::vector<Cloud> Clouds()
{
  std::vector<Cloud> clouds;
  Cloud torus{ "noisy torus", solt_test::Torus(80, 30) };
  std::mt19937_64 random(3);
  std::normal_distribution<double> noise(0.0, 0.002);
  std::uniform_real_distribution<double> box(-1.4, 1.4);
  for (double& v : torus.XYZ)
  {
    v += noise(random);
  }
  for (int i = 0; i < 40; ++i)
  {
    torus.XYZ.insert(torus.XYZ.end(), { box(random), box(random), 0.4 * box(random) });
  }
  for (int i = 0; i < 15; ++i)
  {
    torus.XYZ.insert(torus.XYZ.end(), { 1.0 + 0.01 * noise(random) * 100, 0.5, 0.6 + 0.002 * i });
  }
  clouds.push_back(torus);
  clouds.push_back({ "cube", solt_test::RandomOnCube(2500, 9) });
  // The bundled scans' vertices: a smooth closed shape and a CAD part with sharp creases.
  for (const char* name : { "kitten", "fandisk" })
  {
    vtkSmartPointer<vtkPolyData> mesh = solt_test::ReadPLY(solt_test::DataPath(std::string(name) + ".ply"));
    Cloud c{ name, {} };
    for (vtkIdType i = 0; mesh && i < mesh->GetNumberOfPoints(); ++i)
    {
      double x[3];
      mesh->GetPoint(i, x);
      c.XYZ.insert(c.XYZ.end(), x, x + 3);
    }
    Check(!c.XYZ.empty(), std::string("read ") + name);
    clouds.push_back(c);
  }
  return clouds;
}

struct Settings
{
  std::string Name;
  std::function<void(vtkSOLTSurface*)> Apply;
  // Triangles that may differ from one process, per thousand: the removal of isolated
  // small pieces compares a piece with the largest piece the rank's part holds
  // (docs/design/distributed.md); radius mode on the cube leaves it many small pieces.
  int Tolerance = 0;
};

std::vector<Settings> AllSettings()
{
  return {
    { "defaults", [](vtkSOLTSurface*) {} },
    { "no outlier removal, no orientation",
      [](vtkSOLTSurface* f) {
        f->SetRemoveOutliers(false);
        f->SetOrientNormals(false);
      } },
    { "radius mode", [](vtkSOLTSurface* f) { f->SetNeighborhoodMode(vtkSOLTSurface::RADIUS); },
      10 },
    { "multiplicity 2, 10 neighbours",
      [](vtkSOLTSurface* f) {
        f->SetMinimumMultiplicity(2);
        f->SetNumberOfNeighbors(10);
      } },
    { "adaptive neighbourhoods", [](vtkSOLTSurface* f) { f->SetAdaptiveNeighborhoods(true); } },
  };
}

vtkSmartPointer<vtkPolyData> CloudData(const std::vector<double>& xyz, int size, int rank)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> tag; // travels with the points: the input index
  tag->SetName("InputIndex");
  const std::int64_t n = static_cast<std::int64_t>(xyz.size() / 3);
  for (std::int64_t i = rank; i < n; i += size)
  {
    points->InsertNextPoint(&xyz[3 * i]);
    tag->InsertNextValue(static_cast<double>(i));
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(tag);
  return cloud;
}

// The triangles as sorted triples of global ids (input ids mapped through rankOf).
std::set<std::array<std::int64_t, 3>> Triples(vtkPolyData* pd, const std::vector<std::int64_t>& rankOf)
{
  std::set<std::array<std::int64_t, 3>> triples;
  auto it = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType count;
    const vtkIdType* v;
    it->GetCurrentCell(count, v);
    std::array<std::int64_t, 3> t = { rankOf[v[0]], rankOf[v[1]], rankOf[v[2]] };
    std::sort(t.begin(), t.end());
    triples.insert(t);
  }
  return triples;
}

void CompareOne(SOLTControllerCommunicator& comm, vtkMultiProcessController* controller,
  const Cloud& cloud, const Settings& settings)
{
  const int size = comm.GetSize(), me = comm.GetRank();
  const std::string what = cloud.Name + ", " + settings.Name + ", " + std::to_string(size) + " ranks";
  vtkNew<vtkSOLTSurface> distributed;
  distributed->SetController(controller);
  settings.Apply(distributed);
  distributed->SetInputData(CloudData(cloud.XYZ, size, me));
  distributed->UpdatePiece(me, size, 0); // one piece of several: the ranks run together
  vtkPolyData* out = distributed->GetOutput();
  vtkIdTypeArray* ids = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetGlobalIds());
  vtkUnsignedCharArray* ghosts = vtkUnsignedCharArray::SafeDownCast(
    out->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  vtkDataArray* tag = out->GetPointData()->GetArray("InputIndex");
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  Check(ids && ghosts && tag && normals, what + ": GlobalIds, vtkGhostType, InputIndex, Normals");
  if (!ids || !ghosts || !tag || !normals)
  {
    return;
  }
  // Mine, as bytes: triangles (global ids), then owned points (global id, input index, normal).
  solt::Bytes mine;
  std::vector<std::int64_t> global(out->GetNumberOfPoints());
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    global[i] = ids->GetValue(i);
  }
  const auto triples = Triples(out, global);
  const std::int64_t count = static_cast<std::int64_t>(triples.size());
  solt::AppendBytes(mine, count);
  for (const auto& t : triples)
  {
    solt::AppendBytes(mine, t.data(), 3);
  }
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    if (ghosts->GetValue(i) == 0)
    {
      double row[5] = { static_cast<double>(global[i]), tag->GetTuple1(i), 0, 0, 0 };
      normals->GetTuple(i, row + 2);
      solt::AppendBytes(mine, row, 5);
    }
  }
  std::vector<solt::Bytes> all;
  comm.AllGather(mine, all);
  if (me != 0)
  {
    return;
  }
  // The one-process run, its ids mapped to global ranks (the spatial order of the cloud).
  vtkNew<vtkSOLTSurface> single;
  single->SetController(nullptr);
  settings.Apply(single);
  single->SetInputData(CloudData(cloud.XYZ, 1, 0));
  single->Update();
  const std::int64_t n = static_cast<std::int64_t>(cloud.XYZ.size() / 3);
  solt::LargeVector<std::int64_t> order;
  solt::SpatialOrder(cloud.XYZ.data(), n, order);
  std::vector<std::int64_t> rankOf(n);
  for (std::int64_t r = 0; r < n; ++r)
  {
    rankOf[order[r]] = r;
  }
  const auto expected = Triples(single->GetOutput(), rankOf);
  std::set<std::array<std::int64_t, 3>> got;
  std::int64_t points = 0;
  vtkDataArray* singleNormals = single->GetOutput()->GetPointData()->GetNormals();
  std::int64_t flipped = 0;
  for (const solt::Bytes& bytes : all)
  {
    solt::ByteReader reader(bytes);
    const auto m = reader.Read<std::int64_t>();
    for (std::int64_t t = 0; t < m; ++t)
    {
      std::array<std::int64_t, 3> tri;
      reader.Read(tri.data(), 3);
      Check(got.insert(tri).second, what + ": a triangle output by two ranks");
    }
    while (!reader.AtEnd() && reader.Ok())
    {
      double row[5];
      reader.Read(row, 5);
      ++points;
      const auto input = static_cast<std::int64_t>(row[1]);
      Check(rankOf[input] == static_cast<std::int64_t>(row[0]), what + ": GlobalIds of a point");
      double v[3];
      singleNormals->GetTuple(input, v);
      const double dot = v[0] * row[2] + v[1] * row[3] + v[2] * row[4];
      Check(std::fabs(std::fabs(dot) - (v[0] * v[0] + v[1] * v[1] + v[2] * v[2])) < 1e-5,
        what + ": a normal's direction");
      flipped += dot < 0.0 ? 1 : 0;
    }
  }
  Check(points == n, what + ": every point owned once");
  {
    // Neighbours (sharing a triangle) with opposite normals, in each result.
    std::vector<std::array<double, 3>> byGlobal(n), singleByGlobal(n);
    for (const solt::Bytes& bytes : all)
    {
      solt::ByteReader reader(bytes);
      const auto m = reader.Read<std::int64_t>();
      std::vector<std::int64_t> skip(3 * m);
      reader.Read(skip.data(), skip.size());
      while (!reader.AtEnd() && reader.Ok())
      {
        double row[5];
        reader.Read(row, 5);
        byGlobal[static_cast<std::int64_t>(row[0])] = { row[2], row[3], row[4] };
      }
    }
    for (std::int64_t i = 0; i < n; ++i)
    {
      double v[3];
      singleNormals->GetTuple(i, v);
      singleByGlobal[rankOf[i]] = { v[0], v[1], v[2] };
    }
    int oppositeDistributed = 0, oppositeSingle = 0;
    for (const auto& t : expected)
    {
      for (int e = 0; e < 3; ++e)
      {
        const auto a = t[e], b = t[(e + 1) % 3];
        auto dot = [&](const std::vector<std::array<double, 3>>& nn) {
          return nn[a][0] * nn[b][0] + nn[a][1] * nn[b][1] + nn[a][2] * nn[b][2];
        };
        oppositeDistributed += dot(byGlobal) < 0.0 ? 1 : 0;
        oppositeSingle += dot(singleByGlobal) < 0.0 ? 1 : 0;
      }
    }
    std::printf("%s: opposite neighbour normals: %d one process, %d distributed\n", what.c_str(),
      oppositeSingle, oppositeDistributed);
    // Where one process orients without conflict the signs must be the same; where its own
    // propagation meets conflicts (pairs of neighbours with opposite normals), the result
    // depends on the propagation's path, and the distributed one must not be much worse.
    Check(oppositeSingle > 0 || flipped == 0, what + ": the same normals as one process");
    Check(oppositeDistributed <= 2 * oppositeSingle, what + ": as few orientation conflicts");
  }
  std::int64_t missing = 0, extra = 0;
  for (const auto& t : expected)
  {
    missing += got.count(t) ? 0 : 1;
  }
  for (const auto& t : got)
  {
    extra += expected.count(t) ? 0 : 1;
  }
  std::printf("%s: %zu triangles (one process %zu), %lld missing, %lld extra, %lld normals flipped\n",
    what.c_str(), got.size(), expected.size(), static_cast<long long>(missing),
    static_cast<long long>(extra), static_cast<long long>(flipped));
  Check(1000 * (missing + extra) <= settings.Tolerance * static_cast<std::int64_t>(expected.size()),
    what + ": the same triangles as one process");
}
// All the points (and their array) on rank 0, an empty vtkPolyData without points or
// arrays on the others, as ParaView's serial readers give the other ranks: the same
// number of triangles as one process, and every rank returns (no crash, no hang).
void AllOnRankZero(SOLTControllerCommunicator& comm, vtkMultiProcessController* controller)
{
  const int size = comm.GetSize(), me = comm.GetRank();
  const Cloud cloud = Clouds()[1];
  vtkNew<vtkSOLTSurface> distributed;
  distributed->SetController(controller);
  distributed->SetInputData(me == 0 ? CloudData(cloud.XYZ, 1, 0) : vtkSmartPointer<vtkPolyData>::New());
  distributed->UpdatePiece(me, size, 0);
  std::int64_t triangles = distributed->GetOutput()->GetNumberOfPolys();
  comm.AllReduce(&triangles, 1, solt::Reduction::Sum);
  if (me == 0)
  {
    vtkNew<vtkSOLTSurface> single;
    single->SetInputData(CloudData(cloud.XYZ, 1, 0));
    single->Update();
    const std::int64_t expected = single->GetOutput()->GetNumberOfPolys();
    std::printf("%s, all on rank 0, %d ranks: %lld triangles (one process %lld)\n",
      cloud.Name.c_str(), size, static_cast<long long>(triangles),
      static_cast<long long>(expected));
    Check(expected > 0 && triangles == expected,
      cloud.Name + ", all on rank 0: the triangles of one process");
    Check(distributed->GetOutput()->GetPointData()->GetArray("InputIndex") != nullptr,
      cloud.Name + ", all on rank 0: the points' array travels");
  }
}
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  {
    SOLTControllerCommunicator comm(controller);
    if (comm.GetRank() == 0)
    {
      // A filter run on one rank alone (inside another filter, or on data fetched to rank
      // 0) asks for 1 piece: it must run alone, not wait for the other ranks.
      vtkNew<vtkSOLTSurface> alone;
      alone->SetController(controller);
      alone->SetInputData(CloudData(Clouds()[1].XYZ, 1, 0));
      alone->Update();
      Check(alone->GetOutput()->GetNumberOfPolys() > 0 &&
          !alone->GetOutput()->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()),
        "a one-piece request on one rank runs alone");
    }
    AllOnRankZero(comm, controller);
    for (const Cloud& cloud : Clouds())
    {
      for (const Settings& settings : AllSettings())
      {
        CompareOne(comm, controller, cloud, settings);
      }
    }
    std::int64_t failures = Failures;
    comm.AllReduce(&failures, 1, solt::Reduction::Sum);
    Failures = static_cast<int>(failures);
  }
  controller->Finalize();
  return Failures == 0 ? 0 : 1;
}
