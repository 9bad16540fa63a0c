// SPDX-License-Identifier: BSD-3-Clause
// The remesher's core without VTK: the topology counters on known meshes, the half-edge
// table, the vertex repair, and Remesher::Run on analytic clouds (closed, genus, abort).
#include "AnalyticShapes.h"
#include "OrientedMesh.h"
#include "Remesher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <vector>

namespace
{
std::vector<solt::Index> TrianglesOf(const solt_test::Mesh& mesh)
{
  return std::vector<solt::Index>(mesh.Triangles.begin(), mesh.Triangles.end());
}
}

TEST(Remesher, TopologyOfKnownMeshes)
{
  const solt_test::Mesh sphere = solt_test::GeodesicSphere(3);
  const solt::Index n = static_cast<solt::Index>(sphere.Points.size() / 3);
  solt::MeshTopology t = solt::ComputeMeshTopology(TrianglesOf(sphere), n);
  EXPECT_EQ(t.NonManifoldEdges, 0);
  EXPECT_EQ(t.NonManifoldVertices, 0);
  EXPECT_EQ(t.BoundaryLoops, 0);
  EXPECT_EQ(t.Components, 1);
  EXPECT_EQ(t.UsedPoints, n);
  EXPECT_DOUBLE_EQ(t.Genus, 0.0);

  // One triangle removed: one boundary loop, still genus 0.
  std::vector<solt::Index> open = TrianglesOf(sphere);
  open.resize(open.size() - 3);
  t = solt::ComputeMeshTopology(open, n);
  EXPECT_EQ(t.BoundaryLoops, 1);
  EXPECT_DOUBLE_EQ(t.Genus, 0.0);

  // Two cubes sharing one corner (vertex 0 of the second is vertex 0 of the first): one
  // non-manifold vertex, one component.
  const solt_test::Mesh cube = solt_test::CubeMesh();
  std::vector<solt::Index> bowtie = TrianglesOf(cube);
  for (const std::int32_t v : cube.Triangles)
  {
    bowtie.push_back(v == 0 ? 0 : v + 8);
  }
  t = solt::ComputeMeshTopology(bowtie, 16);
  EXPECT_EQ(t.NonManifoldVertices, 1);
  EXPECT_EQ(t.NonManifoldEdges, 0);
  EXPECT_EQ(t.Components, 1);

  // A fin: a third triangle on a cube edge makes that edge non-manifold.
  std::vector<solt::Index> fin = TrianglesOf(cube);
  fin.insert(fin.end(), { cube.Triangles[0], cube.Triangles[1], 8 });
  t = solt::ComputeMeshTopology(fin, 9);
  EXPECT_EQ(t.NonManifoldEdges, 1);
  EXPECT_GE(t.NonManifoldVertices, 2);
}

// The umbrella counters of an OrientedMesh (what Remesher::Run reports) against the
// sorted counters of its triangle list, on meshes that keep the directed-edge invariant:
// closed, open (one and several loops), two components, a non-manifold vertex.
TEST(Remesher, MeshTopologyFromUmbrellasMatchesTheTriangleList)
{
  const solt_test::Mesh sphere = solt_test::GeodesicSphere(3);
  const solt_test::Mesh cube = solt_test::CubeMesh();
  const solt::Index n = static_cast<solt::Index>(sphere.Points.size() / 3);
  std::vector<std::pair<std::vector<solt::Index>, solt::Index>> cases;
  cases.push_back({ TrianglesOf(sphere), n });
  std::vector<solt::Index> holes;
  for (std::size_t t = 0; t < sphere.Triangles.size() / 3; ++t)
  {
    if (t % 7 != 3) // scattered holes, some adjacent (loops sharing vertices)
    {
      holes.insert(holes.end(), sphere.Triangles.begin() + 3 * t,
        sphere.Triangles.begin() + 3 * t + 3);
    }
  }
  cases.push_back({ holes, n });
  std::vector<solt::Index> bowtie = TrianglesOf(cube), apart = TrianglesOf(cube);
  for (const std::int32_t v : cube.Triangles)
  {
    bowtie.push_back(v == 0 ? 0 : v + 8);
    apart.push_back(v + 8);
  }
  cases.push_back({ bowtie, 16 });
  cases.push_back({ apart, 17 }); // two cubes and an unused point
  for (const auto& c : cases)
  {
    solt::OrientedMesh mesh(nullptr, c.second);
    for (std::size_t t = 0; t < c.first.size(); t += 3)
    {
      ASSERT_TRUE(mesh.CanAdd(c.first[t], c.first[t + 1], c.first[t + 2]));
      mesh.Add(c.first[t], c.first[t + 1], c.first[t + 2]);
    }
    std::vector<std::uint8_t> onBoundary;
    const solt::MeshTopology a = mesh.Topology(&onBoundary);
    const solt::MeshTopology b = solt::ComputeMeshTopology(c.first, c.second);
    EXPECT_EQ(a.NonManifoldEdges, b.NonManifoldEdges);
    EXPECT_EQ(a.NonManifoldVertices, b.NonManifoldVertices);
    EXPECT_EQ(a.BoundaryLoops, b.BoundaryLoops);
    EXPECT_EQ(a.Components, b.Components);
    EXPECT_EQ(a.Edges, b.Edges);
    EXPECT_EQ(a.UsedPoints, b.UsedPoints);
    EXPECT_EQ(a.Triangles, b.Triangles);
    EXPECT_DOUBLE_EQ(a.Genus, b.Genus);
    std::int64_t flagged = 0;
    for (const std::uint8_t f : onBoundary)
    {
      flagged += f;
    }
    EXPECT_EQ(flagged > 0, b.BoundaryLoops > 0);
  }
}

TEST(Remesher, HalfEdgeTableMatchesAMap)
{
  solt::HalfEdgeTable table;
  std::map<std::uint64_t, std::int64_t> reference;
  std::mt19937_64 rng(5);
  for (int step = 0; step < 200000; ++step)
  {
    const std::uint64_t key = rng() % 5000;
    const auto it = reference.find(key);
    if (it == reference.end())
    {
      table.Insert(key, step);
      reference[key] = step;
    }
    else if (rng() % 2)
    {
      table.Erase(key);
      reference.erase(it);
    }
    ASSERT_EQ(table.Find(key), reference.count(key) ? reference[key] : -1) << step;
  }
  for (std::uint64_t key = 0; key < 5000; ++key)
  {
    ASSERT_EQ(table.Find(key), reference.count(key) ? reference[key] : -1) << key;
  }
}

TEST(Remesher, VertexRepairKeepsTheLargestFan)
{
  // Two fans around vertex 0: a square of 4 triangles and a single far triangle.
  const std::vector<double> xyz = { 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0, 0, 0, 1,
    1, 0, 1 };
  solt::OrientedMesh mesh(xyz.data(), 7);
  mesh.Add(0, 1, 2);
  mesh.Add(0, 2, 3);
  mesh.Add(0, 3, 4);
  mesh.Add(0, 4, 1);
  ASSERT_TRUE(mesh.CanAdd(0, 5, 6));
  mesh.Add(0, 5, 6);
  EXPECT_FALSE(mesh.CanAdd(1, 2, 5)) << "1 -> 2 is used";
  std::vector<int> fan;
  EXPECT_EQ(mesh.Fans(0, fan), 2);
  EXPECT_EQ(mesh.RepairVertices(), 1);
  EXPECT_EQ(mesh.GetNumberOfTriangles(), 4);
  EXPECT_EQ(mesh.Fans(0, fan), 1);
  EXPECT_EQ(mesh.BoundaryLoops().size(), 1u);
}

TEST(Remesher, RunClosesASphereAndATorus)
{
  const std::vector<double> sphere = solt_test::FibonacciSphere(3000);
  const std::vector<double> torus = solt_test::Torus(120, 40);
  for (const auto* cloud : { &sphere, &torus })
  {
    const solt::Index n = static_cast<solt::Index>(cloud->size() / 3);
    solt::RemeshResult r;
    ASSERT_TRUE(solt::Remesher::Run(cloud->data(), nullptr, n, solt::RemeshOptions(),
      solt::Execution(), r));
    EXPECT_EQ(r.NonManifoldEdges, 0);
    EXPECT_EQ(r.NonManifoldVertices, 0);
    EXPECT_EQ(r.BoundaryLoops, 0);
    EXPECT_EQ(r.Components, 1);
    EXPECT_EQ(r.UnusedPoints, 0);
    EXPECT_DOUBLE_EQ(r.Genus, cloud == &sphere ? 0.0 : 1.0);
    EXPECT_EQ(r.RepairDroppedTriangles, 0);
    const solt::MeshTopology t = solt::ComputeMeshTopology(r.Triangles, n);
    EXPECT_EQ(t.Triangles, 2 * n - (cloud == &sphere ? 4 : 0)) << "Euler: T = 2V - 4 + 4g";
  }
}

TEST(Remesher, RunStopsOnAbort)
{
  const std::vector<double> sphere = solt_test::FibonacciSphere(20000);
  solt::Execution ex;
  int calls = 0;
  ex.AbortRequested = [&calls]() { return ++calls > 2; };
  solt::RemeshResult r;
  EXPECT_FALSE(solt::Remesher::Run(sphere.data(), nullptr, 20000, solt::RemeshOptions(), ex, r));
  EXPECT_TRUE(r.Triangles.empty());
}

TEST(Remesher, CapHoleStaysOpen)
{
  // A sphere of 3,000 points with a polar cap removed, its rim 10 to 24 x s around
  // (s = sqrt(4 pi / 3000), about the spacing): the candidates bridge part of the smaller
  // caps and leave loops of 3 to 11 edges, within MaximumHoleEdges; the hole is a true
  // one (its centre lies more than a spacing from every point) and must stay open.
  const std::vector<double> sphere = solt_test::FibonacciSphere(3000);
  const double s = std::sqrt(4.0 * M_PI / 3000.0);
  for (const double around : { 10.0, 14.0, 18.0, 24.0 })
  {
    const double r = around * s / (2.0 * M_PI);
    const double z0 = std::sqrt(1.0 - r * r);
    std::vector<double> cloud;
    for (std::size_t i = 0; i < sphere.size(); i += 3)
    {
      if (sphere[i + 2] < z0)
      {
        cloud.insert(cloud.end(), sphere.begin() + i, sphere.begin() + i + 3);
      }
    }
    const solt::Index n = static_cast<solt::Index>(cloud.size() / 3);
    ASSERT_LT(n, 3000 - 4) << around;
    solt::RemeshResult r1;
    ASSERT_TRUE(solt::Remesher::Run(cloud.data(), nullptr, n, solt::RemeshOptions(),
      solt::Execution(), r1));
    EXPECT_EQ(r1.BoundaryLoops, 1) << around;
    EXPECT_DOUBLE_EQ(r1.Genus, 0.0) << around;
    EXPECT_EQ(r1.Components, 1) << around;
    EXPECT_EQ(r1.UnusedPoints, 0) << around;
    EXPECT_EQ(r1.NonManifoldEdges + r1.NonManifoldVertices, 0) << around;
    // Without the empty-disc test the hole filling closes the smaller caps.
    if (around <= 18.0)
    {
      solt::RemeshOptions off;
      off.HoleEmptyRadius = 0.0;
      solt::RemeshResult r0;
      ASSERT_TRUE(solt::Remesher::Run(cloud.data(), nullptr, n, off, solt::Execution(), r0));
      EXPECT_EQ(r0.BoundaryLoops, 0) << around;
      EXPECT_GE(r0.HolesFilled, 1) << around;
    }
  }
}

TEST(Remesher, ClusterOfUnusedPointsIsInserted)
{
  // On a polar cap of 45 points every other point's normal is reversed (a resampled
  // sheet whose normals disagree, as on a doubled input): most candidates there face
  // away from a vertex, so the cap is a cluster of unused points, some of whose 12
  // nearest points are all unused; one insertion pass leaves 4 of them, the repeated
  // passes fill the cluster from its rim.
  const std::vector<double> sphere = solt_test::FibonacciSphere(3000);
  std::vector<double> normals(sphere);
  int flipped = 0;
  for (std::size_t i = 0; i < normals.size(); i += 3)
  {
    if (sphere[i + 2] > 0.97 && (i / 3) % 2 == 1)
    {
      ++flipped;
      for (int c = 0; c < 3; ++c)
      {
        normals[i + c] = -normals[i + c];
      }
    }
  }
  ASSERT_GE(flipped, 15);
  solt::RemeshResult r;
  ASSERT_TRUE(solt::Remesher::Run(sphere.data(), normals.data(), 3000, solt::RemeshOptions(),
    solt::Execution(), r));
  EXPECT_GE(r.InsertedPoints, flipped);
  EXPECT_EQ(r.UnusedPoints, 0);
  EXPECT_EQ(r.NonManifoldEdges + r.NonManifoldVertices, 0);
  EXPECT_EQ(r.Components, 1);
  EXPECT_DOUBLE_EQ(r.Genus, 0.0);
}

TEST(Remesher, HoleSplitAtItsWaistIsOneLoop)
{
  // A dumbbell-shaped hole in a 3,000-point sphere: two discs of radius 2.5-3 s (s about
  // the spacing) whose centres are 7 s apart, joined by a channel 0.6-1.4 s wide. The
  // candidates bridge the channel (narrower than the guard), splitting the hole in two
  // loops; the shorter one encloses an empty disc and the strip between them is removed,
  // so the hole is one loop again (two loops without that step).
  const std::vector<double> sphere = solt_test::FibonacciSphere(3000);
  const double s = std::sqrt(4.0 * M_PI / 3000.0);
  const double cx = 3.5 * s;
  for (const double rad : { 2.5, 3.0 })
  {
    for (const double width : { 0.6, 1.0, 1.4 })
    {
      std::vector<double> cloud;
      for (std::size_t i = 0; i < sphere.size(); i += 3)
      {
        const double x = sphere[i], y = sphere[i + 1], z = sphere[i + 2];
        const double r2 = rad * rad * s * s;
        const bool inDisc =
          z > 0 && ((x - cx) * (x - cx) + y * y < r2 || (x + cx) * (x + cx) + y * y < r2);
        const bool inChannel = z > 0 && std::fabs(x) < cx && std::fabs(y) < 0.5 * width * s;
        if (!inDisc && !inChannel)
        {
          cloud.insert(cloud.end(), sphere.begin() + i, sphere.begin() + i + 3);
        }
      }
      const solt::Index n = static_cast<solt::Index>(cloud.size() / 3);
      solt::RemeshResult r;
      ASSERT_TRUE(solt::Remesher::Run(cloud.data(), nullptr, n, solt::RemeshOptions(),
        solt::Execution(), r));
      EXPECT_EQ(r.BoundaryLoops, 1) << rad << " " << width;
      EXPECT_DOUBLE_EQ(r.Genus, 0.0) << rad << " " << width;
      EXPECT_EQ(r.Components, 1) << rad << " " << width;
      EXPECT_EQ(r.UnusedPoints, 0) << rad << " " << width;
      EXPECT_EQ(r.NonManifoldEdges + r.NonManifoldVertices, 0) << rad << " " << width;
    }
  }
}
