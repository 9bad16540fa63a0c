// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTSmallPiecesSearch.h
 * @brief (private) vtkSOLTSurface's k-nearest search for the isolated small pieces
 * (SOLTRemoveSmallComponents): a few exact queries by scans of the points, so that the
 * neighbour grid is not built again at the peak of the filter's memory for them.
 */
#ifndef SOLTSmallPiecesSearch_h
#define SOLTSmallPiecesSearch_h

#include "Core/LargeAllocator.h"
#include "Core/LocalTriangulation.h"
#include "Core/NearestSet.h"

#include "SOLTNeighborQuery.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cstdint>

// One exact k-nearest query by a scan of every point: the k smallest (squared distance,
// id), as PointGrid::FindKNearest computes and orders them (NearestSet), each thread's
// set over its ranges merged after the scan, so the ids do not depend on the threads.
struct SOLTNearestScan
{
  struct LocalSet : solt::NearestSet
  {
    LocalSet()
      : solt::NearestSet(0)
    {
    }
  };
  const double* XYZ;
  const double* X;
  solt::Index Exclude;
  int K;
  vtkSMPThreadLocal<LocalSet> Best;

  SOLTNearestScan(const double* xyz, solt::Index exclude, int k)
    : XYZ(xyz)
    , X(xyz + 3 * static_cast<std::size_t>(exclude))
    , Exclude(exclude)
    , K(solt::NearestSet(k).K)
  {
  }

  void Initialize() { this->Best.Local().K = this->K; }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    solt::NearestSet& best = this->Best.Local();
    const double* x = this->X;
    for (vtkIdType q = begin; q < end; ++q)
    {
      const double* y = this->XYZ + 3 * q;
      const double dx = y[0] - x[0], dy = y[1] - x[1], dz = y[2] - x[2];
      if (q != this->Exclude)
      {
        best.Offer(dx * dx + dy * dy + dz * dz, static_cast<solt::Index>(q));
      }
    }
  }

  void Reduce() {}

  int Write(int k, solt::Index* ids)
  {
    solt::NearestSet all(k);
    for (const LocalSet& local : this->Best)
    {
      for (int j = 0; j < local.Count; ++j)
      {
        all.Offer(local.D[j], local.Id[j]);
      }
    }
    return all.Write(ids, nullptr);
  }
};

//------------------------------------------------------------------------------
// The k nearest for the isolated small pieces (sequential), which query few points (tens
// in a 10M-point cloud): each query scans the points (SOLTNearestScan: the grid's ids) while
// the scans stay within a budget of visited points, the smaller of scanBudget (by default
// 2^28, 27 scans of 10M points) and ScansPerRebuild scans (a scan costs about 1 ns per
// point, building the grid again some 30: past that many scans the grid is the cheaper
// way); past it `search` answers the rest, on the query's grid built again (freed since
// the neighbourhoods: about 40 bytes per point, which the small pieces' step then holds on
// top of the merge's results). points: the grid's points (null with a user's locator:
// every query goes to `search`).
class SOLTSmallPiecesSearch
{
public:
  static constexpr std::int64_t DefaultScanBudget = std::int64_t(1) << 28;
  static constexpr std::int64_t ScansPerRebuild = 24;

  SOLTSmallPiecesSearch(SOLTNeighborQuery* query, const solt::LargeVector<double>* points,
    const solt::CandidateSearch& search, std::int64_t scanBudget = DefaultScanBudget)
    : Query(query)
    , Points(points)
    , Search(search)
    , ScanBudget(scanBudget)
  {
  }

  int operator()(solt::Index p, int count, solt::Index* ids)
  {
    const auto n = static_cast<std::int64_t>(this->Points ? this->Points->size() / 3 : 0);
    const std::int64_t budget = std::min(this->ScanBudget, ScansPerRebuild * n);
    if (!this->Points || this->Scanned + n > budget || count > solt::NearestSet::MaxK)
    {
      this->Query->Resume();
      return this->Search(p, count, ids);
    }
    this->Scanned += n;
    SOLTNearestScan scan(this->Points->data(), p, count);
    vtkSMPTools::For(0, n, scan);
    return scan.Write(count, ids);
  }

private:
  SOLTNeighborQuery* Query;
  const solt::LargeVector<double>* Points;
  const solt::CandidateSearch& Search;
  std::int64_t ScanBudget;
  std::int64_t Scanned = 0;
};

#endif
