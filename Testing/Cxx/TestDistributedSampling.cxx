// SPDX-License-Identifier: BSD-3-Clause
// The distributed eliminations (Core/DistributedSampling.h) on in-process ranks: the same
// kept set for 1 to 4 ranks when the points keep their global ids, the exact count and
// the distance on any split, and the area split of a count.
#include "DistributedSampling.h"
#include "SampleElimination.h"
#include "ThreadCommunicator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <random>
#include <set>
#include <vector>

namespace
{
// m random points on the unit sphere (area 4 pi).
std::vector<double> SpherePoints(int m, unsigned seed)
{
  std::mt19937_64 random(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> xyz;
  for (int i = 0; i < m; ++i)
  {
    double v[3] = { g(random), g(random), g(random) };
    const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    xyz.insert(xyz.end(), { v[0] / l, v[1] / l, v[2] / l });
  }
  return xyz;
}

enum class Split
{
  Contiguous, // rank r holds a contiguous slice: the global ids of one rank
  Scattered   // point i on rank i % size
};

// The input indices kept over all ranks; count mode when target > 0, else distance d.
std::set<int> Kept(const std::vector<double>& xyz, int size, Split split, double d,
  std::int64_t target, double* achieved = nullptr)
{
  const int m = static_cast<int>(xyz.size() / 3);
  std::set<int> kept;
  std::mutex mutex;
  solt_test::RunRanks(size, [&](solt_test::ThreadCommunicator& comm) {
    const int r = comm.GetRank();
    std::vector<int> mine;
    for (int i = 0; i < m; ++i)
    {
      const bool here = split == Split::Contiguous
        ? static_cast<std::int64_t>(i) * size / m == r
        : i % size == r;
      if (here)
      {
        mine.push_back(i);
      }
    }
    std::vector<double> local;
    for (int i : mine)
    {
      local.insert(local.end(), &xyz[3 * i], &xyz[3 * i] + 3);
    }
    const double area = 4.0 * M_PI;
    const double radius =
      target > 0 ? solt::SampleElimination::ListRadiusForCount(area, target, double(m) / target) : d;
    solt::SampleHalo halo;
    ASSERT_TRUE(solt::BuildSampleHalo(comm, local.data(), mine.size(), radius, true, halo));
    std::vector<std::uint8_t> flags;
    std::int64_t count = 0;
    double reached = 0.0;
    if (target > 0)
    {
      ASSERT_TRUE(solt::DistributedCountElimination(comm, halo, target, area, flags, &reached));
    }
    else
    {
      ASSERT_TRUE(solt::DistributedDistanceElimination(comm, halo, d, nullptr, flags, &count));
    }
    std::lock_guard<std::mutex> lock(mutex);
    for (std::size_t k = 0; k < mine.size(); ++k)
    {
      if (flags[halo.OwnedIndex[k]])
      {
        kept.insert(mine[k]);
      }
    }
    if (achieved)
    {
      *achieved = reached;
    }
  });
  return kept;
}

double Distance(const std::vector<double>& xyz, int a, int b)
{
  const double* p = &xyz[3 * a];
  const double* q = &xyz[3 * b];
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
    (p[2] - q[2]) * (p[2] - q[2]));
}

double SmallestPair(const std::vector<double>& xyz, const std::set<int>& kept)
{
  const std::vector<int> k(kept.begin(), kept.end());
  double best = HUGE_VAL;
  for (std::size_t i = 0; i < k.size(); ++i)
  {
    for (std::size_t j = i + 1; j < k.size(); ++j)
    {
      best = std::min(best, Distance(xyz, k[i], k[j]));
    }
  }
  return best;
}
} // namespace

TEST(DistributedSampling, DistanceEliminationIsTheSameOnAnyNumberOfRanks)
{
  const std::vector<double> xyz = SpherePoints(4000, 5);
  const double d = 0.08;
  const std::set<int> one = Kept(xyz, 1, Split::Contiguous, d, 0);
  ASSERT_GT(one.size(), 500u);
  EXPECT_GE(SmallestPair(xyz, one), d);
  // Maximal: every other point has a kept point closer than d.
  for (int i = 0; i < 4000; ++i)
  {
    bool covered = one.count(i) > 0;
    for (auto it = one.begin(); !covered && it != one.end(); ++it)
    {
      covered = Distance(xyz, i, *it) < d;
    }
    ASSERT_TRUE(covered) << "point " << i << " could have been kept";
  }
  for (int size = 2; size <= 4; ++size)
  {
    EXPECT_EQ(Kept(xyz, size, Split::Contiguous, d, 0), one) << size << " ranks";
    const std::set<int> scattered = Kept(xyz, size, Split::Scattered, d, 0);
    EXPECT_GE(SmallestPair(xyz, scattered), d) << size << " ranks, scattered";
    EXPECT_NEAR(double(scattered.size()), double(one.size()), 0.03 * one.size());
  }
}

TEST(DistributedSampling, CountEliminationIsExactOnAnyNumberOfRanks)
{
  const std::vector<double> xyz = SpherePoints(6000, 9);
  const std::int64_t target = 1500;
  double reached = 0.0;
  const std::set<int> one = Kept(xyz, 1, Split::Contiguous, 0.0, target, &reached);
  ASSERT_EQ(static_cast<std::int64_t>(one.size()), target);
  EXPECT_GE(SmallestPair(xyz, one), reached);
  for (int size = 2; size <= 4; ++size)
  {
    EXPECT_EQ(Kept(xyz, size, Split::Contiguous, 0.0, target), one) << size << " ranks";
    double r = 0.0;
    const std::set<int> scattered = Kept(xyz, size, Split::Scattered, 0.0, target, &r);
    EXPECT_EQ(static_cast<std::int64_t>(scattered.size()), target) << size << " ranks, scattered";
    EXPECT_GE(SmallestPair(xyz, scattered), r);
    EXPECT_GT(r, 0.0);
  }
}

TEST(DistributedSampling, EmptyRanksTakePart)
{
  const std::vector<double> xyz = SpherePoints(3000, 2);
  std::set<int> all;
  // Everything on rank 0 of 3: the others have no points and no halo.
  solt_test::RunRanks(3, [&](solt_test::ThreadCommunicator& comm) {
    const std::int64_t n = comm.GetRank() == 0 ? 3000 : 0;
    solt::SampleHalo halo;
    ASSERT_TRUE(solt::BuildSampleHalo(comm, xyz.data(), n,
      solt::SampleElimination::ListRadiusForCount(4.0 * M_PI, 800, 3000.0 / 800), true, halo));
    std::vector<std::uint8_t> flags;
    double reached = 0.0;
    ASSERT_TRUE(solt::DistributedCountElimination(comm, halo, 800, 4.0 * M_PI, flags, &reached));
    std::int64_t count = std::count(flags.begin(), flags.end(), 1);
    ASSERT_TRUE(comm.AllReduce(&count, 1, solt::Reduction::Sum));
    EXPECT_EQ(count, 800);
  });
}

TEST(DistributedSampling, SplitByWeightGivesTheWholeCount)
{
  for (std::int64_t total : { 0, 1, 7, 1000, 20001 })
  {
    for (const std::vector<double>& w : std::vector<std::vector<double>>{
           { 1.0 }, { 1.0, 1.0, 1.0 }, { 0.0, 2.5, 0.0, 1e-9 }, { 3.0, 0.0 } })
    {
      const std::vector<std::int64_t> share = solt::SplitByWeight(total, w);
      std::int64_t sum = 0;
      for (std::size_t r = 0; r < w.size(); ++r)
      {
        sum += share[r];
        EXPECT_GE(share[r], 0);
        EXPECT_TRUE(w[r] > 0.0 || share[r] == 0) << "no share for a zero weight";
      }
      EXPECT_EQ(sum, total);
    }
  }
  EXPECT_EQ(solt::SplitByWeight(10, { 0.0, 0.0 }), (std::vector<std::int64_t>{ 0, 0 }));
}
