// SPDX-License-Identifier: BSD-3-Clause
// Tests of the VTK-free neighbour selection (Filters/Core/NeighborSelection): sheet
// separation and sector completion on hand-made neighbourhoods.
#include "NeighborSelection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace
{
// p at the origin (id 0), then a 3 x 3 ring of neighbours of pitch 1 at height z (the
// centre one left out when z == 0).
void AddLayer(double z, std::vector<double>& xyz, std::vector<solt::Index>& ids)
{
  for (int i = -1; i <= 1; ++i)
  {
    for (int j = -1; j <= 1; ++j)
    {
      if (z == 0.0 && i == 0 && j == 0)
      {
        continue;
      }
      ids.push_back(static_cast<solt::Index>(xyz.size() / 3));
      xyz.push_back(i + 0.1 * j);
      xyz.push_back(j - 0.1 * i);
      xyz.push_back(z);
    }
  }
}
}

TEST(NeighborSelection, SeparatesTheOtherSideOfAThinSheet)
{
  std::vector<double> xyz = { 0.0, 0.0, 0.0 };
  std::vector<solt::Index> ids;
  AddLayer(0.0, xyz, ids);
  AddLayer(1.2, xyz, ids);
  const int count = static_cast<int>(ids.size());
  double n[3] = { 0.3, 0.0, 0.95 }; // a tilted first plane, as a fit to both sides gives
  const double l = std::sqrt(n[0] * n[0] + n[2] * n[2]);
  n[0] /= l;
  n[2] /= l;
  double cut = 0.0;
  const std::uint64_t all = (std::uint64_t(1) << count) - 1;
  const std::uint64_t other =
    solt::SeparateSheets(xyz.data(), xyz.data(), n, ids.data(), count, 0.2, all, &cut);
  EXPECT_EQ(other, all & ~((std::uint64_t(1) << 8) - 1)) << "the 9 points at z = 1.2";
  EXPECT_NEAR(std::fabs(n[2]), 1.0, 1e-9) << "plane refitted to p's side";
  EXPECT_TRUE(solt::IsAcrossSheet(1.2 * (n[2] > 0 ? 1 : -1), cut));
  EXPECT_FALSE(solt::IsAcrossSheet(0.0, cut));
}

TEST(NeighborSelection, LeavesASingleCurvedSheetAndACreaseAlone)
{
  // A paraboloid z = 0.1 r^2: offsets spread without one outstanding gap.
  std::vector<double> xyz = { 0.0, 0.0, 0.0 };
  std::vector<solt::Index> ids;
  for (int i = -2; i <= 2; ++i)
  {
    for (int j = -2; j <= 2; ++j)
    {
      if (i != 0 || j != 0)
      {
        ids.push_back(static_cast<solt::Index>(xyz.size() / 3));
        xyz.insert(xyz.end(), { double(i), double(j), 0.1 * (i * i + j * j) });
      }
    }
  }
  double n[3] = { 0.0, 0.0, 1.0 }, cut = 0.0;
  const std::uint64_t all = (std::uint64_t(1) << ids.size()) - 1;
  EXPECT_EQ(
    solt::SeparateSheets(xyz.data(), xyz.data(), n, ids.data(), int(ids.size()), 0.2, all, &cut),
    0u);
  // A 90-degree crease seen as one row of the other face (x = 1, z = 1): left alone.
  std::vector<double> crease = { 0.0, 0.0, 0.0 };
  std::vector<solt::Index> cids;
  for (int i = -1; i <= 1; ++i)
  {
    for (int j = -2; j <= 2; ++j)
    {
      if (i != 0 || j != 0)
      {
        cids.push_back(static_cast<solt::Index>(crease.size() / 3));
        crease.insert(crease.end(), { double(i), double(j), 0.0 });
      }
    }
  }
  for (int j = -2; j <= 2; ++j)
  {
    cids.push_back(static_cast<solt::Index>(crease.size() / 3));
    crease.insert(crease.end(), { 1.0, double(j), 1.0 });
  }
  double m[3] = { 0.0, 0.0, 1.0 };
  const std::uint64_t callAll = (std::uint64_t(1) << cids.size()) - 1;
  EXPECT_EQ(solt::SeparateSheets(
              crease.data(), crease.data(), m, cids.data(), int(cids.size()), 0.2, callAll, &cut),
            0u);
  EXPECT_EQ(m[2], 1.0) << "the normal is unchanged";
}

TEST(NeighborSelection, CompleteSectorsAddsTheNearestPointOfEachEmptySector)
{
  // p at the origin; 6 near points on the +x side, then farther candidates all around.
  std::vector<double> xyz = { 0.0, 0.0, 0.0 };
  std::vector<solt::Index> ids;
  for (int k = 0; k < 6; ++k)
  {
    const double a = -1.2 + 0.48 * k; // angles in [-1.2, 1.2] rad
    ids.push_back(static_cast<solt::Index>(xyz.size() / 3));
    xyz.insert(xyz.end(), { std::cos(a), std::sin(a), 0.0 });
  }
  for (int k = 0; k < 16; ++k)
  {
    const double a = 2.0 * 3.14159265358979323846 * (k + 0.5) / 16.0;
    const double r = 2.0 + 0.01 * k; // sorted by distance
    ids.push_back(static_cast<solt::Index>(xyz.size() / 3));
    xyz.insert(xyz.end(), { r * std::cos(a), r * std::sin(a), 0.0 });
  }
  const double n[3] = { 0.0, 0.0, 1.0 };
  const int count = static_cast<int>(ids.size());
  const std::uint64_t all = (std::uint64_t(1) << count) - 1;
  const std::uint64_t pick =
    solt::CompleteSectors(xyz.data(), xyz.data(), n, ids.data(), count, 6, all, 3.0);
  EXPECT_EQ(pick & 63u, 63u) << "the first ones are all kept";
  int added = 0;
  for (int i = 6; i < count; ++i)
  {
    added += (pick >> i) & 1;
  }
  EXPECT_GE(added, 4) << "the empty sectors on the -x side get a point each";
  EXPECT_LE(added, solt::NumberOfSectors);
  EXPECT_EQ(solt::CompleteSectors(xyz.data(), xyz.data(), n, ids.data(), count, 6, all, 1.5), 63u)
    << "nothing within reach";
}

// Rows cut to given sizes keep their first ids in order, with offsets that follow; a
// size beyond a row's length keeps the whole row, and 0 empties it.
TEST(Neighborhoods, CompactRowsKeepsTheFirstIdsOfEachRow)
{
  solt::Neighborhoods nb;
  nb.AllocateFixedRows(4, 5);
  for (std::size_t i = 0; i < nb.Ids.size(); ++i)
  {
    nb.Ids[i] = static_cast<solt::Index>(100 + i);
  }
  const std::uint8_t sizes[4] = { 2, 0, 9, 3 };
  nb.CompactRows(sizes);
  const std::vector<std::int64_t> offsets(nb.Offsets.begin(), nb.Offsets.end());
  EXPECT_EQ(offsets, (std::vector<std::int64_t>{ 0, 2, 2, 7, 10 }));
  const std::vector<solt::Index> ids(nb.Ids.begin(), nb.Ids.end());
  EXPECT_EQ(ids, (std::vector<solt::Index>{ 100, 101, 110, 111, 112, 113, 114, 115, 116,
                   117 }));
  nb.Release();
  EXPECT_TRUE(nb.Ids.empty() && nb.Offsets.empty());
}
