// SPDX-License-Identifier: BSD-3-Clause
// solt::SpatialOrder: a permutation, the same sequence of coordinates for any input
// order, ties by coordinates, exact duplicates in input order, spatially coherent,
// degenerate boxes.
#include "AnalyticShapes.h"
#include "Morton.h"
#include "SpatialOrder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

namespace
{
using Order = solt::LargeVector<std::int64_t>;

Order OrderOf(const std::vector<double>& xyz)
{
  Order order;
  solt::SpatialOrder(xyz.data(), static_cast<std::int64_t>(xyz.size() / 3), order);
  return order;
}

std::vector<std::array<double, 3>> InOrder(const std::vector<double>& xyz, const Order& order)
{
  std::vector<std::array<double, 3>> out;
  for (const std::int64_t i : order)
  {
    out.push_back({ xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2] });
  }
  return out;
}

bool IsPermutation(const Order& order, std::size_t n)
{
  std::vector<std::int64_t> sorted(order.begin(), order.end());
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::int64_t> iota(n);
  std::iota(iota.begin(), iota.end(), std::int64_t(0));
  return sorted == iota;
}

std::vector<double> Shuffled(const std::vector<double>& xyz, unsigned seed)
{
  std::vector<std::size_t> perm(xyz.size() / 3);
  std::iota(perm.begin(), perm.end(), std::size_t(0));
  std::shuffle(perm.begin(), perm.end(), std::mt19937(seed));
  std::vector<double> out;
  for (const std::size_t i : perm)
  {
    out.insert(out.end(), { xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2] });
  }
  return out;
}
} // namespace

TEST(SpatialOrder, SameCoordinateSequenceForAnyInputOrder)
{
  std::vector<double> xyz = solt_test::RandomOnCube(5000, 3);
  // Exact duplicates and points closer than a Morton cell (ties by coordinates).
  for (std::size_t i = 0; i < 300; i += 3)
  {
    xyz.insert(xyz.end(), { xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2] });
    xyz.insert(xyz.end(), { xyz[3 * i + 3] + 1e-12, xyz[3 * i + 4], xyz[3 * i + 5] - 1e-12 });
  }
  const Order order = OrderOf(xyz);
  ASSERT_TRUE(IsPermutation(order, xyz.size() / 3));
  const auto reference = InOrder(xyz, order);
  for (unsigned seed : { 1u, 2u, 3u })
  {
    const std::vector<double> shuffled = Shuffled(xyz, seed);
    EXPECT_TRUE(InOrder(shuffled, OrderOf(shuffled)) == reference) << "seed " << seed;
  }
}

TEST(SpatialOrder, IsMortonOrderWithTiesByCoordinatesAndDuplicatesInInputOrder)
{
  const std::vector<double> xyz = { 0.5, 0.5, 0.5, 0, 0, 0, 1, 1, 1, 0.5, 0.5, 0.5, 0, 0, 1e-300,
    0.5, 0.5, 0.5 };
  const Order order = OrderOf(xyz);
  // (0,0,0) and (0,0,1e-300) share cell 0: by coordinates; the three copies of the centre keep
  // their input order (0, 3, 5); the far corner is last.
  const std::vector<std::int64_t> expected = { 1, 4, 0, 3, 5, 2 };
  EXPECT_TRUE(std::equal(order.begin(), order.end(), expected.begin(), expected.end()));
}

TEST(SpatialOrder, FollowsTheMortonCurve)
{
  const std::vector<double> xyz = Shuffled(solt_test::FibonacciSphere(20000), 9);
  const Order order = OrderOf(xyz);
  // The grid over the points' bounding box, cubic cells of extent / 2^21.
  double lo[3], hi[3];
  for (int c = 0; c < 3; ++c)
  {
    lo[c] = hi[c] = xyz[c];
    for (std::size_t i = 0; i < xyz.size(); i += 3)
    {
      lo[c] = std::min(lo[c], xyz[i + c]);
      hi[c] = std::max(hi[c], xyz[i + c]);
    }
  }
  const double extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
  const double inv = static_cast<double>(solt::MortonMaxCell + 1) / extent;
  std::uint64_t previous = 0;
  for (std::size_t r = 0; r < order.size(); ++r)
  {
    const std::uint64_t code = solt::MortonCode(xyz.data() + 3 * order[r], lo, inv);
    ASSERT_LE(previous, code) << "rank " << r;
    previous = code;
  }
  // Locality: consecutive points are close (a random order averages ~1.3 apart).
  double sum = 0.0;
  for (std::size_t r = 1; r < order.size(); ++r)
  {
    const double* a = xyz.data() + 3 * order[r - 1];
    const double* b = xyz.data() + 3 * order[r];
    sum += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
      (a[2] - b[2]) * (a[2] - b[2]));
  }
  EXPECT_LT(sum / (order.size() - 1), 0.05);
}

TEST(SpatialOrder, DegenerateBoxes)
{
  EXPECT_TRUE(OrderOf({}).empty());
  EXPECT_EQ(OrderOf({ 1, 2, 3 }).size(), 1u);
  // All coincident: the input order.
  const Order same = OrderOf({ 2, 2, 2, 2, 2, 2, 2, 2, 2 });
  EXPECT_TRUE(
    (std::vector<std::int64_t>(same.begin(), same.end()) == std::vector<std::int64_t>{ 0, 1, 2 }));
  // An infinite box (no grid): by coordinates alone.
  const double inf = std::numeric_limits<double>::infinity();
  const Order wide = OrderOf({ 1, 0, 0, -inf, 0, 0, 0, 5, 0, 1e308, 0, 0, -1e308, 0, 0 });
  EXPECT_TRUE((std::vector<std::int64_t>(wide.begin(), wide.end()) ==
    std::vector<std::int64_t>{ 1, 4, 2, 0, 3 }));
}
