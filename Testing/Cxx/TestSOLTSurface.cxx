// SPDX-License-Identifier: BSD-3-Clause
// Tests of the vtkSOLTSurface filter: properties on analytic and real clouds, bad input,
// determinism across thread counts, progress/abort, and a metric baseline.
#include "AnalyticShapes.h"
#include "ProgressRecorder.h"
#include "MessageCounter.h"
#include "MetricBaseline.h"
#include "TestData.h"
#include "vtkSOLTSurface.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>

namespace
{
using solt_test::MessageCounter;

vtkSmartPointer<vtkPolyData> RunSOLT(vtkPolyData* cloud, vtkSOLTSurface* filter = nullptr)
{
  vtkNew<vtkSOLTSurface> own;
  vtkSOLTSurface* f = filter ? filter : own.Get();
  f->SetInputData(cloud);
  f->Update();
  vtkSmartPointer<vtkPolyData> out = f->GetOutput();
  return out;
}

double MeanSpacing(vtkPolyData* cloud)
{
  vtkNew<vtkStaticPointLocator> loc;
  loc->SetDataSet(cloud);
  loc->BuildLocator();
  vtkNew<vtkIdList> ids;
  double sum = 0.0;
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    cloud->GetPoint(i, x);
    loc->FindClosestNPoints(2, x, ids);
    cloud->GetPoint(ids->GetId(0) == i ? ids->GetId(1) : ids->GetId(0), y);
    sum += std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
  }
  return sum / cloud->GetNumberOfPoints();
}

// Largest distance from the sample points to the triangles of surface (holes show up).
double MaxDistanceToSurface(vtkPolyData* surface, const std::vector<double>& samples)
{
  vtkNew<vtkStaticCellLocator> loc;
  loc->SetDataSet(surface);
  loc->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  double worst = 0.0;
  for (std::size_t i = 0; i < samples.size(); i += 3)
  {
    double closest[3], d2;
    vtkIdType cellId;
    int subId;
    loc->FindClosestPoint(&samples[i], closest, cell, cellId, subId, d2);
    worst = std::max(worst, std::sqrt(d2));
  }
  return worst;
}

// Uniform random points on a triangle mesh (area weighted).
std::vector<double> SampleMesh(vtkPolyData* mesh, int n, unsigned seed)
{
  std::vector<double> cdf;
  vtkNew<vtkIdList> ids;
  double total = 0.0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    double a[3], b[3], d[3], u[3], v[3], w[3];
    mesh->GetPoint(ids->GetId(0), a);
    mesh->GetPoint(ids->GetId(1), b);
    mesh->GetPoint(ids->GetId(2), d);
    vtkMath::Subtract(b, a, u);
    vtkMath::Subtract(d, a, v);
    vtkMath::Cross(u, v, w);
    total += 0.5 * vtkMath::Norm(w);
    cdf.push_back(total);
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<double> out;
  for (int i = 0; i < n; ++i)
  {
    const auto c = std::lower_bound(cdf.begin(), cdf.end(), uni(rng) * total) - cdf.begin();
    mesh->GetCellPoints(static_cast<vtkIdType>(std::min<std::size_t>(c, cdf.size() - 1)), ids);
    double r1 = std::sqrt(uni(rng)), r2 = uni(rng);
    double a[3], b[3], d[3];
    mesh->GetPoint(ids->GetId(0), a);
    mesh->GetPoint(ids->GetId(1), b);
    mesh->GetPoint(ids->GetId(2), d);
    for (int k = 0; k < 3; ++k)
    {
      out.push_back((1 - r1) * a[k] + r1 * (1 - r2) * b[k] + r1 * r2 * d[k]);
    }
  }
  return out;
}

int CountUnusedPoints(vtkPolyData* surface)
{
  std::vector<char> used(surface->GetNumberOfPoints(), 0);
  vtkIdType npts;
  const vtkIdType* pts;
  auto it = vtkSmartPointer<vtkCellArrayIterator>::Take(surface->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(npts, pts);
    for (vtkIdType i = 0; i < npts; ++i)
    {
      used[pts[i]] = 1;
    }
  }
  return static_cast<int>(std::count(used.begin(), used.end(), 0));
}

void ExpectSurfaceWithoutHoles(const std::vector<double>& cloudXYZ,
  const std::vector<double>& truth, const char* what)
{
  auto cloud = solt_test::CloudOf(cloudXYZ);
  auto surface = RunSOLT(cloud);
  ASSERT_GT(surface->GetNumberOfCells(), 0) << what;
  EXPECT_EQ(CountUnusedPoints(surface), 0) << what << ": every point is used by a triangle";
  const double spacing = MeanSpacing(cloud);
  const double gap = MaxDistanceToSurface(surface, truth);
  EXPECT_LE(gap, 1.5 * spacing) << what << ": a dense sampling of the true surface lies within "
                                << gap / spacing << " mean spacings of the SOLT";
}
}

//------------------------------------------------------------------------------
TEST(SOLTSurface, SphereHasNoHoles)
{
  ExpectSurfaceWithoutHoles(
    solt_test::FibonacciSphere(3000), solt_test::FibonacciSphere(30000, 1.0, 0.37), "sphere");
}

TEST(SOLTSurface, TorusHasNoHoles)
{
  ExpectSurfaceWithoutHoles(
    solt_test::Torus(90, 30), solt_test::Torus(300, 100, 1.0, 0.35, 0.31), "torus");
}

TEST(SOLTSurface, CubeWithSharpEdgesHasNoHoles)
{
  ExpectSurfaceWithoutHoles(solt_test::CubeSurface(21), solt_test::RandomOnCube(30000, 7), "cube");
}

TEST(SOLTSurface, PlaneGridHasNoHoles)
{
  auto dense = solt_test::PlaneGrid(191, 0.1);
  ExpectSurfaceWithoutHoles(solt_test::PlaneGrid(20, 1.0), dense, "plane grid");
}

TEST(SOLTSurface, FandiskVerticesHaveNoHolesAgainstTheMesh)
{
  auto mesh = solt_test::ReadPLY(solt_test::DataPath("fandisk.ply"));
  ASSERT_GT(mesh->GetNumberOfCells(), 0);
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(mesh->GetPoints());
  auto surface = RunSOLT(cloud);
  EXPECT_EQ(CountUnusedPoints(surface), 0);
  const double spacing = MeanSpacing(cloud);
  const double gap = MaxDistanceToSurface(surface, SampleMesh(mesh, 50000, 3));
  EXPECT_LE(gap, 1.5 * spacing) << "fandisk: worst gap " << gap / spacing << " mean spacings";
}

TEST(SOLTSurface, KittenScanIsCoveredAndPassesArrays)
{
  auto cloud = solt_test::ReadPLY(solt_test::DataPath("kitten.ply"));
  ASSERT_EQ(cloud->GetNumberOfPoints(), 5210);
  auto surface = RunSOLT(cloud);
  EXPECT_EQ(CountUnusedPoints(surface), 0);
  EXPECT_GT(surface->GetNumberOfCells(), cloud->GetNumberOfPoints());
  // Input point arrays are passed through, with the same ids.
  EXPECT_EQ(surface->GetNumberOfPoints(), cloud->GetNumberOfPoints());
  for (int a = 0; a < cloud->GetPointData()->GetNumberOfArrays(); ++a)
  {
    const char* name = cloud->GetPointData()->GetArrayName(a);
    if (name && std::string(name) != "Normals")
    {
      EXPECT_NE(surface->GetPointData()->GetArray(name), nullptr) << name;
    }
  }
}

TEST(SOLTSurface, OutputArraysAreComplete)
{
  auto cloud = solt_test::CloudOf(solt_test::FibonacciSphere(800));
  auto surface = RunSOLT(cloud);
  auto normals = surface->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  EXPECT_STREQ(normals->GetName(), "Normals");
  auto scale = surface->GetPointData()->GetArray("LocalLengthScale");
  ASSERT_NE(scale, nullptr);
  auto mult = surface->GetCellData()->GetArray("Multiplicity");
  ASSERT_NE(mult, nullptr);
  ASSERT_EQ(mult->GetNumberOfTuples(), surface->GetNumberOfCells());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double n[3], x[3];
    normals->GetTuple(i, n);
    surface->GetPoint(i, x);
    EXPECT_NEAR(vtkMath::Norm(n), 1.0, 1e-5);
    EXPECT_GT(vtkMath::Dot(n, x), 0.0) << "outward on a sphere";
    EXPECT_GT(scale->GetTuple1(i), 0.0);
  }
  for (vtkIdType c = 0; c < mult->GetNumberOfTuples(); ++c)
  {
    EXPECT_GE(mult->GetTuple1(c), 1.0);
    EXPECT_LE(mult->GetTuple1(c), 3.0) << "a triangle has at most three proposing fans";
  }
}

TEST(SOLTSurface, AcceptsAnyPointSetAndIgnoresItsCells)
{
  auto mesh = solt_test::ReadPLY(solt_test::DataPath("fandisk.ply"));
  vtkNew<vtkUnstructuredGrid> grid; // same points, and the mesh's cells, which are ignored
  grid->SetPoints(mesh->GetPoints());
  grid->Allocate(mesh->GetNumberOfCells());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    grid->InsertNextCell(VTK_TRIANGLE, ids);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(mesh->GetPoints());
  vtkNew<vtkSOLTSurface> f;
  f->SetInputData(grid);
  f->Update();
  EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  EXPECT_EQ(f->GetOutput()->GetNumberOfCells(), RunSOLT(cloud)->GetNumberOfCells());
}

TEST(SOLTSurface, RadiusModeTriangulates)
{
  auto cloud = solt_test::CloudOf(solt_test::FibonacciSphere(2000));
  vtkNew<vtkSOLTSurface> f;
  f->SetNeighborhoodModeToRadius();
  auto surface = RunSOLT(cloud, f);
  EXPECT_GT(f->GetEffectiveRadius(), 0.0);
  EXPECT_EQ(CountUnusedPoints(surface), 0);
  const double gap = MaxDistanceToSurface(surface, solt_test::FibonacciSphere(20000, 1.0, 0.5));
  EXPECT_LE(gap, 1.5 * MeanSpacing(cloud));
}

TEST(SOLTSurface, AUserLocatorGivesTheSameSurface)
{
  auto cloud = solt_test::ReadPLY(solt_test::DataPath("kitten.ply"));
  auto reference = vtkSmartPointer<vtkPolyData>::New();
  reference->DeepCopy(RunSOLT(cloud));
  vtkNew<vtkSOLTSurface> f;
  vtkNew<vtkStaticPointLocator> locator;
  f->SetLocator(locator);
  auto other = RunSOLT(cloud, f);
  ASSERT_EQ(other->GetNumberOfCells(), reference->GetNumberOfCells());
  vtkIdType n1, n2;
  const vtkIdType *p1, *p2;
  int differ = 0;
  for (vtkIdType c = 0; c < other->GetNumberOfCells(); ++c)
  {
    other->GetCellPoints(c, n1, p1);
    reference->GetCellPoints(c, n2, p2);
    differ += !(p1[0] == p2[0] && p1[1] == p2[1] && p1[2] == p2[2]);
  }
  EXPECT_EQ(differ, 0);
}

void ExpectIdentical(vtkPolyData* one, vtkPolyData* two, const std::string& what)
{
  ASSERT_EQ(one->GetNumberOfCells(), two->GetNumberOfCells()) << what;
  vtkIdType n1, n2;
  const vtkIdType *p1, *p2;
  for (vtkIdType c = 0; c < one->GetNumberOfCells(); ++c)
  {
    one->GetCellPoints(c, n1, p1);
    two->GetCellPoints(c, n2, p2);
    ASSERT_EQ(n1, 3);
    ASSERT_TRUE(p1[0] == p2[0] && p1[1] == p2[1] && p1[2] == p2[2]) << what << ", cell " << c;
  }
  for (const char* name : { "Normals", "LocalLengthScale" })
  {
    auto a = one->GetPointData()->GetArray(name);
    auto b = two->GetPointData()->GetArray(name);
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      ASSERT_EQ(a->GetVariantValue(i).ToDouble(), b->GetVariantValue(i).ToDouble())
        << what << ", " << name;
    }
  }
  auto m1 = one->GetCellData()->GetArray("Multiplicity");
  auto m2 = two->GetCellData()->GetArray("Multiplicity");
  for (vtkIdType c = 0; c < m1->GetNumberOfTuples(); ++c)
  {
    ASSERT_EQ(m1->GetTuple1(c), m2->GetTuple1(c)) << what;
  }
}

// Same output (point order, triangle order, every array) for 1 and 2 threads, with every
// threaded SMP backend this VTK has (ParaView's VTK defaults to Sequential).
TEST(SOLTSurface, IdenticalForOneAndTwoThreads)
{
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(solt_test::ReadPLY(solt_test::DataPath("fandisk.ply"))->GetPoints());
  const std::string initial = vtkSMPTools::GetBackend();
  int backends = 0;
  for (const char* backend : { "STDThread", "TBB", "OpenMP" })
  {
    if (!vtkSMPTools::SetBackend(backend))
    {
      continue;
    }
    ++backends;
    for (int mode : { vtkSOLTSurface::K_NEAREST, vtkSOLTSurface::RADIUS })
    {
      vtkSMPTools::Initialize(1);
      vtkNew<vtkSOLTSurface> f1;
      f1->SetNeighborhoodMode(mode);
      auto one = vtkSmartPointer<vtkPolyData>::New();
      one->DeepCopy(RunSOLT(cloud, f1));
      vtkSMPTools::Initialize(2);
      vtkNew<vtkSOLTSurface> f2;
      f2->SetNeighborhoodMode(mode);
      ExpectIdentical(one, RunSOLT(cloud, f2), std::string(backend) + (mode ? " radius" : " knn"));
    }
  }
  vtkSMPTools::SetBackend(initial.c_str());
  vtkSMPTools::Initialize(0);
  EXPECT_GE(backends, 1) << "no threaded SMP backend to compare with";
}

TEST(SOLTSurface, ReportsProgressAndHonoursAbort)
{
  auto cloud = solt_test::CloudOf(solt_test::FibonacciSphere(60000));
  vtkNew<vtkSOLTSurface> f;
  solt_test::ProgressRecorder progress(f);
  RunSOLT(cloud, f);
  EXPECT_GE(progress.Events(), 10);
  EXPECT_DOUBLE_EQ(progress.Last(), 1.0);
  EXPECT_GT(f->GetOutput()->GetNumberOfCells(), 0);

  progress.Arm(true, 0.35);
  f->Modified();
  RunSOLT(cloud, f);
  // At most the executive's own final event follows the batch that saw the request.
  EXPECT_LE(progress.EventsAfterAbort, 1) << "execution stopped at the abort request";
  EXPECT_EQ(f->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), cloud->GetNumberOfPoints());
}

//------------------------------------------------------------------------------
// Bad input: a clear message, a valid output, no crash.
TEST(SOLTSurfaceBadInput, EmptyInput)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkSOLTSurface> f;
  MessageCounter msgs(f);
  auto out = RunSOLT(empty, f);
  EXPECT_EQ(out->GetNumberOfPoints(), 0);
  EXPECT_EQ(out->GetNumberOfCells(), 0);
  EXPECT_EQ(msgs.Warnings, 1);
}

TEST(SOLTSurfaceBadInput, OneTwoAndThreePoints)
{
  for (int n = 1; n <= 3; ++n)
  {
    std::vector<double> xyz = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
    xyz.resize(3 * n);
    vtkNew<vtkSOLTSurface> f;
    MessageCounter msgs(f);
    auto out = RunSOLT(solt_test::CloudOf(xyz), f);
    EXPECT_EQ(out->GetNumberOfPoints(), n);
    EXPECT_EQ(out->GetNumberOfCells(), n == 3 ? 1 : 0) << n << " points";
    EXPECT_GE(msgs.Warnings, 1) << n << " points";
    EXPECT_EQ(msgs.Errors, 0);
  }
}

TEST(SOLTSurfaceBadInput, AllPointsCoincident)
{
  std::vector<double> xyz;
  for (int i = 0; i < 100; ++i)
  {
    xyz.insert(xyz.end(), { 3.0, -2.0, 1.0 });
  }
  for (int mode : { vtkSOLTSurface::K_NEAREST, vtkSOLTSurface::RADIUS })
  {
    vtkNew<vtkSOLTSurface> f;
    f->SetNeighborhoodMode(mode);
    MessageCounter msgs(f);
    auto out = RunSOLT(solt_test::CloudOf(xyz), f);
    EXPECT_EQ(out->GetNumberOfPoints(), 100);
    EXPECT_EQ(out->GetNumberOfCells(), 0);
    EXPECT_GE(msgs.Warnings, 1);
  }
}

TEST(SOLTSurfaceBadInput, CollinearPoints)
{
  std::vector<double> xyz;
  for (int i = 0; i < 200; ++i)
  {
    xyz.insert(xyz.end(), { 0.5 * i, 0.25 * i, 0.0 });
  }
  vtkNew<vtkSOLTSurface> f;
  MessageCounter msgs(f);
  auto out = RunSOLT(solt_test::CloudOf(xyz), f);
  EXPECT_EQ(out->GetNumberOfCells(), 0);
  EXPECT_GE(msgs.Warnings, 1);
}

TEST(SOLTSurfaceBadInput, ExactlyCoplanarGridGivesNoSlivers)
{
  auto out = RunSOLT(solt_test::CloudOf(solt_test::PlaneGrid(30, 0.5)));
  EXPECT_EQ(out->GetNumberOfCells(), 2 * 29 * 29);
  vtkIdType npts;
  const vtkIdType* ids;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    out->GetCellPoints(c, npts, ids);
    double a[3], b[3], d[3], u[3], v[3], w[3];
    out->GetPoint(ids[0], a);
    out->GetPoint(ids[1], b);
    out->GetPoint(ids[2], d);
    vtkMath::Subtract(b, a, u);
    vtkMath::Subtract(d, a, v);
    vtkMath::Cross(u, v, w);
    EXPECT_NEAR(0.5 * vtkMath::Norm(w), 0.125, 1e-9);
  }
}

TEST(SOLTSurfaceBadInput, DuplicatePoints)
{
  auto xyz = solt_test::FibonacciSphere(1000);
  const auto copy = xyz;
  xyz.insert(xyz.end(), copy.begin(), copy.begin() + 3 * 300);
  auto out = RunSOLT(solt_test::CloudOf(xyz));
  EXPECT_EQ(CountUnusedPoints(out), 0);
  EXPECT_GT(out->GetNumberOfCells(), 1800);
}

TEST(SOLTSurfaceBadInput, NaNAndInfAreSkippedAndCounted)
{
  auto xyz = solt_test::FibonacciSphere(1000);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 30; ++i)
  {
    xyz[3 * (7 * i) + (i % 3)] = (i % 2) ? nan : inf;
  }
  vtkNew<vtkSOLTSurface> f;
  MessageCounter msgs(f);
  auto out = RunSOLT(solt_test::CloudOf(xyz), f);
  EXPECT_EQ(out->GetNumberOfPoints(), 1000);
  EXPECT_EQ(msgs.Warnings, 1);
  EXPECT_EQ(CountUnusedPoints(out), 30) << "exactly the invalid points are unused";
  double n[3];
  out->GetPointData()->GetNormals()->GetTuple(0, n);
  EXPECT_EQ(vtkMath::Norm(n), 0.0);
}

TEST(SOLTSurfaceBadInput, HugeOffsetTriangulatesLikeTheOrigin)
{
  const auto xyz = solt_test::FibonacciSphere(2000);
  auto ref = RunSOLT(solt_test::CloudOf(xyz));
  auto far = RunSOLT(solt_test::CloudOf(xyz, 1e7));
  EXPECT_EQ(CountUnusedPoints(far), 0);
  const double ratio = static_cast<double>(far->GetNumberOfCells()) / ref->GetNumberOfCells();
  EXPECT_NEAR(ratio, 1.0, 0.01);
}

TEST(SOLTSurfaceBadInput, AbsurdNeighbourCountsAreClampedWithAWarning)
{
  auto cloud = solt_test::CloudOf(solt_test::FibonacciSphere(30));
  for (int k : { -5, 0, 2, 29, 500 })
  {
    vtkNew<vtkSOLTSurface> f;
    f->SetNumberOfNeighbors(k);
    MessageCounter msgs(f);
    auto out = RunSOLT(cloud, f);
    EXPECT_GE(msgs.Warnings, k == 29 ? 0 : 1) << "k = " << k;
    EXPECT_GT(out->GetNumberOfCells(), 0) << "k = " << k;
  }
}

TEST(SOLTSurfaceBadInput, NegativeRadiusIsAnError)
{
  auto cloud = solt_test::CloudOf(solt_test::FibonacciSphere(300));
  vtkNew<vtkSOLTSurface> f;
  f->SetNeighborhoodModeToRadius();
  f->SetRadius(-1.0);
  MessageCounter msgs(f);
  auto out = RunSOLT(cloud, f);
  EXPECT_EQ(msgs.Errors, 1);
  EXPECT_EQ(out->GetNumberOfCells(), 0);
  EXPECT_EQ(out->GetNumberOfPoints(), 300);
}

TEST(SOLTSurfaceBadInput, MinimumMultiplicityOutOfRange)
{
  auto cloud = solt_test::CloudOf(solt_test::FibonacciSphere(300));
  vtkNew<vtkSOLTSurface> f;
  f->SetMinimumMultiplicity(7);
  MessageCounter msgs(f);
  auto out = RunSOLT(cloud, f);
  EXPECT_EQ(msgs.Warnings, 1);
  auto mult = out->GetCellData()->GetArray("Multiplicity");
  for (vtkIdType c = 0; c < mult->GetNumberOfTuples(); ++c)
  {
    EXPECT_EQ(mult->GetTuple1(c), 3.0) << "clamped to 3";
  }
}

//------------------------------------------------------------------------------
// Metric baseline: the fandisk SOLT's size and multiplicity histogram.
TEST(SOLTSurfaceMetrics, FandiskBaseline)
{
  auto mesh = solt_test::ReadPLY(solt_test::DataPath("fandisk.ply"));
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(mesh->GetPoints());
  auto surface = RunSOLT(cloud);
  std::map<std::string, double> metrics;
  metrics["triangles"] = static_cast<double>(surface->GetNumberOfCells());
  auto mult = surface->GetCellData()->GetArray("Multiplicity");
  int hist[4] = { 0, 0, 0, 0 };
  for (vtkIdType c = 0; c < mult->GetNumberOfTuples(); ++c)
  {
    hist[std::min(3, static_cast<int>(mult->GetTuple1(c)))]++;
  }
  metrics["multiplicity_1"] = hist[1];
  metrics["multiplicity_2"] = hist[2];
  metrics["multiplicity_3"] = hist[3];
  const auto cmp = solt_test::CompareWithMetricBaseline(metrics, "SOLTSurfaceFandisk");
  EXPECT_TRUE(cmp.Passed) << cmp.Message;
}
