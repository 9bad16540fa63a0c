// SPDX-License-Identifier: BSD-3-Clause
// The core's samplers called directly (no VTK): every mode through one interface, the
// farthest-point sampler's promises, the plan's refusals, the count mode's spacing
// refinement.
#include "AnalyticShapes.h"
#include "ResamplingMetrics.h"
#include "Sampler.h"
#include "SamplingPlan.h"
#include "SpacingRefinement.h"
#include "TriangleGrid.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

namespace
{
solt::TriangleSoup SphereSoup(int levels = 4)
{
  const solt_test::Mesh mesh = solt_test::GeodesicSphere(levels);
  solt::TriangleSoup soup;
  soup.Points.assign(mesh.Points.begin(), mesh.Points.end());
  soup.Triangles.assign(mesh.Triangles.begin(), mesh.Triangles.end());
  const std::int64_t n = soup.GetNumberOfTriangles();
  soup.Weights.assign(n, 1.0);
  soup.Multiplicity.assign(n, 255);
  for (std::int64_t t = 0; t < n; ++t)
  {
    soup.SourceCell.push_back(t);
  }
  return soup;
}

// An execution that splits every loop over `threads` std::threads.
solt::Execution Threaded(int threads, std::vector<std::string>* errors = nullptr)
{
  solt::Execution e;
  e.Threads = threads;
  e.ParallelFor = [threads](std::int64_t b, std::int64_t en, std::int64_t,
                    const solt::Execution::Range& f) {
    std::vector<std::thread> pool;
    for (int k = 0; k < threads; ++k)
    {
      const std::int64_t lo = b + (en - b) * k / threads, hi = b + (en - b) * (k + 1) / threads;
      pool.emplace_back([&f, lo, hi]() {
        if (hi > lo)
        {
          f(lo, hi);
        }
      });
    }
    for (auto& t : pool)
    {
      t.join();
    }
  };
  if (errors)
  {
    e.Fail = [errors](const std::string& m) { errors->push_back(m); };
  }
  return e;
}

solt::SamplingResult Sample(const solt::TriangleSoup& soup, const solt::SamplingParameters& p,
  const solt::Execution& execution, bool* ok = nullptr)
{
  const solt::SurfaceSampler surface(
    soup.Points.data(), soup.Triangles.data(), soup.GetNumberOfTriangles(), soup.Weights.data());
  solt::SamplingResult result;
  const bool done = solt::MakeSampler(p)->Run({ soup, surface, p }, execution, result);
  if (ok)
  {
    *ok = done;
  }
  return result;
}

double SmallestPairDistance(const solt::SampleSet& s)
{
  double best = HUGE_VAL;
  const std::int64_t n = s.GetNumberOfSamples();
  for (std::int64_t i = 0; i < n; ++i)
  {
    for (std::int64_t j = i + 1; j < n; ++j)
    {
      double d2 = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        const double d = s.Positions[3 * i + c] - s.Positions[3 * j + c];
        d2 += d * d;
      }
      best = std::min(best, d2);
    }
  }
  return std::sqrt(best);
}
} // namespace

//------------------------------------------------------------------------------
TEST(Samplers, EveryModeThroughOneInterface)
{
  const solt::TriangleSoup soup = SphereSoup();
  for (const auto mode : { solt::SamplingMode::Random, solt::SamplingMode::BlueNoiseCount,
         solt::SamplingMode::FarthestPoint })
  {
    solt::SamplingParameters p;
    p.Mode = mode;
    p.Target = 800;
    bool ok = false;
    const solt::SamplingResult r = Sample(soup, p, solt::Execution(), &ok);
    ASSERT_TRUE(ok) << static_cast<int>(mode);
    EXPECT_EQ(r.Samples.GetNumberOfSamples(), 800) << "exact count, mode " << static_cast<int>(mode);
    for (std::int64_t i = 0; i < r.Samples.GetNumberOfSamples(); ++i)
    {
      const double* x = &r.Samples.Positions[3 * i];
      // On the geodesic sphere (chords lie inside the unit sphere by < 1%).
      const double radius = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      ASSERT_GT(radius, 0.98);
      ASSERT_LE(radius, 1.0 + 1e-9);
    }
  }
  solt::SamplingParameters p;
  p.Mode = solt::SamplingMode::BlueNoiseDistance;
  p.MinimumDistance = 0.1;
  const solt::SamplingResult r = Sample(soup, p, solt::Execution());
  EXPECT_GT(r.Samples.GetNumberOfSamples(), 500);
  EXPECT_GE(SmallestPairDistance(r.Samples), 0.1) << "the distance is never violated";
}

//------------------------------------------------------------------------------
// Farthest-point selection among the same candidates keeps a smallest pair distance of
// about 0.64 of the hexagonal spacing, where the count elimination (which searches for the
// largest distance that keeps the target) reaches 0.71: the bound is 0.85 of blue noise's.
TEST(Samplers, FarthestPointIsExactAndWellSpread)
{
  const solt::TriangleSoup soup = SphereSoup();
  for (const std::int64_t target : { 1, 2, 500, 2000 })
  {
    solt::SamplingParameters p;
    p.Target = target;
    p.Mode = solt::SamplingMode::FarthestPoint;
    const solt::SamplingResult fps = Sample(soup, p, solt::Execution());
    ASSERT_EQ(fps.Samples.GetNumberOfSamples(), target);
    if (target < 500)
    {
      continue;
    }
    p.Mode = solt::SamplingMode::BlueNoiseCount;
    const solt::SamplingResult blue = Sample(soup, p, solt::Execution());
    const double dFps = SmallestPairDistance(fps.Samples);
    const double dBlue = SmallestPairDistance(blue.Samples);
    const double hex = std::sqrt(8.0 * M_PI / (std::sqrt(3.0) * static_cast<double>(target)));
    EXPECT_GE(dFps, 0.85 * dBlue) << target << " points";
    EXPECT_GE(dFps, 0.6 * hex) << target << " points";
    p.Mode = solt::SamplingMode::Random;
    EXPECT_LT(SmallestPairDistance(Sample(soup, p, solt::Execution()).Samples), 0.3 * dFps)
      << "random points clump; farthest-point ones do not";
    EXPECT_NEAR(fps.MinimumDistance, dFps, 1e-12) << "the reported minimum distance is exact";
  }
}

//------------------------------------------------------------------------------
// A flat square of slivers (area 5e-13 on a unit square): the candidates' spacing is
// 1e-8 of the box, a grid of cells that size would need 1.5 billion cells. The selection
// must coarsen its grid and finish with the exact count.
TEST(Samplers, FarthestPointOnAFlatSliverSoupStaysSmall)
{
  solt::TriangleSoup soup;
  for (int i = 0; i < 10; ++i)
  {
    for (int j = 0; j < 10; ++j)
    {
      const double x = 0.1 * i, y = 0.1 * j;
      const double v[9] = { x, y, 0.0, x + 0.1, y, 0.0, x + 0.05, y + 1e-13, 0.0 };
      const auto first = static_cast<std::int64_t>(soup.Points.size() / 3);
      soup.Points.insert(soup.Points.end(), v, v + 9);
      for (int k = 0; k < 3; ++k)
      {
        soup.Triangles.push_back(first + k);
      }
      soup.Weights.push_back(1.0);
      soup.Multiplicity.push_back(255);
      soup.SourceCell.push_back(10 * i + j);
    }
  }
  solt::SamplingParameters p;
  p.Mode = solt::SamplingMode::FarthestPoint;
  p.Target = 20000;
  bool ok = false;
  const solt::SamplingResult r = Sample(soup, p, solt::Execution(), &ok);
  ASSERT_TRUE(ok);
  EXPECT_EQ(r.Samples.GetNumberOfSamples(), 20000);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  EXPECT_LT(usage.ru_maxrss, 1000 * 1000) << "peak resident kB (a grid by the spacing: 11 GB)";
}

//------------------------------------------------------------------------------
TEST(Samplers, SameResultForAnyThreadCount)
{
  const solt::TriangleSoup soup = SphereSoup();
  for (const auto mode : { solt::SamplingMode::BlueNoiseCount, solt::SamplingMode::FarthestPoint })
  {
    solt::SamplingParameters p;
    p.Mode = mode;
    p.Target = 1500;
    p.Seed = 7;
    const solt::SamplingResult one = Sample(soup, p, solt::Execution());
    const solt::SamplingResult two = Sample(soup, p, Threaded(2));
    ASSERT_EQ(one.Samples.GetNumberOfSamples(), two.Samples.GetNumberOfSamples());
    EXPECT_TRUE(std::equal(one.Samples.Positions.begin(), one.Samples.Positions.end(),
      two.Samples.Positions.begin()))
      << "mode " << static_cast<int>(mode);
    EXPECT_EQ(one.Samples.Triangle, two.Samples.Triangle);
    p.Seed = 8;
    const solt::SamplingResult other = Sample(soup, p, solt::Execution());
    EXPECT_FALSE(std::equal(one.Samples.Positions.begin(), one.Samples.Positions.end(),
      other.Samples.Positions.begin()))
      << "another seed, other points";
  }
}

//------------------------------------------------------------------------------
TEST(Samplers, PlanRefusesWhatCannotBeDone)
{
  solt::SamplingParameters p;
  p.Target = 6 * solt::MaximumNumberOfSamples; // 2.4e9 candidates: beyond the cap
  EXPECT_FALSE(solt::PlanSampling(p, 1.0, 0.0).Valid());
  p.Target = 1000000;
  EXPECT_TRUE(solt::PlanSampling(p, 1.0, 0.0).Valid());
  EXPECT_FALSE(solt::PlanSampling(p, 1.0, 1e6).Valid()) << "1 MB of memory is not enough";
  const solt::SamplingPlan plan = solt::PlanSampling(p, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(plan.Candidates, 4e6);
  EXPECT_DOUBLE_EQ(plan.Bytes, solt::EstimateSamplingBytes(p.Mode, 1e6, 4.0));
  p.Mode = solt::SamplingMode::BlueNoiseDistance;
  p.MinimumDistance = 10.0;
  EXPECT_FALSE(solt::PlanSampling(p, 1.0, 0.0).Warning.empty()) << "a distance beyond the surface";
  // Through a sampler: the error is reported, nothing is produced.
  std::vector<std::string> errors;
  p.Mode = solt::SamplingMode::FarthestPoint;
  p.Target = 6 * solt::MaximumNumberOfSamples;
  bool ok = true;
  const solt::SamplingResult r = Sample(SphereSoup(), p, Threaded(1, &errors), &ok);
  EXPECT_FALSE(ok);
  EXPECT_EQ(r.Samples.GetNumberOfSamples(), 0);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("beyond the cap"), std::string::npos) << errors[0];
}

//------------------------------------------------------------------------------
TEST(Samplers, AbortStopsTheFarthestPointSelection)
{
  const solt::TriangleSoup soup = SphereSoup();
  solt::SamplingParameters p;
  p.Mode = solt::SamplingMode::FarthestPoint;
  p.Target = 20000;
  solt::Execution e;
  int reports = 0;
  e.Progress = [&reports](double) { ++reports; };
  e.AbortRequested = [&reports]() { return reports > 2; };
  bool ok = true;
  Sample(soup, p, e, &ok);
  EXPECT_FALSE(ok);
}

//------------------------------------------------------------------------------
namespace
{
double WeightedArea(const solt::TriangleSoup& soup)
{
  return solt::SurfaceSampler(
    soup.Points.data(), soup.Triangles.data(), soup.GetNumberOfTriangles(), soup.Weights.data())
    .GetWeightedArea();
}

// Uniformity (%) and relative radius of samples on the soup (ResamplingMetrics).
solt::ResamplingMetricsValues SpacingOf(const solt::TriangleSoup& soup, const solt::SampleSet& s)
{
  solt::ResamplingMetrics m(soup.Points.data(), soup.GetNumberOfPoints(), soup.Triangles.data(),
    soup.GetNumberOfTriangles(), s.Positions.data(),
    static_cast<solt::ResamplingMetrics::Index>(s.GetNumberOfSamples()), 1, 0);
  m.ResultDistances(0, m.GetNumberOfResultPoints());
  return m.Finish();
}
} // namespace

TEST(SpacingRefinement, RaisesUniformityAndSmallestDistanceOnASphere)
{
  const solt::TriangleSoup soup = SphereSoup(5);
  const double area = WeightedArea(soup);
  solt::SamplingParameters p;
  p.Target = 3000;
  p.Seed = 3;
  solt::SamplingResult r = Sample(soup, p, Threaded(2));
  const solt::ResamplingMetricsValues before = SpacingOf(soup, r.Samples);
  ASSERT_TRUE(solt::RefineSpacing(soup, area, 12, Threaded(2), r.Samples, 0.6, 0.7));
  const solt::ResamplingMetricsValues after = SpacingOf(soup, r.Samples);
  // Measured: 92.3% / 0.709 after the elimination, 97.8% / 0.842 after 12 iterations.
  EXPECT_EQ(r.Samples.GetNumberOfSamples(), 3000);
  EXPECT_LE(before.Uniformity, 94.0);
  EXPECT_GE(after.Uniformity, 97.3);
  EXPECT_GE(after.RelativeRadius, 0.80);
  EXPECT_GT(after.RelativeRadius, before.RelativeRadius + 0.05);
  // On the surface, on the triangle it names, with weights that give its position back.
  const solt::TriangleGrid grid(
    soup.Points.data(), soup.Triangles.data(), soup.GetNumberOfTriangles());
  for (std::int64_t i = 0; i < r.Samples.GetNumberOfSamples(); ++i)
  {
    const double* x = &r.Samples.Positions[3 * i];
    const auto* v = soup.Triangle(r.Samples.Triangle[i]);
    ASSERT_LE(
      solt::PointTriangleDistance2(x, soup.Point(v[0]), soup.Point(v[1]), soup.Point(v[2])), 1e-20)
      << "sample " << i;
    EXPECT_LE(grid.Closest(x), 1e-20);
    for (int c = 0; c < 3; ++c)
    {
      const double* w = &r.Samples.Barycentric[3 * i];
      const double back =
        w[0] * soup.Point(v[0])[c] + w[1] * soup.Point(v[1])[c] + w[2] * soup.Point(v[2])[c];
      EXPECT_NEAR(back, x[c], 1e-12);
    }
  }
}

TEST(SpacingRefinement, LongRefinementKeepsItsNeighbourListsCurrent)
{
  // Over many iterations samples drift farther than the margin of their neighbour lists;
  // a pair that was not listed must still repel, and the smallest distance reported must
  // be the exact one.
  const solt::TriangleSoup soup = SphereSoup(5);
  const double area = WeightedArea(soup);
  solt::SamplingParameters p;
  p.Target = 3000;
  p.Seed = 5;
  solt::SamplingResult shortRun = Sample(soup, p, Threaded(2));
  solt::SamplingResult longRun = shortRun;
  ASSERT_TRUE(solt::RefineSpacing(soup, area, 12, Threaded(2), shortRun.Samples, 0, 1));
  double smallest = -1.0;
  ASSERT_TRUE(solt::RefineSpacing(soup, area, 100, Threaded(2), longRun.Samples, 0, 1, &smallest));
  const solt::ResamplingMetricsValues a = SpacingOf(soup, shortRun.Samples);
  const solt::ResamplingMetricsValues b = SpacingOf(soup, longRun.Samples);
  EXPECT_GE(b.RelativeRadius, a.RelativeRadius - 0.01);
  EXPECT_GE(b.Uniformity, a.Uniformity - 0.2);
  double brute = HUGE_VAL;
  const auto& x = longRun.Samples.Positions;
  for (std::size_t i = 0; i < x.size() / 3; ++i)
  {
    for (std::size_t j = i + 1; j < x.size() / 3; ++j)
    {
      const double d[3] = { x[3 * i] - x[3 * j], x[3 * i + 1] - x[3 * j + 1],
        x[3 * i + 2] - x[3 * j + 2] };
      brute = std::min(brute, d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }
  }
  EXPECT_NEAR(smallest, std::sqrt(brute), 1e-12);
}

TEST(SpacingRefinement, SameResultForAnyThreadCount)
{
  const solt::TriangleSoup soup = SphereSoup(4);
  const double area = WeightedArea(soup);
  solt::SamplingParameters p;
  p.Target = 2500;
  solt::SamplingResult one = Sample(soup, p, solt::Execution());
  solt::SamplingResult three = Sample(soup, p, Threaded(3));
  ASSERT_TRUE(solt::RefineSpacing(soup, area, 12, solt::Execution(), one.Samples, 0, 1));
  ASSERT_TRUE(solt::RefineSpacing(soup, area, 12, Threaded(3), three.Samples, 0, 1));
  EXPECT_TRUE(std::equal(one.Samples.Positions.begin(), one.Samples.Positions.end(),
    three.Samples.Positions.begin()));
  EXPECT_EQ(one.Samples.Triangle, three.Samples.Triangle);
  EXPECT_EQ(one.Samples.Barycentric, three.Samples.Barycentric);
}

TEST(SpacingRefinement, AbortStops)
{
  const solt::TriangleSoup soup = SphereSoup(4);
  const double area = WeightedArea(soup);
  solt::SamplingParameters p;
  p.Target = 1000;
  solt::SamplingResult r = Sample(soup, p, solt::Execution());
  solt::Execution e;
  int reports = 0;
  e.Progress = [&reports](double) { ++reports; };
  e.AbortRequested = [&reports]() { return reports >= 2; };
  EXPECT_FALSE(solt::RefineSpacing(soup, area, 12, e, r.Samples, 0.6, 0.7));
  EXPECT_EQ(reports, 2) << "stopped after the second iteration";
}

TEST(SpacingRefinement, WalkAndHintedQueryFindTheClosestPoint)
{
  // On a convex surface the local walk and the hinted grid query both find the global
  // closest point of points near the surface.
  const solt::TriangleSoup soup = SphereSoup(4);
  const solt::TriangleGrid grid(
    soup.Points.data(), soup.Triangles.data(), soup.GetNumberOfTriangles());
  const solt::SurfaceWalk walk(soup);
  for (int k = 0; k < 500; ++k)
  {
    // A point up to about one triangle width from triangle t0's centroid, just outside.
    const std::int64_t t0 = (37 * k) % soup.GetNumberOfTriangles();
    const auto* v = soup.Triangle(t0);
    double x[3];
    for (int c = 0; c < 3; ++c)
    {
      x[c] = (soup.Point(v[0])[c] + soup.Point(v[1])[c] + soup.Point(v[2])[c]) / 3.0;
    }
    const double shift[3] = { 0.02 * std::sin(k), 0.02 * std::cos(3.0 * k),
      0.01 * std::sin(7.0 * k) };
    for (int c = 0; c < 3; ++c)
    {
      x[c] += shift[c] * (1 + k % 5);
    }
    // Outside the (inscribed) polyhedron, where the closest point is unique and local.
    const double scale =
      (1.0 + 0.002 * (1 + k % 3)) / std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    for (double& c : x)
    {
      c *= scale;
    }
    std::int64_t exact = -1, hinted = -1, walked = t0;
    double q[3];
    const double d = grid.Closest(x, &exact);
    EXPECT_EQ(grid.ClosestNear(x, t0, &hinted), d);
    EXPECT_EQ(hinted, exact);
    EXPECT_NEAR(walk.Project(x, &walked, q), d, 1e-15) << "point " << k;
  }
}

//------------------------------------------------------------------------------
TEST(Samplers, AreaTablesAreTheSameForAnyThreadCount)
{
  // The CDF's areas and guide table built through a parallel loop: the same sums (the
  // running sum stays sequential), so the same samples, bit for bit.
  solt::TriangleSoup soup = SphereSoup(5);
  for (std::size_t t = 0; t < soup.Weights.size(); ++t)
  {
    soup.Weights[t] = t % 7 == 0 ? 0.0 : 1.0 + 0.5 * std::sin(static_cast<double>(t));
  }
  const std::int64_t nt = soup.GetNumberOfTriangles();
  const solt::SurfaceSampler one(
    soup.Points.data(), soup.Triangles.data(), nt, soup.Weights.data());
  const solt::Execution threaded = Threaded(3);
  const solt::SurfaceSampler three(
    soup.Points.data(), soup.Triangles.data(), nt, soup.Weights.data(), &threaded);
  ASSERT_GT(one.GetNumberOfUsableTriangles(), 0);
  EXPECT_LT(one.GetNumberOfUsableTriangles(), nt) << "the zero weights make triangles unusable";
  EXPECT_EQ(three.GetNumberOfUsableTriangles(), one.GetNumberOfUsableTriangles());
  EXPECT_EQ(three.GetArea(), one.GetArea());
  EXPECT_EQ(three.GetWeightedArea(), one.GetWeightedArea());
  for (std::int64_t i = 0; i < 20000; ++i)
  {
    std::int64_t t1, t3;
    double w1[3], w3[3], x1[3], x3[3];
    one.SampleStratified(5, i, 20000, &t1, w1, x1);
    three.SampleStratified(5, i, 20000, &t3, w3, x3);
    ASSERT_EQ(t3, t1) << "sample " << i;
    ASSERT_NE(soup.Weights[t1], 0.0) << "never an unusable triangle";
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_EQ(x3[c], x1[c]);
    }
  }
}

TEST(SpacingRefinement, WalksFromACopyOfTheVerticesAreTheWalksFromTheSoup)
{
  // The refinement's walks start from a copy of the triangle's vertices (ProjectFrom):
  // the same triangle, point and distance as Project's, bit for bit, whether the point
  // projects inside its first triangle or walks away from it.
  const solt::TriangleSoup soup = SphereSoup(5);
  const solt::SurfaceWalk walk(soup);
  int moved = 0;
  for (int k = 0; k < 2000; ++k)
  {
    const std::int64_t t0 = (7919 * static_cast<std::int64_t>(k)) % soup.GetNumberOfTriangles();
    const auto* v = soup.Triangle(t0);
    double x[3], corners[9];
    for (int c = 0; c < 3; ++c)
    {
      x[c] = (soup.Point(v[0])[c] + soup.Point(v[1])[c] + soup.Point(v[2])[c]) / 3.0 +
        0.01 * std::sin(k * (c + 1.0)) * (k % 4);
      for (int p = 0; p < 3; ++p)
      {
        corners[3 * p + c] = soup.Point(v[p])[c];
      }
    }
    std::int64_t a = t0, f = t0;
    double qa[3], qf[3];
    const double da = walk.Project(x, &a, qa);
    ASSERT_EQ(walk.ProjectFrom(x, corners, &f, qf), da) << "point " << k;
    EXPECT_EQ(f, a);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(qf[c], qa[c]);
    }
    moved += a != t0;
  }
  EXPECT_GT(moved, 100) << "walks that leave their first triangle are tested too";
  EXPECT_LT(moved, 1900) << "and walks that stay on it";
}
