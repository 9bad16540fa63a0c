// SPDX-License-Identifier: BSD-3-Clause
// Tests of the VTK-free projection of samples onto the local quadrics of denoised points
// (Filters/Core/DenoisingProjection): samples inside a sphere move onto it,
// samples near a cube's edges are not rounded, fixed samples and a zero noise scale move
// nothing, and the result does not depend on how the sample range is split.
#include "AnalyticShapes.h"
#include "DenoisingProjection.h"
#include "Execution.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

namespace
{
double SphereResidual(const double* x)
{
  return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - 1.0;
}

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

template <typename F>
double Rms(const std::vector<double>& xyz, F f)
{
  double sum = 0.0;
  for (std::size_t i = 0; i < xyz.size(); i += 3)
  {
    sum += f(&xyz[i]) * f(&xyz[i]);
  }
  return std::sqrt(sum / (xyz.size() / 3));
}

// n samples at random directions on the sphere of radius r (a facet below the unit sphere
// sits that far inside it).
std::vector<double> ShellSamples(int n, double r, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> s;
  for (int i = 0; i < n; ++i)
  {
    double x[3] = { g(rng), g(rng), g(rng) };
    const double l = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    for (double& c : x)
    {
      s.push_back(r * c / l);
    }
  }
  return s;
}

std::vector<double> Project(const std::vector<double>& points, std::vector<double> samples,
  double noise, const std::vector<std::uint8_t>* fixed = nullptr)
{
  solt::DenoisingProjectionOptions options;
  options.NoiseScale = noise;
  const auto n = static_cast<solt::DenoisingProjection::Index>(points.size() / 3);
  solt::DenoisingProjection p(points.data(), n, options);
  EXPECT_TRUE(p.Run(solt::Execution(), samples.data(), fixed ? fixed->data() : nullptr,
    static_cast<std::int64_t>(samples.size() / 3), 0.0, 1.0));
  return samples;
}
} // namespace

TEST(DenoisingProjection, SamplesInsideASphereMoveOntoIt)
{
  // A sphere of 4,000 points (spacing 0.056) with a residual noise of 0.002 per coordinate;
  // samples 0.004 inside it (deeper than a facet between such points: 0.0004).
  std::vector<double> points = solt_test::FibonacciSphere(4000);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.002);
  for (double& x : points)
  {
    x += noise(rng);
  }
  const auto samples = ShellSamples(2000, 0.996, 4);
  const auto out = Project(points, samples, 0.006);
  const double before = Rms(samples, SphereResidual), after = Rms(out, SphereResidual);
  std::cout << "sphere: sample residual RMS " << before << " -> " << after << "\n";
  EXPECT_LT(after, 0.25 * before); // measured 0.0040 -> 0.00044
}

TEST(DenoisingProjection, CubeEdgesAreNotRounded)
{
  const int g = 21;
  const auto points = solt_test::CubeSurface(g);
  const double spacing = 2.0 / (g - 1);
  // Samples on the faces of the clean cube: every one is exactly on the surface, those
  // within two spacings of an edge see a crease in their kernel.
  std::vector<double> samples;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 3000; ++i)
  {
    double x[3] = { u(rng), u(rng), u(rng) };
    x[i % 3] = (i / 3) % 2 ? 1.0 : -1.0;
    samples.insert(samples.end(), x, x + 3);
  }
  const auto out = Project(points, samples, 0.05 * spacing);
  double worst = 0.0;
  for (std::size_t i = 0; i < out.size(); i += 3)
  {
    worst = std::max(worst, CubeResidual(&out[i]));
  }
  std::cout << "cube: worst distance to the surface after the projection " << worst / spacing
            << " spacings\n";
  EXPECT_LT(worst, 0.1 * spacing); // a rounded edge would move samples by a fraction of one
}

TEST(DenoisingProjection, FixedSamplesAndZeroNoiseScaleMoveNothing)
{
  const auto points = solt_test::FibonacciSphere(1000);
  const auto samples = ShellSamples(500, 0.996, 5);
  EXPECT_TRUE(Project(points, samples, 0.0) == samples);
  const std::vector<std::uint8_t> fixed(samples.size() / 3, 1);
  EXPECT_TRUE(Project(points, samples, 0.006, &fixed) == samples);
  EXPECT_FALSE(Project(points, samples, 0.006) == samples);
}

TEST(DenoisingProjection, SplitRangesGiveTheSameResult)
{
  const auto points = solt_test::FibonacciSphere(2000);
  auto samples = ShellSamples(1000, 0.996, 6);
  const auto whole = Project(points, samples, 0.006);
  solt::DenoisingProjectionOptions options;
  options.NoiseScale = 0.006;
  const auto np = static_cast<solt::DenoisingProjection::Index>(points.size() / 3);
  solt::DenoisingProjection p(points.data(), np, options);
  const auto n = static_cast<std::int64_t>(samples.size() / 3);
  p.Reset(n);
  p.Fit(samples.data(), nullptr, n / 3, n);
  p.Fit(samples.data(), nullptr, 0, n / 3);
  EXPECT_GT(p.Apply(samples.data(), n), 0);
  EXPECT_TRUE(whole == samples);
}
