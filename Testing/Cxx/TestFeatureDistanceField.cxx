// SPDX-License-Identifier: BSD-3-Clause
// vtkFeatureDistanceField, distance part: D(x) is 0 on the features and the geodesic
// distance to them elsewhere (cube: compared with the exact distance to the face's
// edges), with no local minimum away from the features.
#include "FeatureDistanceField.h"
#include "ProgressRecorder.h"
#include "TestFeatureGroundTruth.h"
#include "vtkFeatureDistanceField.h"
#include "vtkSOLTSurface.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>

TEST(FeatureDistanceField, CubeMatchesExactDistance)
{
  const auto shape = solt_test::JitteredCube(21, 7);
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(solt_test::CloudOf(shape.Points));
  vtkNew<vtkFeatureDistanceField> field;
  field->SetInputConnection(solt->GetOutputPort());
  field->Update();
  vtkPolyData* out = field->GetOutput();
  vtkDataArray* d = out->GetPointData()->GetArray("FeatureDistance");
  vtkDataArray* isFeature = out->GetPointData()->GetArray("IsFeature");
  ASSERT_NE(d, nullptr);
  ASSERT_NE(isFeature, nullptr);
  double maxError = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    // Exact: on the face |x_a| = 1, the distance to its border is 1 - max(|x_b|, |x_c|).
    int a = 0;
    for (int k = 1; k < 3; ++k)
    {
      a = std::fabs(p[k]) > std::fabs(p[a]) ? k : a;
    }
    const double exact = 1.0 - std::max(std::fabs(p[(a + 1) % 3]), std::fabs(p[(a + 2) % 3]));
    maxError = std::max(maxError, std::fabs(d->GetTuple1(i) - exact));
    if (isFeature->GetTuple1(i) != 0.0)
    {
      EXPECT_EQ(d->GetTuple1(i), 0.0);
    }
    else
    {
      EXPECT_GT(d->GetTuple1(i), 0.0);
    }
  }
  std::cout << "max |D - exact| = " << maxError << " (cube side 2)\n";
  EXPECT_LE(maxError, 0.05 * 2.0);

  // Monotone away from the features: every non-feature point has a neighbour (a point
  // sharing a triangle) strictly closer to the features.
  std::vector<double> lowest(out->GetNumberOfPoints(), 1e300);
  vtkIdType npts;
  const vtkIdType* pts;
  for (out->GetPolys()->InitTraversal(); out->GetPolys()->GetNextCell(npts, pts);)
  {
    for (vtkIdType k = 0; k < npts; ++k)
    {
      for (vtkIdType j = 0; j < npts; ++j)
      {
        if (j != k)
        {
          lowest[pts[k]] = std::min(lowest[pts[k]], d->GetTuple1(pts[j]));
        }
      }
    }
  }
  int minima = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    minima += isFeature->GetTuple1(i) == 0.0 && !(lowest[i] < d->GetTuple1(i));
  }
  EXPECT_EQ(minima, 0);
}

TEST(FeatureDistanceField, CoreOnOverlappingSoup)
{
  // A unit square as two overlapping triangulations (both diagonals, every triangle
  // twice, one copy reversed): duplicated and overlapping triangles must not change D,
  // the distance to the side x = 0.
  const int g = 11;
  std::vector<double> xyz;
  for (int j = 0; j < g; ++j)
  {
    for (int i = 0; i < g; ++i)
    {
      xyz.insert(xyz.end(), { i / double(g - 1), j / double(g - 1), 0.0 });
    }
  }
  std::vector<std::int32_t> tris;
  for (int j = 0; j + 1 < g; ++j)
  {
    for (int i = 0; i + 1 < g; ++i)
    {
      const int a = j * g + i, b = a + 1, c = a + g, e = c + 1;
      tris.insert(tris.end(), { a, b, e, a, e, c, a, b, c, b, e, c, e, b, a });
    }
  }
  std::vector<std::uint8_t> sources(g * g, 0);
  for (int j = 0; j < g; ++j)
  {
    sources[j * g] = 1;
  }
  solt::FeatureDistanceField field(xyz.data(), g * g, tris.data(), tris.size() / 3);
  const auto d = field.Compute(sources);
  for (int p = 0; p < g * g; ++p)
  {
    EXPECT_NEAR(d[p], xyz[3 * p], 1e-9) << "point " << p;
  }
}

TEST(FeatureDistanceField, ReportsProgressAndHonoursAbort)
{
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(solt_test::CloudOf(solt_test::JitteredCube(101, 9).Points)); // 60k points
  solt->Update();
  vtkNew<vtkFeatureDistanceField> f;
  f->SetInputConnection(solt->GetOutputPort());
  solt_test::ProgressRecorder progress(f);
  f->Update();
  EXPECT_GE(progress.Events(), 5);
  EXPECT_DOUBLE_EQ(progress.Last(), 1.0);
  EXPECT_NE(f->GetOutput()->GetPointData()->GetArray("FeatureDistance"), nullptr);

  progress.Arm(true, 0.55);
  f->Modified();
  f->Update();
  // At most the executive's own final event follows the one that saw the request.
  EXPECT_GE(progress.EventsAfterAbort, 0) << "the march reports progress";
  EXPECT_LE(progress.EventsAfterAbort, 1) << "execution stopped at the abort request";
  EXPECT_EQ(f->GetOutput()->GetPointData()->GetArray("FeatureDistance"), nullptr);
}

TEST(FeatureDistanceField, PlanePairsReportProgressAndHonourAbort)
{
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(solt_test::CloudOf(solt_test::JitteredCube(101, 9).Points)); // 60k points
  solt->Update();
  vtkNew<vtkFeatureDistanceField> f;
  f->SetDetectionMethodToPlanePairs();
  f->SetInputConnection(solt->GetOutputPort());
  solt_test::ProgressRecorder progress(f);
  progress.Arm(false, 0.0, 0.4); // the three passes' window
  f->Update();
  progress.ExpectWindowReportedOrStopped();
  EXPECT_GT(f->GetNumberOfFeaturePoints(), 0);

  // An abort requested in the plane-pair passes stops them.
  progress.Arm(true, 0.05, 0.35);
  f->Modified();
  f->Update();
  progress.ExpectWindowReportedOrStopped();
  EXPECT_EQ(f->GetOutput()->GetPointData()->GetArray("FeatureScore"), nullptr);
}

TEST(FeatureDistanceField, PointSourceCloserThanDijkstra)
{
  // Distance to one corner of a unit square triangulated with both diagonals (an
  // overlapping soup): fast marching against the edge-only (Dijkstra) distance.
  const int g = 41;
  std::vector<double> xyz;
  for (int j = 0; j < g; ++j)
  {
    for (int i = 0; i < g; ++i)
    {
      xyz.insert(xyz.end(), { i / double(g - 1), j / double(g - 1), 0.0 });
    }
  }
  std::vector<std::int32_t> tris;
  for (int j = 0; j + 1 < g; ++j)
  {
    for (int i = 0; i + 1 < g; ++i)
    {
      const int a = j * g + i, b = a + 1, c = a + g, e = c + 1;
      tris.insert(tris.end(), { a, b, e, a, e, c, a, b, c, b, e, c });
    }
  }
  std::vector<std::uint8_t> sources(g * g, 0);
  sources[0] = 1;
  solt::FeatureDistanceField field(xyz.data(), g * g, tris.data(), tris.size() / 3);
  double error[2] = { 0.0, 0.0 };
  for (int mode = 0; mode < 2; ++mode)
  {
    field.SetPlaneWaveUpdates(mode == 0);
    const auto d = field.Compute(sources);
    for (int p = 0; p < g * g; ++p)
    {
      const double exact = std::hypot(xyz[3 * p], xyz[3 * p + 1]);
      error[mode] = std::max(error[mode], std::fabs(d[p] - exact));
    }
  }
  std::cout << "max error, side 1: fast marching " << error[0] << ", Dijkstra " << error[1] << "\n";
  EXPECT_LT(error[0], 0.5 * error[1]);
  EXPECT_LT(error[0], 0.03);
}
