// SPDX-License-Identifier: BSD-3-Clause
// Core volume estimates: the exact closed-mesh volume, the winding number, the grid volume.
#include "AnalyticShapes.h"
#include "WindingNumberVolume.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

namespace
{
constexpr double kPi = 3.14159265358979323846;

TEST(WindingNumberVolume, ClosedMeshVolumeIsExact)
{
  const solt_test::Mesh sphere = solt_test::GeodesicSphere(4, 1.0);
  bool closed = false;
  const double v = solt::SignedMeshVolume(sphere.Points.data(), sphere.Triangles.data(),
    static_cast<std::int64_t>(sphere.Triangles.size() / 3), &closed);
  EXPECT_TRUE(closed);
  // An inscribed polyhedron: slightly below the ball, above 99%.
  EXPECT_LT(v, 4.0 / 3.0 * kPi);
  EXPECT_GT(v, 0.99 * 4.0 / 3.0 * kPi);

  // The unit cube as 12 outward triangles: exactly 8 for [-1, 1]^3.
  const solt_test::Mesh cube = solt_test::CubeMesh();
  EXPECT_NEAR(solt::SignedMeshVolume(cube.Points.data(), cube.Triangles.data(), 12, &closed), 8.0, 1e-12);
  EXPECT_TRUE(closed);
}

TEST(WindingNumberVolume, OpenOrInconsistentMeshesAreNotClosed)
{
  solt_test::Mesh cube = solt_test::CubeMesh();
  bool closed = true;
  solt::SignedMeshVolume(cube.Points.data(), cube.Triangles.data(), 11, &closed); // one missing
  EXPECT_FALSE(closed);
  std::swap(cube.Triangles[0], cube.Triangles[1]); // one flipped
  closed = true;
  solt::SignedMeshVolume(cube.Points.data(), cube.Triangles.data(), 12, &closed);
  EXPECT_FALSE(closed);
  solt::SignedMeshVolume(cube.Points.data(), cube.Triangles.data(), 0, &closed);
  EXPECT_FALSE(closed);
}

TEST(WindingNumberVolume, WindingNumberIsOneInsideZeroOutside)
{
  const solt_test::Mesh sphere = solt_test::GeodesicSphere(3, 1.0);
  solt::WindingNumberVolume wn(sphere.Points.data(), sphere.Triangles.data(), nullptr,
    static_cast<std::int64_t>(sphere.Triangles.size() / 3), 16);
  for (double r : { 0.0, 0.3, 0.8 })
  {
    const double x[3] = { r * 0.6, r * 0.0, r * 0.8 };
    EXPECT_NEAR(wn.WindingNumber(x), 1.0, 0.03) << r; // first-order far field
  }
  for (double r : { 1.2, 2.0, 10.0 })
  {
    const double x[3] = { r * 0.6, r * 0.0, r * 0.8 };
    EXPECT_NEAR(wn.WindingNumber(x), 0.0, 0.03) << r;
  }
  // Half weights: a doubled (twice listed, weight 1/2) surface is the same surface.
  std::vector<std::int32_t> twice = sphere.Triangles;
  twice.insert(twice.end(), sphere.Triangles.begin(), sphere.Triangles.end());
  const std::vector<double> half(twice.size() / 3, 0.5);
  solt::WindingNumberVolume wn2(sphere.Points.data(), twice.data(), half.data(),
    static_cast<std::int64_t>(twice.size() / 3), 16);
  const double c[3] = { 0.1, 0.2, 0.3 };
  EXPECT_NEAR(wn2.WindingNumber(c), 1.0, 0.03);
}

TEST(WindingNumberVolume, GridVolumeOfSphereAndCube)
{
  for (int resolution : { 32, 64 })
  {
    const solt_test::Mesh sphere = solt_test::GeodesicSphere(4, 1.0);
    const std::int64_t nt = static_cast<std::int64_t>(sphere.Triangles.size() / 3);
    solt::WindingNumberVolume wn(sphere.Points.data(), sphere.Triangles.data(), nullptr, nt, resolution);
    wn.Evaluate(0, wn.GetNumberOfCells());
    const auto e = wn.Finish();
    const double exact = solt::SignedMeshVolume(sphere.Points.data(), sphere.Triangles.data(), nt, nullptr);
    EXPECT_NEAR(e.Volume / exact, 1.0, resolution == 32 ? 0.02 : 0.01) << resolution;
    EXPECT_LT(e.Ambiguity, 5.0) << resolution;
  }
  const solt_test::Mesh cube = solt_test::CubeMesh();
  solt::WindingNumberVolume wn(cube.Points.data(), cube.Triangles.data(), nullptr, 12, 40);
  wn.Evaluate(0, wn.GetNumberOfCells());
  EXPECT_NEAR(wn.Finish().Volume, 8.0, 1e-9); // cell faces fall on the cube's faces
}

// The triangles of mesh whose centroid lies above z = 0 (an open hemisphere of a sphere).
std::vector<std::int32_t> UpperHalf(const solt_test::Mesh& mesh)
{
  std::vector<std::int32_t> cap;
  for (std::size_t t = 0; t < mesh.Triangles.size(); t += 3)
  {
    double z = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      z += mesh.Points[3 * mesh.Triangles[t + k] + 2];
    }
    if (z > 0.0)
    {
      cap.insert(cap.end(), mesh.Triangles.begin() + t, mesh.Triangles.begin() + t + 3);
    }
  }
  return cap;
}

// EvaluateAll fills the far blocks whose corners agree and evaluates the other cells: the
// same inside count and ambiguity as evaluating every cell, on a closed sphere, on an
// open hemisphere (w changes through its opening, away from the surface) and on two
// nested spheres, with fewer cells evaluated on the sphere.
TEST(WindingNumberVolume, CoarseToFineEqualsEveryCell)
{
  const solt_test::Mesh sphere = solt_test::GeodesicSphere(4, 1.0);
  const std::vector<std::int32_t> cap = UpperHalf(sphere);
  std::vector<std::int32_t> nested = sphere.Triangles;
  std::vector<double> points = sphere.Points;
  const std::int32_t n = static_cast<std::int32_t>(sphere.Points.size() / 3);
  for (std::size_t i = 0; i < sphere.Points.size(); ++i)
  {
    points.push_back(0.4 * sphere.Points[i]); // an inner sphere, wound the other way
  }
  for (std::size_t t = 0; t < sphere.Triangles.size(); t += 3)
  {
    nested.insert(nested.end(), { n + sphere.Triangles[t], n + sphere.Triangles[t + 2],
                                  n + sphere.Triangles[t + 1] });
  }
  const solt::Execution execution;
  const std::vector<std::int32_t>* soups[3] = { &sphere.Triangles, &cap, &nested };
  for (int s = 0; s < 3; ++s)
  {
    for (int resolution : { 32, 64 })
    {
      const std::int64_t nt = static_cast<std::int64_t>(soups[s]->size() / 3);
      solt::WindingNumberVolume all(points.data(), soups[s]->data(), nullptr, nt, resolution);
      all.Evaluate(0, all.GetNumberOfCells());
      solt::WindingNumberVolume coarse(points.data(), soups[s]->data(), nullptr, nt, resolution);
      ASSERT_TRUE(coarse.EvaluateAll(execution, 0.0, 1.0));
      EXPECT_EQ(coarse.Finish().Volume, all.Finish().Volume) << s << " " << resolution;
      EXPECT_EQ(coarse.Finish().Ambiguity, all.Finish().Ambiguity) << s << " " << resolution;
      if (s == 0)
      {
        EXPECT_LT(coarse.GetNumberOfEvaluatedCells(), 0.7 * all.GetNumberOfCells()) << resolution;
      }
      // The tree's subtrees built through a ParallelFor, here in reverse order of single
      // items: the same tree, so bit for bit the same winding numbers.
      solt::Execution reversed;
      reversed.Threads = 2;
      reversed.ParallelFor = [](std::int64_t b, std::int64_t e, std::int64_t,
                               const solt::Execution::Range& f) {
        for (std::int64_t i = e; i-- > b;)
        {
          f(i, i + 1);
        }
      };
      solt::WindingNumberVolume parallel(
        points.data(), soups[s]->data(), nullptr, nt, resolution, &reversed);
      for (const double x : { 0.0, 0.3, 0.7, 0.99, 1.01, 1.5 })
      {
        const double q[3] = { x, 0.5 * x, 0.1 };
        EXPECT_EQ(parallel.WindingNumber(q), all.WindingNumber(q)) << s << " " << x;
      }
    }
  }
}

TEST(WindingNumberVolume, OpenSurfaceIsAmbiguous)
{
  // A hemisphere (the sphere's z > 0 triangles): no enclosed volume to speak of.
  const solt_test::Mesh sphere = solt_test::GeodesicSphere(3, 1.0);
  const std::vector<std::int32_t> cap = UpperHalf(sphere);
  solt::WindingNumberVolume wn(sphere.Points.data(), cap.data(), nullptr,
    static_cast<std::int64_t>(cap.size() / 3), 32);
  wn.Evaluate(0, wn.GetNumberOfCells());
  EXPECT_GT(wn.Finish().Ambiguity, 20.0);
}

// A sphere with holes (every 97th triangle removed, then two neighbouring ones at the
// pole: a two-triangle hole) closed up: the polyhedron's exact volume within the closing
// fans' error, far closer than the grid's; its ambiguity is the fans' share of the area.
// A hemisphere's opening adds half its area: SurfaceVolume leaves it to the winding
// number, as it does an inconsistently wound mesh.
TEST(WindingNumberVolume, SmallHolesAreClosedUp)
{
  const solt_test::Mesh sphere = solt_test::GeodesicSphere(5, 1.0);
  const std::int64_t nt = static_cast<std::int64_t>(sphere.Triangles.size() / 3);
  const double exact =
    solt::SignedMeshVolume(sphere.Points.data(), sphere.Triangles.data(), nt, nullptr);
  std::vector<std::int32_t> holed;
  for (std::int64_t t = 0; t < nt; ++t)
  {
    if (t % 97 != 5)
    {
      holed.insert(
        holed.end(), sphere.Triangles.begin() + 3 * t, sphere.Triangles.begin() + 3 * t + 3);
    }
  }
  const std::int64_t nh = static_cast<std::int64_t>(holed.size() / 3);
  const solt::ClosedUpVolume up = solt::ClosedUpMeshVolume(sphere.Points.data(), holed.data(), nh);
  EXPECT_TRUE(up.Oriented);
  EXPECT_EQ(up.BoundaryEdges, 3 * (nt - nh));
  EXPECT_NEAR(up.Volume, exact, 1e-6 * exact); // flat holes: the fans lie on the removed triangles
  EXPECT_GT(up.AddedAreaPercent, 0.5);
  EXPECT_LT(up.AddedAreaPercent, 2.0);
  const solt::Execution execution;
  const solt::VolumeEstimate e = solt::SurfaceVolume(
    sphere.Points.data(), holed.data(), nullptr, nh, 64, execution, 0.0, 1.0);
  EXPECT_TRUE(e.Valid);
  EXPECT_FALSE(e.Exact);
  EXPECT_DOUBLE_EQ(e.Volume, up.Volume);
  EXPECT_DOUBLE_EQ(e.Ambiguity, up.AddedAreaPercent);
  const solt::VolumeEstimate grid =
    solt::SoupVolume(sphere.Points.data(), holed.data(), nullptr, nh, 64, execution, 0.0, 1.0);
  EXPECT_LT(std::fabs(e.Volume - exact), std::fabs(grid.Volume - exact));
  // Unit weights close up too; other weights make a soup.
  const std::vector<double> ones(static_cast<std::size_t>(nh), 1.0), thirds(ones.size(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(solt::SurfaceVolume(sphere.Points.data(), holed.data(), ones.data(), nh, 64,
                     execution, 0.0, 1.0).Volume, up.Volume);
  EXPECT_NE(solt::SurfaceVolume(sphere.Points.data(), holed.data(), thirds.data(), nh, 64,
              execution, 0.0, 1.0).Volume, up.Volume);

  const std::vector<std::int32_t> cap = UpperHalf(sphere);
  const std::int64_t nc = static_cast<std::int64_t>(cap.size() / 3);
  const solt::ClosedUpVolume capUp = solt::ClosedUpMeshVolume(sphere.Points.data(), cap.data(), nc);
  EXPECT_TRUE(capUp.Oriented);
  EXPECT_GT(capUp.AddedAreaPercent, solt::MaximumClosingAreaPercent);
  const solt::VolumeEstimate capVolume =
    solt::SurfaceVolume(sphere.Points.data(), cap.data(), nullptr, nc, 32, execution, 0.0, 1.0);
  EXPECT_GT(capVolume.Ambiguity, 20.0); // the winding number's, as OpenSurfaceIsAmbiguous

  std::vector<std::int32_t> flipped = holed;
  std::swap(flipped[0], flipped[1]);
  EXPECT_FALSE(solt::ClosedUpMeshVolume(sphere.Points.data(), flipped.data(), nh).Oriented);
  EXPECT_FALSE(solt::ClosedUpMeshVolume(sphere.Points.data(), holed.data(), 0).Oriented);
}

// Weighted soups: a sphere listed twice at weight 1/2 (two fans that agree) is closed, its
// volume the mesh's; where the fans disagree (the two diagonals of quads at weight 1/2,
// the soup SOLT's merge gives) the quads' boundaries are closed by fans that lie in the
// quads' planes (a flat quad: no volume added). A hemisphere is left to the grid.
TEST(WindingNumberVolume, WeightedSoupsAreClosedUp)
{
  const solt_test::Mesh sphere = solt_test::GeodesicSphere(4, 1.0);
  const std::int64_t nt = static_cast<std::int64_t>(sphere.Triangles.size() / 3);
  const double exact =
    solt::SignedMeshVolume(sphere.Points.data(), sphere.Triangles.data(), nt, nullptr);
  std::vector<std::int32_t> twice = sphere.Triangles;
  twice.insert(twice.end(), sphere.Triangles.begin(), sphere.Triangles.end());
  const std::vector<double> half(twice.size() / 3, 0.5);
  const solt::ClosedUpVolume doubled =
    solt::ClosedUpSoupVolume(sphere.Points.data(), twice.data(), half.data(), 2 * nt);
  EXPECT_TRUE(doubled.Oriented);
  EXPECT_EQ(doubled.BoundaryEdges, 0);
  EXPECT_NEAR(doubled.Volume, exact, 1e-12 * exact);

  // The cube [-1, 1]^3 whose top face q0 q1 q2 q3 (counter-clockwise from above) has
  // fans that disagree: q0 and q2 split it along q0 q2, q1 and q3 along q1 q3, so each of
  // the four triangles has multiplicity 2 (weight 2/3). Net boundary: 1/3 of the square's
  // edges, closed by a flat fan: the volume stays 8.
  const solt_test::Mesh cube = solt_test::CubeMesh();
  std::vector<std::int32_t> soup, q;
  std::vector<double> weights;
  for (std::size_t t = 0; t < cube.Triangles.size(); t += 3)
  {
    bool onTop = true;
    for (int k = 0; k < 3; ++k)
    {
      onTop = onTop && cube.Points[3 * cube.Triangles[t + k] + 2] > 0.5;
    }
    if (!onTop)
    {
      soup.insert(soup.end(), cube.Triangles.begin() + t, cube.Triangles.begin() + t + 3);
      weights.push_back(1.0);
    }
  }
  for (std::int32_t v = 0; v < static_cast<std::int32_t>(cube.Points.size() / 3); ++v)
  {
    if (cube.Points[3 * v + 2] > 0.5)
    {
      q.push_back(v);
    }
  }
  ASSERT_EQ(q.size(), 4u);
  std::sort(q.begin(), q.end(), [&cube](std::int32_t a, std::int32_t b) {
    return std::atan2(cube.Points[3 * a + 1], cube.Points[3 * a]) <
      std::atan2(cube.Points[3 * b + 1], cube.Points[3 * b]);
  });
  soup.insert(
    soup.end(), { q[0], q[1], q[2], q[0], q[2], q[3], q[0], q[1], q[3], q[1], q[2], q[3] });
  weights.insert(weights.end(), 4, 2.0 / 3.0);
  const solt::ClosedUpVolume cubeUp = solt::ClosedUpSoupVolume(
    cube.Points.data(), soup.data(), weights.data(), static_cast<std::int64_t>(weights.size()));
  EXPECT_TRUE(cubeUp.Oriented);
  EXPECT_EQ(cubeUp.BoundaryEdges, 4);
  EXPECT_NEAR(cubeUp.Volume, 8.0, 1e-12);
  EXPECT_GT(cubeUp.AddedAreaPercent, 0.0);

  const std::vector<std::int32_t> cap = UpperHalf(sphere);
  const std::int64_t nc = static_cast<std::int64_t>(cap.size() / 3);
  const solt::Execution execution;
  const solt::VolumeEstimate capVolume = solt::ReconstructionVolume(
    sphere.Points.data(), cap.data(), nullptr, nc, 32, execution, 0.0, 1.0);
  EXPECT_GT(capVolume.Ambiguity, 20.0); // the grid's: the opening adds half the area
  const solt::VolumeEstimate sphereVolume = solt::ReconstructionVolume(
    sphere.Points.data(), twice.data(), half.data(), 2 * nt, 32, execution, 0.0, 1.0);
  EXPECT_NEAR(sphereVolume.Volume, exact, 1e-12 * exact);
  EXPECT_EQ(sphereVolume.Ambiguity, 0.0);
}

// The closed-up volumes with an Execution (the edge groups sorted, their boundary and net
// weights found in blocks of vertices through its For) equal the sequential ones bit for
// bit, whatever the split: ranges of single items in reverse order, and two threads. A
// mesh of 81,920 triangles (20 blocks of vertices) with holes; the same as a soup at
// weight 1/2 with a disagreeing half; and a flipped triangle (not oriented).
TEST(WindingNumberVolume, ParallelClosingEqualsSequential)
{
  const solt_test::Mesh sphere = solt_test::GeodesicSphere(6, 1.0);
  const std::int64_t nt = static_cast<std::int64_t>(sphere.Triangles.size() / 3);
  std::vector<std::int32_t> holed;
  for (std::int64_t t = 0; t < nt; ++t)
  {
    if (t % 89 != 7)
    {
      holed.insert(
        holed.end(), sphere.Triangles.begin() + 3 * t, sphere.Triangles.begin() + 3 * t + 3);
    }
  }
  const std::int64_t nh = static_cast<std::int64_t>(holed.size() / 3);
  std::vector<std::int32_t> soup = holed;
  soup.insert(soup.end(), sphere.Triangles.begin(), sphere.Triangles.end());
  std::vector<double> weights(static_cast<std::size_t>(nh), 0.5);
  weights.resize(static_cast<std::size_t>(nh + nt), 0.5);
  std::vector<std::int32_t> flipped = holed;
  std::swap(flipped[3 * (nh / 2)], flipped[3 * (nh / 2) + 1]);

  solt::Execution reversed, twoThreads;
  reversed.Threads = twoThreads.Threads = 2;
  reversed.ParallelFor = [](std::int64_t b, std::int64_t e, std::int64_t,
                           const solt::Execution::Range& f) {
    for (std::int64_t i = e; i-- > b;)
    {
      f(i, i + 1);
    }
  };
  twoThreads.ParallelFor = [](std::int64_t b, std::int64_t e, std::int64_t,
                             const solt::Execution::Range& f) {
    const std::int64_t m = b + (e - b) / 2;
    std::thread other([&] { f(m, e); });
    f(b, m);
    other.join();
  };
  const double* x = sphere.Points.data();
  const solt::ClosedUpVolume mesh = solt::ClosedUpMeshVolume(x, holed.data(), nh);
  const solt::ClosedUpVolume weighted =
    solt::ClosedUpSoupVolume(x, soup.data(), weights.data(), nh + nt);
  ASSERT_TRUE(mesh.Oriented);
  ASSERT_TRUE(weighted.Oriented);
  EXPECT_GT(mesh.BoundaryEdges, 0);
  EXPECT_GT(weighted.BoundaryEdges, 0);
  for (const solt::Execution* execution : { &reversed, &twoThreads })
  {
    const solt::ClosedUpVolume m = solt::ClosedUpMeshVolume(x, holed.data(), nh, execution);
    EXPECT_TRUE(m.Oriented);
    EXPECT_EQ(m.BoundaryEdges, mesh.BoundaryEdges);
    EXPECT_EQ(m.Volume, mesh.Volume);
    EXPECT_EQ(m.AddedAreaPercent, mesh.AddedAreaPercent);
    const solt::ClosedUpVolume w =
      solt::ClosedUpSoupVolume(x, soup.data(), weights.data(), nh + nt, execution);
    EXPECT_TRUE(w.Oriented);
    EXPECT_EQ(w.BoundaryEdges, weighted.BoundaryEdges);
    EXPECT_EQ(w.Volume, weighted.Volume);
    EXPECT_EQ(w.AddedAreaPercent, weighted.AddedAreaPercent);
    EXPECT_FALSE(solt::ClosedUpMeshVolume(x, flipped.data(), nh, execution).Oriented);
  }
}

TEST(WindingNumberVolume, EmptyAndDegenerateInput)
{
  const double pts[9] = { 0, 0, 0, 1, 0, 0, 2, 0, 0 };
  const std::int32_t tri[3] = { 0, 1, 2 };
  solt::WindingNumberVolume none(pts, tri, nullptr, 0, 32);
  EXPECT_EQ(none.GetNumberOfCells(), 0);
  EXPECT_EQ(none.Finish().Volume, 0.0);
  solt::WindingNumberVolume flat(pts, tri, nullptr, 1, 32); // collinear: zero area
  flat.Evaluate(0, flat.GetNumberOfCells());
  EXPECT_EQ(flat.Finish().Volume, 0.0);
  const double x[3] = { 1, 0, 0 };
  EXPECT_TRUE(std::isfinite(flat.WindingNumber(x)));
}
} // namespace
