// SPDX-License-Identifier: BSD-3-Clause
#include "SOLTNeighborQuery.h"

#include "Core/LocalTriangulation.h"

#include "SOLTBatchedFor.h"

#include "vtkAlgorithm.h"
#include "vtkSetGet.h"

#include <cmath>
#include <cstdint>
#include <numeric>

namespace
{
//------------------------------------------------------------------------------
// Neighbourhoods, k-nearest mode: row i of a fixed-row layout gets i's k nearest points.
struct KNearestFunctor
{
  SOLTNeighborQuery& Query;
  solt::Neighborhoods& Rows;
  solt::Index N;
  int K;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType i = begin; i < end; ++i)
    {
      solt::Index* row = this->Rows.Ids.data() + i * this->K;
      bool truncated;
      const int found = this->Query.Find(i, this->K, -1.0, row, &truncated);
      solt::PadRow(static_cast<solt::Index>(i), this->N, found, this->K, row);
    }
  }
};

//------------------------------------------------------------------------------
// Neighbourhoods, automatic radius: the distance from each point to its nearest neighbour.
struct NearestDistanceFunctor
{
  SOLTNeighborQuery& Query;
  const double* XYZ;
  double* Nearest;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType i = begin; i < end; ++i)
    {
      solt::Index q;
      bool truncated;
      if (this->Query.Find(i, 1, -1.0, &q, &truncated) == 1)
      {
        const double* a = this->XYZ + 3 * i;
        const double* b = this->XYZ + 3 * static_cast<std::size_t>(q);
        this->Nearest[i] = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) +
          (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
      }
    }
  }
};

//------------------------------------------------------------------------------
// Neighbourhoods, radius mode: up to Cap neighbours of each point within R, in fixed slots.
struct WithinRadiusFunctor
{
  SOLTNeighborQuery& Query;
  double R;
  int Cap;
  solt::Index* Slots;
  std::uint8_t* Counts;
  std::uint8_t* Truncated;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType i = begin; i < end; ++i)
    {
      bool more;
      const int found = this->Query.Find(i, this->Cap, this->R, this->Slots + i * this->Cap, &more);
      this->Counts[i] = static_cast<std::uint8_t>(found);
      this->Truncated[i] = more;
    }
  }
};

//------------------------------------------------------------------------------
// The automatic radius: the mean nearest-neighbour spacing, progress 0 to 0.1. Returns
// false on abort (the mean then counts the points not reached as 0).
bool FindMeanSpacing(vtkAlgorithm* self, SOLTNeighborQuery& query, const double* xyz,
  solt::Index n, double* mean)
{
  std::vector<double> nearest;
  const bool ok = SOLTFindNearestDistances(self, query, xyz, n, nearest);
  *mean = std::accumulate(nearest.begin(), nearest.end(), 0.0) / n;
  return ok;
}

//------------------------------------------------------------------------------
// Radius queries, progress 0.1 to 0.3, capped to MaxNeighbors per point (with a
// warning). Returns false on abort.
bool FindWithinRadius(vtkAlgorithm* self, SOLTNeighborQuery& query, solt::Index n, double r,
  solt::Neighborhoods& nbrs)
{
  constexpr int cap = solt::LocalTriangulation::MaxNeighbors;
  solt::LargeVector<solt::Index> slots(static_cast<std::size_t>(n) * cap);
  std::vector<std::uint8_t> counts(n, 0);
  std::vector<std::uint8_t> truncated(n, 0);
  WithinRadiusFunctor functor{ query, r, cap, slots.data(), counts.data(), truncated.data() };
  if (!SOLTBatchedFor(self, n, 0.1, 0.3, query.IsThreadSafe(), functor))
  {
    return false;
  }
  nbrs.AssignFromSlots(n, cap, slots.data(), counts.data());
  vtkIdType numTruncated = 0;
  for (const std::uint8_t t : truncated)
  {
    numTruncated += t;
  }
  if (numTruncated > 0)
  {
    vtkWarningWithObjectMacro(self,
      << numTruncated << " neighbourhoods had more than " << cap << " points within radius "
      << r << "; the " << cap << " nearest were kept.");
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
bool SOLTFindNearestDistances(vtkAlgorithm* self, SOLTNeighborQuery& query, const double* xyz,
  solt::Index n, std::vector<double>& nearest)
{
  nearest.assign(static_cast<std::size_t>(n), 0.0);
  NearestDistanceFunctor functor{ query, xyz, nearest.data() };
  return SOLTBatchedFor(self, n, 0.0, 0.1, query.IsThreadSafe(), functor);
}

//------------------------------------------------------------------------------
// Neighbourhoods in k-nearest mode, progress 0 to 0.3. Returns false on abort.
bool SOLTFindKNearest(vtkAlgorithm* self, SOLTNeighborQuery& query, solt::Index n, int k,
  solt::Neighborhoods& nbrs)
{
  nbrs.AllocateFixedRows(n, k);
  KNearestFunctor functor{ query, nbrs, n, k };
  return SOLTBatchedFor(self, n, 0.0, 0.3, query.IsThreadSafe(), functor);
}

//------------------------------------------------------------------------------
// Neighbourhoods in radius mode, progress 0 to 0.3. radius 0: automatic, radiusFactor
// times the mean nearest-neighbour spacing. *effectiveRadius gets the radius used; it
// stays 0 when the automatic radius is 0 (all points coincide: a warning, no
// neighbourhood). Returns false on abort or then.
bool SOLTFindRadiusNeighborhoods(vtkAlgorithm* self, SOLTNeighborQuery& query,
  const double* xyz, solt::Index n, double radius, double radiusFactor,
  solt::Neighborhoods& nbrs, double* effectiveRadius)
{
  double r = radius;
  bool ok = true;
  if (r == 0.0)
  {
    double mean = 0.0;
    ok = FindMeanSpacing(self, query, xyz, n, &mean);
    r = mean * radiusFactor;
    if (!(r > 0.0))
    {
      vtkWarningWithObjectMacro(
        self, "All points coincide: the automatic radius is 0, no triangles.");
      return false;
    }
  }
  *effectiveRadius = r;
  return ok && FindWithinRadius(self, query, n, r, nbrs);
}
