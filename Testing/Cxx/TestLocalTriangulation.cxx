// SPDX-License-Identifier: BSD-3-Clause
// Tests of the VTK-free core (Filters/Core/LocalTriangulation), with a brute-force
// k-nearest-neighbour search written here.
#include "AnalyticShapes.h"
#include "BruteForce.h"
#include "LocalTriangulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace
{
solt::Neighborhoods BruteForceKNN(const std::vector<double>& p, int k)
{
  const int n = static_cast<int>(p.size() / 3);
  solt::Neighborhoods nb;
  nb.Offsets.resize(n + 1);
  for (int i = 0; i < n; ++i)
  {
    const auto d = solt_test::BruteForceNeighbors(p, i);
    nb.Offsets[i] = static_cast<std::int64_t>(i) * k;
    for (int j = 0; j < k; ++j)
    {
      nb.Ids.push_back(d[j].second);
    }
  }
  nb.Offsets[n] = static_cast<std::int64_t>(n) * k;
  return nb;
}

double TriangleArea(const std::vector<double>& p, const solt::Index* t)
{
  const double* a = &p[3 * t[0]];
  const double* b = &p[3 * t[1]];
  const double* c = &p[3 * t[2]];
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  return 0.5 * std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
}

std::map<std::pair<int, int>, int> EdgeUse(const solt::LargeVector<solt::Index>& tris)
{
  std::map<std::pair<int, int>, int> use;
  for (std::size_t t = 0; t < tris.size(); t += 3)
  {
    for (int e = 0; e < 3; ++e)
    {
      int a = tris[t + e], b = tris[t + (e + 1) % 3];
      ++use[{ std::min(a, b), std::max(a, b) }];
    }
  }
  return use;
}
}

// An exact grid is co-circular everywhere: the id rule must make all fans agree, so the
// result is exactly the 2 (g-1)^2 right triangles, each proposed by all three fans.
TEST(LocalTriangulation, RegularGridHasNoSliversAndFansAgree)
{
  const int g = 20;
  auto pts = solt_test::PlaneGrid(g, 0.1);
  auto nb = BruteForceKNN(pts, 16);
  solt::LocalTriangulation lt(pts.data(), nullptr, g * g, nb, {});
  lt.Run(true);
  EXPECT_EQ(lt.GetNumberOfTriangles(), 2 * (g - 1) * (g - 1));
  for (std::int64_t t = 0; t < lt.GetNumberOfTriangles(); ++t)
  {
    EXPECT_NEAR(TriangleArea(pts, &lt.GetTriangles()[3 * t]), 0.5 * 0.01, 1e-12);
    EXPECT_EQ(lt.GetMultiplicity()[t], 3);
  }
}

TEST(LocalTriangulation, EveryPointOfASphereIsUsedAndNormalsAreOutward)
{
  auto pts = solt_test::FibonacciSphere(1500);
  const int n = 1500;
  auto nb = BruteForceKNN(pts, 16);
  solt::LocalTriangulation lt(pts.data(), nullptr, n, nb, {});
  lt.Run(true);
  std::vector<int> used(n, 0);
  for (auto v : lt.GetTriangles())
  {
    used[v] = 1;
  }
  EXPECT_EQ(std::count(used.begin(), used.end(), 1), n);
  for (int i = 0; i < n; ++i)
  {
    const double* nn = &lt.GetNormals()[3 * i];
    const double dot = nn[0] * pts[3 * i] + nn[1] * pts[3 * i + 1] + nn[2] * pts[3 * i + 2];
    ASSERT_GT(dot, 0.9) << "point " << i;
  }
  // Triangles are wound like the outward normals.
  for (std::int64_t t = 0; t < lt.GetNumberOfTriangles(); ++t)
  {
    const solt::Index* tri = &lt.GetTriangles()[3 * t];
    const double* a = &pts[3 * tri[0]];
    const double* b = &pts[3 * tri[1]];
    const double* c = &pts[3 * tri[2]];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double w[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    ASSERT_GT(w[0] * a[0] + w[1] * a[1] + w[2] * a[2], 0.0) << "triangle " << t;
  }
}

// Consistency option: with M = 2 a clean closed sphere is (almost) a 2-manifold.
TEST(LocalTriangulation, MinimumMultiplicityTwoClosesTheSphere)
{
  const int n = 2000;
  auto pts = solt_test::FibonacciSphere(n);
  auto nb = BruteForceKNN(pts, 16);
  solt::LocalTriangulationOptions options;
  options.MinimumMultiplicity = 2;
  solt::LocalTriangulation lt(pts.data(), nullptr, n, nb, options);
  lt.Run(false);
  auto use = EdgeUse(lt.GetTriangles());
  std::size_t two = 0;
  for (const auto& e : use)
  {
    two += e.second == 2;
  }
  EXPECT_GE(static_cast<double>(two), 0.99 * use.size())
    << two << " of " << use.size() << " edges have exactly two triangles";
  for (auto m : lt.GetMultiplicity())
  {
    EXPECT_GE(m, 2);
  }
}

// Duplicated points never give zero-area triangles.
TEST(LocalTriangulation, DuplicatesGiveNoDegenerateTriangles)
{
  auto pts = solt_test::PlaneGrid(12, 1.0);
  const std::vector<double> copy = pts;
  pts.insert(pts.end(), copy.begin(), copy.begin() + 3 * 40); // 40 exact duplicates
  const int n = static_cast<int>(pts.size() / 3);
  auto nb = BruteForceKNN(pts, 16);
  solt::LocalTriangulation lt(pts.data(), nullptr, n, nb, {});
  lt.Run(true);
  ASSERT_GT(lt.GetNumberOfTriangles(), 0);
  for (std::int64_t t = 0; t < lt.GetNumberOfTriangles(); ++t)
  {
    EXPECT_GT(TriangleArea(pts, &lt.GetTriangles()[3 * t]), 1e-3);
  }
  std::set<int> used(lt.GetTriangles().begin(), lt.GetTriangles().end());
  EXPECT_EQ(static_cast<int>(used.size()), n) << "every point, duplicates included, is used";
}

// Collinear points have no tangent plane: no triangle, no crash.
TEST(LocalTriangulation, CollinearPointsGiveNoTriangles)
{
  std::vector<double> pts;
  for (int i = 0; i < 50; ++i)
  {
    pts.insert(pts.end(), { 0.1 * i, 0.2 * i, -0.05 * i });
  }
  auto nb = BruteForceKNN(pts, 8);
  solt::LocalTriangulation lt(pts.data(), nullptr, 50, nb, {});
  lt.Run(true);
  EXPECT_EQ(lt.GetNumberOfTriangles(), 0);
  EXPECT_EQ(lt.GetNumberOfDegeneratePoints(), 50);
}
