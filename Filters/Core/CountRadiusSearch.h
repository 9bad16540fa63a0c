// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CountRadiusSearch.h
 * @brief The radius update of the count elimination's search (one process and
 * distributed alike): the number of samples a distance elimination keeps falls like
 * d^slope, with slope -2 at first (a surface), then the secant of the last two passes in
 * log-log, clamped to [-8, -0.5]; the next d aims 0.2% above the target count and never
 * exceeds the neighbour lists' radius. VTK-free, header-only.
 */
#ifndef solt_CountRadiusSearch_h
#define solt_CountRadiusSearch_h

#include <algorithm>
#include <cmath>

namespace solt
{
struct CountRadiusSearch
{
  double Radius = 0.0; ///< the largest d the neighbour lists allow
  double LastD = 0.0, LastCount = 0.0;

  /// The next d after a pass at d kept count (> 0) samples, for target samples.
  double Next(double d, double count, double target)
  {
    double slope = -2.0;
    if (this->LastCount > 0.0 && this->LastD != d && this->LastCount != count)
    {
      slope = std::log(count / this->LastCount) / std::log(d / this->LastD);
      slope = std::min(-0.5, std::max(-8.0, slope));
    }
    this->LastD = d;
    this->LastCount = count;
    return std::min(this->Radius, d * std::pow(1.002 * target / count, 1.0 / slope));
  }
};
} // namespace solt

#endif
