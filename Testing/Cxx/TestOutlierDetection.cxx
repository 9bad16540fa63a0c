// SPDX-License-Identifier: BSD-3-Clause
// Tests of the VTK-free outlier scoring (Filters/Core/OutlierDetection) and of its use by
// LocalTriangulation (exclusion, triangle guard, small components).
#include "AnalyticShapes.h"
#include "LocalTriangulation.h"
#include "OutlierDetection.h"
#include "PointGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

namespace
{
constexpr int K = 16;

solt::Neighborhoods KNearest(const std::vector<double>& xyz)
{
  const solt::Index n = static_cast<solt::Index>(xyz.size() / 3);
  solt::PointGrid grid(xyz.data(), n);
  solt::Neighborhoods nbrs;
  nbrs.AllocateFixedRows(n, K);
  for (solt::Index i = 0; i < n; ++i)
  {
    solt::Index* row = nbrs.Ids.data() + static_cast<std::size_t>(i) * K;
    solt::PadRow(i, n, grid.FindKNearest(i, K, row), K, row);
  }
  return nbrs;
}

// A unit sphere sample with `count` points uniform in [-1.6, 1.6]^3 appended, each at
// least `gap` from the sphere.
std::vector<double> SphereWithBoxOutliers(int sphere, int count, double gap, unsigned seed)
{
  std::vector<double> xyz = solt_test::FibonacciSphere(sphere);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.6, 1.6);
  for (int added = 0; added < count;)
  {
    const double p[3] = { uni(rng), uni(rng), uni(rng) };
    if (std::fabs(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1.0) > gap)
    {
      xyz.insert(xyz.end(), p, p + 3);
      ++added;
    }
  }
  return xyz;
}

// The full pipeline of vtkSOLTSurface on the core: planes, scores, exclusion, fans,
// guard, merge, small components.
struct Pipeline
{
  std::vector<double> XYZ;
  solt::Neighborhoods Nbrs;
  solt::LocalTriangulation LT;
  solt::OutlierDetection Outliers;

  // isolated: also the isolated small pieces (as vtkSOLTSurface: at most min(4k, n/200)
  // vertices, the k nearest from a grid); steep: then the pieces bridged by steep edges
  // and the spike apexes (as SOLTRemoveSmallComponents).
  Pipeline(
    std::vector<double> xyz, bool remove, double guard, bool isolated = true, bool steep = true)
    : XYZ(std::move(xyz))
    , Nbrs(KNearest(this->XYZ))
    , LT(this->XYZ.data(), nullptr, this->Size(), this->Nbrs, Options(guard))
    , Outliers(this->XYZ.data(), this->LT.GetNormals().data(), this->Size(), this->Nbrs, {})
  {
    const solt::Index n = this->Size();
    this->LT.ComputeTangentPlanes(0, n);
    this->Outliers.Run();
    if (remove)
    {
      this->LT.ExcludePoints(this->Outliers.GetOutlierFlags().data());
      this->LT.RefitTangentPlanes(0, n);
    }
    this->LT.BuildFans(0, n);
    this->LT.ComputeGuardLengths(0, n);
    this->LT.GuardFans(0, n);
    this->LT.CountProposals(0, n);
    this->LT.PrepareProposalBuckets();
    this->LT.FillProposals(0, n);
    this->LT.SortProposalBuckets(0, n);
    this->LT.PrepareTriangles();
    this->LT.EmitTriangles(0, n);
    this->LT.ReleaseProposals();
    if (remove)
    {
      const auto sparse = this->Outliers.GetSparsePoints();
      solt::PointGrid grid(this->XYZ.data(), n);
      const solt::CandidateSearch search = [&grid](solt::Index p, int k, solt::Index* ids) {
        return grid.FindKNearest(p, k, ids);
      };
      solt::LocalTriangulation::PieceTest test;
      if (isolated)
      {
        test = [&](const solt::Index* members, std::size_t m,
                 const std::function<bool(solt::Index)>& inLarger) {
          return this->Outliers.IsIsolatedPiece(members, m, search, inLarger);
        };
      }
      const int limit = std::min<int>(4 * K, static_cast<int>(n / 200));
      this->LT.RemoveSmallComponents(
        K, sparse.data(), this->Outliers.GetMutableOutlierFlags(), limit, test);
      if (steep)
      {
        this->RemoveSteep(limit);
      }
    }
  }

  // FlagSteepBridgedPieces, then FlagSpikeApexes, each followed by RemoveTrianglesOf.
  void RemoveSteep(int limit)
  {
    std::vector<std::uint8_t> drop(static_cast<std::size_t>(this->Size()), 0);
    const double* normals = this->LT.GetNormals().data();
    const double* scales = this->LT.GetLengthScales().data();
    auto count = [this] { return static_cast<std::size_t>(this->LT.GetNumberOfTriangles()); };
    this->Bridged = this->Outliers.FlagSteepBridgedPieces(
      this->LT.GetTriangles().data(), count(), normals, scales, limit, drop.data());
    this->LT.RemoveTrianglesOf(drop.data());
    this->Apexes = this->Outliers.FlagSpikeApexes(
      this->LT.GetTriangles().data(), count(), normals, scales, drop.data());
    this->LT.RemoveTrianglesOf(drop.data());
    for (std::size_t p = 0; p < drop.size(); ++p)
    {
      this->Outliers.GetMutableOutlierFlags()[p] |= drop[p];
    }
  }
  solt::Index Bridged = 0, Apexes = 0;

  solt::Index Size() const { return static_cast<solt::Index>(this->XYZ.size() / 3); }
  static solt::LocalTriangulationOptions Options(double guard)
  {
    solt::LocalTriangulationOptions o;
    o.TriangleGuard = guard;
    return o;
  }
  double Radius(solt::Index p) const
  {
    const double* x = &this->XYZ[3 * static_cast<std::size_t>(p)];
    return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  }
};
}

//------------------------------------------------------------------------------
TEST(OutlierDetection, BoxOutliersAroundASphereAreFlaggedAndNoTriangleUsesThem)
{
  const int sphere = 4000, injected = 80;
  Pipeline run(SphereWithBoxOutliers(sphere, injected, 0.15, 7), true, 2.5);
  const auto& flags = run.Outliers.GetOutlierFlags();
  int flaggedInliers = 0, far = 0, flaggedFar = 0;
  for (solt::Index p = 0; p < run.Size(); ++p)
  {
    // 0.3 is 5 spacings; the nearer ones are left to the guard (checked below).
    const bool isFar = p >= sphere && std::fabs(run.Radius(p) - 1.0) > 0.3;
    far += isFar;
    flaggedFar += isFar && flags[p];
    flaggedInliers += p < sphere && flags[p];
  }
  EXPECT_GT(far, injected / 2);
  EXPECT_EQ(flaggedFar, far) << "every injected point 5 spacings or more off the sphere";
  EXPECT_LT(flaggedInliers, sphere / 1000) << "fewer than 0.1% of the sphere's points";
  const auto& tris = run.LT.GetTriangles();
  ASSERT_GT(tris.size(), 0u);
  double farthest = 0.0;
  for (const solt::Index v : tris)
  {
    ASSERT_EQ(flags[v], 0) << "an outlier is a triangle vertex";
    farthest = std::max(farthest, std::fabs(run.Radius(v) - 1.0));
  }
  EXPECT_LT(farthest, 1e-9) << "every triangle vertex lies on the sphere (the injected "
                                "points not flagged are kept out by the triangle guard)";
}

// Sampling density that changes 3x across a plane is no reason to flag points (the
// local distance ratio compares a point with its own neighbours).
TEST(OutlierDetection, UnevenDensityIsNotFlagged)
{
  std::vector<double> xyz;
  for (int i = 0; i < 40; ++i)
  {
    for (int j = 0; j < 40; ++j)
    {
      xyz.insert(xyz.end(), { i * 0.03, j * 0.03 + 0.0005 * (i % 3), 0.0 });
      if (i < 20)
      {
        continue;
      }
      // the right half gets 8 extra points per cell (3x denser)
      for (int a = 0; a < 3; ++a)
      {
        for (int b = 0; b < 3; ++b)
        {
          if (a || b)
          {
            xyz.insert(xyz.end(), { i * 0.03 + a * 0.01, j * 0.03 + b * 0.01, 0.0 });
          }
        }
      }
    }
  }
  Pipeline run(xyz, true, 2.5);
  EXPECT_EQ(run.Outliers.GetNumberOfOutliers(), 0);
}

// Scanner ghosts: copies of 20-point patches of a sphere displaced 4-7 spacings along
// the normal (out and in). Dense enough to look like surface to their own points, they
// triangulate among themselves; the isolated-piece rule removes them, and only them.
TEST(OutlierDetection, GhostPatchesAreIsolatedPiecesAndRemoved)
{
  constexpr int sphere = 6000, patches = 6, patchSize = 20; // spacing about 0.046
  std::vector<double> xyz = solt_test::FibonacciSphere(sphere);
  const solt::PointGrid grid(xyz.data(), sphere);
  std::vector<double> ghosts;
  std::mt19937 rng(7);
  for (int g = 0; g < patches; ++g)
  {
    solt::Index ids[patchSize];
    ids[0] = static_cast<solt::Index>(rng() % sphere);
    grid.FindKNearest(ids[0], patchSize - 1, ids + 1);
    const double scale = g % 2 ? 0.7 : 1.2 + 0.05 * g; // 4-7 spacings in or out
    for (solt::Index id : ids)
    {
      const double* x = &xyz[3 * static_cast<std::size_t>(id)];
      ghosts.insert(ghosts.end(), { scale * x[0], scale * x[1], scale * x[2] });
    }
  }
  xyz.insert(xyz.end(), ghosts.begin(), ghosts.end());
  auto ghostsInTriangles = [](const Pipeline& run) {
    std::vector<std::uint8_t> seen(run.XYZ.size() / 3, 0);
    int used = 0;
    for (solt::Index v : run.LT.GetTriangles())
    {
      used += v >= sphere && !seen[v] ? 1 : 0;
      seen[v] = 1;
    }
    return used;
  };
  Pipeline without(xyz, true, 3.0, false);
  EXPECT_GT(ghostsInTriangles(without), patches * patchSize / 2)
    << "without the isolated-piece rule the ghosts keep their triangles";
  Pipeline run(xyz, true, 3.0);
  EXPECT_EQ(ghostsInTriangles(run), 0);
  const auto& flags = run.Outliers.GetOutlierFlags();
  for (solt::Index p = 0; p < run.Size(); ++p)
  {
    EXPECT_EQ(flags[p], p >= sphere ? 1 : 0) << "point " << p;
  }
}

// A cloud of many small separate parts (200 spheres of 30 points, each isolated and
// below the vertex limit) is not one surface with debris: nothing is flagged.
TEST(OutlierDetection, ManySmallPartsAreKept)
{
  std::vector<double> xyz;
  const std::vector<double> ball = solt_test::FibonacciSphere(30, 0.2);
  for (int part = 0; part < 200; ++part)
  {
    const double dx = 2.0 * (part % 20), dy = 2.0 * (part / 20);
    for (std::size_t i = 0; i < ball.size(); i += 3)
    {
      xyz.insert(xyz.end(), { ball[i] + dx, ball[i + 1] + dy, ball[i + 2] });
    }
  }
  Pipeline run(xyz, true, 3.0);
  EXPECT_EQ(run.Outliers.GetNumberOfOutliers(), 0);
  std::vector<std::uint8_t> used(run.XYZ.size() / 3, 0);
  for (solt::Index v : run.LT.GetTriangles())
  {
    used[v] = 1;
  }
  EXPECT_EQ(std::count(used.begin(), used.end(), 1), static_cast<std::ptrdiff_t>(used.size()));
}

//------------------------------------------------------------------------------
// Small clusters of ghosts 5 spacings above a plane: their mutual distances are small,
// but most of their neighbours are plane points whose planes pass far from them.
TEST(OutlierDetection, SmallGhostClustersAreFlagged)
{
  std::vector<double> xyz = solt_test::PlaneGrid(40, 0.025);
  const solt::Index plane = static_cast<solt::Index>(xyz.size() / 3);
  const double centres[3][2] = { { 0.3, 0.3 }, { 0.6, 0.5 }, { 0.4, 0.8 } };
  for (const auto& c : centres)
  {
    for (int m = 0; m < 4; ++m)
    {
      xyz.insert(xyz.end(), { c[0] + 0.01 * (m % 2), c[1] + 0.01 * (m / 2), 0.125 });
    }
  }
  Pipeline run(xyz, true, 2.5);
  const auto& flags = run.Outliers.GetOutlierFlags();
  for (solt::Index p = 0; p < run.Size(); ++p)
  {
    EXPECT_EQ(flags[p], p >= plane ? 1 : 0) << "point " << p;
  }
}

// Without the rejection, the triangle guard alone keeps the long triangles of a stray
// point out; off, they are there.
TEST(OutlierDetection, TriangleGuardRejectsLongTriangles)
{
  std::vector<double> xyz = solt_test::PlaneGrid(30, 0.1);
  xyz.insert(xyz.end(), { 1.45, 1.45, 0.3 }); // 3 spacings above the plane
  const solt::Index stray = static_cast<solt::Index>(xyz.size() / 3 - 1);
  auto longest = [](const Pipeline& run) {
    double worst = 0.0;
    const auto& t = run.LT.GetTriangles();
    for (std::size_t i = 0; i < t.size(); i += 3)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double* a = &run.XYZ[3 * static_cast<std::size_t>(t[i + c])];
        const double* b = &run.XYZ[3 * static_cast<std::size_t>(t[i + (c + 1) % 3])];
        worst = std::max(worst, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
      }
    }
    return worst;
  };
  Pipeline off(xyz, false, 0.0);
  Pipeline on(xyz, false, 2.5);
  EXPECT_EQ(off.LT.GetNumberOfRejectedTriangles(), 0);
  EXPECT_GT(longest(off), 0.29) << "the stray point is joined to the plane";
  EXPECT_GT(on.LT.GetNumberOfRejectedTriangles(), 0);
  EXPECT_LE(longest(on), 2.5 * 0.1 + 1e-9);
  for (const solt::Index v : on.LT.GetTriangles())
  {
    EXPECT_NE(v, stray);
  }
}

// A clean sphere loses nothing, with or without the guard, and the guard rejects
// nothing there: the triangles are those of the plain triangulation.
TEST(OutlierDetection, CleanSphereKeepsEveryTriangle)
{
  const auto xyz = solt_test::FibonacciSphere(3000);
  Pipeline plain(xyz, false, 0.0);
  Pipeline guarded(xyz, true, 2.5);
  EXPECT_EQ(guarded.Outliers.GetNumberOfOutliers(), 0);
  EXPECT_EQ(guarded.LT.GetNumberOfRejectedTriangles(), 0);
  EXPECT_EQ(plain.LT.GetTriangles(), guarded.LT.GetTriangles());
}

//------------------------------------------------------------------------------
// Strays about two spacings off a sphere (below the plane-residual limit, so the score
// keeps them) are the apexes of spikes on the surface points under them, and ghost
// patches one to two spacings off are bridged to the sphere by steep edges only: both
// are flagged and lose their triangles, and no sphere point is flagged.
TEST(OutlierDetection, SpikeApexesAndSteepBridgedPatchesAreFlagged)
{
  constexpr int sphere = 6000, strays = 30, patches = 4, patchSize = 25; // spacing 0.046
  std::vector<double> xyz = solt_test::FibonacciSphere(sphere);
  const solt::PointGrid grid(xyz.data(), sphere);
  std::mt19937 rng(11);
  std::vector<double> added;
  for (int s = 0; s < strays; ++s)
  {
    const double* x = &xyz[3 * static_cast<std::size_t>(rng() % sphere)];
    const double scale = 1.08 + 0.01 * (s % 3);
    added.insert(added.end(), { scale * x[0], scale * x[1], scale * x[2] });
  }
  for (int g = 0; g < patches; ++g)
  {
    solt::Index ids[patchSize];
    ids[0] = static_cast<solt::Index>(rng() % sphere);
    grid.FindKNearest(ids[0], patchSize - 1, ids + 1);
    const double scale = g % 2 ? 0.93 : 1.07;
    for (solt::Index id : ids)
    {
      const double* x = &xyz[3 * static_cast<std::size_t>(id)];
      added.insert(added.end(), { scale * x[0], scale * x[1], scale * x[2] });
    }
  }
  xyz.insert(xyz.end(), added.begin(), added.end());
  auto injectedInTriangles = [](const Pipeline& run) {
    std::vector<std::uint8_t> seen(run.XYZ.size() / 3, 0);
    int used = 0;
    for (solt::Index v : run.LT.GetTriangles())
    {
      used += v >= sphere && !seen[v] ? 1 : 0;
      seen[v] = 1;
    }
    return used;
  };
  Pipeline before(xyz, true, 3.0, true, false);
  const int usedBefore = injectedInTriangles(before);
  ASSERT_GT(usedBefore, strays) << "the score and the isolated pieces leave many in";
  Pipeline run(xyz, true, 3.0);
  EXPECT_GT(run.Bridged, 0);
  EXPECT_GT(run.Apexes, 0);
  EXPECT_LT(2 * injectedInTriangles(run), usedBefore) << "most of them lose their triangles";
  const auto& flags = run.Outliers.GetOutlierFlags();
  for (solt::Index p = 0; p < sphere; ++p)
  {
    EXPECT_EQ(flags[p], 0) << "sphere point " << p;
  }
  for (solt::Index v : run.LT.GetTriangles())
  {
    EXPECT_EQ(flags[v], 0) << "a flagged point is a triangle vertex";
  }
}

//------------------------------------------------------------------------------
// The cloud-wide term: points filling a volume (uniform in a cube, Gaussian blob) are all
// flagged; a sphere with Gaussian noise of 0.3 spacings and two jittered planes 1.5
// spacings apart (a thin wall: its neighbourhoods straddle both sheets) are not.
namespace
{
solt::OutlierDetection Scored(const std::vector<double>& xyz, solt::Neighborhoods& nbrs,
  std::vector<double>& normals)
{
  const solt::Index n = static_cast<solt::Index>(xyz.size() / 3);
  solt::LocalTriangulation lt(xyz.data(), nullptr, n, nbrs, {});
  lt.ComputeTangentPlanes(0, n);
  normals.assign(lt.GetNormals().begin(), lt.GetNormals().end());
  solt::OutlierDetection d(xyz.data(), normals.data(), n, nbrs, {});
  d.Run();
  return d;
}

std::vector<double> TwoJitteredPlanes(int g, double gap, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<double> xyz;
  for (const double z : { 0.0, gap })
  {
    for (int i = 0; i < g * g; ++i)
    {
      xyz.insert(xyz.end(), { i % g + jitter(rng), i / g + jitter(rng), z });
    }
  }
  return xyz;
}
}

TEST(OutlierDetection, VolumeNoiseIsFlaggedAsAWhole)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<double> cube, blob;
  for (int i = 0; i < 3 * 5000; ++i)
  {
    cube.push_back(uni(rng));
    blob.push_back(gauss(rng));
  }
  for (const auto* xyz : { &cube, &blob })
  {
    auto nbrs = KNearest(*xyz);
    std::vector<double> normals;
    const auto d = Scored(*xyz, nbrs, normals);
    EXPECT_GT(d.GetMedianSpread(), 0.15);
    EXPECT_TRUE(d.IsVolume());
    EXPECT_EQ(d.GetNumberOfOutliers(), d.GetNumberOfPoints());
  }
}

TEST(OutlierDetection, NoisySurfacesAndThinWallsAreNotVolumes)
{
  // Fibonacci sphere of 4000 points: spacing about sqrt(4 pi / 4000) = 0.056.
  std::vector<double> sphere = solt_test::FibonacciSphere(4000);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.3 * 0.056);
  for (double& c : sphere)
  {
    c += noise(rng);
  }
  for (const auto& xyz : { sphere, TwoJitteredPlanes(30, 1.5, 2), TwoJitteredPlanes(30, 1.0, 2) })
  {
    auto nbrs = KNearest(xyz);
    std::vector<double> normals;
    const auto d = Scored(xyz, nbrs, normals);
    EXPECT_LT(d.GetMedianSpread(), 0.12);
    EXPECT_FALSE(d.IsVolume());
    EXPECT_LT(d.GetNumberOfOutliers(), d.GetNumberOfPoints() / 100);
  }
}
