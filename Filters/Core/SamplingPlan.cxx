// SPDX-License-Identifier: BSD-3-Clause
#include "SamplingPlan.h"

#include "SampleElimination.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h> // sysconf
#endif

namespace solt
{
//------------------------------------------------------------------------------
double EstimateSamplingBytes(SamplingMode mode, double outputPoints, double candidateFactor)
{
  if (mode == SamplingMode::Random)
  {
    return 200.0 * outputPoints;
  }
  const double candidates = candidateFactor * outputPoints;
  return candidates * (250.0 + 29.0 * candidateFactor);
}

//------------------------------------------------------------------------------
double PhysicalMemoryBytes()
{
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGESIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
  return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
#else
  return 0.0;
#endif
}

//------------------------------------------------------------------------------
SamplingPlan PlanSampling(const SamplingParameters& p, double area, double physicalBytes)
{
  SamplingPlan plan;
  const double maxPoints = static_cast<double>(MaximumNumberOfSamples);
  const bool distanceMode = p.Mode == SamplingMode::BlueNoiseDistance;
  double candidates = static_cast<double>(p.Target);
  if (distanceMode)
  {
    const double d = p.MinimumDistance;
    const double hexCount = area / (0.5 * std::sqrt(3.0) * d * d); // hexagonal packing
    candidates = std::max(1.0, p.CandidateFactor * hexCount);
    if (hexCount < 1.0)
    {
      std::ostringstream s;
      s << "MinimumDistance " << d << " is larger than the surface (area " << area
        << "): the result has very few points.";
      plan.Warning = s.str();
    }
    plan.ListRadius = d;
  }
  else if (p.Mode != SamplingMode::Random)
  {
    candidates = p.CandidateFactor * static_cast<double>(p.Target);
    plan.ListRadius = SampleElimination::ListRadiusForCount(area, p.Target, p.CandidateFactor);
  }
  plan.Candidates = candidates;
  if (!(candidates <= maxPoints * 20.0) ||
    candidates > static_cast<double>(std::numeric_limits<std::int32_t>::max() - 1) ||
    (distanceMode && candidates / p.CandidateFactor > maxPoints))
  {
    std::ostringstream s;
    s << "The request implies " << candidates << " candidate points, beyond the cap (at most "
      << MaximumNumberOfSamples << " output points); nothing allocated.";
    plan.Error = s.str();
    return plan;
  }
  const double outputs = p.Mode == SamplingMode::Random ? candidates : candidates / p.CandidateFactor;
  plan.Bytes = EstimateSamplingBytes(p.Mode, outputs, p.CandidateFactor);
  if (physicalBytes > 0.0 && plan.Bytes > 0.8 * physicalBytes)
  {
    std::ostringstream s;
    s << "The request needs about " << plan.Bytes / 1e9 << " GB (" << candidates
      << " candidate points), more than 80% of this machine's " << physicalBytes / 1e9
      << " GB; nothing allocated.";
    plan.Error = s.str();
  }
  return plan;
}
} // namespace solt
