// SPDX-License-Identifier: BSD-3-Clause
// Tests of the VTK-free core (Filters/Core/LocalTriangulation), with a brute-force
// k-nearest-neighbour search written here.
#include "AnalyticShapes.h"
#include "BruteForce.h"
#include "DelaunayFan.h"
#include "LocalTriangulation.h"
#include "Vector3.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <vector>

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

// The merge's emission in ranges of buckets (PrepareTriangleOffsets, AdvanceEmission before
// each range; the proposals of the ranges emitted before give their pages back) writes the
// same triangles and multiplicities as the emission in one go, also with the rows compacted
// to the rings (Neighborhoods::CompactRows) and ranges of uneven sizes, one of them empty.
TEST(LocalTriangulation, EmissionInRangesGivesTheSameTriangles)
{
  const int n = 4000;
  const auto pts = solt_test::FibonacciSphere(n);
  auto whole = BruteForceKNN(pts, 16);
  solt::LocalTriangulation one(pts.data(), nullptr, n, whole, {});
  one.Run(false);
  ASSERT_GT(one.GetNumberOfTriangles(), n);

  auto rows = BruteForceKNN(pts, 16);
  solt::LocalTriangulation ranged(pts.data(), nullptr, n, rows, {});
  ranged.ComputeTangentPlanes(0, n);
  ranged.RefitTangentPlanes(0, n);
  ranged.SeparateSheets(0, n);
  ranged.BuildFans(0, n);
  ranged.WidenOpenFans(0, ranged.CollectOpenFans());
  ranged.ComputeGuardLengths(0, n);
  ranged.GuardFans(0, n);
  ranged.ApplySheetNormals(0, n);
  ranged.ReleaseFanBuffers();
  ranged.CompactNeighborRows();
  ranged.CountProposals(0, n);
  ranged.PrepareProposalBuckets();
  ranged.FillProposals(0, n);
  ranged.SortProposalBuckets(0, n);
  ranged.PrepareTriangleOffsets();
  const solt::Index ends[] = { 1, 1000, 1000, 2500, 3999, n };
  solt::Index begin = 0;
  for (const solt::Index end : ends)
  {
    ranged.AdvanceEmission(end);
    ranged.EmitTriangles(begin, end);
    begin = end;
  }
  ranged.ReleaseProposals();
  EXPECT_TRUE(ranged.GetTriangles() == one.GetTriangles());
  EXPECT_TRUE(ranged.GetMultiplicity() == one.GetMultiplicity());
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

namespace
{
// The fan of steps 3-4 written plainly, with std::atan2 for every angle: what DelaunayFan
// must reproduce exactly (its angles are atan2's only near a decision). No two
// neighbours coincide in these tests, so SeparateCoincident does nothing.
int ReferenceFan(const std::vector<double>& pts, const std::vector<int>& ids,
  const double* normal, double h, solt::Index center, solt::Index* ring, std::uint64_t* closedOut)
{
  struct C
  {
    double X, Y, A, D;
    int Id;
  };
  const double pi = 3.14159265358979323846;
  double u[3], v[3];
  solt::vector3::TangentBasis(normal, u, v);
  const double* xp = &pts[3 * static_cast<std::size_t>(center)];
  std::vector<C> c;
  for (int id : ids)
  {
    double d[3];
    solt::vector3::Sub(&pts[3 * static_cast<std::size_t>(id)], xp, d);
    const double x = solt::vector3::Dot(d, u) / h, y = solt::vector3::Dot(d, v) / h;
    c.push_back({ x, y, std::atan2(y, x), std::sqrt(solt::vector3::Dot(d, d)), id });
  }
  std::stable_sort(c.begin(), c.end(),
    [](const C& a, const C& b) { return a.A < b.A || (a.A == b.A && a.D < b.D); });
  std::vector<C> o;
  for (const C& e : c)
  {
    if (!o.empty() && e.A - o.back().A <= 1e-9)
    {
      if (e.D < o.back().D)
      {
        o.back() = e;
      }
      continue;
    }
    o.push_back(e);
  }
  if (o.size() > 1 && o[0].A + 2 * pi - o.back().A <= 1e-9)
  {
    o[0].D < o.back().D ? o.pop_back() : (void)o.erase(o.begin());
  }
  const int m = static_cast<int>(o.size());
  if (m < 2)
  {
    return 0;
  }
  auto wedge = [pi](double a, double b) {
    double w = b - a;
    while (w <= 0.0)
    {
      w += 2 * pi;
    }
    return w;
  };
  std::vector<int> prev(m), next(m), stack(m);
  std::vector<char> alive(m, 1), closed(m);
  for (int i = 0; i < m; ++i)
  {
    prev[i] = (i + m - 1) % m;
    next[i] = (i + 1) % m;
    closed[i] = wedge(o[i].A, o[next[i]].A) < solt::LocalTriangulation::MaxWedgeAngle;
    stack[i] = i;
  }
  int live = m;
  while (!stack.empty() && live > 2)
  {
    const int j = stack.back();
    stack.pop_back();
    const int ia = prev[j], ic = next[j];
    if (!alive[j] || !closed[ia] || !closed[j] || ia == ic || wedge(o[ia].A, o[ic].A) >= pi)
    {
      continue;
    }
    const C &A = o[ia], &B = o[j], &Cc = o[ic];
    if (!((B.X - A.X) * (Cc.Y - A.Y) - (B.Y - A.Y) * (Cc.X - A.X) > 0.0))
    {
      continue;
    }
    const double la = A.X * A.X + A.Y * A.Y, lb = B.X * B.X + B.Y * B.Y,
                 lc = Cc.X * Cc.X + Cc.Y * Cc.Y;
    const double det = A.X * (B.Y * lc - lb * Cc.Y) - A.Y * (B.X * lc - lb * Cc.X) +
      la * (B.X * Cc.Y - B.Y * Cc.X);
    const double l = std::max(la, std::max(lb, lc));
    const bool flip = std::fabs(det) <= 1e-10 * l * l
      ? std::min(A.Id, Cc.Id) < std::min<int>(center, B.Id)
      : det < 0.0;
    if (flip)
    {
      alive[j] = 0;
      --live;
      next[ia] = ic;
      prev[ic] = ia;
      closed[ia] = 1;
      stack.push_back(ia);
      stack.push_back(ic);
    }
  }
  int first = 0;
  while (!alive[first])
  {
    ++first;
  }
  int count = 0;
  std::uint64_t bits = 0;
  for (int i = first;;)
  {
    ring[count] = o[i].Id;
    bits |= closed[i] ? std::uint64_t(1) << count : 0;
    ++count;
    i = next[i];
    if (i == first)
    {
      break;
    }
  }
  *closedOut = bits;
  return count;
}
}

// DelaunayFan decides on approximate angles and falls back to atan2 near every
// threshold: on fans made to sit on those thresholds (wedges of exactly 3/4 pi and pi
// give or take 1e-12 .. 1e-7 rad, neighbours on one ray or 1e-10 .. 1e-6 rad apart,
// neighbours across the -pi/pi cut, grids, up to 40 neighbours) its rings and closed
// wedges must be exactly those of the plain atan2 fan.
TEST(DelaunayFan, SameRingsAsWithAtan2Everywhere)
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double pi = 3.14159265358979323846;
  const double normal[3] = { 0.0, 0.0, 1.0 };
  double u[3], v[3];
  solt::vector3::TangentBasis(normal, u, v);
  const double nearThreshold[] = { 0.75 * pi, pi, 0.0, -pi, 0.5 * pi };
  const double offsets[] = { 0.0, 1e-12, -1e-12, 1e-9, -1e-9, 2e-9, 1e-7, -1e-7, 1e-6, 3e-6 };
  solt::DelaunayFan fan;
  int fans = 0, differences = 0;
  for (int trial = 0; trial < 4000; ++trial)
  {
    const int k = trial % 10 == 0 ? 40 : 3 + static_cast<int>(unit(rng) * 14);
    std::vector<double> angles;
    for (int i = 0; i < k; ++i)
    {
      const double kind = unit(rng);
      double a;
      if (kind < 0.3 && !angles.empty())
      {
        // At a threshold from an earlier neighbour, or on its ray.
        const double base = angles[static_cast<std::size_t>(unit(rng) * angles.size())];
        a = base + nearThreshold[static_cast<int>(unit(rng) * 5)] +
          offsets[static_cast<int>(unit(rng) * 10)];
      }
      else if (kind < 0.4)
      {
        a = pi + offsets[static_cast<int>(unit(rng) * 10)]; // across the cut
      }
      else if (kind < 0.5)
      {
        a = 0.25 * pi * static_cast<int>(unit(rng) * 8); // a grid's directions
      }
      else
      {
        a = 2 * pi * unit(rng);
      }
      angles.push_back(a);
    }
    // Points at these angles (distances 0.2 .. 1, some on a grid), ids in random order.
    std::vector<double> pts = { 0.0, 0.0, 0.0 };
    std::vector<int> ids;
    for (int i = 0; i < k; ++i)
    {
      const double r = trial % 7 == 0 ? 0.5 * (1 + i % 2) : 0.2 + 0.8 * unit(rng);
      const double x = r * std::cos(angles[i]), y = r * std::sin(angles[i]);
      for (int c = 0; c < 3; ++c)
      {
        pts.push_back(x * u[c] + y * v[c]);
      }
      ids.push_back(i + 1);
    }
    std::shuffle(ids.begin(), ids.end(), rng);
    // Same ray and same distance would be a duplicate: keep the inputs apart.
    bool apart = true;
    for (int i = 1; apart && i <= k; ++i)
    {
      for (int j = i + 1; apart && j <= k; ++j)
      {
        double d[3];
        solt::vector3::Sub(&pts[3 * i], &pts[3 * j], d);
        apart = solt::vector3::Dot(d, d) > 1e-8;
      }
    }
    if (!apart)
    {
      continue;
    }
    double h = 0.0;
    fan.Clear();
    for (int id : ids)
    {
      double d[3];
      solt::vector3::Sub(&pts[3 * id], &pts[0], d);
      fan.Add(id, std::sqrt(solt::vector3::Dot(d, d)));
      h = std::max(h, std::sqrt(solt::vector3::Dot(d, d)));
    }
    solt::Index ring[64], expected[64];
    std::uint64_t closed = 0, expectedClosed = 0;
    int m = 0;
    fan.Project(pts.data(), pts.data(), normal, h, 1e-6);
    fan.SeparateCoincident(pts.data(), h, 1e-6);
    if (fan.SortCounterClockwise() >= 2)
    {
      fan.LinkRing(solt::LocalTriangulation::MaxWedgeAngle);
      fan.FlipToDelaunay(0);
      m = fan.WriteRing(ring, &closed);
    }
    const int me = ReferenceFan(pts, ids, normal, h, 0, expected, &expectedClosed);
    ++fans;
    const bool same = m == me && closed == expectedClosed && std::equal(ring, ring + m, expected);
    differences += !same;
    EXPECT_TRUE(same) << "trial " << trial << ": ring of " << m << " vs " << me;
  }
  EXPECT_GT(fans, 3000);
  EXPECT_EQ(differences, 0);
}
