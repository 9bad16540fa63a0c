// SPDX-License-Identifier: BSD-3-Clause
#include "NeighborSelection.h"

#include "Vector3.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace solt
{
namespace
{
using vector3::Dot;
using vector3::Sub;
using vector3::TangentBasis;

constexpr double Pi = 3.14159265358979323846;

// Whether the ids in `mask` (3 or more) project to p's tangent plane (normal n) along one
// line: the smaller eigenvalue of their 2D covariance is below SheetRowRatio of the larger.
bool IsRow(const double* points,
           const double* xp,
           const double* n,
           const Index* ids,
           int count,
           std::uint64_t mask)
{
  double u[3], v[3];
  TangentBasis(n, u, v);
  double sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0, m = 0.0;
  for (int i = 0; i < count; ++i)
  {
    if (mask & (std::uint64_t(1) << i))
    {
      double d[3];
      Sub(points + 3 * static_cast<std::size_t>(ids[i]), xp, d);
      const double x = Dot(d, u), y = Dot(d, v);
      sx += x;
      sy += y;
      sxx += x * x;
      syy += y * y;
      sxy += x * y;
      m += 1.0;
    }
  }
  if (m < 3.0)
  {
    return false;
  }
  const double a = sxx / m - sx * sx / (m * m), c = syy / m - sy * sy / (m * m);
  const double b = sxy / m - sx * sy / (m * m);
  const double mean = 0.5 * (a + c), radius = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  return !(mean - radius >= SheetRowRatio * (mean + radius));
}

// Signed offset along the normal and squared in-plane distance of one point; I = -1 is p.
struct NormalOffset
{
  double T, R2;
  int I;
};
} // namespace

//------------------------------------------------------------------------------
bool FitPlaneNormal(const double* points,
                    const double* x0,
                    const Index* ids,
                    std::int64_t count,
                    std::uint64_t skip,
                    double* normal,
                    double* spread)
{
  // Accumulate about x0 (not the origin) to keep precision for far-off clouds.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sq = Eigen::Matrix3d::Zero();
  double used = 1.0;
  for (std::int64_t i = 0; i < count; ++i)
  {
    if (i < 64 && (skip & (std::uint64_t(1) << i)))
    {
      continue;
    }
    const double* x = points + 3 * static_cast<std::size_t>(ids[i]);
    const Eigen::Vector3d d(x[0] - x0[0], x[1] - x0[1], x[2] - x0[2]);
    sum += d;
    sq += d * d.transpose();
    used += 1.0;
  }
  const Eigen::Vector3d mean = sum / used;
  const Eigen::Matrix3d cov = sq / used - mean * mean.transpose();
  const double scale = cov.trace();
  if (!(scale > 0.0) || !std::isfinite(scale))
  {
    return false; // all neighbours coincide with x0
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(cov / scale);
  const Eigen::Vector3d lambda = solver.eigenvalues(); // increasing
  if (!(lambda(1) > 1e-6 * lambda(2)))
  {
    return false; // collinear: no tangent plane
  }
  Eigen::Vector3d nrm = solver.eigenvectors().col(0);
  const double len = nrm.norm();
  if (!(len > 0.0) || !std::isfinite(len))
  {
    return false;
  }
  nrm /= len;
  if (spread)
  {
    *spread = lambda(0);
  }
  normal[0] = nrm(0);
  normal[1] = nrm(1);
  normal[2] = nrm(2);
  return true;
}

//------------------------------------------------------------------------------
namespace
{
// One split of the offsets along n: the mask of the ids on the other side of the widest
// gap, and whether the split is clear (the criterion of NeighborSelection.h).
struct SheetSplit
{
  std::uint64_t Other = 0;
  int Own = 0; // points on p's side, p included
  bool Clear = false;
};

SheetSplit SplitAtWidestGap(const double* points,
                            const double* xp,
                            const double* n,
                            const Index* ids,
                            int count)
{
  std::array<NormalOffset, 65> o;
  o[0] = { 0.0, 0.0, -1 };
  for (int i = 0; i < count; ++i)
  {
    double d[3];
    Sub(points + 3 * static_cast<std::size_t>(ids[i]), xp, d);
    const double t = Dot(n, d);
    o[i + 1] = { t, std::max(0.0, Dot(d, d) - t * t), i };
  }
  const int m = count + 1;
  std::sort(o.begin(),
            o.begin() + m,
            [](const NormalOffset& a, const NormalOffset& b)
            { return a.T < b.T || (a.T == b.T && a.I < b.I); });
  // The widest gap splits the sorted offsets into [0, split] and [split + 1, m).
  int split = 0, self = 0;
  double gap = -1.0;
  for (int j = 0; j + 1 < m; ++j)
  {
    if (o[j + 1].T - o[j].T > gap)
    {
      gap = o[j + 1].T - o[j].T;
      split = j;
    }
    self = o[j + 1].I < 0 ? j + 1 : self;
  }
  const bool lower = self <= split; // p's side is the lower cluster
  const int first = lower ? 0 : split + 1, last = lower ? split + 1 : m; // p's side
  SheetSplit result;
  result.Own = last - first;
  double inner = 0.0, r2 = 0.0;
  for (int j = 0; j + 1 < m; ++j)
  {
    inner = j == split ? inner : std::max(inner, o[j + 1].T - o[j].T);
  }
  for (int j = 0; j < m; ++j)
  {
    if (j >= first && j < last)
    {
      r2 = std::max(r2, o[j].R2);
    }
    else
    {
      result.Other |= std::uint64_t(1) << o[j].I;
    }
  }
  bool beneath = true;
  for (int j = 0; j < m && m - result.Own < FewOtherSheetPoints; ++j)
  {
    beneath = beneath && ((j >= first && j < last) ||
                          o[j].R2 <= SheetBeneathRatio * SheetBeneathRatio * o[j].T * o[j].T);
  }
  const double spacing = std::sqrt(Pi * r2 / result.Own);
  result.Clear = result.Own >= MinOwnSheetPoints && m - result.Own >= MinOtherSheetPoints &&
                 beneath && gap >= SheetGapContrast * inner && gap >= SheetGapFactor * spacing;
  return result;
}

// The offset along n midway between p's side and the other side (0 when the refitted
// plane no longer separates them: no cut).
double SheetCut(const double* points,
                const double* xp,
                const double* n,
                const Index* ids,
                int count,
                std::uint64_t other)
{
  double ownLo = 0.0, ownHi = 0.0;
  double otherLo = std::numeric_limits<double>::infinity(), otherHi = -otherLo;
  for (int i = 0; i < count; ++i)
  {
    double d[3];
    Sub(points + 3 * static_cast<std::size_t>(ids[i]), xp, d);
    const double t = Dot(n, d);
    if (other & (std::uint64_t(1) << i))
    {
      otherLo = std::min(otherLo, t);
      otherHi = std::max(otherHi, t);
    }
    else
    {
      ownLo = std::min(ownLo, t);
      ownHi = std::max(ownHi, t);
    }
  }
  if (otherLo > ownHi)
  {
    return 0.5 * (ownHi + otherLo);
  }
  return otherHi < ownLo ? 0.5 * (ownLo + otherHi) : 0.0;
}
} // namespace

//------------------------------------------------------------------------------
std::uint64_t SeparateSheets(const double* points,
                             const double* xp,
                             double* np,
                             const Index* ids,
                             int count,
                             double spread,
                             std::uint64_t similar,
                             double* cut)
{
  *cut = 0.0;
  if (count + 1 < MinOwnSheetPoints + MinOtherSheetPoints || count > 64 ||
      !(spread >= SheetSpreadGate))
  {
    return 0;
  }
  // Starting planes: p's PCA plane, then those of p and its 6 and 3 nearest neighbours
  // (more likely all on p's side when the far side tilts the first).
  const int nearest[3] = { count, SheetNearestFit, SheetNearestFit / 2 };
  for (int g = 0; g < 3; ++g)
  {
    double n[3] = { np[0], np[1], np[2] };
    if (g > 0 && !FitPlaneNormal(points, xp, ids, std::min(count, nearest[g]), 0, n, nullptr))
    {
      continue;
    }
    for (int iteration = 0; iteration < SheetIterations; ++iteration)
    {
      const SheetSplit split = SplitAtWidestGap(points, xp, n, ids, count);
      // The plane of p's side alone: the final plane after a clear split, or the next
      // guess (a plane fitted to both sides is tilted, which blurs the gap).
      double refit[3];
      if (split.Own < MinOwnSheetPoints ||
          !FitPlaneNormal(points, xp, ids, count, split.Other, refit, nullptr))
      {
        break;
      }
      if (split.Clear &&
          (!(split.Other & similar) || IsRow(points, xp, refit, ids, count, split.Other)))
      {
        return 0; // a crease: the other face is filtered out or seen as one row
      }
      if (split.Clear)
      {
        std::copy(refit, refit + 3, np);
        *cut = SheetCut(points, xp, np, ids, count, split.Other);
        return split.Other;
      }
      std::copy(refit, refit + 3, n);
    }
  }
  return 0;
}

//------------------------------------------------------------------------------
std::uint64_t CompleteSectors(const double* points,
                              const double* xp,
                              const double* np,
                              const Index* ids,
                              int count,
                              int keep,
                              std::uint64_t eligible,
                              double reach)
{
  double u[3], v[3];
  TangentBasis(np, u, v);
  // Sector of ids[i] in p's tangent plane, -1 when it projects onto p; its distance in *dist.
  auto sectorOf = [&](int i, double* dist)
  {
    double d[3];
    Sub(points + 3 * static_cast<std::size_t>(ids[i]), xp, d);
    *dist = std::sqrt(Dot(d, d));
    const double x = Dot(d, u), y = Dot(d, v);
    if (x == 0.0 && y == 0.0)
    {
      return -1;
    }
    const int s =
      static_cast<int>(std::floor((std::atan2(y, x) + Pi) / (2.0 * Pi) * NumberOfSectors));
    return std::max(0, std::min(NumberOfSectors - 1, s));
  };
  std::uint64_t chosen = 0;
  unsigned occupied = 0;
  count = std::min(count, 64);
  keep = std::min(keep, count);
  double dist;
  for (int i = 0; i < keep; ++i)
  {
    if (eligible & (std::uint64_t(1) << i))
    {
      chosen |= std::uint64_t(1) << i;
      const int s = sectorOf(i, &dist);
      occupied |= s >= 0 ? 1u << s : 0u;
    }
  }
  const unsigned all = (1u << NumberOfSectors) - 1;
  for (int i = keep; i < count && occupied != all; ++i)
  {
    if (!(eligible & (std::uint64_t(1) << i)))
    {
      continue;
    }
    const int s = sectorOf(i, &dist);
    if (!(dist < reach))
    {
      break; // sorted by distance: all the others are farther
    }
    if (s >= 0 && !(occupied & (1u << s)))
    {
      chosen |= std::uint64_t(1) << i;
      occupied |= 1u << s;
    }
  }
  return chosen;
}
} // namespace solt
