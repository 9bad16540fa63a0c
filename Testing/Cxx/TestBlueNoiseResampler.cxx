// SPDX-License-Identifier: BSD-3-Clause
// vtkBlueNoiseResampler: exact counts, the minimum distance, points on the surface,
// attributes, determinism, density, bad input.
#include "AnalyticShapes.h"
#include "MessageCounter.h"
#include "MetricBaseline.h"
#include "ProgressRecorder.h"
#include "TestData.h"
#include "TriangleGrid.h"
#include "vtkBlueNoiseResampler.h"
#include "vtkFeatureDistanceField.h"
#include "vtkResamplingMetrics.h"
#include "vtkSOLTSurface.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <vector>
#include <string>

#include <unistd.h>

namespace
{
vtkSmartPointer<vtkPolyData> Surface(const std::vector<double>& xyz)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (std::size_t i = 0; i < xyz.size(); i += 3)
  {
    pts->InsertNextPoint(&xyz[i]);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(pts);
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(cloud);
  solt->Update();
  vtkSmartPointer<vtkPolyData> out = solt->GetOutput();
  return out;
}

struct Resample
{
  vtkNew<vtkBlueNoiseResampler> Filter;
  solt_test::MessageCounter Messages{ Filter };
  int& Errors = Messages.Errors;
  int& Warnings = Messages.Warnings;
  vtkPolyData* Run(vtkPolyData* input)
  {
    this->Filter->SetInputData(input);
    this->Filter->Update();
    return this->Filter->GetOutput();
  }
};

double MinPairDistance(vtkPolyData* pd)
{
  double best = std::numeric_limits<double>::infinity();
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double a[3];
    pd->GetPoint(i, a);
    for (vtkIdType j = i + 1; j < pd->GetNumberOfPoints(); ++j)
    {
      double b[3];
      pd->GetPoint(j, b);
      best = std::min(best, vtkMath::Distance2BetweenPoints(a, b));
    }
  }
  return std::sqrt(best);
}

double MaxDistanceToSurface(vtkPolyData* surface, vtkPolyData* points)
{
  std::vector<double> xyz(3 * surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    surface->GetPoint(i, &xyz[3 * i]);
  }
  std::vector<std::int32_t> tris;
  vtkIdType npts;
  const vtkIdType* ids;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, npts, ids);
    tris.insert(tris.end(), { static_cast<std::int32_t>(ids[0]), static_cast<std::int32_t>(ids[1]),
                              static_cast<std::int32_t>(ids[2]) });
  }
  solt::TriangleGrid grid(xyz.data(), tris.data(), static_cast<std::int64_t>(tris.size() / 3));
  double worst = 0.0;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double x[3];
    points->GetPoint(i, x);
    worst = std::max(worst, std::sqrt(grid.Closest(x)));
  }
  return worst;
}
}

TEST(BlueNoiseResampler, ExactCountDownAndUp)
{
  auto sphere = Surface(solt_test::FibonacciSphere(3000));
  for (vtkIdType target : { 1234, 3000, 9000 })
  {
    Resample r;
    r.Filter->SetTargetNumberOfPoints(target);
    auto out = r.Run(sphere);
    EXPECT_EQ(out->GetNumberOfPoints(), target);
    EXPECT_EQ(out->GetNumberOfVerts(), target);
    EXPECT_EQ(r.Errors, 0);
  }
}

TEST(BlueNoiseResampler, FarthestPointModeIsExactOnTheSurfaceAndThreadIndependent)
{
  auto sphere = Surface(solt_test::FibonacciSphere(3000));
  auto run = [&](int threads) {
    vtkSMPTools::Initialize(threads);
    Resample r;
    r.Filter->SetSamplingModeToFarthestPoint();
    r.Filter->SetTargetNumberOfPoints(1500);
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(r.Run(sphere));
    EXPECT_EQ(r.Errors, 0);
    return copy;
  };
  vtkSMPTools::SetBackend("STDThread");
  auto a = run(1), b = run(2);
  vtkSMPTools::Initialize(0);
  ASSERT_EQ(a->GetNumberOfPoints(), 1500);
  ASSERT_EQ(b->GetNumberOfPoints(), 1500);
  EXPECT_LT(MaxDistanceToSurface(sphere, a), 1e-9);
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    a->GetPoint(i, x);
    b->GetPoint(i, y);
    ASSERT_TRUE(x[0] == y[0] && x[1] == y[1] && x[2] == y[2]) << i;
  }
  ASSERT_NE(a->GetPointData()->GetNormals(), nullptr);
  ASSERT_NE(a->GetPointData()->GetArray("SourceTriangle"), nullptr);
  // The reported smallest pair distance is the result's, and well spread (> 0.6 hex).
  const double reported = a->GetFieldData()->GetArray("MinimumDistance")->GetTuple1(0);
  EXPECT_NEAR(reported, MinPairDistance(a), 1e-6);
  EXPECT_GT(reported, 0.6 * std::sqrt(8.0 * M_PI / (std::sqrt(3.0) * 1500.0)));
}

TEST(BlueNoiseResampler, MinimumDistanceIsNeverViolated)
{
  auto sphere = Surface(solt_test::FibonacciSphere(2000));
  Resample r;
  r.Filter->SetSamplingModeToBlueNoiseDistance();
  r.Filter->SetMinimumDistance(0.08);
  auto out = r.Run(sphere);
  ASSERT_GT(out->GetNumberOfPoints(), 1000) << "a near-maximal set";
  EXPECT_GE(MinPairDistance(out), 0.08);
  auto field = vtkDataArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("MinimumDistance"));
  ASSERT_NE(field, nullptr);
  EXPECT_GE(field->GetTuple1(0), 0.08);
}

TEST(BlueNoiseResampler, MinimumDistanceFieldIsTheResultsSmallestPairDistance)
{
  // Count and distance modes take it from the elimination's lists, the spacing
  // refinement from its own lists, relaxation and the feature path from a search of the
  // result: the same value either way.
  auto sphere = Surface(solt_test::FibonacciSphere(2000));
  for (int mode = 0; mode < 5; ++mode)
  {
    Resample r;
    if (mode == 1)
    {
      r.Filter->SetSamplingModeToBlueNoiseDistance();
      r.Filter->SetMinimumDistance(0.08);
    }
    else
    {
      r.Filter->SetTargetNumberOfPoints(mode == 3 ? 40 : 1500);
      r.Filter->SetRelaxationIterations(mode == 2 ? 5 : 0);
      r.Filter->SetRefinementIterations(mode == 4 ? 0 : 12);
    }
    auto out = r.Run(sphere);
    auto field = vtkDataArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("MinimumDistance"));
    ASSERT_NE(field, nullptr) << mode;
    EXPECT_NEAR(field->GetTuple1(0), MinPairDistance(out), 1e-12) << mode;
  }
}

TEST(BlueNoiseResampler, AbortDuringTheEliminationGivesAnEmptyOutput)
{
  // The elimination reports progress in [0.5, 0.6] between its passes and rounds and
  // stops there when asked: an abort requested at the first of those reports ends the
  // run with an empty output, and progress never went backwards.
  auto torus = Surface(solt_test::Torus(80, 30));
  for (bool abort : { false, true })
  {
    Resample r;
    solt_test::ProgressRecorder progress(r.Filter);
    progress.Arm(abort, 0.5, 0.6);
    r.Filter->SetTargetNumberOfPoints(20000);
    auto out = r.Run(torus);
    EXPECT_EQ(out->GetNumberOfPoints(), abort ? 0 : 20000) << abort;
    progress.ExpectWindowReportedOrStopped();
  }
}

TEST(BlueNoiseResampler, SamplesLieOnTheSurfaceWithAndWithoutRelaxation)
{
  auto torus = Surface(solt_test::Torus(80, 30));
  for (int iterations : { 0, 5 })
  {
    Resample r;
    r.Filter->SetTargetNumberOfPoints(3000);
    r.Filter->SetRelaxationIterations(iterations);
    auto out = r.Run(torus);
    ASSERT_EQ(out->GetNumberOfPoints(), 3000);
    EXPECT_LE(MaxDistanceToSurface(torus, out), 1e-9) << iterations << " iterations";
  }
}

TEST(BlueNoiseResampler, RelaxationMakesSpacingMoreUniform)
{
  auto sphere = Surface(solt_test::FibonacciSphere(8000));
  auto uniformity = [](vtkPolyData* pd) {
    std::vector<double> nn(pd->GetNumberOfPoints(), std::numeric_limits<double>::infinity());
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    {
      double a[3];
      pd->GetPoint(i, a);
      for (vtkIdType j = 0; j < pd->GetNumberOfPoints(); ++j)
      {
        double b[3];
        pd->GetPoint(j, b);
        if (i != j)
        {
          nn[i] = std::min(nn[i], std::sqrt(vtkMath::Distance2BetweenPoints(a, b)));
        }
      }
    }
    double mu = 0.0, var = 0.0;
    for (double d : nn)
    {
      mu += d / nn.size();
    }
    for (double d : nn)
    {
      var += (d - mu) * (d - mu) / nn.size();
    }
    return 100.0 * (1.0 - std::sqrt(var) / mu);
  };
  // The relaxation against the elimination's own points (no spacing refinement).
  Resample plain, relaxed;
  plain.Filter->SetTargetNumberOfPoints(2000);
  relaxed.Filter->SetTargetNumberOfPoints(2000);
  plain.Filter->SetRefinementIterations(0);
  relaxed.Filter->SetRefinementIterations(0);
  relaxed.Filter->SetRelaxationIterations(20);
  const double u0 = uniformity(plain.Run(sphere));
  const double u1 = uniformity(relaxed.Run(sphere));
  EXPECT_GE(u0, 90.0);
  EXPECT_GT(u1, u0 + 1.0) << "plain " << u0 << "%, relaxed " << u1 << "%";
}

TEST(BlueNoiseResampler, LocalDensityIsUniformOnTheSphere)
{
  auto sphere = Surface(solt_test::FibonacciSphere(4000));
  Resample r;
  r.Filter->SetTargetNumberOfPoints(6000);
  auto out = r.Run(sphere);
  // Points per geodesic disc of radius 0.3 around 26 well spread centres.
  const double cosR = std::cos(0.3);
  const double expected = 6000 * (1.0 - cosR) / 2.0;
  auto centres = solt_test::FibonacciSphere(26, 1.0, 0.123);
  for (std::size_t c = 0; c < centres.size(); c += 3)
  {
    int count = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double x[3];
      out->GetPoint(i, x);
      count += vtkMath::Dot(x, &centres[c]) / vtkMath::Norm(x) >= cosR;
    }
    EXPECT_NEAR(count, expected, 0.1 * expected) << "centre " << c / 3;
  }
}

TEST(BlueNoiseResampler, AttributesAreInterpolated)
{
  auto plane = Surface(solt_test::PlaneGrid(15, 1.0));
  vtkNew<vtkDoubleArray> height; // linear in x: exact under barycentric interpolation
  height->SetName("Height");
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  for (vtkIdType i = 0; i < plane->GetNumberOfPoints(); ++i)
  {
    double x[3];
    plane->GetPoint(i, x);
    height->InsertNextValue(2.0 * x[0] + 1.0);
    label->InsertNextValue(static_cast<int>(x[1]) % 3);
  }
  plane->GetPointData()->AddArray(height);
  plane->GetPointData()->AddArray(label);
  Resample r;
  r.Filter->SetTargetNumberOfPoints(500); // upsampling from 225 points
  auto out = r.Run(plane);
  ASSERT_EQ(out->GetNumberOfPoints(), 500);
  auto h = out->GetPointData()->GetArray("Height");
  auto l = out->GetPointData()->GetArray("Label");
  auto n = out->GetPointData()->GetNormals();
  auto src = out->GetPointData()->GetArray("SourceTriangle");
  ASSERT_TRUE(h && l && n && src);
  EXPECT_EQ(l->GetDataType(), VTK_INT);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3], nn[3];
    out->GetPoint(i, x);
    EXPECT_NEAR(h->GetTuple1(i), 2.0 * x[0] + 1.0, 1e-9);
    const double lab = l->GetTuple1(i);
    EXPECT_TRUE(lab == 0 || lab == 1 || lab == 2) << "integer arrays take a vertex's value";
    n->GetTuple(i, nn);
    EXPECT_NEAR(std::fabs(nn[2]), 1.0, 1e-6);
    EXPECT_GE(src->GetTuple1(i), 0);
    EXPECT_LT(src->GetTuple1(i), plane->GetNumberOfCells());
  }
}

TEST(BlueNoiseResampler, DeterministicForASeedWhateverTheThreads)
{
  auto sphere = Surface(solt_test::FibonacciSphere(3000));
  auto run = [&](int threads, int seed) {
    vtkSMPTools::Initialize(threads);
    Resample r;
    r.Filter->SetTargetNumberOfPoints(2500);
    r.Filter->SetRelaxationIterations(3);
    r.Filter->SetSeed(seed);
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(r.Run(sphere));
    return copy;
  };
  vtkSMPTools::SetBackend("STDThread");
  auto a = run(1, 7), b = run(2, 7), c = run(2, 8);
  vtkSMPTools::Initialize(0);
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  int differ = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    a->GetPoint(i, x);
    b->GetPoint(i, y);
    ASSERT_TRUE(x[0] == y[0] && x[1] == y[1] && x[2] == y[2]) << i;
    c->GetPoint(i, y);
    differ += !(x[0] == y[0] && x[1] == y[1] && x[2] == y[2]);
  }
  EXPECT_GT(differ, a->GetNumberOfPoints() / 2) << "another seed, another sample set";
}

TEST(BlueNoiseResamplerBadInput, NoTrianglesOrZeroArea)
{
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 0);
  pts->InsertNextPoint(1, 0, 0);
  pts->InsertNextPoint(2, 0, 0);
  cloud->SetPoints(pts);
  Resample none;
  EXPECT_EQ(none.Run(cloud)->GetNumberOfPoints(), 0);
  EXPECT_EQ(none.Errors, 1);
  vtkNew<vtkCellArray> polys;
  const vtkIdType collinear[3] = { 0, 1, 2 };
  polys->InsertNextCell(3, collinear);
  cloud->SetPolys(polys);
  Resample flat;
  EXPECT_EQ(flat.Run(cloud)->GetNumberOfPoints(), 0);
  EXPECT_EQ(flat.Errors, 1);
}

TEST(BlueNoiseResamplerBadInput, AbsurdTargetsAndDistances)
{
  auto sphere = Surface(solt_test::FibonacciSphere(500));
  for (vtkIdType target : { vtkIdType(0), vtkIdType(-5), vtkIdType(1) << 40 })
  {
    Resample r;
    r.Filter->SetTargetNumberOfPoints(target);
    EXPECT_EQ(r.Run(sphere)->GetNumberOfPoints(), 0) << target;
    EXPECT_EQ(r.Errors, 1) << target;
  }
  for (double d : { 0.0, -1.0, 1e-9 })
  {
    Resample r;
    r.Filter->SetSamplingModeToBlueNoiseDistance();
    r.Filter->SetMinimumDistance(d);
    EXPECT_EQ(r.Run(sphere)->GetNumberOfPoints(), 0) << d;
    EXPECT_EQ(r.Errors, 1) << d << ": non-positive, or implying too many candidates";
  }
  Resample huge;
  huge.Filter->SetSamplingModeToBlueNoiseDistance();
  huge.Filter->SetMinimumDistance(100.0);
  auto out = huge.Run(sphere);
  EXPECT_GE(huge.Warnings, 1);
  EXPECT_EQ(out->GetNumberOfPoints(), 1) << "a distance beyond the surface leaves one point";
}

// Polygons naming points that do not exist (an OBJ or VTP written by a faulty tool): each
// filter skips them with a warning and works on the rest; none reads out of bounds.
TEST(BlueNoiseResamplerBadInput, PolygonsNamingMissingPointsAreSkipped)
{
  auto sphere = Surface(solt_test::FibonacciSphere(2000));
  auto bad = vtkSmartPointer<vtkPolyData>::New();
  bad->DeepCopy(sphere);
  vtkNew<vtkCellArray> polys;
  polys->DeepCopy(sphere->GetPolys());
  const vtkIdType beyond[3] = { 0, 1, 999999 }, negative[3] = { -1, 2, 3 };
  polys->InsertNextCell(3, beyond);
  polys->InsertNextCell(3, negative);
  bad->SetPolys(polys);
  bad->GetCellData()->RemoveArray("Multiplicity"); // one value short now: not used
  Resample r;
  r.Filter->SetTargetNumberOfPoints(1000);
  vtkPolyData* out = r.Run(bad);
  EXPECT_EQ(r.Errors, 0);
  EXPECT_GE(r.Warnings, 1);
  EXPECT_EQ(out->GetNumberOfPoints(), 1000);
  vtkNew<vtkFeatureDistanceField> field;
  solt_test::MessageCounter fieldMessages{ field };
  field->SetInputData(bad);
  field->Update();
  EXPECT_EQ(fieldMessages.Errors, 0);
  EXPECT_GE(fieldMessages.Warnings, 1);
  EXPECT_EQ(field->GetOutput()->GetNumberOfPoints(), bad->GetNumberOfPoints());
  vtkNew<vtkResamplingMetrics> metrics;
  solt_test::MessageCounter metricMessages{ metrics };
  metrics->SetReferenceData(bad);
  metrics->SetResultData(out);
  metrics->SetComputeVolume(false);
  metrics->Update();
  EXPECT_EQ(metricMessages.Errors, 0);
  EXPECT_GE(metricMessages.Warnings, 1);
}

// A target below the feature samples' count still gets exactly the target (with a warning).
TEST(BlueNoiseResamplerBadInput, FeatureAwareTargetBelowTheFeatureSamplesIsExact)
{
  auto cube = Surface(solt_test::CubeSurface(20));
  for (const vtkIdType target : { 1, 5 }) // the cube's 8 corners alone are more
  {
    Resample r;
    r.Filter->SetFeatureAware(true);
    r.Filter->SetTargetNumberOfPoints(target);
    vtkPolyData* out = r.Run(cube);
    EXPECT_EQ(r.Errors, 0);
    EXPECT_EQ(out->GetNumberOfPoints(), target);
    EXPECT_GE(r.Warnings, 1) << "the feature samples alone exceed " << target;
    vtkDataArray* fixed = out->GetPointData()->GetArray("IsFeatureSample");
    ASSERT_NE(fixed, nullptr);
    EXPECT_EQ(fixed->GetRange()[0], 1.0) << "only feature samples";
  }
}

TEST(BlueNoiseResamplerBadInput, NaNVerticesAreSkipped)
{
  auto sphere = Surface(solt_test::FibonacciSphere(800));
  sphere->GetPoints()->SetPoint(5, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  Resample r;
  r.Filter->SetTargetNumberOfPoints(400);
  auto out = r.Run(sphere);
  EXPECT_EQ(out->GetNumberOfPoints(), 400);
  EXPECT_EQ(r.Warnings, 1);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    ASSERT_TRUE(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]));
  }
}

// Two triangles 1e-27 across and no input normals: the geometric normals' cross products
// (1e-54) must come out as unit vectors, not NaN (1 / length overflows float).
TEST(BlueNoiseResamplerBadInput, TinyTrianglesGetUnitNormals)
{
  for (double size : { 1e-27, 1e-100, 1e30 })
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    const double corners[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0.5 }, { 0, 1, 0.5 } };
    for (const auto& c : corners)
    {
      points->InsertNextPoint(size * c[0], size * c[1], size * c[2]);
    }
    vtkNew<vtkCellArray> cells;
    const vtkIdType t0[3] = { 0, 1, 2 }, t1[3] = { 0, 2, 3 };
    cells->InsertNextCell(3, t0);
    cells->InsertNextCell(3, t1);
    vtkNew<vtkPolyData> mesh;
    mesh->SetPoints(points);
    mesh->SetPolys(cells);
    Resample r;
    r.Filter->SetTargetNumberOfPoints(50);
    auto out = r.Run(mesh);
    ASSERT_EQ(out->GetNumberOfPoints(), 50) << size << ": " << r.Errors << " errors, " << r.Messages.LastWarning;
    vtkDataArray* normals = out->GetPointData()->GetNormals();
    ASSERT_NE(normals, nullptr);
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double v[3];
      normals->GetTuple(i, v);
      ASSERT_NEAR(vtkMath::Norm(v), 1.0, 1e-6) << size << ": normal " << i;
    }
  }
}

// Quality on real data: the defaults (spacing refinement included), and the elimination
// and the relaxation alone (RefinementIterations 0).
namespace
{
struct QualityRun
{
  std::map<std::string, double> Values;
  // refine < 0: the filter's default RefinementIterations.
  QualityRun(vtkPolyData* reference, vtkPolyData* cloud, vtkIdType target, int relax,
    double factor, int refine = -1)
  {
    vtkNew<vtkSOLTSurface> solt;
    solt->SetInputData(cloud);
    vtkNew<vtkBlueNoiseResampler> resampler;
    resampler->SetInputConnection(solt->GetOutputPort());
    resampler->SetTargetNumberOfPoints(target);
    resampler->SetRelaxationIterations(relax);
    resampler->SetCandidateFactor(factor);
    if (refine >= 0)
    {
      resampler->SetRefinementIterations(refine);
    }
    resampler->SetSeed(1);
    vtkNew<vtkResamplingMetrics> metrics;
    metrics->SetReferenceData(reference);
    metrics->SetResultConnection(resampler->GetOutputPort());
    metrics->ComputeVolumeOff();
    metrics->Update();
    vtkTable* t = vtkTable::SafeDownCast(metrics->GetOutputDataObject(0));
    for (vtkIdType c = 0; t && c < t->GetNumberOfColumns(); ++c)
    {
      if (auto a = vtkDataArray::SafeDownCast(t->GetColumn(c)))
      {
        this->Values[t->GetColumnName(c)] = a->GetTuple1(0);
      }
    }
  }
  double operator[](const char* name) const
  {
    auto it = this->Values.find(name);
    return it == this->Values.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
  }
};

vtkSmartPointer<vtkPolyData> VerticesOf(vtkPolyData* mesh)
{
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(mesh->GetPoints());
  return cloud;
}
}

TEST(BlueNoiseQuality, BunnyWithRelaxationMeetsTheTargets)
{
  const std::string path = solt_test::SharedDataPath("meshes/bunny.ply");
  if (path.empty())
  {
    GTEST_SKIP() << "meshes/bunny.ply is not in ../shared/data (Stanford terms: not committed)";
  }
  auto mesh = solt_test::ReadPLY(path);
  vtkSMPTools::SetBackend("STDThread");
  // 30 iterations: 97.7% and 0.82.
  const QualityRun q(mesh, VerticesOf(mesh), 20000, 30, 4.0, 0);
  EXPECT_EQ(q["ResultPoints"], 20000.0);
  EXPECT_GE(q["Uniformity"], 97.0);
  EXPECT_GE(q["RelativeRadius"], 0.75);
  EXPECT_LE(q["PointToSurfaceMeanPercent"], 0.05);
  EXPECT_LE(q["CoveragePercent"], 1.5);
  // Chamfer against the bunny mesh (its surface, both directions): target 0.2%.
  EXPECT_LE(q["SurfaceChamferDistancePercent"], 0.2);
  // Against its 35,947 vertices the same samples are ~0.23%: the vertices' own spacing
  // sets that floor (50 relaxation iterations still give 0.230%).
  EXPECT_LE(q["ChamferDistancePercent"], 0.25);
}

TEST(BlueNoiseQuality, BunnyWithTheDefaultsMeetsTheTargets)
{
  const std::string path = solt_test::SharedDataPath("meshes/bunny.ply");
  if (path.empty())
  {
    GTEST_SKIP() << "meshes/bunny.ply is not in ../shared/data (Stanford terms: not committed)";
  }
  auto mesh = solt_test::ReadPLY(path);
  vtkSMPTools::SetBackend("STDThread");
  // Every resampler setting at its default (relaxation 0, CandidateFactor 4, refinement
  // 12) but the seed (1), through the SOLT of the bunny's vertices: measured
  // 97.84% / 0.825 (the elimination alone: 92.5% / 0.711).
  const QualityRun q(mesh, VerticesOf(mesh), 20000, 0, 4.0);
  EXPECT_EQ(q["ResultPoints"], 20000.0);
  std::cout << "bunny 20k, defaults: uniformity " << q["Uniformity"]
            << "%, relative radius " << q["RelativeRadius"] << "\n";
  EXPECT_GE(q["Uniformity"], 97.5);
  EXPECT_GE(q["RelativeRadius"], 0.81);
  EXPECT_LE(q["PointToSurfaceMeanPercent"], 0.05);
  EXPECT_LE(q["CoveragePercent"], 1.5);
  EXPECT_LE(q["SurfaceChamferDistancePercent"], 0.2);
}

TEST(BlueNoiseQuality, BunnyWithoutRelaxation)
{
  const std::string path = solt_test::SharedDataPath("meshes/bunny.ply");
  if (path.empty())
  {
    GTEST_SKIP() << "meshes/bunny.ply is not in ../shared/data (Stanford terms: not committed)";
  }
  auto mesh = solt_test::ReadPLY(path);
  vtkSMPTools::SetBackend("STDThread");
  // CandidateFactor 10 meets every target (measured 94.8% / 0.762; factor 8: 94.2% /
  // 0.752); the default 4 meets the uniformity one (92.5%) but not the relative radius
  // (0.711).
  const QualityRun dense(mesh, VerticesOf(mesh), 20000, 0, 10.0, 0);
  EXPECT_GE(dense["Uniformity"], 92.0);
  EXPECT_GE(dense["RelativeRadius"], 0.75);
  EXPECT_LE(dense["PointToSurfaceMeanPercent"], 0.05);
  EXPECT_LE(dense["CoveragePercent"], 1.5);
  EXPECT_LE(dense["SurfaceChamferDistancePercent"], 0.2);
  const QualityRun fast(mesh, VerticesOf(mesh), 20000, 0, 4.0, 0);
  EXPECT_GE(fast["Uniformity"], 92.0);
  EXPECT_GE(fast["RelativeRadius"], 0.70);
  EXPECT_LE(fast["PointToSurfaceMeanPercent"], 0.05);
  EXPECT_LE(fast["CoveragePercent"], 1.5);
  EXPECT_LE(fast["SurfaceChamferDistancePercent"], 0.2);
}

TEST(BlueNoiseQuality, PUGANFandiskUpsampling)
{
  const std::string cloudPath = solt_test::SharedDataPath("clouds/pugan_fandisk_2048.ply");
  const std::string meshPath = solt_test::SharedDataPath("meshes/pugan_fandisk.ply");
  if (cloudPath.empty() || meshPath.empty())
  {
    GTEST_SKIP() << "the PU-GAN fandisk files are not in ../shared/data (research use: not committed)";
  }
  auto cloud = solt_test::ReadPLY(cloudPath);
  auto mesh = solt_test::ReadPLY(meshPath);
  vtkSMPTools::SetBackend("STDThread");
  for (vtkIdType factor : { 4, 16 })
  {
    const QualityRun plain(mesh, VerticesOf(cloud), factor * 2048, 0, 10.0, 0);
    const QualityRun relaxed(mesh, VerticesOf(cloud), factor * 2048, 30, 4.0, 0);
    EXPECT_EQ(plain["ResultPoints"], factor * 2048.0);
    EXPECT_GE(plain["Uniformity"], 92.0) << factor;
    // Measured 0.7508 (4x), 0.7601 (16x) without the triangle guard; the default guard
    // (3) opens 6 triangles of this sparse, clumpy cloud's SOLT: 0.7314 (4x), 0.7603 (16x).
    EXPECT_GE(plain["RelativeRadius"], 0.725) << factor;
    EXPECT_GE(relaxed["Uniformity"], 97.0) << factor; // 20 iterations: 97.1 / 96.98
    // The sparse input's SOLT is the surface: samples stay within 0.15% of the true mesh.
    EXPECT_LE(plain["PointToSurfaceMeanPercent"], 0.15) << factor;
    EXPECT_LE(relaxed["PointToSurfaceMeanPercent"], 0.15) << factor;
    std::cout << "PU-GAN fandisk " << factor << "x: chamfer " << plain["ChamferDistancePercent"]
              << "% / " << relaxed["ChamferDistancePercent"] << "% (relaxed), surface chamfer "
              << plain["SurfaceChamferDistancePercent"] << "% / " << relaxed["SurfaceChamferDistancePercent"]
              << "%, p2s "
              << plain["PointToSurfaceMeanPercent"] << "% / " << relaxed["PointToSurfaceMeanPercent"]
              << "%, uniformity " << plain["Uniformity"] << "% / " << relaxed["Uniformity"]
              << "%, relative radius " << plain["RelativeRadius"] << " / " << relaxed["RelativeRadius"] << "\n";
  }
}

TEST(BlueNoiseMetrics, KittenBaseline)
{
  auto kitten = solt_test::ReadPLY(solt_test::DataPath("kitten.ply"));
  vtkSMPTools::SetBackend("STDThread");
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(VerticesOf(kitten));
  solt->Update();
  std::map<std::string, double> metrics;
  for (int relax : { 0, 10 })
  {
    const QualityRun q(solt->GetOutput(), VerticesOf(kitten), 3000, relax, 4.0);
    const std::string tag = relax ? "relaxed_" : "plain_";
    for (const char* name : { "ResultPoints", "Uniformity", "RelativeRadius", "ChamferDistancePercent",
           "SurfaceChamferDistancePercent", "PointToSurfaceMeanPercent", "CoveragePercent",
           "Hausdorff99DistancePercent" })
    {
      metrics[tag + name] = q[name];
    }
  }
  const auto cmp = solt_test::CompareWithMetricBaseline(metrics, "BlueNoiseKitten");
  EXPECT_TRUE(cmp.Passed) << cmp.Message;
}

TEST(BlueNoiseResamplerBadInput, EmptyPiecesOfADistributedRunAreSilent)
{
  // Under MPI a rank's piece may be empty: valid empty outputs, no warning or error. A
  // single-piece empty input still warns (SOLT) or is an error (resampler).
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkSOLTSurface> solt;
  solt_test::MessageCounter soltMessages{ solt };
  solt->SetInputData(empty);
  vtkNew<vtkBlueNoiseResampler> resampler;
  solt_test::MessageCounter resamplerMessages{ resampler };
  resampler->SetInputConnection(solt->GetOutputPort());
  resampler->UpdatePiece(1, 2, 0);
  EXPECT_EQ(soltMessages.Warnings + soltMessages.Errors, 0);
  EXPECT_EQ(resamplerMessages.Warnings + resamplerMessages.Errors, 0);
  EXPECT_EQ(resampler->GetOutput()->GetNumberOfPoints(), 0);
  resampler->UpdatePiece(0, 1, 0);
  EXPECT_EQ(soltMessages.Warnings, 1);
  EXPECT_EQ(resamplerMessages.Errors, 1);
}

TEST(BlueNoiseResamplerBadInput, RequestsBeyondThePhysicalMemoryAreRefused)
{
  const double physical =
    static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  if (physical > 100e9)
  {
    GTEST_SKIP() << "this machine has more than 100 GB: 90M points would fit";
  }
  auto surface = Surface(solt_test::FibonacciSphere(500));
  Resample r;
  r.Filter->SetTargetNumberOfPoints(90000000); // under the 100M cap, ~130 GB of work
  vtkPolyData* out = r.Run(surface);
  EXPECT_EQ(r.Errors, 1);
  EXPECT_EQ(out->GetNumberOfPoints(), 0);
}
