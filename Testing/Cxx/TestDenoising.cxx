// SPDX-License-Identifier: BSD-3-Clause
// Tests of the VTK-free denoising core (Filters/Core/Denoising): noise on smooth shapes
// drops, a cube's edges stay sharp, strength 0 and excluded points do not move, and the
// result does not depend on how the point range is split.
#include "AnalyticShapes.h"
#include "Denoising.h"
#include "Execution.h"
#include "PointGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

namespace
{
solt::Neighborhoods KNearest(const std::vector<double>& xyz, int k)
{
  const auto n = static_cast<solt::Index>(xyz.size() / 3);
  solt::PointGrid grid(xyz.data(), n);
  solt::Neighborhoods nbrs;
  nbrs.AllocateFixedRows(n, k);
  for (solt::Index i = 0; i < n; ++i)
  {
    grid.FindKNearest(i, k, nbrs.Ids.data() + static_cast<std::size_t>(i) * k);
  }
  return nbrs;
}

std::vector<double> AddNoise(std::vector<double> xyz, double sigma, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (double& x : xyz)
  {
    x += noise(rng);
  }
  return xyz;
}

// The denoised positions, all iterations run sequentially in one range.
std::vector<double> Denoise(const std::vector<double>& xyz, const solt::DenoisingOptions& options,
  const std::uint8_t* excluded = nullptr, solt::Index* creasePoints = nullptr)
{
  const auto nbrs = KNearest(xyz, 16);
  solt::Denoising d(xyz.data(), static_cast<solt::Index>(xyz.size() / 3), nbrs, excluded, options);
  EXPECT_TRUE(d.Run(solt::Execution(), 0.0, 1.0));
  if (creasePoints)
  {
    *creasePoints = d.GetNumberOfCreasePoints();
  }
  return std::vector<double>(d.GetPositions().begin(), d.GetPositions().end());
}

// RMS of f over the points.
template <typename F>
double Rms(const std::vector<double>& xyz, F f)
{
  double sum = 0.0;
  for (std::size_t i = 0; i < xyz.size(); i += 3)
  {
    const double e = f(&xyz[i]);
    sum += e * e;
  }
  return std::sqrt(sum / (xyz.size() / 3));
}

double SphereResidual(const double* x)
{
  return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - 1.0;
}

// Distance to the surface of the cube [-1, 1]^3 (points near it, inside or outside).
double CubeResidual(const double* x)
{
  const double m = std::max({ std::fabs(x[0]), std::fabs(x[1]), std::fabs(x[2]) });
  if (m < 1.0)
  {
    return 1.0 - m;
  }
  double s = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    const double e = std::max(0.0, std::fabs(x[c]) - 1.0);
    s += e * e;
  }
  return std::sqrt(s);
}

// Distance from x to the nearest of the cube's 12 edge lines, for a point near an edge
// but away from the corners (|third coordinate| < 0.8).
double CubeEdgeDistance(const double* x)
{
  double best = 1e300;
  for (int free = 0; free < 3; ++free)
  {
    const int a = (free + 1) % 3, b = (free + 2) % 3;
    if (std::fabs(x[free]) < 0.8)
    {
      const double da = std::fabs(x[a]) - 1.0, db = std::fabs(x[b]) - 1.0;
      best = std::min(best, std::sqrt(da * da + db * db));
    }
  }
  return best;
}
} // namespace

TEST(Denoising, NoisySphereResidualDrops)
{
  const auto clean = solt_test::FibonacciSphere(4000);
  const double spacing = std::sqrt(4.0 * 3.14159265358979 / 4000);
  const auto noisy = AddNoise(clean, 0.25 * spacing / std::sqrt(3.0), 7);
  const auto out = Denoise(noisy, solt::DenoisingOptions());
  const double before = Rms(noisy, SphereResidual), after = Rms(out, SphereResidual);
  std::cout << "sphere: residual RMS " << before << " -> " << after << "\n";
  EXPECT_LT(after, before / 1.7); // measured 0.0080 -> 0.0037
}

TEST(Denoising, NoisyPlaneResidualDrops)
{
  const auto clean = solt_test::PlaneGrid(40, 1.0);
  const auto noisy = AddNoise(clean, 0.15, 11);
  const auto out = Denoise(noisy, solt::DenoisingOptions());
  // Interior points only: the grid's border has one-sided neighbourhoods.
  auto interior = [](const std::vector<double>& xyz) {
    std::vector<double> r;
    for (std::size_t i = 0; i < xyz.size(); i += 3)
    {
      const double u = xyz[i], v = xyz[i + 1];
      if (u > 3 && u < 36 && v > 3 && v < 36)
      {
        r.insert(r.end(), { u, v, xyz[i + 2] });
      }
    }
    return r;
  };
  auto height = [](const double* x) { return x[2]; };
  const double before = Rms(interior(noisy), height), after = Rms(interior(out), height);
  std::cout << "plane: height RMS " << before << " -> " << after << "\n";
  EXPECT_LT(after, before / 2.5); // measured 0.151 -> 0.051
}

TEST(Denoising, CubeEdgesStaySharp)
{
  const int g = 21;
  const double spacing = 2.0 / (g - 1);
  const auto clean = solt_test::CubeSurface(g);
  const auto noisy = AddNoise(clean, 0.05 * spacing, 5);
  solt::Index creasePoints = 0;
  const auto out = Denoise(noisy, solt::DenoisingOptions(), nullptr, &creasePoints);
  // Points on an edge line of the clean cube, away from the corners: after denoising
  // still on the edge (a rounded edge would pull them inwards by a fraction of a
  // spacing); all points near an edge: closer to the cube than before.
  double worstEdge = 0.0, edgeBefore = 0.0, edgeAfter = 0.0, nearBefore = 0.0, nearAfter = 0.0;
  int onEdge = 0, near = 0;
  for (std::size_t i = 0; i < clean.size(); i += 3)
  {
    const double e = CubeEdgeDistance(&clean[i]);
    if (e < 1e-9)
    {
      worstEdge = std::max(worstEdge, CubeEdgeDistance(&out[i]) / spacing);
      edgeBefore += CubeEdgeDistance(&noisy[i]) / spacing;
      edgeAfter += CubeEdgeDistance(&out[i]) / spacing;
      ++onEdge;
    }
    if (e < 2.5 * spacing)
    {
      nearBefore += std::pow(CubeResidual(&noisy[i]), 2);
      nearAfter += std::pow(CubeResidual(&out[i]), 2);
      ++near;
    }
  }
  std::cout << "cube: " << creasePoints << " crease points; " << onEdge
            << " edge points, worst distance to the edge " << worstEdge
            << " spacings, mean " << edgeBefore / onEdge << " -> " << edgeAfter / onEdge
            << "; near-edge RMS " << std::sqrt(nearBefore / near) << " -> "
            << std::sqrt(nearAfter / near) << "\n";
  ASSERT_GT(onEdge, 0);
  EXPECT_GT(creasePoints, 0);
  // A rounded edge would pull its points a fraction of a spacing inwards; here they stay
  // within the noise (sigma 0.05 spacing per coordinate) of the edge.
  EXPECT_LT(worstEdge, 0.25);
  EXPECT_LE(edgeAfter, edgeBefore);
  EXPECT_LT(nearAfter, 0.5 * nearBefore);
}

TEST(Denoising, CleanCubeBarelyMoves)
{
  const int g = 21;
  const double spacing = 2.0 / (g - 1);
  const auto clean = solt_test::CubeSurface(g);
  const auto out = Denoise(clean, solt::DenoisingOptions());
  double worst = 0.0;
  for (std::size_t i = 0; i < clean.size(); i += 3)
  {
    const double d[3] = { out[i] - clean[i], out[i + 1] - clean[i + 1], out[i + 2] - clean[i + 2] };
    if (CubeEdgeDistance(&clean[i]) < 1e300) // away from the corners
    {
      worst = std::max(worst, std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / spacing);
    }
  }
  std::cout << "clean cube: largest move away from the corners " << worst << " spacings\n";
  EXPECT_LT(worst, 0.02);
}

TEST(Denoising, StrayNeighbourDoesNotPullTheFit)
{
  auto xyz = solt_test::PlaneGrid(20, 1.0);
  const std::size_t stray = 3 * (10 * 20 + 10);
  xyz[stray + 2] = 3.0; // 3 spacings above the plane
  solt::DenoisingOptions options;
  options.Iterations = 1;
  const auto out = Denoise(xyz, options);
  double worst = 0.0;
  for (std::size_t i = 0; i < xyz.size(); i += 3)
  {
    const double du = xyz[i] - xyz[stray], dv = xyz[i + 1] - xyz[stray + 1];
    if (i != stray && du * du + dv * dv < 4.5 * 4.5 && std::fabs(xyz[i]) > 4 &&
      std::fabs(xyz[i]) < 15)
    {
      worst = std::max(worst, std::fabs(out[i + 2]));
    }
  }
  std::cout << "stray neighbour: largest height of its neighbours after the fit " << worst << "\n";
  EXPECT_LT(worst, 0.02);
}

TEST(Denoising, StrengthZeroMovesNothing)
{
  const auto noisy = AddNoise(solt_test::FibonacciSphere(1000), 0.01, 3);
  solt::DenoisingOptions options;
  options.Strength = 0.0;
  const auto out = Denoise(noisy, options);
  EXPECT_TRUE(out == noisy);
}

TEST(Denoising, StrengthCapsTheMove)
{
  const auto noisy = AddNoise(solt_test::FibonacciSphere(2000), 0.02, 3);
  const double spacing = std::sqrt(4.0 * 3.14159265358979 / 2000);
  solt::DenoisingOptions options;
  options.Strength = 0.1;
  const auto nbrs = KNearest(noisy, 16);
  solt::Denoising d(noisy.data(), 2000, nbrs, nullptr, options);
  ASSERT_TRUE(d.Run(solt::Execution(), 0.0, 1.0));
  double worst = 0.0;
  for (solt::Index p = 0; p < 2000; ++p)
  {
    worst = std::max(worst, d.GetDisplacement(p));
  }
  // The cap is 0.1 local spacings (about the mean spacing here, up to its variation).
  EXPECT_GT(worst, 0.0);
  EXPECT_LT(worst, 0.1 * 1.5 * spacing);
}

TEST(Denoising, ExcludedPointsNeitherMoveNorCount)
{
  auto xyz = AddNoise(solt_test::PlaneGrid(20, 1.0), 0.1, 9);
  const std::size_t stray = 3 * (10 * 20 + 10);
  auto lifted = xyz;
  lifted[stray + 2] = 2.0;
  std::vector<std::uint8_t> excluded(400, 0);
  excluded[stray / 3] = 1;
  const auto reference = Denoise(xyz, solt::DenoisingOptions(), excluded.data());
  const auto out = Denoise(lifted, solt::DenoisingOptions(), excluded.data());
  EXPECT_EQ(out[stray + 2], 2.0);
  // The same neighbourhoods (the lifted point is excluded from both fits): the same result.
  const auto a = KNearest(xyz, 16), b = KNearest(lifted, 16);
  if (std::equal(a.Ids.begin(), a.Ids.end(), b.Ids.begin()))
  {
    for (std::size_t i = 0; i < xyz.size(); ++i)
    {
      if (i / 3 != stray / 3)
      {
        EXPECT_EQ(out[i], reference[i]) << i;
      }
    }
  }
}

TEST(Denoising, SplitRangesGiveTheSameResult)
{
  const int g = 15;
  const auto noisy = AddNoise(solt_test::CubeSurface(g), 0.01, 2);
  const auto n = static_cast<solt::Index>(noisy.size() / 3);
  const auto nbrs = KNearest(noisy, 16);
  solt::DenoisingOptions options;
  solt::Denoising whole(noisy.data(), n, nbrs, nullptr, options);
  solt::Denoising split(noisy.data(), n, nbrs, nullptr, options);
  ASSERT_TRUE(whole.Run(solt::Execution(), 0.0, 1.0));
  for (int it = 0; it < split.GetNumberOfIterations(); ++it)
  {
    for (solt::Index b = n; b > 0; b -= 37) // backwards, in ranges of 37
    {
      split.ComputeNormals(std::max<solt::Index>(0, b - 37), b);
    }
    split.EstimateNoise();
    for (solt::Index b = n; b > 0; b -= 37)
    {
      split.FitPoints(std::max<solt::Index>(0, b - 37), b);
    }
    split.FinishIteration();
  }
  EXPECT_TRUE(whole.GetPositions() == split.GetPositions());
}
