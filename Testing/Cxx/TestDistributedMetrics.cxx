// SPDX-License-Identifier: BSD-3-Clause
// The distributed resampling metrics (Core/DistributedMetrics.h) on in-process ranks:
// every metric, the nearest-neighbour histogram and the triangle quality equal, bit for
// bit, those of one process on the union of the pieces, for 1 to 4 ranks, compact,
// round-robin and empty pieces, with and without reference triangles; and the exact sums
// they rest on (Core/ExactSum.h) do not depend on the order of their terms.
#include "AnalyticShapes.h"
#include "DistributedMetrics.h"
#include "ThreadCommunicator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <random>
#include <vector>

namespace
{
using solt::ResamplingMetricsValues;

enum class Split
{
  Compact,    // contiguous slices of the index order (the geodesic sphere's are patches)
  RoundRobin, // item i on rank i % size: no piece is compact
  LastEmpty   // round-robin over all ranks but the last, which holds nothing
};

int RankOf(std::int64_t i, std::int64_t n, int size, Split split)
{
  switch (split)
  {
    case Split::Compact:
      return static_cast<int>(i * size / std::max<std::int64_t>(n, 1));
    case Split::RoundRobin:
      return static_cast<int>(i % size);
    default:
      return size == 1 ? 0 : static_cast<int>(i % (size - 1));
  }
}

// The pieces of a reference mesh (points owned by RankOf their index, triangles by RankOf
// theirs, each with ghost copies of the vertices it does not own) and of a result cloud.
struct Piece
{
  std::vector<double> Reference, Surface, Result;
  std::vector<std::int32_t> Triangles;
  std::vector<std::int64_t> ReferenceIds, SurfaceIds; // global ids of the points here
};

Piece MakePiece(const solt_test::Mesh& reference, bool withTriangles,
  const std::vector<double>& result, int size, int rank, Split split)
{
  Piece p;
  const std::int64_t nRef = static_cast<std::int64_t>(reference.Points.size() / 3);
  const std::int64_t nTri = static_cast<std::int64_t>(reference.Triangles.size() / 3);
  const std::int64_t nRes = static_cast<std::int64_t>(result.size() / 3);
  std::vector<std::int32_t> local(static_cast<std::size_t>(nRef), -1);
  for (std::int64_t i = 0; i < nRef; ++i)
  {
    if (RankOf(i, nRef, size, split) == rank)
    {
      local[i] = static_cast<std::int32_t>(p.SurfaceIds.size());
      p.SurfaceIds.push_back(i);
      p.ReferenceIds.push_back(i);
      p.Reference.insert(p.Reference.end(), &reference.Points[3 * i], &reference.Points[3 * i] + 3);
    }
  }
  p.Surface = p.Reference;
  for (std::int64_t t = 0; withTriangles && t < nTri; ++t)
  {
    if (RankOf(t, nTri, size, split) != rank)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t v = reference.Triangles[3 * t + k];
      if (local[v] < 0) // a ghost copy
      {
        local[v] = static_cast<std::int32_t>(p.SurfaceIds.size());
        p.SurfaceIds.push_back(v);
        p.Surface.insert(p.Surface.end(), &reference.Points[3 * v], &reference.Points[3 * v] + 3);
      }
      p.Triangles.push_back(local[v]);
    }
  }
  for (std::int64_t i = 0; i < nRes; ++i)
  {
    if (RankOf(i, nRes, size, split) == rank)
    {
      p.Result.insert(p.Result.end(), &result[3 * i], &result[3 * i] + 3);
    }
  }
  return p;
}

solt::MetricsPiece View(const Piece& p)
{
  solt::MetricsPiece v;
  v.ReferencePoints = p.Reference.data();
  v.NumberOfReferencePoints = static_cast<std::int32_t>(p.Reference.size() / 3);
  v.SurfacePoints = p.Surface.data();
  v.Triangles = p.Triangles.data();
  v.NumberOfTriangles = static_cast<std::int64_t>(p.Triangles.size() / 3);
  v.ResultPoints = p.Result.data();
  v.NumberOfResultPoints = static_cast<std::int32_t>(p.Result.size() / 3);
  return v;
}

// The union of the pieces in rank order, as one process sees it.
struct Union
{
  std::vector<double> Reference, Result;
  std::vector<std::int32_t> Triangles;
};

Union UnionOf(const std::vector<Piece>& pieces, std::int64_t nRef)
{
  Union u;
  std::vector<std::int32_t> index(static_cast<std::size_t>(nRef), -1);
  for (const Piece& p : pieces)
  {
    for (std::size_t i = 0; i < p.ReferenceIds.size(); ++i)
    {
      index[p.ReferenceIds[i]] = static_cast<std::int32_t>(u.Reference.size() / 3);
      u.Reference.insert(u.Reference.end(), &p.Reference[3 * i], &p.Reference[3 * i] + 3);
    }
    u.Result.insert(u.Result.end(), p.Result.begin(), p.Result.end());
  }
  for (const Piece& p : pieces)
  {
    for (std::int32_t v : p.Triangles)
    {
      u.Triangles.push_back(index[p.SurfaceIds[v]]);
    }
  }
  return u;
}

// Bit-identical, NaN equal to NaN.
void ExpectSame(double expected, double actual, const char* name)
{
  EXPECT_TRUE(std::memcmp(&expected, &actual, sizeof(double)) == 0 ||
    (std::isnan(expected) && std::isnan(actual)))
    << name << ": one process " << expected << ", distributed " << actual;
}

void ExpectSameValues(const ResamplingMetricsValues& a, const ResamplingMetricsValues& b)
{
#define SOLT_SAME(field) ExpectSame(a.field, b.field, #field)
  SOLT_SAME(Diagonal);
  SOLT_SAME(ChamferDistance);
  SOLT_SAME(ChamferSquaredPaper);
  SOLT_SAME(HausdorffDistance);
  SOLT_SAME(Hausdorff99Distance);
  SOLT_SAME(PointToSurfaceMean);
  SOLT_SAME(PointToSurfaceMax);
  SOLT_SAME(Coverage);
  SOLT_SAME(SurfaceChamferDistance);
  SOLT_SAME(MeanNearestNeighbor);
  SOLT_SAME(StdNearestNeighbor);
  SOLT_SAME(MinNearestNeighbor);
  SOLT_SAME(Uniformity);
  SOLT_SAME(SurfaceArea);
  SOLT_SAME(RelativeRadius);
  SOLT_SAME(CompressionRatio);
#undef SOLT_SAME
}

// A result cloud near the sphere: jittered Fibonacci points, a few exact duplicates of
// reference vertices and a stray far off.
std::vector<double> ResultCloud(const solt_test::Mesh& reference, int n)
{
  std::vector<double> xyz = solt_test::FibonacciSphere(n, 1.0);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  for (double& c : xyz)
  {
    c += jitter(random);
  }
  for (int i = 0; i < 5; ++i)
  {
    xyz.insert(xyz.end(), &reference.Points[3 * 7 * i], &reference.Points[3 * 7 * i] + 3);
  }
  xyz.insert(xyz.end(), { 3.0, 0.5, -0.25 });
  return xyz;
}

void CheckSplits(bool withTriangles, std::int64_t coverageSamples)
{
  const solt_test::Mesh reference = solt_test::GeodesicSphere(4); // 2,048 triangles
  const std::vector<double> result = ResultCloud(reference, 700);
  const std::int64_t nRef = static_cast<std::int64_t>(reference.Points.size() / 3);
  const int bins = 17;
  for (int size = 1; size <= 4; ++size)
  {
    for (Split split : { Split::Compact, Split::RoundRobin, Split::LastEmpty })
    {
      SCOPED_TRACE("ranks " + std::to_string(size) + ", split " +
        std::to_string(static_cast<int>(split)) + (withTriangles ? ", triangles" : ", points"));
      std::vector<Piece> pieces;
      for (int r = 0; r < size; ++r)
      {
        pieces.push_back(MakePiece(reference, withTriangles, result, size, r, split));
      }
      const Union u = UnionOf(pieces, nRef);
      solt::ResamplingMetrics one(u.Reference.data(),
        static_cast<std::int32_t>(u.Reference.size() / 3), u.Triangles.data(),
        static_cast<std::int64_t>(u.Triangles.size() / 3), u.Result.data(),
        static_cast<std::int32_t>(u.Result.size() / 3), coverageSamples, 5);
      const double stages[4] = { 0, 0, 0, 0 };
      ASSERT_TRUE(one.Compute(solt::Execution(), stages));
      const ResamplingMetricsValues expected = one.Finish();
      const solt::DistanceHistogram histogram = one.GetNearestNeighborHistogram(bins);
      const solt::TriangleQuality quality = solt::MeasureTriangles(u.Reference.data(),
        u.Triangles.data(), static_cast<std::int64_t>(u.Triangles.size() / 3));
      std::mutex mutex;
      solt_test::RunRanks(size, [&](solt_test::ThreadCommunicator& comm) {
        const Piece& p = pieces[comm.GetRank()];
        solt::DistributedMetricsResult got;
        const bool ok =
          solt::ComputeDistributedMetrics(comm, View(p), coverageSamples, 5, bins, got);
        solt::TriangleQuality q;
        const bool measured = solt::MeasureTrianglesDistributed(comm, p.Surface.data(),
          p.Triangles.data(), static_cast<std::int64_t>(p.Triangles.size() / 3), q);
        std::lock_guard<std::mutex> lock(mutex);
        ASSERT_TRUE(ok && measured);
        EXPECT_EQ(got.ReferencePoints, nRef);
        EXPECT_EQ(got.ResultPoints, static_cast<std::int64_t>(result.size() / 3));
        ExpectSameValues(expected, got.Values);
        ExpectSame(histogram.Width, got.Histogram.Width, "histogram width");
        EXPECT_EQ(histogram.Counts, got.Histogram.Counts);
        EXPECT_EQ(quality.Triangles, q.Triangles);
        ExpectSame(quality.MinimumAngle, q.MinimumAngle, "MinimumAngle");
        ExpectSame(quality.MeanMinimumAngle, q.MeanMinimumAngle, "MeanMinimumAngle");
        ExpectSame(quality.Above20Percent, q.Above20Percent, "Above20Percent");
        ExpectSame(quality.MeanArea, q.MeanArea, "MeanArea");
        EXPECT_EQ(quality.AreaCounts, q.AreaCounts);
      });
    }
  }
}
} // namespace

TEST(DistributedMetrics, EqualOneProcessOnEverySplitWithTriangles)
{
  CheckSplits(true, 20000);
}

TEST(DistributedMetrics, EqualOneProcessOnEverySplitWithoutTriangles)
{
  CheckSplits(false, 20000);
}

// Sanity of the figures compared above: they are not trivially equal (zeros, NaN).
TEST(DistributedMetrics, FiguresAreMeaningful)
{
  const solt_test::Mesh reference = solt_test::GeodesicSphere(4);
  const std::vector<double> result = ResultCloud(reference, 700);
  solt::ResamplingMetrics one(reference.Points.data(),
    static_cast<std::int32_t>(reference.Points.size() / 3), reference.Triangles.data(),
    static_cast<std::int64_t>(reference.Triangles.size() / 3), result.data(),
    static_cast<std::int32_t>(result.size() / 3), 20000, 5);
  const double stages[4] = { 0, 0, 0, 0 };
  ASSERT_TRUE(one.Compute(solt::Execution(), stages));
  const ResamplingMetricsValues m = one.Finish();
  EXPECT_GT(m.ChamferDistance, 0.0);
  EXPECT_NEAR(m.HausdorffDistance, 2.0, 0.1); // the stray at distance ~2 from the sphere
  EXPECT_GT(m.MinNearestNeighbor, 0.0);
  EXPECT_GT(m.Coverage, 0.0);
  EXPECT_NEAR(m.SurfaceArea, 4.0 * M_PI, 0.1);
  EXPECT_GT(m.Uniformity, 0.0);
}

TEST(ExactSum, OrderAndSplitDoNotChangeTheBits)
{
  std::mt19937_64 random(3);
  std::lognormal_distribution<double> value(0.0, 8.0);
  std::vector<double> v;
  for (int i = 0; i < 20000; ++i)
  {
    v.push_back(i % 3 == 0 ? -value(random) : value(random));
  }
  v.push_back(5e-324);
  solt::ExactSum forward, backward, halves[2];
  forward.Add(1e300); // cancelled exactly, whatever comes between
  backward.Add(-1e300);
  long double reference = 0.0L;
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    forward.Add(v[i]);
    backward.Add(v[v.size() - 1 - i]);
    halves[i % 2].Add(v[i]);
  }
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end(),
    [](double a, double b) { return std::fabs(a) < std::fabs(b); });
  for (double x : sorted)
  {
    reference += x;
  }
  forward.Add(-1e300);
  backward.Add(1e300);
  halves[0].Merge(halves[1]);
  const double f = forward.Value();
  EXPECT_EQ(f, backward.Value());
  EXPECT_EQ(f, halves[0].Value());
  EXPECT_NEAR(f, static_cast<double>(reference), 1e-12 * std::fabs(f));
  solt::ExactSum small;
  small.Add(0.5);
  small.Add(0.25);
  small.Add(-1.0);
  EXPECT_EQ(small.Value(), -0.25);
  solt::ExactSum special;
  special.Add(1.0);
  special.Add(HUGE_VAL);
  EXPECT_EQ(special.Value(), HUGE_VAL);
}
