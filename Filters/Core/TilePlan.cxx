// SPDX-License-Identifier: BSD-3-Clause
#include "TilePlan.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace solt
{
//------------------------------------------------------------------------------
bool PlanTiles(std::int64_t n, double maxBytes, TilePlan& plan, std::string* why)
{
  const double points = static_cast<double>(std::max<std::int64_t>(n, 0));
  const double whole = TilePlan::WholeCloudBytesPerPoint * points;
  const double perTilePoint = TilePlan::TileBytesPerPoint * (1.0 + TilePlan::HaloAllowance);
  const double left = maxBytes - whole;
  std::ostringstream text;
  if (!(left > 0.0))
  {
    text << "the whole-cloud state of " << n << " points alone needs about "
         << std::ceil(whole / 1048576.0) << " MB (" << TilePlan::WholeCloudBytesPerPoint
         << " bytes per point)";
    if (why)
    {
      *why = text.str();
    }
    return false;
  }
  // One tile when the in-memory run fits.
  if (TilePlan::TileBytesPerPoint * points <= maxBytes)
  {
    plan.NumberOfTiles = 1;
    plan.PeakBytes = TilePlan::TileBytesPerPoint * points;
    return true;
  }
  const double tilePoints = std::floor(left / perTilePoint);
  if (tilePoints < static_cast<double>(TilePlan::MinimumTilePoints) ||
    std::ceil(points / tilePoints) > 1e6)
  {
    text << "tiles of at most " << tilePoints << " points (" << perTilePoint
         << " bytes per point with the halo) are below the " << TilePlan::MinimumTilePoints
         << " points of the smallest tile";
    if (why)
    {
      *why = text.str();
    }
    return false;
  }
  plan.NumberOfTiles = static_cast<int>(std::ceil(points / tilePoints));
  plan.PeakBytes = whole + perTilePoint * std::ceil(points / plan.NumberOfTiles);
  return true;
}

//------------------------------------------------------------------------------
std::vector<std::int64_t> TileStarts(std::int64_t n, int tiles)
{
  tiles = std::max(1, tiles);
  std::vector<std::int64_t> starts(static_cast<std::size_t>(tiles) + 1);
  for (int t = 0; t <= tiles; ++t)
  {
    // n t / T without overflow for any n below 2^63 / 2^20.
    starts[t] = static_cast<std::int64_t>(
      (static_cast<long double>(n) * t) / static_cast<long double>(tiles));
  }
  starts[tiles] = n;
  return starts;
}
} // namespace solt
