// SPDX-License-Identifier: BSD-3-Clause
// Tests of vtkSOLTSurface's outlier rejection and triangle guard: the output arrays and
// counts, the switches, all-noise clouds, thread independence.
#include "AnalyticShapes.h"
#include "MessageCounter.h"
#include "TestData.h"
#include "vtkSOLTSurface.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
constexpr int SpherePoints = 4000;

// A unit sphere sample and `count` points uniform in [-1.6, 1.6]^3, 0.3 (5 spacings) or
// more off the sphere, appended after the sphere's points.
vtkSmartPointer<vtkPolyData> SphereWithBoxOutliers(int count, unsigned seed)
{
  std::vector<double> xyz = solt_test::FibonacciSphere(SpherePoints);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.6, 1.6);
  for (int added = 0; added < count;)
  {
    const double p[3] = { uni(rng), uni(rng), uni(rng) };
    if (std::fabs(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1.0) > 0.3)
    {
      xyz.insert(xyz.end(), p, p + 3);
      ++added;
    }
  }
  return solt_test::CloudOf(xyz);
}

vtkSmartPointer<vtkPolyData> RunFilter(vtkSOLTSurface* f, vtkPolyData* cloud)
{
  f->SetInputData(cloud);
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(f->GetOutput());
  return out;
}

std::vector<vtkIdType> Connectivity(vtkPolyData* surface)
{
  std::vector<vtkIdType> ids;
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < surface->GetNumberOfPolys(); ++c)
  {
    surface->GetPolys()->GetCellAtId(c, cell);
    for (vtkIdType i = 0; i < cell->GetNumberOfIds(); ++i)
    {
      ids.push_back(cell->GetId(i));
    }
  }
  return ids;
}
}

//------------------------------------------------------------------------------
TEST(SOLTSurfaceOutliers, BoxOutliersAreFlaggedAndNoTriangleUsesThem)
{
  const int injected = 60;
  auto cloud = SphereWithBoxOutliers(injected, 3);
  vtkNew<vtkSOLTSurface> f;
  auto out = RunFilter(f, cloud);
  auto* flags = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("IsOutlier"));
  vtkDataArray* scores = out->GetPointData()->GetArray("OutlierScore");
  ASSERT_TRUE(flags && scores);
  vtkIdType flaggedInliers = 0, flaggedInjected = 0;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    if (scores->GetTuple1(p) > f->GetOutlierThreshold())
    {
      EXPECT_EQ(flags->GetValue(p), 1) << "a score above the threshold is always flagged";
    }
    (p < SpherePoints ? flaggedInliers : flaggedInjected) += flags->GetValue(p);
  }
  EXPECT_EQ(flaggedInjected, injected);
  EXPECT_LT(flaggedInliers, SpherePoints / 1000);
  EXPECT_EQ(f->GetNumberOfOutliers(), flaggedInliers + flaggedInjected);
  const auto ids = Connectivity(out);
  ASSERT_FALSE(ids.empty());
  for (const vtkIdType v : ids)
  {
    ASSERT_LT(v, SpherePoints) << "an injected point is a triangle vertex";
  }
}

// Off: scored and counted, not applied; with the guard off too, the triangulation is
// the plain one, which joins the injected points to the sphere.
TEST(SOLTSurfaceOutliers, RemoveOutliersOffKeepsThePlainTriangulation)
{
  auto cloud = SphereWithBoxOutliers(60, 3);
  vtkNew<vtkSOLTSurface> off;
  off->RemoveOutliersOff();
  off->SetTriangleGuard(0.0);
  auto plain = RunFilter(off, cloud);
  EXPECT_GT(off->GetNumberOfOutliers(), 0);
  EXPECT_EQ(off->GetNumberOfRejectedTriangles(), 0);
  vtkIdType injectedVertices = 0;
  for (const vtkIdType v : Connectivity(plain))
  {
    injectedVertices += v >= SpherePoints;
  }
  EXPECT_GT(injectedVertices, 0);

  // On a clean sphere the defaults give exactly the plain triangulation.
  auto clean = SphereWithBoxOutliers(0, 3);
  vtkNew<vtkSOLTSurface> defaults;
  auto a = RunFilter(off, clean);
  auto b = RunFilter(defaults, clean);
  EXPECT_EQ(defaults->GetNumberOfOutliers(), 0);
  EXPECT_EQ(defaults->GetNumberOfRejectedTriangles(), 0);
  EXPECT_EQ(Connectivity(a), Connectivity(b));
}

TEST(SOLTSurfaceOutliers, TriangleGuardCountsItsRejections)
{
  auto cloud = SphereWithBoxOutliers(60, 5);
  vtkNew<vtkSOLTSurface> f;
  f->RemoveOutliersOff(); // the guard alone
  f->SetTriangleGuard(0.0);
  RunFilter(f, cloud);
  EXPECT_EQ(f->GetNumberOfRejectedTriangles(), 0);
  const vtkIdType unguarded = f->GetOutput()->GetNumberOfPolys();
  f->SetTriangleGuard(2.5);
  RunFilter(f, cloud);
  EXPECT_GT(f->GetNumberOfRejectedTriangles(), 0);
  EXPECT_LT(f->GetOutput()->GetNumberOfPolys(), unguarded);
}

TEST(SOLTSurfaceOutliers, AbsurdGuardAndThresholdAreClamped)
{
  vtkNew<vtkSOLTSurface> f;
  {
    solt_test::MessageCounter messages(f);
    f->SetTriangleGuard(0.5);
    EXPECT_EQ(f->GetTriangleGuard(), 1.0);
    f->SetTriangleGuard(1e9);
    EXPECT_EQ(f->GetTriangleGuard(), 100.0);
    f->SetTriangleGuard(-3.0);
    EXPECT_EQ(f->GetTriangleGuard(), 0.0);
    f->SetTriangleGuard(std::nan(""));
    EXPECT_EQ(f->GetTriangleGuard(), 0.0);
    EXPECT_EQ(messages.Warnings, 4);
  }
  f->SetOutlierThreshold(0.0);
  EXPECT_EQ(f->GetOutlierThreshold(), 0.1);
  f->SetOutlierThreshold(1e9);
  EXPECT_EQ(f->GetOutlierThreshold(), 100.0);
}

// A cloud in which every point is an outlier (random noise, and the threshold at its
// minimum, below the local distance ratio term of any point): a warning, a valid
// output with the points and no triangle.
TEST(SOLTSurfaceOutliers, AllPointsFlaggedGivesAWarningAndNoTriangles)
{
  vtkNew<vtkPoints> pts;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int i = 0; i < 2000; ++i)
  {
    pts->InsertNextPoint(uni(rng), uni(rng), uni(rng));
  }
  vtkNew<vtkPolyData> noise;
  noise->SetPoints(pts);
  vtkNew<vtkSOLTSurface> f;
  f->SetOutlierThreshold(0.1);
  solt_test::MessageCounter messages(f);
  auto out = RunFilter(f, noise);
  EXPECT_EQ(f->GetNumberOfOutliers(), 2000);
  EXPECT_EQ(out->GetNumberOfPolys(), 0);
  EXPECT_EQ(out->GetNumberOfPoints(), 2000);
  EXPECT_EQ(messages.Warnings, 1);
}

// Volume noise with the default threshold: every point flagged by the cloud-wide term,
// one warning that says the neighbourhoods fill a volume, no triangle.
TEST(SOLTSurfaceOutliers, VolumeNoiseGivesAWarningAndNoTriangles)
{
  std::vector<double> xyz;
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int i = 0; i < 3 * 3000; ++i)
  {
    xyz.push_back(uni(rng));
  }
  vtkNew<vtkSOLTSurface> f;
  solt_test::MessageCounter messages(f);
  auto out = RunFilter(f, solt_test::CloudOf(xyz));
  EXPECT_EQ(f->GetNumberOfOutliers(), 3000);
  EXPECT_EQ(out->GetNumberOfPolys(), 0);
  EXPECT_EQ(out->GetNumberOfPoints(), 3000);
  EXPECT_EQ(messages.Warnings, 1);
  EXPECT_NE(messages.LastWarning.find("fill a volume"), std::string::npos)
    << messages.LastWarning;
}

TEST(SOLTSurfaceOutliers, IdenticalForOneAndTwoThreads)
{
  auto cloud = SphereWithBoxOutliers(200, 9);
  vtkSMPTools::Initialize(1);
  vtkNew<vtkSOLTSurface> f1;
  auto one = RunFilter(f1, cloud);
  vtkSMPTools::Initialize(2);
  vtkNew<vtkSOLTSurface> f2;
  auto two = RunFilter(f2, cloud);
  vtkSMPTools::Initialize(0);
  EXPECT_EQ(Connectivity(one), Connectivity(two));
  EXPECT_EQ(f1->GetNumberOfOutliers(), f2->GetNumberOfOutliers());
  EXPECT_EQ(f1->GetNumberOfRejectedTriangles(), f2->GetNumberOfRejectedTriangles());
  for (const char* name : { "OutlierScore", "IsOutlier" })
  {
    vtkDataArray* a = one->GetPointData()->GetArray(name);
    vtkDataArray* b = two->GetPointData()->GetArray(name);
    ASSERT_TRUE(a && b);
    for (vtkIdType p = 0; p < a->GetNumberOfTuples(); ++p)
    {
      ASSERT_EQ(a->GetTuple1(p), b->GetTuple1(p)) << name << " " << p;
    }
  }
}
