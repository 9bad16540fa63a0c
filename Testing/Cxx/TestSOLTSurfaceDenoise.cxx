// SPDX-License-Identifier: BSD-3-Clause
// Tests of vtkSOLTSurface's optional denoising: off leaves the points bit-identical, on
// moves them towards the true surface in a new vtkPoints of the input's precision (the
// input untouched) with a DenoiseDisplacement array, the same for one and two threads;
// bad strengths are clamped or refused; progress stays monotone and abort works.
#include "AnalyticShapes.h"
#include "MessageCounter.h"
#include "ProgressRecorder.h"
#include "vtkSOLTSurface.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace
{
// A noisy unit sphere (Gaussian noise of sigma per coordinate), in float or double.
vtkSmartPointer<vtkPolyData> NoisySphere(int n, double sigma, int type = VTK_FLOAT)
{
  const auto xyz = solt_test::FibonacciSphere(n);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, sigma);
  vtkNew<vtkPoints> pts;
  pts->SetDataType(type);
  pts->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double x = xyz[3 * i] + noise(rng), y = xyz[3 * i + 1] + noise(rng);
    pts->SetPoint(i, x, y, xyz[3 * i + 2] + noise(rng));
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  return pd;
}

vtkSmartPointer<vtkPolyData> RunSOLT(vtkPolyData* cloud, vtkSOLTSurface* f)
{
  f->SetInputData(cloud);
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(f->GetOutput());
  return out;
}

double MeanSphereResidual(vtkPoints* pts)
{
  double sum = 0.0;
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double x[3];
    pts->GetPoint(i, x);
    sum += std::fabs(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - 1.0);
  }
  return sum / pts->GetNumberOfPoints();
}
} // namespace

TEST(SOLTSurfaceDenoise, OffLeavesThePointsUnchanged)
{
  auto cloud = NoisySphere(2000, 0.01);
  vtkNew<vtkSOLTSurface> f;
  auto out = RunSOLT(cloud, f);
  EXPECT_EQ(f->GetOutput()->GetPoints(), cloud->GetPoints()) << "the input's points are shared";
  EXPECT_EQ(out->GetPointData()->GetArray("DenoiseDisplacement"), nullptr);
  EXPECT_EQ(f->GetDenoiseTime(), 0.0);
}

TEST(SOLTSurfaceDenoise, OnMovesTowardsTheSurface)
{
  for (int type : { VTK_FLOAT, VTK_DOUBLE })
  {
    auto cloud = NoisySphere(3000, 0.01, type);
    vtkNew<vtkPoints> copy;
    copy->SetDataType(type);
    copy->DeepCopy(cloud->GetPoints());
    vtkNew<vtkSOLTSurface> f;
    f->DenoiseOn();
    auto out = RunSOLT(cloud, f);
    ASSERT_EQ(out->GetNumberOfPoints(), cloud->GetNumberOfPoints());
    EXPECT_EQ(out->GetPoints()->GetDataType(), type) << "the input's precision";
    EXPECT_GT(out->GetNumberOfCells(), 0);
    EXPECT_GT(f->GetDenoiseTime(), 0.0);
    const double before = MeanSphereResidual(cloud->GetPoints());
    const double after = MeanSphereResidual(out->GetPoints());
    std::cout << "sphere residual " << before << " -> " << after << "\n";
    EXPECT_LT(after, 0.7 * before); // measured 0.0080 -> 0.0039
    // The input is untouched; the displacement array holds the length of each move.
    vtkDataArray* d = out->GetPointData()->GetArray("DenoiseDisplacement");
    ASSERT_NE(d, nullptr);
    EXPECT_TRUE(vtkFloatArray::SafeDownCast(d) != nullptr);
    double largest = 0.0;
    for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
    {
      double a[3], b[3], c[3];
      cloud->GetPoint(i, a);
      copy->GetPoint(i, b);
      out->GetPoint(i, c);
      ASSERT_EQ(a[0], b[0]);
      ASSERT_EQ(a[2], b[2]);
      const double moved = std::sqrt(vtkMath::Distance2BetweenPoints(a, c));
      EXPECT_NEAR(d->GetTuple1(i), moved, 1e-6 + 1e-4 * moved);
      largest = std::max(largest, moved);
    }
    EXPECT_GT(largest, 0.0);
  }
}

TEST(SOLTSurfaceDenoise, StrengthZeroMovesNothing)
{
  auto cloud = NoisySphere(1000, 0.01, VTK_DOUBLE);
  vtkNew<vtkSOLTSurface> f;
  f->DenoiseOn();
  f->SetDenoiseStrength(0.0);
  auto out = RunSOLT(cloud, f);
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    cloud->GetPoint(i, a);
    out->GetPoint(i, b);
    ASSERT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << i;
  }
}

TEST(SOLTSurfaceDenoise, IdenticalForOneAndTwoThreads)
{
  auto cloud = NoisySphere(20000, 0.005);
  vtkSMPTools::Initialize(1);
  vtkNew<vtkSOLTSurface> f1;
  f1->DenoiseOn();
  auto one = RunSOLT(cloud, f1);
  vtkSMPTools::Initialize(2);
  vtkNew<vtkSOLTSurface> f2;
  f2->DenoiseOn();
  auto two = RunSOLT(cloud, f2);
  vtkSMPTools::Initialize(0);
  ASSERT_EQ(one->GetNumberOfPoints(), two->GetNumberOfPoints());
  ASSERT_EQ(one->GetNumberOfCells(), two->GetNumberOfCells());
  for (vtkIdType i = 0; i < one->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    one->GetPoint(i, a);
    two->GetPoint(i, b);
    ASSERT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << i;
  }
}

TEST(SOLTSurfaceDenoise, BadStrengthIsClampedOrRefused)
{
  auto cloud = NoisySphere(500, 0.01);
  for (double s : { -1.0, 11.0, std::numeric_limits<double>::infinity() })
  {
    vtkNew<vtkSOLTSurface> f;
    f->DenoiseOn();
    f->SetDenoiseStrength(s);
    solt_test::MessageCounter msgs(f);
    auto out = RunSOLT(cloud, f);
    EXPECT_EQ(msgs.Warnings, 1) << s;
    EXPECT_GT(out->GetNumberOfCells(), 0) << s;
  }
  vtkNew<vtkSOLTSurface> f;
  f->DenoiseOn();
  f->SetDenoiseStrength(std::nan(""));
  solt_test::MessageCounter msgs(f);
  auto out = RunSOLT(cloud, f);
  EXPECT_EQ(msgs.Errors, 1);
  EXPECT_EQ(out->GetNumberOfCells(), 0);
  for (int it : { 0, 11 })
  {
    vtkNew<vtkSOLTSurface> g;
    g->DenoiseOn();
    g->SetDenoiseIterations(it);
    solt_test::MessageCounter m(g);
    EXPECT_GT(RunSOLT(cloud, g)->GetNumberOfCells(), 0);
    EXPECT_EQ(m.Warnings, 1) << it;
  }
}

TEST(SOLTSurfaceDenoise, ProgressAndAbort)
{
  auto cloud = NoisySphere(60000, 0.002);
  vtkNew<vtkSOLTSurface> f;
  f->DenoiseOn();
  solt_test::ProgressRecorder progress(f);
  RunSOLT(cloud, f);
  EXPECT_DOUBLE_EQ(progress.Last(), 1.0);
  // An abort inside the denoising window (0.3 - 0.32): no triangles, the input points.
  progress.Arm(true, 0.31);
  f->Modified();
  auto out = RunSOLT(cloud, f);
  EXPECT_LE(progress.EventsAfterAbort, 1);
  EXPECT_EQ(out->GetNumberOfCells(), 0);
  double a[3], b[3];
  cloud->GetPoint(7, a);
  out->GetPoint(7, b);
  EXPECT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]);
}
