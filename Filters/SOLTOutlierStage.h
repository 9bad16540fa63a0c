// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTOutlierStage.h
 * @brief (private) vtkSOLTSurface's outlier stage: solt::OutlierDetection run in batches
 * between the tangent planes and the fans, the exclusion of the flagged points from the
 * local triangulation, and the `OutlierScore` / `IsOutlier` point arrays.
 */
#ifndef SOLTOutlierStage_h
#define SOLTOutlierStage_h

#include "Core/LocalTriangulation.h"
#include "Core/OutlierDetection.h"

#include "SOLTBatchedFor.h"
#include "SOLTLargeArray.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <functional>
#include <vector>

/// Scores every point of lt from its tangent planes (after ComputeTangentPlanes, before
/// BuildFans), moving the progress from p0 to p1; when apply, the flagged points are
/// excluded from lt and the planes next to them refitted. Returns false on abort.
inline bool SOLTRunOutlierStage(vtkAlgorithm* self, solt::LocalTriangulation& lt,
  solt::OutlierDetection& detection, bool apply, double p0, double p1)
{
  const vtkIdType n = lt.GetNumberOfPoints();
  const double p01 = p0 + 0.4 * (p1 - p0), p02 = p0 + 0.8 * (p1 - p0);
  bool ok = SOLTBatchedFor(self, n, p0, p01, [&detection](vtkIdType b, vtkIdType e) {
    detection.ComputeSpacings(static_cast<solt::Index>(b), static_cast<solt::Index>(e));
  });
  if (ok)
  {
    detection.PrepareScores();
  }
  ok = ok && SOLTBatchedFor(self, n, p01, p02, [&detection](vtkIdType b, vtkIdType e) {
    detection.ComputeScores(static_cast<solt::Index>(b), static_cast<solt::Index>(e));
  });
  if (!ok || !apply || detection.GetNumberOfOutliers() == 0)
  {
    return ok;
  }
  lt.ExcludePoints(detection.GetOutlierFlags().data());
  return SOLTBatchedFor(self, n, p02, p1, [&lt](vtkIdType b, vtkIdType e) {
    lt.RefitTangentPlanes(static_cast<solt::Index>(b), static_cast<solt::Index>(e));
  });
}

/// After the merge: the pieces of the triangle set with no more vertices than one
/// neighbourhood, at least half of them sparse (mean neighbour distance above 3x the
/// cloud's median), and the isolated pieces (OutlierDetection::IsIsolatedPiece, with
/// the k nearest of `search`) with at most min(4 k, n / 200, largest piece / 20)
/// vertices, are removed and their vertices flagged as outliers; then the pieces of at
/// most that many vertices bridged to a larger one by steep edges only
/// (OutlierDetection::FlagSteepBridgedPieces) and the spike apexes (FlagSpikeApexes) are
/// flagged and their triangles removed.
/// cloudSize: n of a larger cloud these points are part of (a distributed run), 0: these
/// points.
inline void SOLTRemoveSmallComponents(solt::LocalTriangulation& lt,
  solt::OutlierDetection& detection, const solt::CandidateSearch& search,
  std::int64_t cloudSize = 0)
{
  const std::vector<std::uint8_t> sparse = detection.GetSparsePoints();
  const int k = detection.GetNeighborhoodSize();
  const std::int64_t n = cloudSize > 0 ? cloudSize : detection.GetNumberOfPoints();
  const int isolatedLimit =
    static_cast<int>(std::min<std::int64_t>(4 * static_cast<std::int64_t>(k), n / 200));
  solt::LocalTriangulation::PieceTest isolated;
  if (search)
  {
    isolated = [&detection, &search](const solt::Index* members, std::size_t count,
                 const std::function<bool(solt::Index)>& inLargerPiece) {
      return detection.IsIsolatedPiece(members, count, search, inLargerPiece);
    };
  }
  lt.RemoveSmallComponents(
    k, sparse.data(), detection.GetMutableOutlierFlags(), isolatedLimit, isolated);
  // Then the ghost patches bridged to the surface by steep edges only, and the spike
  // apexes, on what is left.
  std::vector<std::uint8_t> drop(static_cast<std::size_t>(detection.GetNumberOfPoints()), 0);
  const double* normals = lt.GetNormals().data();
  const double* scales = lt.GetLengthScales().data();
  for (int pass = 0; pass < 2; ++pass)
  {
    const solt::Index* tris = lt.GetTriangles().data();
    const std::size_t numTris = static_cast<std::size_t>(lt.GetNumberOfTriangles());
    const solt::Index found = pass == 0
      ? detection.FlagSteepBridgedPieces(tris, numTris, normals, scales, isolatedLimit, drop.data())
      : detection.FlagSpikeApexes(tris, numTris, normals, scales, drop.data());
    if (found > 0)
    {
      lt.RemoveTrianglesOf(drop.data());
    }
  }
  std::uint8_t* flags = detection.GetMutableOutlierFlags();
  for (std::size_t p = 0; p < drop.size(); ++p)
  {
    flags[p] |= drop[p];
  }
}

/// The `OutlierScore` (float) and `IsOutlier` (unsigned char 0/1) point arrays, zero
/// until CopyResults (skipped NaN/Inf points stay 0).
struct SOLTOutlierArrays
{
  vtkNew<vtkFloatArray> Scores;
  vtkNew<vtkUnsignedCharArray> Flags;

  explicit SOLTOutlierArrays(vtkIdType numPts)
  {
    this->Scores->SetName("OutlierScore");
    SOLTAllocateLarge(this->Scores.Get(), numPts, 1);
    this->Scores->Fill(0.0);
    this->Flags->SetName("IsOutlier");
    SOLTAllocateLarge(this->Flags.Get(), numPts, 1);
    this->Flags->Fill(0);
  }

  // The detection's results, from compact ids to input ids.
  void CopyResults(const solt::OutlierDetection& detection, const std::vector<vtkIdType>& original)
  {
    const auto& scores = detection.GetScores();
    const auto& flags = detection.GetOutlierFlags();
    float* sOut = this->Scores->GetPointer(0);
    unsigned char* fOut = this->Flags->GetPointer(0);
    for (solt::Index i = 0; i < detection.GetNumberOfPoints(); ++i)
    {
      sOut[original[i]] = scores[i];
      fOut[original[i]] = flags[i];
    }
  }

  void AttachTo(vtkPolyData* output)
  {
    output->GetPointData()->AddArray(this->Scores);
    output->GetPointData()->AddArray(this->Flags);
  }
};

#endif
