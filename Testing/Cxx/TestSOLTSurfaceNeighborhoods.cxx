// SPDX-License-Identifier: BSD-3-Clause
// Tests of vtkSOLTSurface's neighbourhood choices: sheet separation on thin walls and
// sector completion (AdaptiveNeighborhoods) on clouds of uneven density.
#include "SOLTSmallPiecesSearch.h"
#include "TestData.h"
#include "vtkSOLTSurface.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkGenericCell.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
// An n x n jittered grid of pitch 1 (jitter up to 0.3) in the plane z.
void AddJitteredPlane(int n, double z, std::mt19937& rng, std::vector<double>& xyz)
{
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      xyz.push_back(i + 0.5 + jitter(rng));
      xyz.push_back(j + 0.5 + jitter(rng));
      xyz.push_back(z);
    }
  }
}

// Triangles of the surface with vertices on both planes (ids below and from `split`)
// whose centroid lies farther than `margin` from the border of the square [0, n]^2.
int CountBridging(vtkPolyData* surface, vtkIdType split, double n, double margin)
{
  int bridging = 0;
  vtkIdType npts;
  const vtkIdType* pts;
  auto it = vtkSmartPointer<vtkCellArrayIterator>::Take(surface->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(npts, pts);
    int below = 0;
    double c[3] = { 0.0, 0.0, 0.0 };
    for (vtkIdType i = 0; i < npts; ++i)
    {
      below += pts[i] < split;
      double x[3];
      surface->GetPoint(pts[i], x);
      c[0] += x[0] / npts;
      c[1] += x[1] / npts;
    }
    const double border = std::min(std::min(c[0], n - c[0]), std::min(c[1], n - c[1]));
    bridging += below > 0 && below < npts && border > margin;
  }
  return bridging;
}

vtkSmartPointer<vtkPolyData> SOLTOf(
  vtkPolyData* cloud, bool sheets, bool adaptive, double guard = 3.0)
{
  vtkNew<vtkSOLTSurface> f;
  f->SetTriangleGuard(guard);
  f->SetSheetSeparation(sheets);
  f->SetAdaptiveNeighborhoods(adaptive);
  f->SetInputData(cloud);
  f->Update();
  vtkSmartPointer<vtkPolyData> out = f->GetOutput();
  return out;
}

// A plane z = 0 of L x W whose density grows 20x along x (random, fixed seed).
std::vector<double> GradedPlane(int n, double length, double width, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const double a = std::log(20.0) / length;
  std::vector<double> xyz;
  for (int i = 0; i < n; ++i)
  {
    // Inverse CDF of the density exp(a x) on [0, length].
    xyz.push_back(std::log(1.0 + uni(rng) * (std::exp(a * length) - 1.0)) / a);
    xyz.push_back(uni(rng) * width);
    xyz.push_back(0.0);
  }
  return xyz;
}

// Points of a grid of step `step` inside the plane (a margin from its border) that no
// triangle covers (the surface lies in z = 0, so covered means at distance 0), and the
// largest distance from a grid point to the triangles into *worst.
int CountUncovered(vtkPolyData* surface,
                   double length,
                   double width,
                   double margin,
                   double step,
                   double* worst)
{
  vtkNew<vtkStaticCellLocator> loc;
  loc->SetDataSet(surface);
  loc->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  int uncovered = 0;
  *worst = 0.0;
  for (double x = margin; x <= length - margin; x += step)
  {
    for (double y = margin; y <= width - margin; y += step)
    {
      double p[3] = { x, y, 0.0 }, closest[3], d2;
      vtkIdType cellId;
      int subId;
      loc->FindClosestPoint(p, closest, cell, cellId, subId, d2);
      uncovered += d2 > 1e-18;
      *worst = std::max(*worst, std::sqrt(d2));
    }
  }
  return uncovered;
}
}

//------------------------------------------------------------------------------
// The isolated small pieces' k nearest (SOLTSmallPiecesSearch): the scans of the points
// give the grid's ids in the grid's order, ties by id included (a cloud with duplicates),
// with one and two threads; past the budget (0 here) the grid answers, built again.
TEST(SOLTSurfaceNeighborhoods, SmallPiecesScansGiveTheGridsNearest)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const solt::Index n = 3000;
  solt::LargeVector<double> xyz(3 * static_cast<std::size_t>(n));
  for (auto& c : xyz)
  {
    c = u(rng);
  }
  std::copy_n(xyz.begin(), 300, xyz.begin() + 300); // 100 points twice
  SOLTNeighborQuery query(xyz, n, nullptr);
  const solt::CandidateSearch grid = [&query](solt::Index p, int count, solt::Index* ids) {
    bool truncated;
    return query.Find(p, count, -1.0, ids, &truncated);
  };
  for (int threads : { 1, 2 })
  {
    vtkSMPTools::Initialize(threads);
    query.Suspend();
    SOLTSmallPiecesSearch scans(&query, &xyz, grid);
    SOLTSmallPiecesSearch pastBudget(&query, &xyz, grid, 0);
    for (solt::Index p = 0; p < n; p += 37)
    {
      solt::Index a[64], b[64], c[64];
      const int found = scans(p, 64, a);
      ASSERT_EQ(found, 64);
      ASSERT_EQ(pastBudget(p, 64, b), 64);
      ASSERT_EQ(grid(p, 64, c), 64);
      EXPECT_TRUE(std::equal(a, a + 64, c)) << "point " << p << ", " << threads << " threads";
      EXPECT_TRUE(std::equal(b, b + 64, c)) << "point " << p;
    }
  }
  vtkSMPTools::Initialize(0);
}

TEST(SOLTSurfaceSheets, TwoPlanesOneAndAHalfSpacingsApartAreNotBridged)
{
  std::mt19937 rng(11);
  std::vector<double> xyz;
  AddJitteredPlane(30, 0.0, rng, xyz);
  const vtkIdType split = static_cast<vtkIdType>(xyz.size() / 3);
  AddJitteredPlane(30, 1.5, rng, xyz);
  auto cloud = solt_test::CloudOf(xyz);
  auto separated = SOLTOf(cloud, true, false);
  ASSERT_GT(separated->GetNumberOfCells(), 2 * 2 * 29 * 29 * 0.9) << "both planes triangulated";
  std::cout << "bridging triangles: " << CountBridging(separated, split, 30.0, -1.0) << " (all), "
            << CountBridging(separated, split, 30.0, 2.0) << " (2 spacings from the open border)\n";
  // The open border of two stacked squares (unlike a closed wall's rim) is excluded. A
  // neighbourhood whose split stays unclear can still bridge: at most 1 per mille.
  EXPECT_LE(CountBridging(separated, split, 30.0, 2.0), separated->GetNumberOfCells() / 1000)
    << "triangles join the two planes";
  // Without the separation the fans bridge the gap (the case this guards against).
  EXPECT_GT(CountBridging(SOLTOf(cloud, false, false), split, 30.0, 2.0), 100);
}

TEST(SOLTSurfaceSheets, ASinglePlaneIsUnchanged)
{
  // A flat, a noisy and a curved single sheet show no split: the separation changes nothing.
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<double> xyz;
  AddJitteredPlane(30, 0.0, rng, xyz);
  for (std::size_t i = 0; i < xyz.size(); i += 3)
  {
    xyz[i + 2] = 0.02 * (xyz[i] - 15.0) * (xyz[i] - 15.0) + noise(rng);
  }
  auto cloud = solt_test::CloudOf(xyz);
  auto on = SOLTOf(cloud, true, false), off = SOLTOf(cloud, false, false);
  EXPECT_EQ(on->GetNumberOfCells(), off->GetNumberOfCells());
}

TEST(SOLTSurfaceSheets, IdenticalForOneAndTwoThreads)
{
  std::mt19937 rng(5);
  std::vector<double> xyz;
  AddJitteredPlane(25, 0.0, rng, xyz);
  AddJitteredPlane(25, 1.0, rng, xyz);
  auto cloud = solt_test::CloudOf(xyz);
  vtkSMPTools::Initialize(1);
  auto one = vtkSmartPointer<vtkPolyData>::New();
  one->DeepCopy(SOLTOf(cloud, true, true));
  vtkSMPTools::Initialize(2);
  auto two = SOLTOf(cloud, true, true);
  vtkSMPTools::Initialize(0);
  ASSERT_EQ(one->GetNumberOfCells(), two->GetNumberOfCells());
  vtkIdType n1, n2;
  const vtkIdType *p1, *p2;
  for (vtkIdType c = 0; c < one->GetNumberOfCells(); ++c)
  {
    one->GetCellPoints(c, n1, p1);
    two->GetCellPoints(c, n2, p2);
    ASSERT_EQ(std::vector<vtkIdType>(p1, p1 + n1), std::vector<vtkIdType>(p2, p2 + n2))
      << "triangle " << c;
  }
}

//------------------------------------------------------------------------------
TEST(SOLTSurfaceDensity, TwentyFoldGradedPlaneHasNoLargeHoles)
{
  const double length = 60.0, width = 30.0;
  auto cloud = solt_test::CloudOf(GradedPlane(3000, length, width, 5));
  // Mean spacing about 1.8 at the sparse end, 0.4 at the dense end; a margin of 3 leaves
  // the open border out. Fans of random points leave hairline slits between them even at
  // uniform density, so a hole is a grid point farther than 0.7 (0.4 sparse spacings)
  // from every triangle. The triangle guard is off here: at its default (3) it opens
  // triangles across the density gradient (largest distance 0.96 with sector completion,
  // 1.00 without; docs/design/solt-surface.md), which this test does not measure.
  double adaptiveWorst = 0.0, fixedWorst = 0.0;
  const int adaptive =
    CountUncovered(SOLTOf(cloud, true, true, 0.0), length, width, 3.0, 0.25, &adaptiveWorst);
  const int fixed =
    CountUncovered(SOLTOf(cloud, true, false, 0.0), length, width, 3.0, 0.25, &fixedWorst);
  std::cout << "uncovered grid points " << adaptive << " (adaptive) vs " << fixed
            << "; largest distance " << adaptiveWorst << " vs " << fixedWorst << "\n";
  EXPECT_LE(adaptiveWorst, 0.7) << "a hole in the SOLT of the graded plane";
  EXPECT_LT(adaptiveWorst, fixedWorst);
  EXPECT_LT(adaptive, fixed) << "sector completion covers what the k nearest leave open ("
                             << adaptive << " vs " << fixed << " uncovered grid points; worst "
                             << adaptiveWorst << " vs " << fixedWorst << ")";
}
