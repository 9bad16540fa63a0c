// SPDX-License-Identifier: BSD-3-Clause
#include "AnalyticShapes.h"

#include <cmath>
#include <random>

namespace solt_test
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
}

std::vector<double> FibonacciSphere(int n, double r, double phase)
{
  std::vector<double> p;
  p.reserve(3 * n);
  const double golden = Pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i)
  {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double a = golden * i + 2.0 * Pi * phase;
    p.push_back(r * rho * std::cos(a));
    p.push_back(r * rho * std::sin(a));
    p.push_back(r * z);
  }
  return p;
}

std::vector<double> Torus(int nu, int nv, double R, double r, double offset)
{
  std::vector<double> p;
  p.reserve(3 * nu * nv);
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const double u = 2.0 * Pi * (i + offset) / nu;
      const double v = 2.0 * Pi * (j + 0.5 * (i % 2) + offset) / nv;
      p.push_back((R + r * std::cos(v)) * std::cos(u));
      p.push_back((R + r * std::cos(v)) * std::sin(u));
      p.push_back(r * std::sin(v));
    }
  }
  return p;
}

std::vector<double> CubeSurface(int g)
{
  std::vector<double> p;
  for (int i = 0; i < g; ++i)
  {
    for (int j = 0; j < g; ++j)
    {
      for (int k = 0; k < g; ++k)
      {
        if (i == 0 || j == 0 || k == 0 || i == g - 1 || j == g - 1 || k == g - 1)
        {
          p.push_back(-1.0 + 2.0 * i / (g - 1));
          p.push_back(-1.0 + 2.0 * j / (g - 1));
          p.push_back(-1.0 + 2.0 * k / (g - 1));
        }
      }
    }
  }
  return p;
}

std::vector<double> PlaneGrid(int g, double h)
{
  std::vector<double> p;
  p.reserve(3 * g * g);
  for (int i = 0; i < g; ++i)
  {
    for (int j = 0; j < g; ++j)
    {
      p.push_back(h * i);
      p.push_back(h * j);
      p.push_back(0.0);
    }
  }
  return p;
}

std::vector<double> RandomOnCube(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::uniform_int_distribution<int> face(0, 5);
  std::vector<double> p;
  p.reserve(3 * n);
  for (int i = 0; i < n; ++i)
  {
    const int f = face(rng);
    double x[3] = { uni(rng), uni(rng), uni(rng) };
    x[f / 2] = (f % 2) ? 1.0 : -1.0;
    p.insert(p.end(), x, x + 3);
  }
  return p;
}
}
