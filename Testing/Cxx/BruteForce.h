// SPDX-License-Identifier: BSD-3-Clause
// Brute-force references the tests compare the fast structures with.
#ifndef solt_BruteForce_h
#define solt_BruteForce_h

#include <algorithm>
#include <utility>
#include <vector>

namespace solt_test
{
/// Every other point of the 3n-coordinate cloud p with its squared distance to point i,
/// by increasing (distance, id).
inline std::vector<std::pair<double, int>> BruteForceNeighbors(const std::vector<double>& p, int i)
{
  std::vector<std::pair<double, int>> d;
  const int n = static_cast<int>(p.size() / 3);
  for (int j = 0; j < n; ++j)
  {
    if (j != i)
    {
      const double dx = p[3 * i] - p[3 * j], dy = p[3 * i + 1] - p[3 * j + 1],
                   dz = p[3 * i + 2] - p[3 * j + 2];
      d.emplace_back(dx * dx + dy * dy + dz * dz, j);
    }
  }
  std::sort(d.begin(), d.end());
  return d;
}
}

#endif
