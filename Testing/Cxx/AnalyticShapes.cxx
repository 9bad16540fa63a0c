// SPDX-License-Identifier: BSD-3-Clause
#include "AnalyticShapes.h"

#include <algorithm>
#include <cmath>
#include <map>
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

Mesh GeodesicSphere(int levels, double r)
{
  Mesh m;
  m.Points = { 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1 };
  m.Triangles = { 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5 };
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> middle;
    auto mid = [&](std::int32_t a, std::int32_t b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = middle.find(key);
      if (it != middle.end())
      {
        return it->second;
      }
      double x[3], n = 0.0;
      for (int j = 0; j < 3; ++j)
      {
        x[j] = 0.5 * (m.Points[3 * a + j] + m.Points[3 * b + j]);
        n += x[j] * x[j];
      }
      n = std::sqrt(n);
      const std::int32_t id = static_cast<std::int32_t>(m.Points.size() / 3);
      for (int j = 0; j < 3; ++j)
      {
        m.Points.push_back(x[j] / n);
      }
      middle.emplace(key, id);
      return id;
    };
    std::vector<std::int32_t> next;
    for (std::size_t t = 0; t < m.Triangles.size(); t += 3)
    {
      const std::int32_t a = m.Triangles[t], b = m.Triangles[t + 1], c = m.Triangles[t + 2];
      const std::int32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.insert(next.end(), { a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca });
    }
    m.Triangles.swap(next);
  }
  for (double& x : m.Points)
  {
    x *= r;
  }
  return m;
}

Mesh CubeMesh()
{
  Mesh m;
  for (int i = 0; i < 8; ++i)
  {
    m.Points.insert(m.Points.end(), { (i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0 });
  }
  // Two triangles per face, counter-clockwise seen from outside.
  m.Triangles = { 0, 2, 3, 0, 3, 1, // z = -1
    4, 5, 7, 4, 7, 6,               // z = +1
    0, 1, 5, 0, 5, 4,               // y = -1
    2, 6, 7, 2, 7, 3,               // y = +1
    0, 4, 6, 0, 6, 2,               // x = -1
    1, 3, 7, 1, 7, 5 };             // x = +1
  return m;
}
}
