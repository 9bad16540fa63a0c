// SPDX-License-Identifier: BSD-3-Clause
// vtkFeatureDistanceField, detection part: every true sharp edge found (recall, precision),
// polylines on the creases, no features on smooth surfaces, bad input, determinism.
//
// Recall and precision are measured on points: the true feature points are the input
// points lying on a true sharp edge (within 1e-5 of the diagonal; analytic edges for the
// generated shapes, mesh edges with a dihedral angle > 30 degrees for fandisk and
// blade); recall = detected true feature points / true feature points; precision =
// detected points within 0.1% of the diagonal of a true sharp edge / detected points.
#include "AnalyticShapes.h"
#include "MessageCounter.h"
#include "TestData.h"
#include "TestFeatureGroundTruth.h"
#include "vtkFeatureDistanceField.h"
#include "vtkSOLTSurface.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>

namespace
{
using namespace solt_test;

struct Detection
{
  double Recall = 0.0;
  double Precision = 0.0;
  int TruePoints = 0;
  int Detected = 0;
  double PolylineOnEdge = 0.0; // fraction of polyline points within 0.1% of the diagonal of a true edge
  vtkIdType Polylines = 0;
  int ClosedGaps = 0; // crease gaps the detection closed (sliver-only crease points)
};

Detection Evaluate(vtkPolyData* cloud, const std::vector<Segment>& edges, vtkSOLTSurface* solt,
  double angle = 30.0, int method = vtkFeatureDistanceField::TRIANGLE_NORMALS)
{
  solt->SetInputData(cloud);
  vtkNew<vtkFeatureDistanceField> features;
  features->SetInputConnection(solt->GetOutputPort());
  features->SetFeatureAngle(angle);
  features->SetDetectionMethod(method);
  features->ComputeDistanceOff();
  features->Update();
  vtkPolyData* out = features->GetOutput(0);
  vtkPolyData* lines = features->GetOutput(1);
  vtkDataArray* isFeature = out->GetPointData()->GetArray("IsFeature");
  Detection r;
  r.ClosedGaps = features->GetNumberOfClosedGaps();
  if (!isFeature)
  {
    ADD_FAILURE() << "no IsFeature array";
    return r;
  }
  const double diag = Diagonal(cloud);
  int hits = 0, found = 0;
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    const double d = EdgeDistance(p, edges);
    const bool detected = isFeature->GetTuple1(i) != 0.0;
    if (d <= 1e-5 * diag)
    {
      ++r.TruePoints;
      found += detected;
    }
    if (detected)
    {
      ++r.Detected;
      hits += d <= 1e-3 * diag;
    }
  }
  r.Recall = r.TruePoints ? static_cast<double>(found) / r.TruePoints : 1.0;
  r.Precision = r.Detected ? static_cast<double>(hits) / r.Detected : 1.0;
  r.Polylines = lines->GetNumberOfLines();
  vtkIdType npts;
  const vtkIdType* pts;
  int linePoints = 0, onEdge = 0;
  for (lines->GetLines()->InitTraversal(); lines->GetLines()->GetNextCell(npts, pts);)
  {
    for (vtkIdType k = 0; k < npts; ++k)
    {
      double p[3];
      lines->GetPoint(pts[k], p);
      ++linePoints;
      onEdge += EdgeDistance(p, edges) <= 1e-3 * diag;
    }
  }
  r.PolylineOnEdge = linePoints ? static_cast<double>(onEdge) / linePoints : 0.0;
  std::cout << "true feature points " << r.TruePoints << ", detected " << r.Detected
            << ", recall " << r.Recall << ", precision " << r.Precision << ", polylines "
            << r.Polylines << ", polyline points on true edges " << r.PolylineOnEdge << ", gaps closed "
            << r.ClosedGaps << "\n";
  return r;
}

vtkSmartPointer<vtkPolyData> MeshCloud(vtkPolyData* mesh)
{
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(mesh->GetPoints());
  return cloud;
}
} // namespace

TEST(FeatureDetection, Cube)
{
  const auto shape = JitteredCube(21, 3);
  auto cloud = CloudOf(shape.Points);
  vtkNew<vtkSOLTSurface> solt;
  const auto r = Evaluate(cloud, shape.Edges, solt);
  EXPECT_GE(r.Recall, 0.95);
  EXPECT_GE(r.Precision, 0.90);
  EXPECT_GE(r.Polylines, 12); // 12 edges between 8 corners
  EXPECT_GE(r.PolylineOnEdge, 0.95);
  EXPECT_EQ(r.ClosedGaps, 0); // every crease point is detected: nothing to close
}

TEST(FeatureDetection, Cylinder)
{
  const auto shape = ClosedCylinder(0.08, 5);
  auto cloud = CloudOf(shape.Points);
  vtkNew<vtkSOLTSurface> solt;
  const auto r = Evaluate(cloud, shape.Edges, solt);
  EXPECT_GE(r.Recall, 0.95);
  EXPECT_GE(r.Precision, 0.90);
  EXPECT_GE(r.Polylines, 2); // the two rims
  EXPECT_GE(r.PolylineOnEdge, 0.95);
}

TEST(FeatureDetection, Fandisk)
{
  auto mesh = ReadPLY(DataPath("fandisk.ply"));
  ASSERT_GT(mesh->GetNumberOfPoints(), 0);
  const auto edges = SharpMeshEdges(mesh, 30.0);
  ASSERT_GT(edges.size(), 100u);
  vtkNew<vtkSOLTSurface> solt;
  const auto r = Evaluate(MeshCloud(mesh), edges, solt);
  // Measured: recall 100% (712 of 712), precision 99.0%, 98.7% of the polyline points on a
  // true edge (before the gap traces and detour removal: 99.3%, 97.9%, 96.7%); 7 gaps
  // closed (5 of the crease vertices have only sliver fans).
  EXPECT_GE(r.ClosedGaps, 1);
  EXPECT_GE(r.Recall, 0.99);
  EXPECT_GE(r.Precision, 0.98);
  EXPECT_GT(r.Polylines, 0);
  EXPECT_GE(r.PolylineOnEdge, 0.98);
}

// The blade: a 10 x 129 plate 0.64 thick, open at both ends, whose two tips are noses
// about 0.1 thick, each with a flat 0.02-0.03 wide between two sharp edges (45 + 63 and
// 37 + 72 degrees: those four lines are all its edges over 30 degrees).
// - The cloud, as a scanner that resolves the sharp edges would give it: 200,000 points
//   uniform on the surface (spacing 0.11, a sixth of the thickness) plus points along the
//   sharp edges at that spacing. Not the mesh's vertices: they lie on y-slices 1.87 apart,
//   0.011-0.03 apart across each nose, so a vertex's neighbours are its own slice (its
//   plane is the slice's, whatever the surface); alone they give no surface (recall 0 with
//   k = 16, k = 64, radius 2, 2.5, 3); added to 200,000 uniform points, they are the true
//   points, and TRIANGLE_NORMALS finds 35% of them (precision 57%), PLANE_PAIRS 64%
//   (precision 98% on an equivalent cloud).
// - TRIANGLE_NORMALS on this cloud: recall 57%, precision 61%, 5,037 polylines. The noses
//   are thinner than a neighbourhood, so fans mix both sides: a band 2-10 spacings wide
//   along each tip scores 30-180, and the orientation propagated round a tip meets itself
//   in score-180 seams mid-plate. (Tried and reverted, on the vertex cloud:
//   unfolding folded tips, dropping steep neighbours, a sheet-separating plane refit,
//   unoriented scores; none above 56% recall.)
// - PLANE_PAIRS (Filters/Core/PlanePairScores.h) only looks at positions: measured recall
//   98.6% (of 4,778 true points), precision 99.8%, 2 polylines (one per tip), 99.9% of
//   the polyline points on a true edge, 1.9-2.3 s with the SOLT.
TEST(FeatureDetection, Blade)
{
  auto mesh = ReadPLY(DataPath("blade.ply"));
  ASSERT_GT(mesh->GetNumberOfPoints(), 0);
  const auto edges = SharpMeshEdges(mesh, 30.0);
  ASSERT_GT(edges.size(), 10u);
  auto cloud = CloudOf(BladeScan(mesh, edges));
  vtkNew<vtkSOLTSurface> solt;
  const auto r = Evaluate(cloud, edges, solt, 30.0, vtkFeatureDistanceField::PLANE_PAIRS);
  EXPECT_GE(r.Recall, 0.95);
  EXPECT_GE(r.Precision, 0.90);
  EXPECT_GT(r.Polylines, 0);
  EXPECT_LE(r.Polylines, 20); // whole tips, not fragments
  EXPECT_GE(r.PolylineOnEdge, 0.95);
}

// PLANE_PAIRS on the generated shapes (scan-like: grids with their edges sampled).
TEST(FeatureDetection, PlanePairsCubeAndCylinder)
{
  for (int shapeIndex = 0; shapeIndex < 2; ++shapeIndex)
  {
    const auto shape = shapeIndex == 0 ? JitteredCube(21, 3) : ClosedCylinder(0.08, 5);
    vtkNew<vtkSOLTSurface> solt;
    const auto r = Evaluate(CloudOf(shape.Points), shape.Edges, solt, 30.0, vtkFeatureDistanceField::PLANE_PAIRS);
    EXPECT_GE(r.Recall, 0.95);
    EXPECT_GE(r.Precision, 0.90);
    EXPECT_GE(r.Polylines, shapeIndex == 0 ? 12 : 2); // polylines end at the cube's corners
    EXPECT_GE(r.PolylineOnEdge, 0.95);
  }
}

TEST(FeatureDetection, SphereHasNoFeatures)
{
  auto cloud = CloudOf(FibonacciSphere(3000));
  for (int method : { vtkFeatureDistanceField::TRIANGLE_NORMALS, vtkFeatureDistanceField::PLANE_PAIRS })
  {
    vtkNew<vtkSOLTSurface> solt;
    const auto r = Evaluate(cloud, {}, solt, 30.0, method);
    EXPECT_EQ(r.Detected, 0);
    EXPECT_EQ(r.Polylines, 0);
  }
}

TEST(FeatureDetection, SmoothScanHasFewFeatures)
{
  // The kitten is a smooth real scan: its noise makes some large triangle angles, in
  // small clusters that MinimumFeatureSize removes (measured: 504 feature points with
  // size 1, 73 of 5,210 with the default 10).
  auto kitten = ReadPLY(DataPath("kitten.ply"));
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(MeshCloud(kitten));
  vtkNew<vtkFeatureDistanceField> features;
  features->SetInputConnection(solt->GetOutputPort());
  features->Update();
  const vtkIdType filtered = features->GetNumberOfFeaturePoints();
  features->SetMinimumFeatureSize(1);
  features->Update();
  const vtkIdType all = features->GetNumberOfFeaturePoints();
  std::cout << "kitten feature points: " << all << " (size 1), " << filtered << " (default)\n";
  EXPECT_LT(filtered, all / 3);
  EXPECT_LT(filtered, kitten->GetNumberOfPoints() * 3 / 100);
}

TEST(FeatureDetection, BadInput)
{
  for (int method : { vtkFeatureDistanceField::TRIANGLE_NORMALS, vtkFeatureDistanceField::PLANE_PAIRS })
  {
    SCOPED_TRACE(method);
    // No points, points without triangles: an error, empty outputs.
    for (int c = 0; c < 2; ++c)
    {
      auto cloud = CloudOf(c == 0 ? std::vector<double>{} : JitteredCube(5, 1).Points);
      vtkNew<vtkFeatureDistanceField> features;
      features->SetDetectionMethod(method);
      MessageCounter messages(features);
      features->SetInputData(cloud);
      features->Update();
      EXPECT_EQ(messages.Errors, 1);
      EXPECT_EQ(features->GetOutput(0)->GetNumberOfPoints(), 0);
      EXPECT_EQ(features->GetOutput(1)->GetNumberOfCells(), 0);
    }
    // NaN points inside a SOLT: skipped with a warning, no feature, distance -1.
    const auto shape = JitteredCube(11, 2);
    vtkNew<vtkSOLTSurface> solt;
    solt->SetInputData(CloudOf(shape.Points));
    solt->Update();
    vtkNew<vtkPolyData> surface;
    surface->DeepCopy(solt->GetOutput());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    surface->GetPoints()->SetPoint(0, nan, nan, nan);
    vtkNew<vtkFeatureDistanceField> features;
    features->SetDetectionMethod(method);
    MessageCounter messages(features);
    features->SetInputData(surface);
    features->Update();
    EXPECT_EQ(messages.Errors, 0);
    EXPECT_EQ(messages.Warnings, 1);
    vtkPointData* pd = features->GetOutput()->GetPointData();
    ASSERT_NE(pd->GetArray("IsFeature"), nullptr);
    EXPECT_EQ(pd->GetArray("IsFeature")->GetTuple1(0), 0.0);
    EXPECT_EQ(pd->GetArray("FeatureDistance")->GetTuple1(0), -1.0);
    EXPECT_GT(features->GetNumberOfFeaturePoints(), 0);
    // A surface without features: no feature, a warning, distance -1 everywhere.
    vtkNew<vtkSOLTSurface> sphere;
    sphere->SetInputData(CloudOf(FibonacciSphere(500)));
    vtkNew<vtkFeatureDistanceField> none;
    none->SetDetectionMethod(method);
    MessageCounter noneMessages(none);
    none->SetInputConnection(sphere->GetOutputPort());
    none->Update();
    EXPECT_EQ(noneMessages.Warnings, 1);
    EXPECT_EQ(none->GetOutput()->GetPointData()->GetArray("FeatureDistance")->GetRange()[1], -1.0);
  }
}

// PLANE_PAIRS on degenerate triangle soups: all points coincident, a handful of points,
// all on one plane, huge coordinates. Valid outputs, no features where there are none.
TEST(FeatureDetection, PlanePairsDegenerateInput)
{
  auto run = [](const std::vector<double>& xyz, const std::vector<vtkIdType>& tris) {
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
    {
      pts->InsertNextPoint(&xyz[i]);
    }
    vtkNew<vtkCellArray> polys;
    for (std::size_t t = 0; t + 2 < tris.size(); t += 3)
    {
      polys->InsertNextCell(3, &tris[t]);
    }
    vtkNew<vtkPolyData> surface;
    surface->SetPoints(pts);
    surface->SetPolys(polys);
    vtkNew<vtkFeatureDistanceField> features;
    features->SetDetectionMethodToPlanePairs();
    features->SetInputData(surface);
    MessageCounter messages(features);
    features->Update();
    EXPECT_EQ(messages.Errors, 0);
    EXPECT_EQ(features->GetOutput()->GetNumberOfPoints(), surface->GetNumberOfPoints());
    return features->GetNumberOfFeaturePoints();
  };
  // 30 coincident points, fanned.
  std::vector<double> same;
  std::vector<vtkIdType> fan;
  for (int i = 0; i < 30; ++i)
  {
    same.insert(same.end(), { 1.0, 2.0, 3.0 });
    if (i >= 2)
    {
      fan.insert(fan.end(), { 0, i - 1, i });
    }
  }
  EXPECT_EQ(run(same, fan), 0);
  // 4 points (fewer than a neighbourhood).
  EXPECT_EQ(run({ 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 }, { 0, 1, 2, 0, 1, 3, 0, 2, 3, 1, 2, 3 }), 0);
  // A flat grid, at the origin and 1e12 away: no crease.
  for (double offset : { 0.0, 1e12 })
  {
    std::vector<double> grid;
    std::vector<vtkIdType> tris;
    for (int j = 0; j < 20; ++j)
    {
      for (int i = 0; i < 20; ++i)
      {
        grid.insert(grid.end(), { offset + i, offset + j, offset });
        if (i > 0 && j > 0)
        {
          const vtkIdType a = j * 20 + i;
          tris.insert(tris.end(), { a - 21, a - 20, a, a - 21, a, a - 1 });
        }
      }
    }
    EXPECT_EQ(run(grid, tris), 0) << "offset " << offset;
  }
}

TEST(FeatureDetection, SameForAnyThreadCount)
{
  auto mesh = ReadPLY(DataPath("fandisk.ply"));
  std::vector<std::vector<double>> runs;
  vtkSMPTools::SetBackend("STDThread"); // ParaView's VTK defaults to the sequential backend
  const auto cylinder = ClosedCylinder(0.08, 5);
  for (int run = 0; run < 4; ++run)
  {
    // Runs 0, 1: the fandisk, TRIANGLE_NORMALS; runs 2, 3: the cylinder, PLANE_PAIRS.
    vtkSMPTools::Initialize(1 + run % 2);
    vtkNew<vtkSOLTSurface> solt;
    solt->SetInputData(run < 2 ? MeshCloud(mesh) : CloudOf(cylinder.Points));
    vtkNew<vtkFeatureDistanceField> features;
    features->SetInputConnection(solt->GetOutputPort());
    features->SetDetectionMethod(run < 2 ? 0 : 1);
    features->Update();
    std::vector<double> values;
    for (const char* name : { "FeatureScore", "IsFeature", "FeatureDistance" })
    {
      vtkDataArray* a = features->GetOutput()->GetPointData()->GetArray(name);
      for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
      {
        values.push_back(a->GetTuple1(i));
      }
    }
    vtkIdType npts;
    const vtkIdType* pts;
    vtkCellArray* lines = features->GetOutput(1)->GetLines();
    for (lines->InitTraversal(); lines->GetNextCell(npts, pts);)
    {
      values.insert(values.end(), pts, pts + npts);
    }
    runs.push_back(values);
  }
  vtkSMPTools::Initialize(0);
  EXPECT_EQ(runs[0], runs[1]);
  EXPECT_EQ(runs[2], runs[3]);
  EXPECT_GT(runs[2].size(), runs[0].size() / 10); // the cylinder run has features
}
