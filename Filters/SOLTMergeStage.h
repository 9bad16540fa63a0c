// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTMergeStage.h
 * @brief (private) vtkSOLTSurface's merge: the fans' triangle proposals counted, bucketed
 * and sorted, then the triangles emitted in ranges of buckets, each range's proposals given
 * back once it is out, so that the proposals (about 35 bytes per point) and the triangles
 * (25) are not held whole at once (the merge is the SOLT's peak).
 */
#ifndef SOLTMergeStage_h
#define SOLTMergeStage_h

#include "Core/LocalTriangulation.h"

#include "SOLTBatchedFor.h"

#include <cstdint>

/// Runs LocalTriangulation's steps from CountProposals to ReleaseProposals over lt's
/// points (after the fans), moving the progress from p0 to p1. Returns false on abort
/// (the proposals are then left allocated for lt's destructor).
inline bool SOLTRunMergeStage(vtkAlgorithm* self, solt::LocalTriangulation& lt, double p0,
  double p1)
{
  using LT = solt::LocalTriangulation;
  const vtkIdType n = lt.GetNumberOfPoints();
  const double step = (p1 - p0) / 4;
  const auto stage = [&lt](void (LT::*f)(solt::Index, solt::Index), solt::Index offset) {
    return [&lt, f, offset](vtkIdType b, vtkIdType e) {
      (lt.*f)(offset + static_cast<solt::Index>(b), offset + static_cast<solt::Index>(e));
    };
  };
  bool ok = SOLTBatchedFor(self, n, p0, p0 + step, stage(&LT::CountProposals, 0));
  if (ok)
  {
    lt.PrepareProposalBuckets();
  }
  ok = ok && SOLTBatchedFor(self, n, p0 + step, p0 + 2 * step, stage(&LT::FillProposals, 0));
  ok = ok &&
    SOLTBatchedFor(self, n, p0 + 2 * step, p0 + 3 * step, stage(&LT::SortProposalBuckets, 0));
  if (ok)
  {
    lt.PrepareTriangleOffsets();
  }
  constexpr int ranges = 8;
  for (int r = 0; ok && r < ranges; ++r)
  {
    const auto b = static_cast<solt::Index>(static_cast<std::int64_t>(n) * r / ranges);
    const auto e = static_cast<solt::Index>(static_cast<std::int64_t>(n) * (r + 1) / ranges);
    lt.AdvanceEmission(e);
    ok = SOLTBatchedFor(self, e - b, p0 + (3 + double(r) / ranges) * step,
      p0 + (3 + double(r + 1) / ranges) * step, stage(&LT::EmitTriangles, b));
  }
  if (ok)
  {
    lt.ReleaseProposals();
  }
  return ok;
}

#endif
