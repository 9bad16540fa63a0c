// SPDX-License-Identifier: BSD-3-Clause
// The tiles of a cloud in one process (Core/TileHalo.h, Core/TilePlan.h): every tile's
// halo holds the exact neighbourhoods of its rings and its reverse neighbours, as a
// rank's halo does; the plan fits the bound or says why not.
#include "DistributedTestCloud.h"
#include "SpatialOrder.h"
#include "TileHalo.h"
#include "TilePlan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

//------------------------------------------------------------------------------
TEST(TileHalo, HaloHoldsTheNeighbourhoodsOfEveryRing)
{
  const std::vector<double> xyz = solt_test::DistributedTestCloud(1500, 11);
  const auto n = static_cast<std::int64_t>(xyz.size() / 3);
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
  const solt::TileHalo halos(sorted.data(), n, options);
  for (int tiles : { 2, 3, 5 })
  {
    const std::vector<std::int64_t> starts = solt::TileStarts(n, tiles);
    ASSERT_EQ(starts.front(), 0);
    ASSERT_EQ(starts.back(), n);
    for (int t = 0; t < tiles; ++t)
    {
      solt::HaloCloud halo;
      halos.Gather(starts, t, halo);
      ASSERT_EQ(halo.NumberOfOwned, starts[t + 1] - starts[t]);
      ASSERT_TRUE(std::is_sorted(halo.GlobalRank.begin(), halo.GlobalRank.end()));
      const std::set<std::int64_t> known(halo.GlobalRank.begin(), halo.GlobalRank.end());
      ASSERT_EQ(known.size(), halo.GlobalRank.size()) << "no point twice";
      std::set<std::int64_t> ring1;
      for (std::int64_t i = 0; i < halo.GetNumberOfPoints(); ++i)
      {
        const std::int64_t g = halo.GlobalRank[i];
        for (int c = 0; c < 3; ++c)
        {
          ASSERT_EQ(halo.XYZ[3 * i + c], sorted[3 * g + c]);
        }
        const bool owned = g >= starts[t] && g < starts[t + 1];
        EXPECT_EQ(halo.Ring[i] == 0, owned);
        EXPECT_EQ(halo.Owner[i] == t, owned);
        EXPECT_TRUE(g >= starts[halo.Owner[i]] && g < starts[halo.Owner[i] + 1]);
        if (owned)
        {
          for (std::int64_t q : knn[g])
          {
            ASSERT_TRUE(known.count(q)) << tiles << " tiles: neighbour " << q << " of " << g;
            ring1.insert(q);
          }
        }
      }
      for (std::int64_t p : ring1)
      {
        for (std::int64_t q : knn[p])
        {
          ASSERT_TRUE(known.count(q)) << tiles << " tiles: 2-ring " << q << " of " << p;
        }
      }
      for (std::int64_t q = 0; q < n; ++q)
      {
        for (std::int64_t p : knn[q])
        {
          if (p >= starts[t] && p < starts[t + 1])
          {
            ASSERT_TRUE(known.count(q)) << tiles << " tiles: reverse neighbour " << q;
          }
        }
      }
      EXPECT_LT(halo.GetNumberOfPoints(), n) << "a tile's part is not the whole cloud";
    }
  }
}

//------------------------------------------------------------------------------
TEST(TilePlan, FitsTheBoundOrSaysWhy)
{
  solt::TilePlan plan;
  std::string why;
  const std::int64_t n = 1000000;
  ASSERT_TRUE(solt::PlanTiles(n, 1e12, plan, &why));
  EXPECT_EQ(plan.NumberOfTiles, 1) << "the whole cloud fits";
  const double whole = solt::TilePlan::WholeCloudBytesPerPoint * n;
  for (double extra : { 1e6, 1e7 }) // below the in-memory 217 bytes per point
  {
    ASSERT_TRUE(solt::PlanTiles(n, whole + extra, plan, &why)) << why;
    EXPECT_GT(plan.NumberOfTiles, 1);
    EXPECT_LE(plan.PeakBytes, whole + extra) << plan.NumberOfTiles << " tiles";
  }
  EXPECT_FALSE(solt::PlanTiles(n, whole * 0.9, plan, &why));
  EXPECT_NE(why.find("whole-cloud"), std::string::npos) << why;
  EXPECT_FALSE(solt::PlanTiles(n, whole + 1000.0, plan, &why)) << "tiles below 64 points";
  EXPECT_NE(why.find("smallest tile"), std::string::npos) << why;
}
