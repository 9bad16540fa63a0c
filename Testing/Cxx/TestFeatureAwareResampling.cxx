// SPDX-License-Identifier: BSD-3-Clause
// vtkBlueNoiseResampler with FeatureAware on: samples exactly on the creases with no gap
// wider than 1.5 spacings, blue noise that keeps away from them and is denser near them,
// the plain result on surfaces without features, clamped parameters, determinism.
//
// Gap along a crease: every point of a true sharp edge (sampled at 1/10 of each edge)
// must have a feature sample within 0.75 x the feature spacing (field `FeatureSpacing`):
// then no two consecutive samples along the crease are more than 1.5 spacings apart.
#include "AnalyticShapes.h"
#include "MessageCounter.h"
#include "ProgressRecorder.h"
#include "TestData.h"
#include "TestFeatureGroundTruth.h"
#include "vtkBlueNoiseResampler.h"
#include "vtkSOLTSurface.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

namespace
{
using namespace solt_test;

vtkSmartPointer<vtkPolyData> Resample(vtkPolyData* cloud, vtkIdType target, bool featureAware,
  double factor = 2.0, int* warnings = nullptr, int method = 0)
{
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(cloud);
  vtkNew<vtkBlueNoiseResampler> resampler;
  MessageCounter messages(resampler);
  resampler->SetInputConnection(solt->GetOutputPort());
  resampler->SetTargetNumberOfPoints(target);
  resampler->SetFeatureAware(featureAware);
  resampler->SetFeatureDensityFactor(factor);
  resampler->SetFeatureDetectionMethod(method);
  resampler->SetSeed(3);
  resampler->Update();
  if (warnings)
  {
    *warnings = messages.Warnings;
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(resampler->GetOutput());
  return out;
}

struct CreaseCheck
{
  double WorstGap = 0.0;      // largest crease-point-to-nearest-feature-sample, / spacing
  double WorstOffCrease = 0.0; // largest feature-sample-to-true-edge distance, / diagonal
  double ClosestFree = 0.0;    // smallest free-to-feature-sample distance, / spacing
  int FeatureSamples = 0;
  double GapFreeFraction = 0.0; // crease points with a feature sample within 0.75 spacing
  double OnCreaseFraction = 0.0; // feature samples within 0.1% of the diagonal of a crease
};

CreaseCheck CheckCreases(vtkPolyData* out, const std::vector<Segment>& edges, double diag)
{
  CreaseCheck r;
  vtkDataArray* flag = out->GetPointData()->GetArray("IsFeatureSample");
  vtkDataArray* spacingArray = out->GetFieldData()->GetArray("FeatureSpacing");
  if (!flag || !spacingArray)
  {
    ADD_FAILURE() << "no IsFeatureSample / FeatureSpacing";
    return r;
  }
  const double spacing = spacingArray->GetTuple1(0);
  std::vector<std::array<double, 3>> fixed, free;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    std::array<double, 3> p;
    out->GetPoint(i, p.data());
    (flag->GetTuple1(i) != 0.0 ? fixed : free).push_back(p);
  }
  r.FeatureSamples = static_cast<int>(fixed.size());
  int onCrease = 0, creasePoints = 0, covered = 0;
  for (const auto& p : fixed)
  {
    const double d = EdgeDistance(p.data(), edges) / diag;
    r.WorstOffCrease = std::max(r.WorstOffCrease, d);
    onCrease += d <= 1e-3;
  }
  r.OnCreaseFraction = fixed.empty() ? 0.0 : static_cast<double>(onCrease) / fixed.size();
  for (const auto& e : edges)
  {
    for (int k = 0; k <= 10; ++k)
    {
      double q[3];
      for (int c = 0; c < 3; ++c)
      {
        q[c] = e[c] + (e[3 + c] - e[c]) * k / 10.0;
      }
      double best = std::numeric_limits<double>::infinity();
      for (const auto& p : fixed)
      {
        best = std::min(best, std::sqrt(vtkMath::Distance2BetweenPoints(q, p.data())));
      }
      r.WorstGap = std::max(r.WorstGap, 2.0 * best / spacing);
      ++creasePoints;
      covered += 2.0 * best <= 1.5 * spacing;
    }
  }
  r.GapFreeFraction = creasePoints ? static_cast<double>(covered) / creasePoints : 0.0;
  r.ClosestFree = std::numeric_limits<double>::infinity();
  for (const auto& f : free)
  {
    for (const auto& p : fixed)
    {
      r.ClosestFree = std::min(r.ClosestFree, std::sqrt(vtkMath::Distance2BetweenPoints(f.data(), p.data())) / spacing);
    }
  }
  std::cout << "feature samples " << r.FeatureSamples << " of " << out->GetNumberOfPoints()
            << ", spacing " << spacing << ", worst gap " << r.WorstGap
            << " spacings, worst off-crease " << r.WorstOffCrease
            << " diagonals, closest free sample " << r.ClosestFree << " spacings; crease points "
            << "without a gap " << r.GapFreeFraction << ", feature samples on a crease "
            << r.OnCreaseFraction << "\n";
  return r;
}

void ExpectCreasesKept(const CreaseCheck& r)
{
  EXPECT_GT(r.FeatureSamples, 0);
  EXPECT_LE(r.WorstGap, 1.5);
  EXPECT_LE(r.WorstOffCrease, 1e-3);
  EXPECT_GE(r.ClosestFree, 0.75 * (1.0 - 1e-6));
}
} // namespace

TEST(FeatureAwareResampling, Cube)
{
  const auto shape = JitteredCube(21, 3);
  auto cloud = CloudOf(shape.Points);
  auto out = Resample(cloud, 3000, true);
  EXPECT_EQ(out->GetNumberOfPoints(), 3000);
  ExpectCreasesKept(CheckCreases(out, shape.Edges, Diagonal(cloud)));
}

TEST(FeatureAwareResampling, Cylinder)
{
  const auto shape = ClosedCylinder(0.08, 5);
  auto cloud = CloudOf(shape.Points);
  auto out = Resample(cloud, 2000, true);
  EXPECT_EQ(out->GetNumberOfPoints(), 2000);
  ExpectCreasesKept(CheckCreases(out, shape.Edges, Diagonal(cloud)));
}

TEST(FeatureAwareResampling, Fandisk)
{
  auto mesh = ReadPLY(DataPath("fandisk.ply"));
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(mesh->GetPoints());
  auto out = Resample(cloud, 6000, true);
  EXPECT_EQ(out->GetNumberOfPoints(), 6000);
  // Every crease point has a feature sample within 0.75 spacing (worst gap measured 0.99
  // spacings; 4.6 before the gap traces of FeatureDetection). The fandisk's creases are
  // sampled unevenly: beside a few corners, vertices next to a crease are flagged
  // (precision 99.0%, TestFeatureDetection) and one 6-point polyline runs off the crease,
  // so not every feature sample is on a crease: measured 98.8% (96.3% before), asserted
  // 98%, the rest up to 2.9% of the diagonal away. All other shapes: every one. The 6-point
  // path lies on a flat face 1.3-3% of the diagonal beside a crease, on triangles that
  // several fans agree on and that bridge the crease (scores 87-102). Tried:
  // ignoring triangles more than 30-60 degrees off all three of their vertices' SOLT
  // normals, in the scores or in the crease-edge test only: 99.4-99.9% of the samples on
  // a crease, but crease points lost (recall 97.6-99.4%) left gaps of 4.4-8.7 spacings.
  const auto r = CheckCreases(out, SharpMeshEdges(mesh, 30.0), Diagonal(cloud));
  EXPECT_LE(r.WorstGap, 1.5);
  EXPECT_GE(r.GapFreeFraction, 1.0);
  EXPECT_GE(r.OnCreaseFraction, 0.98);
  EXPECT_GE(r.ClosestFree, 0.75 * (1.0 - 1e-6));
}

TEST(FeatureAwareResampling, BladeWithPlanePairs)
{
  // The blade scan of TestFeatureDetection (its tips are noses thinner than a
  // neighbourhood: TRIANGLE_NORMALS does not find them there).
  auto mesh = ReadPLY(DataPath("blade.ply"));
  ASSERT_GT(mesh->GetNumberOfPoints(), 0);
  const auto edges = SharpMeshEdges(mesh, 30.0);
  auto cloud = CloudOf(BladeScan(mesh, edges));
  auto out = Resample(cloud, 20000, true, 2.0, nullptr, 1);
  EXPECT_EQ(out->GetNumberOfPoints(), 20000);
  const auto r = CheckCreases(out, edges, Diagonal(cloud));
  EXPECT_LE(r.WorstGap, 1.5);
  // All feature samples on a crease without the triangle guard; the default guard (3)
  // opens a fan triangle at a tip, and 1 of 1125 samples lands off the crease there.
  EXPECT_GE(r.OnCreaseFraction, 0.999);
  EXPECT_GE(r.ClosestFree, 0.75 * (1.0 - 1e-6));
}

TEST(FeatureAwareResampling, DenserNearFeatures)
{
  // Mean nearest-neighbour distance of the free samples near the features (D below one
  // surface spacing) against far from them (D above three): about 1 / factor.
  const auto shape = JitteredCube(21, 3);
  auto out = Resample(CloudOf(shape.Points), 3000, true, 2.0);
  vtkDataArray* d = out->GetPointData()->GetArray("FeatureDistance");
  vtkDataArray* flag = out->GetPointData()->GetArray("IsFeatureSample");
  ASSERT_NE(d, nullptr);
  const double surface = out->GetFieldData()->GetArray("SurfaceSpacing")->GetTuple1(0);
  double nearSum = 0.0, farSum = 0.0;
  int nearCount = 0, farCount = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    if (flag->GetTuple1(i) != 0.0)
    {
      continue;
    }
    double p[3], best = std::numeric_limits<double>::infinity();
    out->GetPoint(i, p);
    for (vtkIdType j = 0; j < out->GetNumberOfPoints(); ++j)
    {
      double q[3];
      out->GetPoint(j, q);
      if (j != i)
      {
        best = std::min(best, vtkMath::Distance2BetweenPoints(p, q));
      }
    }
    const double di = d->GetTuple1(i);
    if (di < 1.0 * surface)
    {
      nearSum += std::sqrt(best);
      ++nearCount;
    }
    else if (di > 3.0 * surface)
    {
      farSum += std::sqrt(best);
      ++farCount;
    }
  }
  ASSERT_GT(nearCount, 0);
  ASSERT_GT(farCount, 0);
  const double ratio = (nearSum / nearCount) / (farSum / farCount);
  std::cout << "nearest-neighbour distance near / far features: " << ratio << "\n";
  EXPECT_LT(ratio, 0.7);
  EXPECT_GT(ratio, 0.35);
}

TEST(FeatureAwareResampling, SphereGivesPlainBlueNoise)
{
  auto cloud = CloudOf(FibonacciSphere(3000));
  auto plain = Resample(cloud, 1500, false);
  int warnings = -1;
  auto aware = Resample(cloud, 1500, true, 2.0, &warnings);
  EXPECT_EQ(warnings, 0);
  ASSERT_EQ(plain->GetNumberOfPoints(), aware->GetNumberOfPoints());
  for (vtkIdType i = 0; i < plain->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    plain->GetPoint(i, a);
    aware->GetPoint(i, b);
    ASSERT_EQ(vtkMath::Distance2BetweenPoints(a, b), 0.0) << "point " << i;
  }
  EXPECT_EQ(aware->GetPointData()->GetArray("IsFeatureSample"), nullptr);
}

TEST(FeatureAwareResampling, TinyParametersAreClamped)
{
  const auto shape = JitteredCube(11, 4);
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(CloudOf(shape.Points));
  vtkNew<vtkBlueNoiseResampler> resampler;
  MessageCounter messages(resampler);
  resampler->SetInputConnection(solt->GetOutputPort());
  resampler->SetTargetNumberOfPoints(800);
  resampler->FeatureAwareOn();
  resampler->SetFeatureDensityFactor(0.01);
  resampler->SetFeatureBandWidth(1e-6);
  resampler->Update();
  EXPECT_EQ(messages.Warnings, 2);
  EXPECT_EQ(messages.Errors, 0);
  EXPECT_EQ(resampler->GetOutput()->GetNumberOfPoints(), 800);
  // Factor clamped to 1: the spacing along the features is the surface spacing.
  vtkFieldData* fd = resampler->GetOutput()->GetFieldData();
  EXPECT_DOUBLE_EQ(fd->GetArray("FeatureSpacing")->GetTuple1(0), fd->GetArray("SurfaceSpacing")->GetTuple1(0));
}

TEST(FeatureAwareResampling, SameForAnyThreadCount)
{
  auto mesh = ReadPLY(DataPath("fandisk.ply"));
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(mesh->GetPoints());
  std::vector<std::vector<double>> runs;
  vtkSMPTools::SetBackend("STDThread"); // ParaView's VTK defaults to the sequential backend
  for (int threads : { 1, 2 })
  {
    vtkSMPTools::Initialize(threads);
    auto out = Resample(cloud, 3000, true);
    std::vector<double> xyz;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double p[3];
      out->GetPoint(i, p);
      xyz.insert(xyz.end(), p, p + 3);
      xyz.push_back(out->GetPointData()->GetArray("IsFeatureSample")->GetTuple1(i));
      xyz.push_back(out->GetPointData()->GetArray("FeatureDistance")->GetTuple1(i));
    }
    runs.push_back(xyz);
  }
  vtkSMPTools::Initialize(0);
  EXPECT_EQ(runs[0], runs[1]);
}

TEST(FeatureAwareResampling, ReportsProgressAndHonoursAbortDuringTheElimination)
{
  // The feature-aware elimination reports progress in [0.5, 0.6] between its rounds and
  // stops there when asked: an empty output, progress never backwards.
  const auto shape = JitteredCube(21, 3);
  auto cloud = CloudOf(shape.Points);
  for (bool abort : { false, true })
  {
    vtkNew<vtkSOLTSurface> solt;
    solt->SetInputData(cloud);
    vtkNew<vtkBlueNoiseResampler> resampler;
    resampler->SetInputConnection(solt->GetOutputPort());
    resampler->SetTargetNumberOfPoints(20000);
    resampler->FeatureAwareOn();
    ProgressRecorder progress(resampler);
    progress.Arm(abort, 0.5, 0.6);
    resampler->Update();
    EXPECT_EQ(resampler->GetOutput()->GetNumberOfPoints(), abort ? 0 : 20000) << abort;
    progress.ExpectWindowReportedOrStopped();
  }
}
