// SPDX-License-Identifier: BSD-3-Clause
// vtkResamplingMetrics on cases with known answers, against brute force, and bad input.
#include "AnalyticShapes.h"
#include "MessageCounter.h"
#include "ProgressRecorder.h"
#include "TestData.h"
#include "TriangleGrid.h"
#include "vtkResamplingMetrics.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace
{
// A g x g grid on [0, 1]^2 (z = 0), triangulated.
vtkSmartPointer<vtkPolyData> UnitSquareMesh(int g)
{
  auto pd = solt_test::CloudOf(solt_test::PlaneGrid(g, 1.0 / (g - 1)));
  vtkNew<vtkCellArray> polys;
  for (int i = 0; i + 1 < g; ++i)
  {
    for (int j = 0; j + 1 < g; ++j)
    {
      const vtkIdType a = i * g + j, b = (i + 1) * g + j, c = (i + 1) * g + j + 1, d = i * g + j + 1;
      const vtkIdType t1[3] = { a, b, c }, t2[3] = { a, c, d };
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  }
  pd->SetPolys(polys);
  return pd;
}

struct MetricsRun
{
  vtkNew<vtkResamplingMetrics> Filter;
  solt_test::MessageCounter Messages{ Filter };
  int& Errors = Messages.Errors;
  int& Warnings = Messages.Warnings;
  // The volume (a SOLT reconstruction per input) only where a test is about it.
  MetricsRun(vtkDataObject* reference, vtkDataObject* result, bool volume = false)
  {
    this->Filter->SetComputeVolume(volume);
    this->Filter->SetReferenceData(reference);
    this->Filter->SetResultData(result);
    this->Filter->Update();
  }
  double Get(const char* name)
  {
    vtkTable* t = vtkTable::SafeDownCast(this->Filter->GetOutputDataObject(0));
    auto col = vtkDataArray::SafeDownCast(t->GetColumnByName(name));
    EXPECT_NE(col, nullptr) << name;
    return col ? col->GetTuple1(0) : std::numeric_limits<double>::quiet_NaN();
  }
};

double BruteNN(const std::vector<double>& from, std::size_t i, const std::vector<double>& to,
  bool skipSame)
{
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < to.size(); j += 3)
  {
    if (skipSame && j == i)
    {
      continue;
    }
    const double dx = from[i] - to[j], dy = from[i + 1] - to[j + 1], dz = from[i + 2] - to[j + 2];
    best = std::min(best, std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  return best;
}
}

TEST(ResamplingMetrics, ConcentricSpheresHausdorffIsTheRadiusDifference)
{
  auto inner = solt_test::FibonacciSphere(500, 1.0);
  auto outer = solt_test::FibonacciSphere(500, 1.1);
  MetricsRun run(solt_test::CloudOf(inner), solt_test::CloudOf(outer));
  EXPECT_NEAR(run.Get("HausdorffDistance"), 0.1, 1e-9);
  EXPECT_NEAR(run.Get("ChamferDistance"), 0.1, 1e-9);
  EXPECT_NEAR(run.Get("Hausdorff99Distance"), 0.1, 1e-9);
  EXPECT_NEAR(run.Get("HausdorffDistancePercent"), 100.0 * 0.1 / run.Get("Diagonal"), 1e-9);
  EXPECT_NEAR(run.Get("CompressionRatio"), 1.0, 1e-12);
}

TEST(ResamplingMetrics, PerfectLatticeIsPerfectlyUniform)
{
  auto lattice = solt_test::PlaneGrid(30, 0.5);
  MetricsRun run(UnitSquareMesh(5), solt_test::CloudOf(lattice));
  EXPECT_NEAR(run.Get("Uniformity"), 100.0, 1e-9);
  EXPECT_NEAR(run.Get("MeanNearestNeighbor"), 0.5, 1e-12);
  EXPECT_NEAR(run.Get("MinNearestNeighbor"), 0.5, 1e-12);
}

TEST(ResamplingMetrics, ACloudAgainstItselfHasZeroDistances)
{
  auto cloud = solt_test::CloudOf(solt_test::FibonacciSphere(2000));
  MetricsRun run(cloud, cloud);
  for (const char* name : { "ChamferDistance", "ChamferSquaredPaper", "HausdorffDistance",
         "Hausdorff99Distance", "Coverage" })
  {
    EXPECT_EQ(run.Get(name), 0.0) << name;
  }
  EXPECT_TRUE(std::isnan(run.Get("PointToSurfaceMean"))) << "no reference triangles";
  EXPECT_EQ(run.Errors, 0);
}

TEST(ResamplingMetrics, CoverageOfACutOutPatchIsItsInradius)
{
  const double R = 0.1;
  std::vector<double> holed;
  const int g = 201;
  for (int i = 0; i < g; ++i)
  {
    for (int j = 0; j < g; ++j)
    {
      const double x = i / (g - 1.0), y = j / (g - 1.0);
      if ((x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5) >= R * R)
      {
        holed.insert(holed.end(), { x, y, 0.0 });
      }
    }
  }
  MetricsRun run(UnitSquareMesh(11), solt_test::CloudOf(holed));
  EXPECT_NEAR(run.Get("Coverage"), R, 0.005) << "the disc's centre is R from the result";
  // Without the hole the coverage is about half a grid diagonal.
  MetricsRun full(UnitSquareMesh(11), solt_test::CloudOf(solt_test::PlaneGrid(g, 1.0 / (g - 1))));
  EXPECT_LE(full.Get("Coverage"), 0.5 * std::sqrt(2.0) / (g - 1) + 1e-9);
  EXPECT_NEAR(full.Get("SurfaceArea"), 1.0, 1e-12);
}

TEST(ResamplingMetrics, PointToSurfaceIsExactNotNearestVertex)
{
  // One big triangle; result points 0.01 above its interior, far from its vertices.
  auto tri = solt_test::CloudOf({ 0, 0, 0, 10, 0, 0, 0, 10, 0 });
  vtkNew<vtkCellArray> polys;
  const vtkIdType ids[3] = { 0, 1, 2 };
  polys->InsertNextCell(3, ids);
  tri->SetPolys(polys);
  MetricsRun run(tri, solt_test::CloudOf({ 2, 2, 0.01, 3, 2, -0.01, 2.5, 3, 0.01 }));
  EXPECT_NEAR(run.Get("PointToSurfaceMean"), 0.01, 1e-12);
  EXPECT_NEAR(run.Get("PointToSurfaceMax"), 0.01, 1e-12);
}

TEST(ResamplingMetrics, AgreesWithBruteForceOnRandomClouds)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 3; ++trial)
  {
    std::vector<double> a, b;
    for (int i = 0; i < 300 + 50 * trial; ++i)
    {
      a.insert(a.end(), { u(rng), u(rng), 0.3 * u(rng) });
    }
    for (int i = 0; i < 200 + 70 * trial; ++i)
    {
      b.insert(b.end(), { u(rng), u(rng), 0.3 * u(rng) });
    }
    std::vector<double> ab, ba, bb;
    for (std::size_t i = 0; i < b.size(); i += 3)
    {
      ba.push_back(BruteNN(b, i, a, false));
      bb.push_back(BruteNN(b, i, b, true));
    }
    for (std::size_t i = 0; i < a.size(); i += 3)
    {
      ab.push_back(BruteNN(a, i, b, false));
    }
    auto mean = [](const std::vector<double>& v) {
      double s = 0.0;
      for (double x : v)
      {
        s += x;
      }
      return s / v.size();
    };
    auto pct99 = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[static_cast<std::size_t>(std::ceil(0.99 * v.size())) - 1];
    };
    MetricsRun run(solt_test::CloudOf(a), solt_test::CloudOf(b));
    EXPECT_NEAR(run.Get("ChamferDistance"), 0.5 * (mean(ba) + mean(ab)), 1e-12);
    EXPECT_NEAR(run.Get("HausdorffDistance"),
      std::max(*std::max_element(ba.begin(), ba.end()), *std::max_element(ab.begin(), ab.end())),
      1e-12);
    EXPECT_NEAR(run.Get("Hausdorff99Distance"), std::max(pct99(ba), pct99(ab)), 1e-12);
    const double mu = mean(bb);
    double var = 0.0;
    for (double d : bb)
    {
      var += (d - mu) * (d - mu);
    }
    EXPECT_NEAR(run.Get("Uniformity"), 100.0 * (1.0 - std::sqrt(var / bb.size()) / mu), 1e-9);
    EXPECT_NEAR(run.Get("MinNearestNeighbor"), *std::min_element(bb.begin(), bb.end()), 1e-12);
  }
}

TEST(ResamplingMetrics, TriangleDistanceAgreesWithBruteForce)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> pts;
  std::vector<std::int32_t> tris;
  for (int t = 0; t < 200; ++t)
  {
    const double c[3] = { u(rng), u(rng), u(rng) };
    for (int v = 0; v < 3; ++v)
    {
      pts.insert(pts.end(), { c[0] + 0.2 * u(rng), c[1] + 0.2 * u(rng), c[2] + 0.2 * u(rng) });
      tris.push_back(3 * t + v);
    }
  }
  solt::TriangleGrid grid(pts.data(), tris.data(), 200);
  for (int q = 0; q < 300; ++q)
  {
    const double x[3] = { 1.5 * u(rng), 1.5 * u(rng), 1.5 * u(rng) };
    double best = std::numeric_limits<double>::infinity();
    for (int t = 0; t < 200; ++t)
    {
      best = std::min(best, solt::PointTriangleDistance2(x, &pts[9 * t], &pts[9 * t + 3], &pts[9 * t + 6]));
    }
    ASSERT_NEAR(grid.Closest(x), best, 1e-12);
  }
  // Closest point of a triangle to a point above an edge, a vertex and the interior.
  const double a[3] = { 0, 0, 0 }, b[3] = { 1, 0, 0 }, c[3] = { 0, 1, 0 };
  const double pe[3] = { 0.5, -1, 0 }, pv[3] = { 2, -1, 0 }, pi[3] = { 0.2, 0.2, 3 };
  EXPECT_NEAR(solt::PointTriangleDistance2(pe, a, b, c), 1.0, 1e-15);
  EXPECT_NEAR(solt::PointTriangleDistance2(pv, a, b, c), 2.0, 1e-15);
  EXPECT_NEAR(solt::PointTriangleDistance2(pi, a, b, c), 9.0, 1e-15);
}

TEST(ResamplingMetrics, IdenticalForOneAndTwoThreads)
{
  auto ref = UnitSquareMesh(30);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> res;
  for (int i = 0; i < 30000; ++i)
  {
    res.insert(res.end(), { u(rng), u(rng), 0.01 * u(rng) });
  }
  auto cloud = solt_test::CloudOf(res);
  const char* names[] = { "ChamferDistance", "HausdorffDistance", "Hausdorff99Distance",
    "PointToSurfaceMean", "PointToSurfaceMax", "Coverage", "Uniformity", "RelativeRadius",
  };
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(1);
  MetricsRun one(ref, cloud);
  vtkSMPTools::Initialize(2);
  MetricsRun two(ref, cloud);
  for (const char* name : names)
  {
    EXPECT_EQ(one.Get(name), two.Get(name)) << name;
  }
  // The volume path on a closed shape (the open square's volume error is NaN).
  auto sphere = solt_test::CloudOf(solt_test::FibonacciSphere(3000));
  vtkSMPTools::Initialize(1);
  MetricsRun vone(sphere, solt_test::CloudOf(solt_test::FibonacciSphere(2000, 1.0, 0.3)), true);
  vtkSMPTools::Initialize(2);
  MetricsRun vtwo(sphere, solt_test::CloudOf(solt_test::FibonacciSphere(2000, 1.0, 0.3)), true);
  vtkSMPTools::Initialize(0);
  EXPECT_TRUE(std::isfinite(vone.Get("VolumeError")));
  EXPECT_EQ(vone.Get("VolumeError"), vtwo.Get("VolumeError"));
}

TEST(ResamplingMetricsBadInput, EmptyOrTinyInputsAreErrors)
{
  vtkNew<vtkPolyData> empty;
  auto cloud = solt_test::CloudOf(solt_test::FibonacciSphere(100));
  MetricsRun noRef(empty, cloud);
  EXPECT_EQ(noRef.Errors, 1);
  EXPECT_EQ(vtkTable::SafeDownCast(noRef.Filter->GetOutputDataObject(0))->GetNumberOfColumns(), 0);
  MetricsRun oneResult(cloud, solt_test::CloudOf({ 0, 0, 0 }));
  EXPECT_EQ(oneResult.Errors, 1);
  vtkNew<vtkResamplingMetrics> missing;
  missing->SetReferenceData(cloud);
  missing->SetResultData(empty); // not a missing connection, but an empty result
  missing->Update();
  EXPECT_EQ(vtkTable::SafeDownCast(missing->GetOutputDataObject(0))->GetNumberOfColumns(), 0);
}

TEST(ResamplingMetricsBadInput, CoordinatesBeyondTheDoubleRangeAreAnError)
{
  // Two points at -1e308 and 1e308: finite, but their span overflows (no grid can hold it).
  auto xyz = solt_test::FibonacciSphere(300);
  xyz.insert(xyz.end(), { 1e308, 1e308, 1e308, -1e308, -1e308, -1e308 });
  MetricsRun run(solt_test::CloudOf(xyz), solt_test::CloudOf(xyz));
  EXPECT_EQ(run.Errors, 1);
  EXPECT_EQ(vtkTable::SafeDownCast(run.Filter->GetOutputDataObject(0))->GetNumberOfColumns(), 0);
  MetricsRun mixed(solt_test::CloudOf(solt_test::FibonacciSphere(300)), solt_test::CloudOf(xyz));
  EXPECT_EQ(mixed.Errors, 1);
}

TEST(ResamplingMetricsBadInput, NaNPointsAreSkippedWithAWarning)
{
  auto xyz = solt_test::FibonacciSphere(300);
  auto withNaN = xyz;
  withNaN[5] = std::numeric_limits<double>::quiet_NaN();
  withNaN[33] = std::numeric_limits<double>::infinity();
  MetricsRun run(solt_test::CloudOf(xyz), solt_test::CloudOf(withNaN));
  EXPECT_EQ(run.Warnings, 1);
  EXPECT_EQ(run.Get("ResultPoints"), 298.0);
  EXPECT_TRUE(std::isfinite(run.Get("ChamferDistance")));
}

namespace
{
vtkSmartPointer<vtkPolyData> MeshData(const solt_test::Mesh& m)
{
  auto pd = solt_test::CloudOf(m.Points);
  vtkNew<vtkCellArray> polys;
  for (std::size_t t = 0; t < m.Triangles.size(); t += 3)
  {
    const vtkIdType ids[3] = { m.Triangles[t], m.Triangles[t + 1], m.Triangles[t + 2] };
    polys->InsertNextCell(3, ids);
  }
  pd->SetPolys(polys);
  return pd;
}
constexpr double kBall = 4.0 / 3.0 * 3.14159265358979323846;
}

TEST(ResamplingMetricsVolume, ClosedReferenceIsExactAndASphereCloudKeepsItsVolume)
{
  auto sphere = MeshData(solt_test::GeodesicSphere(5, 1.0));
  MetricsRun run(sphere, solt_test::CloudOf(solt_test::FibonacciSphere(4000)), true);
  EXPECT_EQ(run.Errors, 0);
  EXPECT_EQ(run.Get("ReferenceVolumeExact"), 1.0);
  EXPECT_NEAR(run.Get("ReferenceVolume"), kBall, 0.005 * kBall);
  EXPECT_NEAR(run.Get("ResultVolume"), kBall, 0.02 * kBall);
  EXPECT_LT(run.Get("VolumeError"), 2.0);
  EXPECT_LT(run.Get("VolumeAmbiguity"), 10.0);
}

TEST(ResamplingMetricsVolume, AReferenceFromTheGridIsComparedWithAResultFromTheGrid)
{
  // A sphere mesh with one triangle repeated has edges of three triangles, so its volume
  // comes from the winding-number grid, whose cells cut by the surface bias it. The
  // result, the mesh's own vertices, is then measured on the grid too, so the bias cancels
  // instead of showing as a volume error.
  solt_test::Mesh mesh = solt_test::GeodesicSphere(5, 1.0);
  mesh.Triangles.insert(mesh.Triangles.end(), mesh.Triangles.begin(), mesh.Triangles.begin() + 3);
  MetricsRun run(MeshData(mesh), solt_test::CloudOf(mesh.Points), true);
  EXPECT_EQ(run.Errors, 0);
  EXPECT_EQ(run.Get("ReferenceVolumeExact"), 0.0);
  EXPECT_NEAR(run.Get("ReferenceVolume"), kBall, 0.01 * kBall);
  EXPECT_LT(run.Get("VolumeError"), 0.03) << "measured 0.058 with the result's volume closed up";
}

TEST(ResamplingMetricsVolume, AShrunkResultShowsItsVolumeLoss)
{
  // Radius 0.9: 27.1% less volume.
  MetricsRun run(MeshData(solt_test::GeodesicSphere(5, 1.0)), solt_test::CloudOf(solt_test::FibonacciSphere(4000, 0.9)), true);
  EXPECT_NEAR(run.Get("VolumeError"), 100.0 * (1.0 - 0.729), 2.0);
}

TEST(ResamplingMetricsVolume, CloudReferenceIsReconstructed)
{
  auto torusRef = solt_test::CloudOf(solt_test::Torus(120, 40, 1.0, 0.35));
  auto torusRes = solt_test::CloudOf(solt_test::Torus(90, 30, 1.0, 0.35, 0.5));
  MetricsRun run(torusRef, torusRes, true);
  const double exact = 2.0 * 3.14159265358979323846 * 3.14159265358979323846 * 1.0 * 0.35 * 0.35;
  EXPECT_EQ(run.Get("ReferenceVolumeExact"), 0.0);
  EXPECT_NEAR(run.Get("ReferenceVolume"), exact, 0.03 * exact);
  EXPECT_NEAR(run.Get("ResultVolume"), exact, 0.03 * exact);
  EXPECT_LT(run.Get("VolumeError"), 3.0);
}

TEST(ResamplingMetricsVolume, TheInnerSOLTReportsProgressAndHonoursAbort)
{
  // The result's volume step, [0.8, 0.98], runs a SOLT of the result: its progress shows in
  // [0.8, 0.89], and an abort requested there stops it and the filter (empty table).
  auto sphere = MeshData(solt_test::GeodesicSphere(5, 1.0));
  auto cloud = solt_test::CloudOf(solt_test::FibonacciSphere(20000));
  for (bool abort : { false, true })
  {
    vtkNew<vtkResamplingMetrics> metrics;
    solt_test::ProgressRecorder progress(metrics);
    progress.Arm(abort, 0.8, 0.89);
    metrics->SetReferenceData(sphere);
    metrics->SetResultData(cloud);
    metrics->Update();
    vtkTable* t = vtkTable::SafeDownCast(metrics->GetOutputDataObject(0));
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->GetNumberOfRows(), abort ? 0 : 1) << abort;
    progress.ExpectWindowReportedOrStopped();
  }
}

TEST(ResamplingMetricsVolume, OpenSurfacesAreFlaggedAndVolumeCanBeTurnedOff)
{
  auto square = UnitSquareMesh(30);
  MetricsRun open(square, solt_test::CloudOf(solt_test::PlaneGrid(20, 1.0 / 19)), true);
  EXPECT_EQ(open.Errors, 0);
  EXPECT_EQ(open.Get("ReferenceVolumeExact"), 0.0);
  const double ambiguity = open.Get("VolumeAmbiguity");
  EXPECT_TRUE(std::isnan(ambiguity) || ambiguity > 50.0) << ambiguity;

  vtkNew<vtkResamplingMetrics> off;
  off->ComputeVolumeOff();
  off->SetReferenceData(MeshData(solt_test::GeodesicSphere(3, 1.0)));
  off->SetResultData(solt_test::CloudOf(solt_test::FibonacciSphere(500)));
  off->Update();
  auto t = vtkTable::SafeDownCast(off->GetOutputDataObject(0));
  EXPECT_TRUE(std::isnan(vtkDataArray::SafeDownCast(t->GetColumnByName("VolumeError"))->GetTuple1(0)));
  EXPECT_TRUE(std::isfinite(vtkDataArray::SafeDownCast(t->GetColumnByName("ChamferDistance"))->GetTuple1(0)));
}

namespace
{
// A mesh of the given points (x, y, z) and triangles.
vtkSmartPointer<vtkPolyData> TriangleMesh(
  const std::vector<double>& xyz, const std::vector<vtkIdType>& triangles)
{
  auto pd = solt_test::CloudOf(xyz);
  vtkNew<vtkCellArray> polys;
  for (std::size_t t = 0; t < triangles.size(); t += 3)
  {
    polys->InsertNextCell(3, triangles.data() + t);
  }
  pd->SetPolys(polys);
  return pd;
}

vtkTable* AreaHistogram(MetricsRun& run)
{
  return vtkTable::SafeDownCast(run.Filter->GetOutputDataObject(2));
}

double Column(vtkTable* t, const char* name, vtkIdType row)
{
  auto col = vtkDataArray::SafeDownCast(t->GetColumnByName(name));
  EXPECT_NE(col, nullptr) << name;
  return col ? col->GetTuple1(row) : std::numeric_limits<double>::quiet_NaN();
}
}

TEST(ResamplingMetricsTriangles, ARightTriangleGridHas45DegreesAndEqualAreas)
{
  auto grid = UnitSquareMesh(11);
  MetricsRun run(grid, grid);
  EXPECT_EQ(run.Errors + run.Warnings, 0);
  EXPECT_EQ(run.Get("ResultTriangles"), 200.0);
  EXPECT_NEAR(run.Get("MinimumAngle"), 45.0, 1e-9);
  EXPECT_NEAR(run.Get("MeanMinimumAngle"), 45.0, 1e-9);
  EXPECT_EQ(run.Get("MinimumAngleAbove20Percent"), 100.0);
  EXPECT_EQ(run.Get("MinimumAngleAbove30Percent"), 100.0);
  EXPECT_NEAR(run.Get("MeanTriangleArea"), 0.5 * 0.1 * 0.1, 1e-12);
  vtkTable* h = AreaHistogram(run);
  ASSERT_EQ(h->GetNumberOfRows(), 30);
  double total = 0.0;
  for (vtkIdType b = 0; b < 30; ++b)
  {
    total += Column(h, "Count", b);
    EXPECT_NEAR(Column(h, "BinLower", b), 0.1 * b, 1e-12);
  }
  EXPECT_EQ(total, 200.0);
  // Every area is the mean (a ratio of 1 to rounding): bin [0.9, 1) or [1, 1.1).
  EXPECT_EQ(Column(h, "Count", 9) + Column(h, "Count", 10), 200.0);
  EXPECT_NEAR(Column(h, "Fraction", 9) + Column(h, "Fraction", 10), 1.0, 1e-12);
}

TEST(ResamplingMetricsTriangles, KnownAreasAndAnglesFillTheirBins)
{
  // Areas 0.55 and 1.45 (mean 1: ratios in bins 5 and 14), minimum angles atan(1 / 1.1)
  // and atan(1 / 2.9); a third triangle 100x the others lands in the last bin.
  const double pi = 3.14159265358979323846;
  auto two = TriangleMesh({ 0, 0, 0, 1.1, 0, 0, 0, 1, 0, 3, 0, 0, 5.9, 0, 0, 3, 1, 0 },
    { 0, 1, 2, 3, 4, 5 });
  MetricsRun run(two, two);
  EXPECT_EQ(run.Get("ResultTriangles"), 2.0);
  EXPECT_NEAR(run.Get("MinimumAngle"), std::atan(1.0 / 2.9) * 180.0 / pi, 1e-9);
  EXPECT_NEAR(run.Get("MeanMinimumAngle"),
    0.5 * (std::atan(1.0 / 1.1) + std::atan(1.0 / 2.9)) * 180.0 / pi, 1e-9);
  EXPECT_EQ(run.Get("MinimumAngleAbove20Percent"), 50.0);
  EXPECT_EQ(run.Get("MinimumAngleAbove30Percent"), 50.0);
  EXPECT_NEAR(run.Get("MeanTriangleArea"), 1.0, 1e-12);
  vtkTable* h = AreaHistogram(run);
  for (vtkIdType b = 0; b < h->GetNumberOfRows(); ++b)
  {
    EXPECT_EQ(Column(h, "Count", b), (b == 5 || b == 14) ? 1.0 : 0.0) << "bin " << b;
  }
  auto three = TriangleMesh({ 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 100, 0, 1, 0, 2, 1 },
    { 0, 1, 2, 3, 4, 5 }); // areas 0.5 and 100: ratios 0.01 and 1.99
  auto skewed = TriangleMesh({ 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1, 0, 0, 2,
                               1, 0, 2, 0, 1, 2, 0, 0, 3, 1000, 0, 3, 0, 1, 3 },
    { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11 }); // 0.5, 0.5, 0.5, 500: mean 125.375
  MetricsRun runSkewed(skewed, skewed);
  vtkTable* hs = AreaHistogram(runSkewed);
  ASSERT_EQ(hs->GetNumberOfRows(), 30);
  EXPECT_EQ(Column(hs, "Count", 0), 3.0);  // 0.004 of the mean
  EXPECT_EQ(Column(hs, "Count", 29), 1.0); // 3.99 of the mean: the last bin holds it
  MetricsRun runThree(three, three);
  EXPECT_EQ(Column(AreaHistogram(runThree), "Count", 0), 1.0);
  EXPECT_EQ(Column(AreaHistogram(runThree), "Count", 19), 1.0);
}

TEST(ResamplingMetricsTriangles, ACloudResultHasNoTriangleQuality)
{
  auto grid = UnitSquareMesh(6);
  MetricsRun run(grid, solt_test::CloudOf(solt_test::PlaneGrid(6, 0.2)));
  EXPECT_EQ(run.Errors, 0);
  EXPECT_EQ(run.Get("ResultTriangles"), 0.0);
  EXPECT_TRUE(std::isnan(run.Get("MinimumAngle")));
  EXPECT_TRUE(std::isnan(run.Get("MinimumAngleAbove20Percent")));
  EXPECT_TRUE(std::isnan(run.Get("MeanTriangleArea")));
  EXPECT_EQ(AreaHistogram(run)->GetNumberOfRows(), 0);
  // The point metrics do not depend on whether the result carries triangles.
  MetricsRun meshRun(grid, grid);
  MetricsRun cloudRun(grid, solt_test::CloudOf(solt_test::PlaneGrid(6, 0.2)));
  EXPECT_EQ(meshRun.Get("ResultPoints"), cloudRun.Get("ResultPoints"));
  EXPECT_NEAR(meshRun.Get("ChamferDistance"), cloudRun.Get("ChamferDistance"), 1e-12);
}

TEST(ResamplingMetricsBadInput, DegenerateAndNaNTrianglesOfAMeshResult)
{
  // A flat (collinear) triangle counts with a minimum angle of 0; a triangle on a NaN
  // point is left out with the point's warning.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto mesh = TriangleMesh({ 0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, nan, 0, 0 },
    { 0, 1, 2, 0, 1, 3, 0, 2, 4 });
  auto reference = UnitSquareMesh(4);
  MetricsRun run(reference, mesh);
  EXPECT_EQ(run.Errors, 0);
  EXPECT_EQ(run.Warnings, 1);
  EXPECT_EQ(run.Get("ResultTriangles"), 2.0);
  EXPECT_EQ(run.Get("MinimumAngle"), 0.0);
  EXPECT_EQ(run.Get("MinimumAngleAbove20Percent"), 50.0);
  vtkTable* h = AreaHistogram(run);
  EXPECT_EQ(Column(h, "Count", 0), 1.0);  // the flat triangle: area 0
  // 0.5 of a mean of 0.25: a ratio of 2, on the edge of bins 19 and 20 to rounding.
  EXPECT_EQ(Column(h, "Count", 19) + Column(h, "Count", 20), 1.0);
  // Only degenerate triangles: a mean area of 0, every bin empty, no division by zero.
  auto flat = TriangleMesh({ 0, 0, 0, 1, 0, 0, 2, 0, 0 }, { 0, 1, 2 });
  MetricsRun flatRun(reference, flat);
  EXPECT_EQ(flatRun.Get("ResultTriangles"), 1.0);
  EXPECT_EQ(flatRun.Get("MeanTriangleArea"), 0.0);
  double total = 0.0;
  for (vtkIdType b = 0; b < AreaHistogram(flatRun)->GetNumberOfRows(); ++b)
  {
    total += Column(AreaHistogram(flatRun), "Count", b);
  }
  EXPECT_EQ(total, 0.0);
}
