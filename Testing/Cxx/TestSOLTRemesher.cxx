// SPDX-License-Identifier: BSD-3-Clause
// vtkSOLTRemesher: manifold, closed, outward, genus-preserving meshes of blue-noise clouds
// (sphere, torus, eight.ply), bad input, abort.
#include "AnalyticShapes.h"
#include "MessageCounter.h"
#include "ProgressRecorder.h"
#include "TestData.h"
#include "vtkBlueNoiseResampler.h"
#include "vtkSOLTRemesher.h"
#include "vtkSOLTSurface.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace
{
// A blue-noise cloud of `count` points on the SOLT surface of `xyz` (relaxed).
vtkSmartPointer<vtkPolyData> BlueNoise(const std::vector<double>& xyz, vtkIdType count)
{
  vtkNew<vtkSOLTSurface> surface;
  surface->SetInputData(solt_test::CloudOf(xyz));
  vtkNew<vtkBlueNoiseResampler> resampler;
  resampler->SetInputConnection(surface->GetOutputPort());
  resampler->SetTargetNumberOfPoints(count);
  resampler->SetRelaxationIterations(5);
  resampler->Update();
  vtkSmartPointer<vtkPolyData> out = resampler->GetOutput();
  return out;
}

struct Remesh
{
  vtkNew<vtkSOLTRemesher> Filter;
  solt_test::MessageCounter Messages{ Filter };
  vtkPolyData* Run(vtkPolyData* input)
  {
    this->Filter->SetInputData(input);
    this->Filter->Update();
    return this->Filter->GetOutput();
  }
};

// Independent topology checks of a triangle mesh, from its cells only.
struct Topology
{
  vtkIdType NonManifoldEdges = 0, SameDirectionEdges = 0, BoundaryEdges = 0,
            NonManifoldVertices = 0, UsedPoints = 0, Edges = 0, Triangles = 0;
  double SignedVolume = 0.0;
};

Topology Check(vtkPolyData* mesh)
{
  Topology topo;
  std::map<std::pair<vtkIdType, vtkIdType>, std::vector<int>> edges; // (lo, hi) -> +1/-1
  std::vector<std::vector<std::pair<vtkIdType, vtkIdType>>> links(mesh->GetNumberOfPoints());
  vtkCellArray* polys = mesh->GetPolys();
  vtkNew<vtkIdList> ids;
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    EXPECT_EQ(ids->GetNumberOfIds(), 3);
    ++topo.Triangles;
    double x[3][3];
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % 3);
      edges[{ std::min(a, b), std::max(a, b) }].push_back(a < b ? 1 : -1);
      links[a].emplace_back(b, ids->GetId((k + 2) % 3));
      mesh->GetPoint(a, x[k]);
    }
    double c[3];
    vtkMath::Cross(x[1], x[2], c);
    topo.SignedVolume += vtkMath::Dot(x[0], c) / 6.0;
  }
  topo.Edges = static_cast<vtkIdType>(edges.size());
  for (const auto& e : edges)
  {
    topo.NonManifoldEdges += e.second.size() > 2 ? 1 : 0;
    topo.BoundaryEdges += e.second.size() == 1 ? 1 : 0;
    topo.SameDirectionEdges += e.second.size() == 2 && e.second[0] == e.second[1] ? 1 : 0;
  }
  // A vertex is manifold when its link edges (b -> c) form one chain or one cycle.
  for (const auto& link : links)
  {
    if (link.empty())
    {
      continue;
    }
    ++topo.UsedPoints;
    std::map<vtkIdType, vtkIdType> next;
    std::map<vtkIdType, int> in;
    for (const auto& e : link)
    {
      next[e.first] = e.second;
      in[e.second]++;
    }
    vtkIdType start = link[0].first;
    for (const auto& e : link)
    {
      if (in.find(e.first) == in.end())
      {
        start = e.first;
      }
    }
    std::size_t walked = 0;
    for (vtkIdType v = start; next.count(v) && walked <= link.size(); v = next[v])
    {
      ++walked;
      if (next[v] == start)
      {
        break;
      }
    }
    topo.NonManifoldVertices += walked == link.size() ? 0 : 1;
  }
  return topo;
}

double FieldValue(vtkPolyData* pd, const char* name)
{
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : std::numeric_limits<double>::quiet_NaN();
}

// Euler genus of a closed mesh with one component.
double ClosedGenus(const Topology& t)
{
  return (2.0 - static_cast<double>(t.UsedPoints - t.Edges + t.Triangles)) / 2.0;
}

void ExpectClosedManifold(vtkPolyData* mesh, vtkIdType numPts, double genus)
{
  const Topology t = Check(mesh);
  EXPECT_EQ(t.NonManifoldEdges, 0);
  EXPECT_EQ(t.NonManifoldVertices, 0);
  EXPECT_EQ(t.BoundaryEdges, 0);
  EXPECT_EQ(t.SameDirectionEdges, 0) << "each interior edge used once in each direction";
  EXPECT_GT(t.SignedVolume, 0.0) << "outward";
  EXPECT_EQ(t.UsedPoints, numPts) << "every point used";
  EXPECT_DOUBLE_EQ(ClosedGenus(t), genus);
  EXPECT_EQ(FieldValue(mesh, "Components"), 1.0);
  EXPECT_EQ(FieldValue(mesh, "BoundaryLoops"), 0.0);
  EXPECT_EQ(FieldValue(mesh, "NonManifoldEdges"), 0.0);
  EXPECT_EQ(FieldValue(mesh, "NonManifoldVertices"), 0.0);
  EXPECT_EQ(FieldValue(mesh, "UnusedPoints"), 0.0);
  EXPECT_DOUBLE_EQ(FieldValue(mesh, "Genus"), genus);
}
} // namespace

TEST(SOLTRemesher, SphereIsClosedOutwardGenusZero)
{
  auto cloud = BlueNoise(solt_test::FibonacciSphere(4000), 3000);
  ASSERT_EQ(cloud->GetNumberOfPoints(), 3000);
  Remesh r;
  vtkPolyData* mesh = r.Run(cloud);
  EXPECT_EQ(mesh->GetNumberOfPoints(), 3000);
  ExpectClosedManifold(mesh, 3000, 0.0);
  EXPECT_EQ(r.Messages.Warnings + r.Messages.Errors, 0) << r.Messages.LastWarning;
  // Quality arrays: one value per triangle; relaxed blue noise gives few slivers.
  auto* angles = vtkFloatArray::SafeDownCast(mesh->GetCellData()->GetArray("MinimumAngle"));
  auto* areas = vtkFloatArray::SafeDownCast(mesh->GetCellData()->GetArray("Area"));
  ASSERT_TRUE(angles && areas);
  ASSERT_EQ(angles->GetNumberOfTuples(), mesh->GetNumberOfCells());
  vtkIdType above20 = 0;
  double area = 0.0;
  for (vtkIdType t = 0; t < angles->GetNumberOfTuples(); ++t)
  {
    above20 += angles->GetValue(t) > 20.0f ? 1 : 0;
    area += areas->GetValue(t);
  }
  EXPECT_GT(static_cast<double>(above20), 0.95 * angles->GetNumberOfTuples());
  EXPECT_NEAR(area, 4.0 * vtkMath::Pi(), 0.03 * 4.0 * vtkMath::Pi());
}

TEST(SOLTRemesher, TorusKeepsGenusOne)
{
  auto cloud = BlueNoise(solt_test::Torus(120, 45), 4000);
  ASSERT_EQ(cloud->GetNumberOfPoints(), 4000);
  Remesh r;
  ExpectClosedManifold(r.Run(cloud), 4000, 1.0);
}

TEST(SOLTRemesher, EightKeepsGenusTwo)
{
  auto eight = solt_test::ReadPLY(solt_test::DataPath("eight.ply"));
  ASSERT_EQ(eight->GetNumberOfPoints(), 315);
  vtkNew<vtkBlueNoiseResampler> resampler;
  resampler->SetInputData(eight);
  resampler->SetTargetNumberOfPoints(4000);
  resampler->SetRelaxationIterations(5);
  resampler->Update();
  Remesh r;
  ExpectClosedManifold(r.Run(resampler->GetOutput()), 4000, 2.0);
}

TEST(SOLTRemesher, BladeKnifeEdgesAreNotGlued)
{
  // The turbine blade's trailing edge is thinner than the spacing: fans mix its two sides.
  // The mesh's genus 0, 2 boundary loops and 1 component must come out (no handle across
  // the edge), manifold and oriented.
  auto blade = solt_test::ReadPLY(solt_test::DataPath("blade.ply"));
  vtkNew<vtkBlueNoiseResampler> resampler;
  resampler->SetInputData(blade);
  resampler->SetTargetNumberOfPoints(5000);
  resampler->SetRelaxationIterations(10);
  resampler->Update();
  Remesh r;
  vtkPolyData* mesh = r.Run(resampler->GetOutput());
  const Topology t = Check(mesh);
  EXPECT_EQ(t.NonManifoldEdges + t.NonManifoldVertices + t.SameDirectionEdges, 0);
  EXPECT_DOUBLE_EQ(FieldValue(mesh, "Genus"), 0.0);
  EXPECT_EQ(FieldValue(mesh, "BoundaryLoops"), 2.0);
  EXPECT_EQ(FieldValue(mesh, "Components"), 1.0);
  EXPECT_EQ(t.UsedPoints, 5000);
}

TEST(SOLTRemesher, FertilityKeepsGenusFour)
{
  const std::string path = solt_test::SharedDataPath("meshes/fertility.ply");
  if (path.empty())
  {
    GTEST_SKIP() << "meshes/fertility.ply is absent from the shared data";
  }
  vtkNew<vtkBlueNoiseResampler> resampler;
  resampler->SetInputData(solt_test::ReadPLY(path));
  resampler->SetTargetNumberOfPoints(8000);
  resampler->SetRelaxationIterations(5);
  resampler->Update();
  Remesh r;
  ExpectClosedManifold(r.Run(resampler->GetOutput()), 8000, 4.0);
}

// The triangles as canonical rotations (smallest id first), sorted: the mesh as a set.
std::vector<std::vector<vtkIdType>> TriangleSet(
  vtkPolyData* mesh, const std::vector<vtkIdType>& map)
{
  std::vector<std::vector<vtkIdType>> out;
  vtkNew<vtkIdList> ids;
  for (mesh->GetPolys()->InitTraversal(); mesh->GetPolys()->GetNextCell(ids);)
  {
    std::vector<vtkIdType> t = { map[ids->GetId(0)], map[ids->GetId(1)], map[ids->GetId(2)] };
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SOLTRemesher, DoesNotDependOnNormalsThreadsOrPointOrder)
{
  auto cloud = BlueNoise(solt_test::FibonacciSphere(3000), 2000);
  const vtkIdType n = cloud->GetNumberOfPoints();
  std::vector<vtkIdType> identity(n), reversed(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    identity[i] = i;
    reversed[i] = n - 1 - i;
  }
  Remesh with;
  const auto reference = TriangleSet(with.Run(cloud), identity);
  // Without input normals: the same mesh, outward, no warning.
  vtkNew<vtkPolyData> bare;
  bare->SetPoints(cloud->GetPoints());
  Remesh without;
  vtkPolyData* bareMesh = without.Run(bare);
  EXPECT_EQ(TriangleSet(bareMesh, identity), reference);
  EXPECT_GT(Check(bareMesh).SignedVolume, 0.0) << "outward without input normals too";
  EXPECT_EQ(without.Messages.Warnings, 0) << "normals are optional";
  // One thread: the same mesh.
  vtkSMPTools::Initialize(1);
  Remesh single;
  EXPECT_EQ(TriangleSet(single.Run(cloud), identity), reference);
  vtkSMPTools::Initialize(0);
  // Points in reverse order: the same triangles on the same points.
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < n; ++i)
  {
    pts->InsertNextPoint(cloud->GetPoint(reversed[i]));
  }
  vtkNew<vtkPolyData> permuted;
  permuted->SetPoints(pts);
  Remesh perm;
  EXPECT_EQ(TriangleSet(perm.Run(permuted), reversed), reference);
}

TEST(SOLTRemesher, FlatDiscKeepsItsRim)
{
  std::vector<double> xyz;
  for (int i = 0; i < 1500; ++i)
  {
    // A sunflower disc: even spacing, one boundary.
    const double r = std::sqrt((i + 0.5) / 1500.0), a = i * 2.399963229728653;
    xyz.insert(xyz.end(), { r * std::cos(a), r * std::sin(a), 0.0 });
  }
  Remesh r;
  vtkPolyData* mesh = r.Run(solt_test::CloudOf(xyz));
  const Topology t = Check(mesh);
  EXPECT_GT(t.Triangles, 2500);
  EXPECT_EQ(t.NonManifoldEdges + t.NonManifoldVertices + t.SameDirectionEdges, 0);
  EXPECT_EQ(FieldValue(mesh, "BoundaryLoops"), 1.0) << "a disc, not a closed pillow";
  EXPECT_EQ(FieldValue(mesh, "Components"), 1.0);
  EXPECT_DOUBLE_EQ(FieldValue(mesh, "Genus"), 0.0);
  EXPECT_EQ(t.UsedPoints, 1500);
}

TEST(SOLTRemesher, BadInputWarnsAndGivesAValidMesh)
{
  auto expectValid = [](vtkPolyData* mesh, vtkIdType points) {
    EXPECT_EQ(mesh->GetNumberOfPoints(), points);
    const Topology t = Check(mesh);
    EXPECT_EQ(t.NonManifoldEdges + t.NonManifoldVertices + t.SameDirectionEdges, 0);
    EXPECT_EQ(mesh->GetCellData()->GetArray("MinimumAngle")->GetNumberOfTuples(),
      mesh->GetNumberOfCells());
  };
  {
    Remesh r;
    vtkNew<vtkPolyData> empty;
    expectValid(r.Run(empty), 0);
    EXPECT_EQ(r.Messages.Warnings, 1);
  }
  const std::vector<double> corners = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
  for (int count : { 1, 2, 3 })
  {
    Remesh r;
    auto cloud = solt_test::CloudOf(
      std::vector<double>(corners.begin(), corners.begin() + 3 * count));
    expectValid(r.Run(cloud), count);
    EXPECT_GE(r.Messages.Warnings, count < 3 ? 1 : 0) << count;
    EXPECT_EQ(r.Messages.Errors, 0);
  }
  {
    Remesh r;
    std::vector<double> line;
    for (int i = 0; i < 200; ++i)
    {
      line.insert(line.end(), { 0.01 * i, 0.02 * i, -0.01 * i });
    }
    expectValid(r.Run(solt_test::CloudOf(line)), 200);
    EXPECT_EQ(r.Run(solt_test::CloudOf(line))->GetNumberOfCells(), 0);
    EXPECT_GE(r.Messages.Warnings, 1) << "collinear";
  }
  {
    // Duplicates and NaN points on a sphere: warned about, left unused, mesh still closed.
    auto cloud = BlueNoise(solt_test::FibonacciSphere(3000), 2000);
    vtkNew<vtkPoints> pts;
    pts->DeepCopy(cloud->GetPoints());
    for (vtkIdType i = 0; i < 50; ++i)
    {
      pts->InsertNextPoint(pts->GetPoint(7 * i));
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    pts->InsertNextPoint(nan, 0.0, 0.0);
    vtkNew<vtkPolyData> bad;
    bad->SetPoints(pts);
    Remesh r;
    vtkPolyData* mesh = r.Run(bad);
    expectValid(mesh, 2051);
    EXPECT_GE(r.Messages.Warnings, 2) << "NaN and unused duplicates";
    EXPECT_EQ(FieldValue(mesh, "UnusedPoints"), 51.0);
    EXPECT_EQ(Check(mesh).BoundaryEdges, 0);
  }
}

TEST(SOLTRemesher, ReportsProgressAndHonoursAbort)
{
  auto cloud = solt_test::CloudOf(solt_test::FibonacciSphere(60000));
  Remesh r;
  solt_test::ProgressRecorder progress(r.Filter);
  r.Run(cloud);
  EXPECT_GE(progress.Events(), 10);
  EXPECT_DOUBLE_EQ(progress.Last(), 1.0);
  EXPECT_GT(r.Filter->GetOutput()->GetNumberOfCells(), 0);
  progress.Arm(true, 0.05, 0.3);
  r.Filter->Modified();
  r.Run(cloud);
  EXPECT_LE(progress.EventsAfterAbort, 1) << "execution stopped at the abort request";
  EXPECT_EQ(r.Filter->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(r.Filter->GetOutput()->GetNumberOfPoints(), cloud->GetNumberOfPoints());
}

namespace
{
vtkSmartPointer<vtkPolyData> PolyOf(
  const std::vector<double>& xyz, const std::vector<vtkIdType>& tris)
{
  auto pd = solt_test::CloudOf(xyz);
  vtkNew<vtkCellArray> polys;
  for (std::size_t t = 0; t + 2 < tris.size(); t += 3)
  {
    polys->InsertNextCell(3, tris.data() + t);
  }
  pd->SetPolys(polys);
  return pd;
}

double Count(vtkFieldData* fd, const char* name)
{
  vtkDataArray* a = fd->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetTuple1(0) : -1.0;
}
}

TEST(SOLTRemesherTopology, CountsTheDefectsOfAnyMesh)
{
  const solt_test::Mesh sphere = solt_test::GeodesicSphere(2);
  std::vector<vtkIdType> tris(sphere.Triangles.begin(), sphere.Triangles.end());
  vtkNew<vtkFieldData> clean;
  ASSERT_TRUE(vtkSOLTRemesher::ComputeTopology(PolyOf(sphere.Points, tris), clean));
  for (const char* name : { "NonManifoldEdges", "InconsistentEdges", "NonManifoldVertices",
         "BoundaryLoops", "UnusedPoints", "DuplicateTriangles", "DegenerateTriangles" })
  {
    EXPECT_EQ(Count(clean, name), 0.0) << name;
  }
  EXPECT_EQ(Count(clean, "Genus"), 0.0);
  EXPECT_EQ(Count(clean, "Components"), 1.0);
  EXPECT_EQ(Count(clean, "Triangles"), static_cast<double>(tris.size() / 3));

  // One face flipped: its three edges run the same way as their neighbours'.
  auto flipped = tris;
  std::swap(flipped[1], flipped[2]);
  vtkNew<vtkFieldData> f;
  vtkSOLTRemesher::ComputeTopology(PolyOf(sphere.Points, flipped), f);
  EXPECT_EQ(Count(f, "InconsistentEdges"), 3.0);
  EXPECT_EQ(Count(f, "NonManifoldEdges"), 0.0);

  // One face duplicated (reversed), the last removed (a hole on the octahedron's opposite
  // face, away from the duplicate), one degenerate, one stray point.
  auto defects = tris;
  defects.insert(defects.end(), { tris[5], tris[4], tris[3] });
  defects.erase(defects.begin() + static_cast<std::ptrdiff_t>(tris.size()) - 3,
    defects.begin() + static_cast<std::ptrdiff_t>(tris.size())); // the last: far from the first
  defects.insert(defects.end(), { tris[9], tris[9], tris[10] });
  auto points = sphere.Points;
  points.insert(points.end(), { 5.0, 5.0, 5.0 });
  vtkNew<vtkFieldData> d;
  vtkSOLTRemesher::ComputeTopology(PolyOf(points, defects), d);
  EXPECT_EQ(Count(d, "DuplicateTriangles"), 1.0);
  EXPECT_EQ(Count(d, "NonManifoldEdges"), 3.0); // the duplicate's edges have 3 triangles
  EXPECT_EQ(Count(d, "DegenerateTriangles"), 1.0);
  EXPECT_EQ(Count(d, "UnusedPoints"), 1.0);
  EXPECT_GE(Count(d, "BoundaryLoops"), 1.0);
}

TEST(SOLTRemesherBadInput, TopologyOfEmptyOrInvalidMeshes)
{
  vtkNew<vtkFieldData> none;
  EXPECT_FALSE(vtkSOLTRemesher::ComputeTopology(nullptr, nullptr));
  EXPECT_TRUE(vtkSOLTRemesher::ComputeTopology(nullptr, none)); // no mesh: all zero
  EXPECT_EQ(Count(none, "Triangles"), 0.0);
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkFieldData> e;
  EXPECT_TRUE(vtkSOLTRemesher::ComputeTopology(empty, e));
  EXPECT_EQ(Count(e, "Components"), 0.0);
  // Ids outside the points are skipped, not read.
  vtkNew<vtkFieldData> bad;
  EXPECT_TRUE(vtkSOLTRemesher::ComputeTopology(
    PolyOf({ 0, 0, 0, 1, 0, 0, 0, 1, 0 }, { 0, 1, 2, 0, 1, 7, -1, 0, 1 }), bad));
  EXPECT_EQ(Count(bad, "Triangles"), 1.0);
  EXPECT_EQ(Count(bad, "BoundaryLoops"), 1.0);
}
