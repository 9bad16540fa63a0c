// SPDX-License-Identifier: BSD-3-Clause
// The distributed point cloud (Core/DistributedPoints.h) on 1-4 in-process ranks: the
// partition gives every point the rank it has in the one-process spatial order, whatever
// the input distribution; the halo holds the exact neighbourhoods of every ring.
#include "DistributedPoints.h"
#include "SpatialOrder.h"
#include "DistributedTestCloud.h"
#include "ThreadCommunicator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <iostream>
#include <mutex>
#include <random>
#include <set>
#include <vector>

namespace
{
enum class Split
{
  Blocks,     // contiguous blocks of the input
  RoundRobin, // point i on rank i % size: no piece is compact
  AllOnLast,  // one rank holds everything, the others are empty
};

std::vector<std::int64_t> InputIdsOf(Split split, std::int64_t n, int size, int rank)
{
  std::vector<std::int64_t> ids;
  for (std::int64_t i = 0; i < n; ++i)
  {
    const bool mine = split == Split::Blocks ? (i * size / n == rank)
      : split == Split::RoundRobin           ? (i % size == rank)
                                             : rank == size - 1;
    if (mine)
    {
      ids.push_back(i);
    }
  }
  return ids;
}

struct RankResult
{
  solt::DistributedCloud Cloud;
  std::vector<std::int64_t> InputIds; // the ids this rank was given
  solt::HaloCloud Halo;
};

// Partition (and halo) on `size` ranks; each rank's result.
std::vector<RankResult> RunDistributed(const std::vector<double>& xyz, int size, Split split,
  const solt::HaloOptions* halo = nullptr)
{
  const std::int64_t n = static_cast<std::int64_t>(xyz.size() / 3);
  std::vector<RankResult> results(size);
  solt_test::RunRanks(size, [&](solt_test::ThreadCommunicator& comm) {
    RankResult& result = results[comm.GetRank()];
    result.InputIds = InputIdsOf(split, n, size, comm.GetRank());
    std::vector<double> mine;
    for (std::int64_t i : result.InputIds)
    {
      mine.insert(mine.end(), xyz.begin() + 3 * i, xyz.begin() + 3 * i + 3);
    }
    // Each point's record: its index in the whole input.
    const auto* records = reinterpret_cast<const std::uint8_t*>(result.InputIds.data());
    ASSERT_TRUE(solt::PartitionInSpatialOrder(comm, mine.data(),
      static_cast<std::int64_t>(result.InputIds.size()), result.Cloud, solt::Execution(), records,
      sizeof(std::int64_t)));
    if (halo)
    {
      ASSERT_TRUE(solt::GatherHalo(comm, result.Cloud, *halo, result.Halo));
    }
  });
  return results;
}

} // namespace

//------------------------------------------------------------------------------
// The owned ranges, concatenated over the ranks, are the one-process spatial order (same
// coordinates rank by rank: exact duplicates are interchangeable), for every split.
TEST(DistributedPoints, PartitionIsTheOneProcessOrderForAnySplit)
{
  const std::vector<double> xyz = solt_test::DistributedTestCloud(3000, 7);
  const std::int64_t n = static_cast<std::int64_t>(xyz.size() / 3);
  solt::LargeVector<std::int64_t> order;
  solt::SpatialOrder(xyz.data(), n, order);
  for (int size = 1; size <= 4; ++size)
  {
    for (Split split : { Split::Blocks, Split::RoundRobin, Split::AllOnLast })
    {
      const std::vector<RankResult> results = RunDistributed(xyz, size, split);
      std::int64_t next = 0;
      for (int r = 0; r < size; ++r)
      {
        const solt::DistributedCloud& cloud = results[r].Cloud;
        EXPECT_EQ(cloud.GlobalCount, n);
        EXPECT_EQ(cloud.FirstRank, next) << "ranges follow each other";
        const std::int64_t m = cloud.GetNumberOfPoints();
        EXPECT_GT(m, n / size / 2) << size << " ranks, rank " << r << ": balanced ranges";
        EXPECT_LT(m, 2 * n / size) << size << " ranks, rank " << r;
        for (std::int64_t i = 0; i < m; ++i, ++next)
        {
          const std::int64_t source =
            results[cloud.SourceRank[i]].InputIds[cloud.SourceIndex[i]];
          for (int c = 0; c < 3; ++c)
          {
            ASSERT_EQ(xyz[3 * source + c], xyz[3 * order[next] + c])
              << size << " ranks, global rank " << next;
            ASSERT_EQ(cloud.XYZ[3 * i + c], xyz[3 * source + c]);
          }
          std::int64_t record;
          std::memcpy(&record, &cloud.Records[sizeof record * i], sizeof record);
          ASSERT_EQ(record, source) << "the record travels with its point";
        }
      }
      EXPECT_EQ(next, n) << "every point owned once";
    }
  }
}

//------------------------------------------------------------------------------
// After ring 1 a rank knows the exact k nearest of its owned points; after ring 2 those
// of their neighbours too (brute force over the whole cloud, ties by global rank).
TEST(DistributedPoints, HaloHoldsTheNeighbourhoodsOfEveryRing)
{
  const std::vector<double> xyz = solt_test::DistributedTestCloud(1500, 11);
  const std::int64_t n = static_cast<std::int64_t>(xyz.size() / 3);
  solt::LargeVector<std::int64_t> order;
  solt::SpatialOrder(xyz.data(), n, order);
  std::vector<double> sorted(xyz.size());
  for (std::int64_t r = 0; r < n; ++r)
  {
    std::copy_n(xyz.begin() + 3 * order[r], 3, sorted.begin() + 3 * r);
  }
  solt::HaloOptions options;
  options.Neighbors = 10;
  options.Rings = 2;
  options.ReverseNeighbors = true;
  std::vector<std::vector<std::int64_t>> knn(n);
  for (std::int64_t p = 0; p < n; ++p)
  {
    knn[p] = solt_test::BruteKNearest(sorted, p, options.Neighbors);
  }
  for (int size : { 2, 3, 4 })
  {
    const std::vector<RankResult> results = RunDistributed(xyz, size, Split::RoundRobin, &options);
    std::int64_t ghosts = 0, necessary = 0;
    for (int r = 0; r < size; ++r)
    {
      const solt::HaloCloud& halo = results[r].Halo;
      const std::set<std::int64_t> known(halo.GlobalRank.begin(), halo.GlobalRank.end());
      ASSERT_EQ(known.size(), halo.GlobalRank.size()) << "no point twice";
      ASSERT_TRUE(std::is_sorted(halo.GlobalRank.begin(), halo.GlobalRank.end()));
      std::set<std::int64_t> ring1;
      for (std::int64_t i = 0; i < halo.GetNumberOfPoints(); ++i)
      {
        const std::int64_t g = halo.GlobalRank[i];
        for (int c = 0; c < 3; ++c)
        {
          ASSERT_EQ(halo.XYZ[3 * i + c], sorted[3 * g + c]) << "ghost coordinates";
        }
        EXPECT_EQ(halo.Ring[i] == 0, halo.Owner[i] == r);
        std::int64_t record;
        std::memcpy(&record, &halo.Records[sizeof record * i], sizeof record);
        for (int c = 0; c < 3; ++c)
        {
          ASSERT_EQ(xyz[3 * record + c], sorted[3 * g + c]) << "a ghost's record";
        }
        if (halo.Ring[i] == 0)
        {
          for (std::int64_t q : knn[g])
          {
            ASSERT_TRUE(known.count(q)) << size << " ranks: neighbour " << q << " of " << g;
            ring1.insert(q);
          }
        }
      }
      std::set<std::int64_t> needed = ring1;
      for (std::int64_t p : ring1)
      {
        for (std::int64_t q : knn[p])
        {
          ASSERT_TRUE(known.count(q)) << size << " ranks: 2-ring " << q << " of " << p;
          needed.insert(q);
        }
      }
      for (std::int64_t i = 0; i < halo.GetNumberOfPoints(); ++i)
      {
        needed.insert(halo.Ring[i] == 0 ? halo.GlobalRank[i] : -1);
      }
      // The reverse neighbours: every point with an owned point among its k nearest.
      std::set<std::int64_t> owned;
      for (std::int64_t i = 0; i < halo.GetNumberOfPoints(); ++i)
      {
        if (halo.Ring[i] == 0)
        {
          owned.insert(halo.GlobalRank[i]);
        }
      }
      for (std::int64_t q = 0; q < n; ++q)
      {
        for (std::int64_t p : knn[q])
        {
          if (owned.count(p))
          {
            ASSERT_TRUE(known.count(q)) << size << " ranks: reverse neighbour " << q << " of " << p;
            needed.insert(q);
          }
        }
      }
      ghosts += halo.GetNumberOfPoints() - halo.NumberOfOwned;
      necessary += static_cast<std::int64_t>(needed.size()) - 1 - halo.NumberOfOwned;
    }
    std::cout << size << " ranks: " << ghosts << " ghosts, " << necessary << " necessary\n";
    EXPECT_LT(ghosts, 2 * necessary) << size << " ranks: the halos hold little beyond the rings";
  }
}

//------------------------------------------------------------------------------
TEST(DistributedPoints, EmptyAndTinyClouds)
{
  for (int n : { 0, 1, 3, 5 })
  {
    std::vector<double> xyz;
    for (int i = 0; i < n; ++i)
    {
      xyz.insert(xyz.end(), { 1.0 * i, 0.5 * i * i, 0.0 });
    }
    solt::HaloOptions options;
    for (int size : { 1, 4 })
    {
      const std::vector<RankResult> results = RunDistributed(xyz, size, Split::Blocks, &options);
      std::int64_t owned = 0;
      for (const RankResult& result : results)
      {
        EXPECT_EQ(result.Cloud.GlobalCount, n);
        owned += result.Halo.NumberOfOwned;
        if (result.Halo.NumberOfOwned > 0)
        {
          EXPECT_EQ(result.Halo.GetNumberOfPoints(), n) << "fewer than k: everything is known";
        }
      }
      EXPECT_EQ(owned, n);
    }
  }
}

//------------------------------------------------------------------------------
// A stop asked on one rank stops all of them (no rank waits forever for the others).
TEST(DistributedPoints, AbortOnOneRankStopsAll)
{
  const std::vector<double> xyz = solt_test::DistributedTestCloud(500, 3);
  std::mutex mutex;
  std::vector<bool> returned;
  solt_test::RunRanks(3, [&](solt_test::ThreadCommunicator& comm) {
    solt::Execution execution;
    const bool stop = comm.GetRank() == 1;
    execution.AbortRequested = [stop] { return stop; };
    solt::DistributedCloud cloud;
    const bool ok = solt::PartitionInSpatialOrder(
      comm, xyz.data(), comm.GetRank() == 0 ? static_cast<std::int64_t>(xyz.size() / 3) : 0, cloud,
      execution);
    std::lock_guard<std::mutex> lock(mutex);
    returned.push_back(ok);
  });
  ASSERT_EQ(returned.size(), 3u);
  for (bool ok : returned)
  {
    EXPECT_FALSE(ok);
  }
}

//------------------------------------------------------------------------------
// The exact median and order statistics of values spread over the ranks (negative,
// zero, -0, duplicates, huge), against nth_element on all of them.
TEST(DistributedPoints, GlobalOrderStatisticsAreExact)
{
  std::mt19937_64 random(5);
  std::vector<double> all;
  for (int i = 0; i < 999; ++i)
  {
    const double v = std::ldexp(std::uniform_real_distribution<double>(-1.0, 1.0)(random),
      static_cast<int>(random() % 200) - 100);
    all.push_back(i % 7 == 0 ? 0.25 : v);
  }
  all.push_back(-0.0);
  all.push_back(1e300);
  for (int size : { 1, 2, 3, 4 })
  {
    for (std::int64_t k : { std::int64_t(0), std::int64_t(1), std::int64_t(500), std::int64_t(1000),
           std::int64_t(1001) })
    {
      std::vector<double> results(size);
      solt_test::RunRanks(size, [&](solt_test::ThreadCommunicator& comm) {
        std::vector<double> mine;
        for (std::size_t i = comm.GetRank(); i < all.size(); i += size)
        {
          mine.push_back(all[i]);
        }
        ASSERT_TRUE(solt::GlobalOrderStatistic(comm, mine, k, &results[comm.GetRank()]));
      });
      std::vector<double> sorted = all;
      std::sort(sorted.begin(), sorted.end());
      for (double r : results)
      {
        if (k < static_cast<std::int64_t>(sorted.size()))
        {
          EXPECT_EQ(r, sorted[k]) << size << " ranks, k " << k;
        }
        else
        {
          EXPECT_TRUE(std::isnan(r)) << "k beyond the values";
        }
      }
    }
  }
}
