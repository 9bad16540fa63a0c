// SPDX-License-Identifier: BSD-3-Clause
// solt::PointGrid against brute force: exact k-nearest and radius queries, ties by id.
#include "AnalyticShapes.h"
#include "BruteForce.h"
#include "PointGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace
{
void ExpectExact(const std::vector<double>& pts, int k, double radius)
{
  const int n = static_cast<int>(pts.size() / 3);
  solt::PointGrid grid(pts.data(), n);
  std::vector<solt::PointGrid::Index> ids(200);
  std::vector<std::pair<double, solt::PointGrid::Index>> scratch;
  for (int i = 0; i < n; i += 7)
  {
    const auto ref = solt_test::BruteForceNeighbors(pts, i);
    const int got = grid.FindKNearest(i, k, ids.data());
    ASSERT_EQ(got, std::min<int>(k, n - 1));
    for (int j = 0; j < got; ++j)
    {
      ASSERT_EQ(ids[j], ref[j].second) << "point " << i << " rank " << j;
    }
    bool truncated = false;
    const int inside = grid.FindWithinRadius(i, radius, 200, ids.data(), &truncated, scratch);
    const auto expected = std::count_if(
      ref.begin(), ref.end(), [radius](const auto& e) { return e.first <= radius * radius; });
    ASSERT_EQ(inside, std::min<long>(expected, 200));
    EXPECT_EQ(truncated, expected > 200);
    for (int j = 0; j < inside; ++j)
    {
      ASSERT_EQ(ids[j], ref[j].second);
    }
  }
}
}

TEST(PointGrid, ExactOnASphere)
{
  ExpectExact(solt_test::FibonacciSphere(3000), 16, 0.1);
}

TEST(PointGrid, ExactWithTiesOnAFlatGrid)
{
  ExpectExact(solt_test::PlaneGrid(40, 1.0), 24, 2.5); // many equal distances
}

TEST(PointGrid, ExactOnClusteredRandomPoints)
{
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> pts;
  for (int i = 0; i < 2000; ++i)
  {
    const double s = (i % 10 == 0) ? 50.0 : 0.01; // a tight cluster and far outliers
    pts.insert(pts.end(), { s * g(rng), s * g(rng), s * g(rng) });
  }
  ExpectExact(pts, 12, 0.02);
}

TEST(PointGrid, FewerPointsThanAsked)
{
  std::vector<double> pts = { 0, 0, 0, 1, 0, 0, 0, 2, 0 };
  solt::PointGrid grid(pts.data(), 3);
  solt::PointGrid::Index ids[8];
  EXPECT_EQ(grid.FindKNearest(0, 8, ids), 2);
  EXPECT_EQ(ids[0], 1);
  EXPECT_EQ(ids[1], 2);
}

// Values over 76 orders of magnitude (a file read with the wrong record length), and
// duplicates: the grid's cells are hopeless, its k-d tree answers exactly the same.
TEST(PointGrid, ExactOnGarbageSpreadOverManyOrdersOfMagnitude)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> exponent(-38.0, 38.0), sign(-1.0, 1.0);
  std::vector<double> pts;
  for (int i = 0; i < 3000; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      pts.push_back((sign(rng) < 0 ? -1.0 : 1.0) * std::pow(10.0, exponent(rng)));
    }
  }
  for (int i = 0; i < 300; ++i) // 300 copies of ten points: coincident leaves
  {
    pts.insert(pts.end(), pts.begin() + 3 * (i % 10), pts.begin() + 3 * (i % 10) + 3);
  }
  solt::PointGrid grid(pts.data(), static_cast<int>(pts.size() / 3));
  EXPECT_TRUE(grid.UsesTree());
  ExpectExact(pts, 16, 1e30);
  ExpectExact(pts, 40, 0.0);
}

TEST(PointGrid, SurfacesKeepTheGrid)
{
  const auto sphere = solt_test::FibonacciSphere(20000);
  EXPECT_FALSE(solt::PointGrid(sphere.data(), 20000).UsesTree());
}
