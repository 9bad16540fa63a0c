// SPDX-License-Identifier: BSD-3-Clause
/**
 * Metric regression: named metric values compared with a committed JSON baseline.
 *
 * Baseline format (Testing/Data/Baseline/<name>.json):
 *   { "metrics": { "<metric>": { "value": 12946, "abs_tol": 0, "rel_tol": 0.02 }, ... } }
 * A metric passes when |measured - value| <= max(abs_tol, rel_tol * |value|). Every
 * baseline metric must be measured and every measured metric must be in the baseline, so a
 * renamed or new metric is noticed. With SOLT_UPDATE_BASELINES=1 the baseline is rewritten
 * with the measured values, keeping existing tolerances (new metrics get `rel_tol`
 * DefaultRelativeTolerance).
 */
#ifndef solt_MetricBaseline_h
#define solt_MetricBaseline_h

#include <map>
#include <string>
#include <vector>

namespace solt_test
{
constexpr double DefaultRelativeTolerance = 0.02;

struct MetricComparison
{
  bool Passed = false;
  std::vector<std::string> Failures; // one line per failing metric
  std::string Message;
};

MetricComparison CompareWithMetricBaseline(
  const std::map<std::string, double>& measured, const std::string& name);
}

#endif
