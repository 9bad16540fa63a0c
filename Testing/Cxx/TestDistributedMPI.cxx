// SPDX-License-Identifier: BSD-3-Clause
// The distributed point cloud over real MPI ranks (run by ctest under mpirun -np 1..4):
// SOLTControllerCommunicator's collectives and its all-to-all schedule, then the
// partition and the halo, checked on every rank against what one process computes on
// the whole cloud. Exit status 0 on every rank when all checks pass on all ranks.
#include "DistributedPoints.h"
#include "DistributedTestCloud.h"
#include "SOLTControllerCommunicator.h"
#include "SpatialOrder.h"

#include "vtkMPIController.h"
#include "vtkNew.h"

#include <algorithm>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

namespace
{
int Failures = 0;

void Check(bool ok, const std::string& what, int rank)
{
  if (!ok)
  {
    ++Failures;
    if (Failures <= 10)
    {
      std::fprintf(stderr, "rank %d: FAILED: %s\n", rank, what.c_str());
    }
  }
}

// Every rank sends rank-and-destination-specific bytes of varied sizes to every rank.
void CheckCollectives(SOLTControllerCommunicator& comm)
{
  const int size = comm.GetSize(), me = comm.GetRank();
  std::vector<solt::Bytes> send(size), received;
  for (int r = 0; r < size; ++r)
  {
    for (int i = 0; i < 1000 * ((me + 2 * r) % 3); ++i)
    {
      send[r].push_back(static_cast<std::uint8_t>(7 * me + 13 * r + i));
    }
  }
  Check(comm.Exchange(send, received), "exchange", me);
  for (int r = 0; r < size; ++r)
  {
    bool same = received[r].size() == static_cast<std::size_t>(1000 * ((r + 2 * me) % 3));
    for (std::size_t i = 0; same && i < received[r].size(); ++i)
    {
      same = received[r][i] == static_cast<std::uint8_t>(7 * r + 13 * me + static_cast<int>(i));
    }
    Check(same, "bytes from rank " + std::to_string(r), me);
  }
  std::int64_t sum[2] = { me + 1, -me };
  double low[1] = { 10.0 - me };
  Check(comm.AllReduce(sum, 2, solt::Reduction::Sum) && sum[0] == size * (size + 1) / 2 &&
      sum[1] == -size * (size - 1) / 2,
    "integer sum", me);
  Check(comm.AllReduce(low, 1, solt::Reduction::Min) && low[0] == 11.0 - size, "minimum", me);
  solt::Bytes mine(static_cast<std::size_t>(me), static_cast<std::uint8_t>(me));
  std::vector<solt::Bytes> all;
  Check(comm.AllGather(mine, all), "gather", me);
  for (int r = 0; r < size; ++r)
  {
    Check(all[r] == solt::Bytes(static_cast<std::size_t>(r), static_cast<std::uint8_t>(r)),
      "gathered bytes of rank " + std::to_string(r), me);
  }
}

// The partition and a 2-ring halo of a scattered split, against the one-process order.
void CheckCloud(SOLTControllerCommunicator& comm)
{
  const int size = comm.GetSize(), me = comm.GetRank();
  const std::vector<double> xyz = solt_test::DistributedTestCloud(2000, 5);
  const std::int64_t n = static_cast<std::int64_t>(xyz.size() / 3);
  std::vector<double> mine;
  for (std::int64_t i = me; i < n; i += size)
  {
    mine.insert(mine.end(), xyz.begin() + 3 * i, xyz.begin() + 3 * i + 3);
  }
  solt::DistributedCloud cloud;
  Check(solt::PartitionInSpatialOrder(comm, mine.data(), static_cast<std::int64_t>(mine.size() / 3),
          cloud),
    "partition", me);
  solt::LargeVector<std::int64_t> order;
  solt::SpatialOrder(xyz.data(), n, order);
  std::vector<double> sorted(xyz.size());
  for (std::int64_t r = 0; r < n; ++r)
  {
    std::copy_n(xyz.begin() + 3 * order[r], 3, sorted.begin() + 3 * r);
  }
  Check(cloud.GlobalCount == n, "global count", me);
  for (std::int64_t i = 0; i < cloud.GetNumberOfPoints(); ++i)
  {
    const std::int64_t g = cloud.FirstRank + i;
    Check(g < n && std::equal(&cloud.XYZ[3 * i], &cloud.XYZ[3 * i] + 3, &sorted[3 * g]),
      "owned point at global rank " + std::to_string(g), me);
  }
  std::int64_t owned = cloud.GetNumberOfPoints();
  Check(comm.AllReduce(&owned, 1, solt::Reduction::Sum) && owned == n, "every point owned once", me);

  solt::HaloOptions options;
  options.Neighbors = 12;
  options.Rings = 2;
  solt::HaloCloud halo;
  Check(solt::GatherHalo(comm, cloud, options, halo), "halo", me);
  const std::set<std::int64_t> known(halo.GlobalRank.begin(), halo.GlobalRank.end());
  for (std::int64_t i = 0; i < halo.NumberOfOwned && i < cloud.GetNumberOfPoints(); ++i)
  {
    for (std::int64_t q : solt_test::BruteKNearest(sorted, cloud.FirstRank + i, options.Neighbors))
    {
      Check(known.count(q) == 1, "neighbour " + std::to_string(q) + " in the halo", me);
      for (std::int64_t q2 : solt_test::BruteKNearest(sorted, q, options.Neighbors))
      {
        Check(known.count(q2) == 1, "2-ring " + std::to_string(q2) + " in the halo", me);
      }
    }
  }
}
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  {
    SOLTControllerCommunicator comm(controller);
    for (int size = 1; size <= 9; ++size)
    {
      // The tournament: every pair of ranks meets exactly once.
      std::vector<std::set<int>> met(size);
      for (int round = 0; round < SOLTControllerCommunicator::RoundsFor(size); ++round)
      {
        for (int r = 0; r < size; ++r)
        {
          const int p = SOLTControllerCommunicator::Partner(r, round, size);
          Check(p < 0 || (p != r && SOLTControllerCommunicator::Partner(p, round, size) == r),
            "tournament pairs", comm.GetRank());
          if (p >= 0)
          {
            met[r].insert(p);
          }
        }
      }
      for (int r = 0; r < size; ++r)
      {
        Check(static_cast<int>(met[r].size()) == size - 1, "meets everyone", comm.GetRank());
      }
    }
    CheckCollectives(comm);
    CheckCloud(comm);
    std::int64_t failures = Failures;
    comm.AllReduce(&failures, 1, solt::Reduction::Sum);
    if (comm.GetRank() == 0)
    {
      std::printf("%d ranks: %lld failed checks\n", comm.GetSize(), static_cast<long long>(failures));
    }
    Failures = static_cast<int>(failures);
  }
  controller->Finalize();
  return Failures == 0 ? 0 : 1;
}
