// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTNeighborQuery.h
 * @brief (private) vtkSOLTSurface's neighbourhoods: k nearest or within a radius (the
 * automatic radius is a factor times the mean nearest-neighbour spacing), on SOLT's bucket
 * grid or on a user's vtkAbstractPointLocator, in batches that report progress and honour
 * abort (SOLTBatchedFor).
 */
#ifndef SOLTNeighborQuery_h
#define SOLTNeighborQuery_h

#include "Core/LargeAllocator.h"
#include "Core/Neighborhoods.h"
#include "Core/PointGrid.h"

#include "vtkAbstractPointLocator.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

class vtkAlgorithm;

// The neighbour queries, on SOLT's bucket grid (default) or on the user's locator,
// which is given a compact copy of the finite points. Queries may run from several
// threads when IsThreadSafe().
class SOLTNeighborQuery
{
public:
  SOLTNeighborQuery(const solt::LargeVector<double>& xyz, solt::Index n,
    vtkAbstractPointLocator* locator)
    : XYZ(xyz.data())
    , N(n)
    , Locator(locator)
  {
    if (locator)
    {
      vtkNew<vtkPoints> compactPoints;
      compactPoints->SetDataTypeToDouble();
      compactPoints->SetNumberOfPoints(n);
      std::copy(xyz.begin(), xyz.end(),
        static_cast<vtkDoubleArray*>(compactPoints->GetData())->GetPointer(0));
      this->Compact->SetPoints(compactPoints);
      locator->SetDataSet(this->Compact);
      locator->BuildLocator();
    }
    else
    {
      this->Grid.reset(new solt::PointGrid(xyz.data(), n));
    }
  }

  // Only SOLT's grid and vtkStaticPointLocator are documented thread safe for queries.
  bool IsThreadSafe() const
  {
    return !this->Locator || vtkStaticPointLocator::SafeDownCast(this->Locator);
  }

  // The `cap` nearest neighbours of point i within radius r (r < 0: no radius), i
  // excluded, by increasing (distance, id). Returns the count; *truncated when more
  // were inside the radius.
  int Find(vtkIdType i, int cap, double r, solt::Index* out, bool* truncated)
  {
    *truncated = false;
    if (this->Grid)
    {
      return r < 0.0
        ? this->Grid->FindKNearest(static_cast<solt::Index>(i), cap, out)
        : this->Grid->FindWithinRadius(
            static_cast<solt::Index>(i), r, cap, out, truncated, this->Hits.Local());
    }
    return this->FindWithLocator(i, cap, r, out, truncated);
  }

  // Frees SOLT's grid (about 38 bytes per point) while no query runs, e.g. during the
  // merge, the peak of vtkSOLTSurface's memory; Resume rebuilds the same grid from the
  // same points. A user's locator is kept. Not thread safe.
  void Suspend()
  {
    if (!this->Locator)
    {
      this->Grid.reset();
    }
  }
  void Resume()
  {
    if (!this->Locator && !this->Grid)
    {
      this->Grid.reset(new solt::PointGrid(this->XYZ, this->N));
    }
  }

  // Detaches the locator from the compact copy and frees the grid.
  void Release()
  {
    if (this->Locator)
    {
      this->Locator->SetDataSet(nullptr); // do not keep the compact copy alive
    }
    this->Grid.reset();
  }

private:
  int FindWithLocator(vtkIdType i, int cap, double r, solt::Index* out, bool* truncated)
  {
    vtkIdList* list = this->List.Local();
    auto& hits = this->Hits.Local();
    const double* a = this->XYZ + 3 * i;
    if (r < 0.0)
    {
      this->Locator->FindClosestNPoints(cap + 1, a, list);
    }
    else
    {
      this->Locator->FindPointsWithinRadius(r, a, list);
    }
    hits.clear();
    for (vtkIdType j = 0; j < list->GetNumberOfIds(); ++j)
    {
      const vtkIdType q = list->GetId(j);
      if (q != i)
      {
        const double* b = this->XYZ + 3 * q;
        hits.emplace_back((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
            (a[2] - b[2]) * (a[2] - b[2]),
          static_cast<solt::Index>(q));
      }
    }
    const std::size_t keep = std::min<std::size_t>(hits.size(), cap);
    std::partial_sort(hits.begin(), hits.begin() + keep, hits.end());
    for (std::size_t j = 0; j < keep; ++j)
    {
      out[j] = hits[j].second;
    }
    *truncated = r >= 0.0 && hits.size() > keep;
    return static_cast<int>(keep);
  }

  const double* XYZ;
  solt::Index N;
  vtkAbstractPointLocator* Locator;
  std::unique_ptr<solt::PointGrid> Grid;
  vtkNew<vtkPolyData> Compact;
  vtkSMPThreadLocalObject<vtkIdList> List;
  vtkSMPThreadLocal<std::vector<std::pair<double, solt::Index>>> Hits;
};

/// Every point's distance to its nearest other point (0 when it has none), progress 0
/// to 0.1. Returns false on abort (the points not reached keep 0).
bool SOLTFindNearestDistances(vtkAlgorithm* self, SOLTNeighborQuery& query, const double* xyz,
  solt::Index n, std::vector<double>& nearest);

/// Neighbourhoods in k-nearest mode (row i: i's k nearest points, padded), progress 0 to
/// 0.3. Returns false on abort.
bool SOLTFindKNearest(vtkAlgorithm* self, SOLTNeighborQuery& query, solt::Index n, int k,
  solt::Neighborhoods& nbrs);

/// Neighbourhoods in radius mode, progress 0 to 0.3. radius 0: automatic, radiusFactor
/// times the mean nearest-neighbour spacing. *effectiveRadius gets the radius used; it
/// stays 0 when the automatic radius is 0 (all points coincide: a warning, no
/// neighbourhood). Returns false on abort or then.
bool SOLTFindRadiusNeighborhoods(vtkAlgorithm* self, SOLTNeighborQuery& query,
  const double* xyz, solt::Index n, double radius, double radiusFactor,
  solt::Neighborhoods& nbrs, double* effectiveRadius);

#endif
