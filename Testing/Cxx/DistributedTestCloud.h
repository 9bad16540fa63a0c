// SPDX-License-Identifier: BSD-3-Clause
// The test cloud of the distributed stages' tests (in-process and MPI) and a brute-force
// k-nearest search to check their halos against.
#ifndef DistributedTestCloud_h
#define DistributedTestCloud_h

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace solt_test
{
// Points on a unit sphere, a denser patch, a few exact duplicates and far strays.
inline std::vector<double> DistributedTestCloud(int n, unsigned seed)
{
  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal;
  std::vector<double> xyz;
  for (int i = 0; i < n; ++i)
  {
    double v[3] = { normal(random), normal(random), normal(random) };
    const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (double& c : v)
    {
      c /= length;
    }
    if (i % 5 == 0)
    {
      v[0] = 0.05 * v[0] + 0.95; // the dense patch near (1, 0, 0)
    }
    xyz.insert(xyz.end(), v, v + 3);
  }
  for (int i = 0; i < 8 && n > 8; ++i)
  {
    const std::array<double, 3> copy = { xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2] };
    xyz.insert(xyz.end(), copy.begin(), copy.end()); // exact duplicates
  }
  if (n > 8)
  {
    const double strays[6] = { 40.0, 0.0, 0.0, -3.0, 25.0, 7.0 };
    xyz.insert(xyz.end(), strays, strays + 6);
  }
  return xyz;
}

// The k nearest of point p among all points (p excluded), by (distance, global rank).
inline std::vector<std::int64_t> BruteKNearest(const std::vector<double>& sorted, std::int64_t p, int k)
{
  const std::int64_t n = static_cast<std::int64_t>(sorted.size() / 3);
  std::vector<std::pair<double, std::int64_t>> d;
  for (std::int64_t q = 0; q < n; ++q)
  {
    if (q != p)
    {
      double d2 = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        const double e = sorted[3 * q + c] - sorted[3 * p + c];
        d2 += e * e;
      }
      d.emplace_back(d2, q);
    }
  }
  std::partial_sort(d.begin(), d.begin() + std::min<std::size_t>(k, d.size()), d.end());
  std::vector<std::int64_t> ids;
  for (std::size_t i = 0; i < std::min<std::size_t>(k, d.size()); ++i)
  {
    ids.push_back(d[i].second);
  }
  return ids;
}
} // namespace solt_test

#endif
