// SPDX-License-Identifier: BSD-3-Clause
#include "Remesher.h"

#include "DisjointSets.h"

#include "LocalTriangulation.h"
#include "NormalOrientation.h"
#include "OrientedMesh.h"
#include "PointGrid.h"
#include "RemeshSteps.h"
#include "Stopwatch.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <numeric>

namespace solt
{
namespace
{
//------------------------------------------------------------------------------
// The fan triangles of every point (step 1): all multiplicities, wound like the oriented
// normals. Progress 0 to 0.5. Returns false on abort.
struct Candidates
{
  LargeVector<Index> Triangles;
  LargeVector<std::uint8_t> Multiplicity;
  LargeVector<double> Normals; // the fans' oriented PCA normals, 3 per point
};

// The radius within which most points have their k nearest: 1.1 x the 90th percentile of
// the k-th nearest distance over 256 evenly spread points (exact queries), 0 when it is
// not positive (coincident points).
double NeighborRadius(const PointGrid& grid, Index n, int k)
{
  const Index samples = std::min<Index>(n, 256);
  std::vector<double> kth;
  std::vector<Index> ids(static_cast<std::size_t>(k));
  std::vector<double> d2(static_cast<std::size_t>(k));
  for (Index s = 0; s < samples; ++s)
  {
    const Index p = static_cast<Index>(static_cast<std::int64_t>(s) * n / samples);
    if (grid.FindKNearest(p, k, ids.data(), d2.data()) == k)
    {
      kth.push_back(d2[k - 1]);
    }
  }
  if (kth.empty())
  {
    return 0.0;
  }
  auto q = kth.begin() + static_cast<std::ptrdiff_t>(0.9 * static_cast<double>(kth.size() - 1));
  std::nth_element(kth.begin(), q, kth.end());
  const double r = 1.1 * std::sqrt(*q);
  return std::isfinite(r) && r > 0.0 ? r : 0.0;
}

// Points counting-sorted into cubic cells of a given size over their bounding box (the
// coordinates copied in cell order), for the neighbour search below.
struct CellGrid
{
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Size = 0.0;
  std::int64_t Dims[3] = { 1, 1, 1 };
  std::vector<std::int32_t> Start; // cells + 1
  std::vector<Index> Ids;          // in cell order
  std::vector<double> XYZ;         // in cell order

  // False when the grid would need more than maxCells cells.
  bool Build(const double* points, Index n, double size, std::int64_t maxCells)
  {
    double hi[3];
    for (int c = 0; c < 3; ++c)
    {
      this->Origin[c] = hi[c] = points[c];
    }
    for (std::size_t i = 1; i < static_cast<std::size_t>(n); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        this->Origin[c] = std::min(this->Origin[c], points[3 * i + c]);
        hi[c] = std::max(hi[c], points[3 * i + c]);
      }
    }
    this->Size = size;
    std::int64_t cells = 1;
    for (int c = 0; c < 3; ++c)
    {
      const double d = std::floor((hi[c] - this->Origin[c]) / size) + 1.0;
      if (!(d <= static_cast<double>(maxCells)))
      {
        return false;
      }
      this->Dims[c] = static_cast<std::int64_t>(d);
      cells *= this->Dims[c];
      if (cells > maxCells)
      {
        return false;
      }
    }
    this->Start.assign(static_cast<std::size_t>(cells) + 1, 0);
    std::vector<std::int64_t> cellOf(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
    {
      cellOf[i] = this->CellOf(points + 3 * i);
      ++this->Start[cellOf[i] + 1];
    }
    for (std::int64_t c = 0; c < cells; ++c)
    {
      this->Start[c + 1] += this->Start[c];
    }
    std::vector<std::int32_t> cursor(this->Start.begin(), this->Start.end() - 1);
    this->Ids.resize(static_cast<std::size_t>(n));
    this->XYZ.resize(3 * static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
    {
      const std::size_t slot = static_cast<std::size_t>(cursor[cellOf[i]]++);
      this->Ids[slot] = static_cast<Index>(i);
      std::copy_n(points + 3 * i, 3, this->XYZ.data() + 3 * slot);
    }
    return true;
  }
  std::int64_t Axis(double x, int c) const
  {
    const double f = std::floor((x - this->Origin[c]) / this->Size);
    return std::max<std::int64_t>(0, std::min<std::int64_t>(this->Dims[c] - 1,
      f > 0.0 ? static_cast<std::int64_t>(f) : 0));
  }
  std::int64_t CellOf(const double* x) const
  {
    return (this->Axis(x[2], 2) * this->Dims[1] + this->Axis(x[1], 1)) * this->Dims[0] +
      this->Axis(x[0], 0);
  }
};

// The k nearest of every point of the cells [c0, c1) of grid (its cells at least `radius`
// wide) into their rows, by increasing (squared distance, id) like
// PointGrid::FindKNearest: the points of the 27 cells around a cell hold everything within
// the radius of its points, gathered once per cell; a point with fewer than k of them
// within the radius is searched in `exact` instead.
void NearestInCells(const CellGrid& grid, const PointGrid& exact, Index n, double radius,
  int k, std::int64_t c0, std::int64_t c1, Neighborhoods& nbrs)
{
  const double r2 = radius * radius;
  std::vector<double> near;  // candidates' coordinates, 3 per candidate
  std::vector<Index> nearIds;
  std::vector<double> d2;
  std::vector<std::pair<double, Index>> within;
  const std::int64_t nx = grid.Dims[0], ny = grid.Dims[1], nz = grid.Dims[2];
  for (std::int64_t cell = c0; cell < c1; ++cell)
  {
    if (grid.Start[cell] == grid.Start[cell + 1])
    {
      continue;
    }
    const std::int64_t cx = cell % nx, cy = (cell / nx) % ny, cz = cell / (nx * ny);
    near.clear();
    nearIds.clear();
    for (std::int64_t z = std::max<std::int64_t>(0, cz - 1); z <= std::min(nz - 1, cz + 1); ++z)
    {
      for (std::int64_t y = std::max<std::int64_t>(0, cy - 1); y <= std::min(ny - 1, cy + 1); ++y)
      {
        const std::int64_t row = (z * ny + y) * nx;
        const std::int32_t b = grid.Start[row + std::max<std::int64_t>(0, cx - 1)];
        const std::int32_t e = grid.Start[row + std::min(nx - 1, cx + 1) + 1];
        near.insert(near.end(), grid.XYZ.begin() + 3 * static_cast<std::size_t>(b),
          grid.XYZ.begin() + 3 * static_cast<std::size_t>(e));
        nearIds.insert(nearIds.end(), grid.Ids.begin() + b, grid.Ids.begin() + e);
      }
    }
    const std::size_t m = nearIds.size();
    for (std::int32_t s = grid.Start[cell]; s < grid.Start[cell + 1]; ++s)
    {
      const Index p = grid.Ids[s];
      const double* x = grid.XYZ.data() + 3 * static_cast<std::size_t>(s);
      // The distances first (a loop without branches), then those within the radius.
      d2.resize(m);
      for (std::size_t j = 0; j < m; ++j)
      {
        const double* y = near.data() + 3 * j;
        const double dx = y[0] - x[0], dy = y[1] - x[1], dz = y[2] - x[2];
        d2[j] = dx * dx + dy * dy + dz * dz;
      }
      // Compacted without branches (about a third of the candidates are kept).
      within.resize(m);
      std::size_t count = 0;
      for (std::size_t j = 0; j < m; ++j)
      {
        within[count] = { d2[j], nearIds[j] };
        count += static_cast<std::size_t>((d2[j] <= r2) & (nearIds[j] != p));
      }
      Index* out = nbrs.Ids.data() + static_cast<std::size_t>(p) * k;
      if (count < static_cast<std::size_t>(k))
      {
        PadRow(p, n, exact.FindKNearest(p, k, out), k, out);
        continue;
      }
      if (count > static_cast<std::size_t>(k))
      {
        std::nth_element(within.begin(), within.begin() + (k - 1), within.begin() + count);
      }
      std::sort(within.begin(), within.begin() + k);
      for (int j = 0; j < k; ++j)
      {
        out[j] = within[j].second;
      }
    }
  }
}

// The k nearest of every point (rows of nbrs, as PointGrid::FindKNearest gives them: by
// increasing (distance, id)). A blue-noise sample has its k nearest within about the same
// radius everywhere (NeighborRadius), so a grid of cells that wide finds them among the
// points of the 27 cells around each point's; a point with fewer than k within the radius
// falls back to the exact search of grid, so the rows are the same. Progress p0 to p1.
// Returns false on abort.
bool FindNeighbors(const PointGrid& grid, const double* points, Index n, int k,
  const Execution& ex, double p0, double p1, Neighborhoods& nbrs)
{
  nbrs.AllocateFixedRows(n, k);
  const double radius = NeighborRadius(grid, n, k);
  CellGrid cells;
  // Cells of the radius, wider when that would make more than 8 per point (a large
  // cloud in a large box): the 27 around a point's still hold its ball.
  double size = radius;
  const std::int64_t maxCells = 8 * static_cast<std::int64_t>(n) + 64;
  while (radius > 0.0 && size < 4.0 * radius && !cells.Build(points, n, size, maxCells))
  {
    size *= 1.25;
  }
  if (radius > 0.0 && !cells.Ids.empty())
  {
    const std::int64_t count = static_cast<std::int64_t>(cells.Start.size()) - 1;
    return ex.BatchedFor(count, p0, p1, [&](std::int64_t b, std::int64_t e) {
      NearestInCells(cells, grid, n, radius, k, b, e, nbrs);
    });
  }
  return ex.BatchedFor(n, p0, p1, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i)
    {
      Index* row = nbrs.Ids.data() + i * k;
      PadRow(static_cast<Index>(i), n, grid.FindKNearest(static_cast<Index>(i), k, row), k, row);
    }
  });
}

bool ComputeCandidates(const double* points, const double* normals, Index n,
  const RemeshOptions& options, const Execution& ex, const PointGrid& grid, Candidates& out)
{
  const int k = std::max(3, std::min({ options.NumberOfNeighbors, LocalTriangulation::MaxNeighbors,
                              static_cast<int>(n) - 1 }));
  Neighborhoods nbrs;
  bool ok = FindNeighbors(grid, points, n, k, ex, 0.0, 0.15, nbrs);
  LocalTriangulationOptions lto;
  lto.TangentThreshold = options.TangentThreshold;
  lto.MinimumMultiplicity = 1;
  lto.TriangleGuard = options.TriangleGuard;
  LocalTriangulation lt(points, nullptr, n, nbrs, lto);
  lt.SetCandidateSearch(
    [&grid](Index p, int count, Index* ids) { return grid.FindKNearest(p, count, ids); });
  using LT = LocalTriangulation;
  auto stage = [&](void (LT::*f)(Index, Index), double p0, double p1, std::int64_t count) {
    ok = ok && ex.BatchedFor(count, p0, p1, [&](std::int64_t b, std::int64_t e) {
      (lt.*f)(static_cast<Index>(b), static_cast<Index>(e));
    });
  };
  stage(&LT::ComputeTangentPlanes, 0.15, 0.2, n);
  stage(&LT::SeparateSheets, 0.2, 0.22, n);
  stage(&LT::BuildFans, 0.22, 0.32, n);
  if (ok)
  {
    stage(&LT::WidenOpenFans, 0.32, 0.35, lt.CollectOpenFans());
  }
  stage(&LT::ComputeGuardLengths, 0.35, 0.35, n);
  stage(&LT::GuardFans, 0.35, 0.35, n);
  stage(&LT::ApplySheetNormals, 0.35, 0.35, n);
  stage(&LT::CountProposals, 0.35, 0.37, n);
  if (ok)
  {
    lt.PrepareProposalBuckets();
  }
  stage(&LT::FillProposals, 0.37, 0.4, n);
  stage(&LT::SortProposalBuckets, 0.4, 0.43, n);
  if (ok)
  {
    lt.PrepareTriangles();
  }
  stage(&LT::EmitTriangles, 0.43, 0.46, n);
  if (!ok)
  {
    return false;
  }
  lt.ReleaseProposals();
  if (!normals)
  {
    lt.OrientNormals();
    ex.For(0, lt.GetNumberOfTriangles(),
      [&](std::int64_t b, std::int64_t e) { lt.OrientTriangles(b, e); });
  }
  out.Triangles.assign(lt.GetTriangles().begin(), lt.GetTriangles().end());
  out.Multiplicity.assign(lt.GetMultiplicity().begin(), lt.GetMultiplicity().end());
  if (!normals)
  {
    out.Normals.assign(lt.GetNormals().begin(), lt.GetNormals().end());
  }
  else
  {
    // The input's normals (a resampled mesh's own) are the better guide: the candidates
    // are wound like them, and judged by them (FacesLikeItsVertices); the fans' normal
    // orientation is then not needed.
    out.Normals.assign(normals, normals + 3 * static_cast<std::size_t>(n));
    ex.For(0, static_cast<std::int64_t>(out.Multiplicity.size()),
      [&](std::int64_t b, std::int64_t e) {
        WindTrianglesLikeNormals(points, normals, out.Triangles.data(), b, e);
      });
  }
  ex.Report(0.5);
  return !ex.Aborted();
}

// Whether triangle v (3 ids) faces the side of each of its vertices' oriented normals
// (a positive dot product with each; a vertex without a normal does not count). A
// triangle that joins the two sides of a thin wall or of a knife edge lies across the
// wall and faces away from one side's normals; a triangle across a sharp crease (less
// than 180 degrees) faces both sides.
constexpr double FacingCosine = -0.5;

bool FacesLikeItsVertices(const double* points, const double* normals, const Index* v)
{
  const double* a = points + 3 * static_cast<std::size_t>(v[0]);
  const double* b = points + 3 * static_cast<std::size_t>(v[1]);
  const double* c = points + 3 * static_cast<std::size_t>(v[2]);
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double x[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
    u[0] * w[1] - u[1] * w[0] };
  const double length = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  for (int k = 0; k < 3; ++k)
  {
    const double* nv = normals + 3 * static_cast<std::size_t>(v[k]);
    const double nl = std::sqrt(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]);
    if (nv[0] * x[0] + nv[1] * x[1] + nv[2] * x[2] < FacingCosine * length * nl)
    {
      return false;
    }
  }
  return true;
}

// Candidates flatter than this (degrees) are never kept: three nearly collinear points of
// a boundary or a crease line, which a fan may join (0.0001 degrees on the bunny's rim).
constexpr double MinimumCandidateAngle = 1.0;

//------------------------------------------------------------------------------
// Step 2: greedy consensus selection, then gap closing by the candidates below the
// consensus (repeated while it adds triangles, at most 4 passes).
void SelectTriangles(const double* points, const Candidates& cand, const RemeshOptions& options,
  const Execution& ex, OrientedMesh& mesh, RemeshResult& result)
{
  const std::int64_t m = static_cast<std::int64_t>(cand.Multiplicity.size());
  LargeVector<float> quality(static_cast<std::size_t>(m));
  ex.For(0, m, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t t = b; t < e; ++t)
    {
      const Index* v = cand.Triangles.data() + 3 * t;
      const std::size_t a = v[0], b2 = v[1], c = v[2];
      quality[t] = static_cast<float>(
        MinimumAngleDegrees(points + 3 * a, points + 3 * b2, points + 3 * c));
      if (!FacesLikeItsVertices(points, cand.Normals.data(), v))
      {
        quality[t] = -1.0f; // never kept
      }
    }
  });
  // The order as one integer sort: keys (multiplicity, quality) complemented so that
  // ascending keys run by decreasing multiplicity, then decreasing quality, ties by index.
  // A non-negative float's bits order like its value; the rejected (negative) candidates
  // are never kept, so their relative order does not matter (key 0 for all of them).
  LargeVector<std::pair<std::uint64_t, std::int64_t>> keyed(static_cast<std::size_t>(m));
  ex.For(0, m, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t t = b; t < e; ++t)
    {
      std::uint32_t bits = 0;
      if (quality[t] > 0.0f)
      {
        std::memcpy(&bits, &quality[t], sizeof(bits));
      }
      keyed[t] = { ~((static_cast<std::uint64_t>(cand.Multiplicity[t]) << 32) | bits), t };
    }
  });
  std::sort(keyed.begin(), keyed.end());
  LargeVector<std::int64_t> order(static_cast<std::size_t>(m));
  for (std::int64_t i = 0; i < m; ++i)
  {
    order[i] = keyed[i].second;
  }
  LargeVector<std::pair<std::uint64_t, std::int64_t>>().swap(keyed);
  std::size_t first = 0;
  for (; first < order.size(); ++first)
  {
    const std::int64_t t = order[first];
    if (cand.Multiplicity[t] < options.MinimumMultiplicity)
    {
      break;
    }
    if (quality[t] < MinimumCandidateAngle)
    {
      continue;
    }
    const Index* v = cand.Triangles.data() + 3 * t;
    if (mesh.CanAdd(v[0], v[1], v[2]))
    {
      mesh.Add(v[0], v[1], v[2]);
      ++result.ConsensusTriangles;
    }
  }
  for (int pass = 0; pass < 4; ++pass)
  {
    std::int64_t added = 0;
    for (std::size_t i = first; i < order.size(); ++i)
    {
      const Index* v = cand.Triangles.data() + 3 * order[i];
      if (quality[order[i]] < MinimumCandidateAngle || !mesh.CanAdd(v[0], v[1], v[2]))
      {
        continue;
      }
      int closes = 0;
      for (int k = 0; k < 3; ++k)
      {
        closes += mesh.EdgeOwner(v[(k + 1) % 3], v[k]) >= 0 ? 1 : 0;
      }
      if (closes >= options.GapEdges)
      {
        mesh.Add(v[0], v[1], v[2]);
        ++added;
      }
    }
    result.GapTriangles += added;
    if (added == 0)
    {
      break;
    }
  }
}

//------------------------------------------------------------------------------
// Step 3b: removes the connected pieces of at most maxTriangles triangles that also hold
// less than 1% of all triangles (fragments where the fans disagreed: along a knife edge,
// a wall thinner than the spacing); their points are then inserted like unused points.
// Returns the triangles removed.
std::int64_t RemoveFragments(OrientedMesh& mesh, std::int64_t maxTriangles)
{
  const Index n = mesh.GetNumberOfPoints();
  DisjointSets sets(n);
  auto find = [&sets](Index x) { return static_cast<Index>(sets.Find(x)); };
  for (std::int64_t t = 0; t < mesh.GetNumberOfSlots(); ++t)
  {
    if (mesh.IsAlive(t))
    {
      const Index* v = mesh.Triangle(t);
      sets.Unite(v[0], v[1]);
      sets.Unite(v[0], v[2]);
    }
  }
  std::vector<std::int64_t> size(static_cast<std::size_t>(n), 0);
  for (std::int64_t t = 0; t < mesh.GetNumberOfSlots(); ++t)
  {
    size[find(mesh.Triangle(t)[0])] += mesh.IsAlive(t) ? 1 : 0;
  }
  const double total = static_cast<double>(mesh.GetNumberOfTriangles());
  std::int64_t removed = 0;
  for (std::int64_t t = 0; t < mesh.GetNumberOfSlots(); ++t)
  {
    const std::int64_t s = size[find(mesh.Triangle(t)[0])];
    if (mesh.IsAlive(t) && s <= maxTriangles && static_cast<double>(s) < 0.01 * total)
    {
      mesh.Remove(t);
      ++removed;
    }
  }
  return removed;
}

//------------------------------------------------------------------------------
// Step 6: closed components to a positive signed volume, open ones to the input normals
// (when given). Returns the triangles, compacted, with the flips applied.
std::vector<Index> OrientComponents(const OrientedMesh& mesh, const double* points,
  const double* normals, Index n, const std::vector<std::uint8_t>& onBoundary,
  const std::vector<Index>& component, std::int64_t* flipped)
{
  std::vector<Index> tris = mesh.Compact();
  const std::int64_t numTris = static_cast<std::int64_t>(tris.size() / 3);
  auto find = [&component](Index x) { return component[x]; };
  // Per component root: open?, signed volume (about the origin: the points are centred),
  // agreement with the normals.
  std::vector<std::uint8_t> open(static_cast<std::size_t>(n), 0);
  std::vector<double> volume(static_cast<std::size_t>(n), 0.0), agree(n, 0.0);
  for (std::int64_t t = 0; t < numTris; ++t)
  {
    const Index* v = tris.data() + 3 * t;
    const Index root = find(v[0]);
    const double* a = points + 3 * static_cast<std::size_t>(v[0]);
    const double* b = points + 3 * static_cast<std::size_t>(v[1]);
    const double* c = points + 3 * static_cast<std::size_t>(v[2]);
    double u[3], w[3], x[3];
    for (int i = 0; i < 3; ++i)
    {
      u[i] = b[i] - a[i];
      w[i] = c[i] - a[i];
    }
    x[0] = u[1] * w[2] - u[2] * w[1];
    x[1] = u[2] * w[0] - u[0] * w[2];
    x[2] = u[0] * w[1] - u[1] * w[0];
    volume[root] += (a[0] * x[0] + a[1] * x[1] + a[2] * x[2]) / 6.0;
    for (int k = 0; k < 3 && normals; ++k)
    {
      const double* nv = normals + 3 * static_cast<std::size_t>(v[k]);
      agree[root] += nv[0] * x[0] + nv[1] * x[1] + nv[2] * x[2];
    }
    open[root] |= onBoundary[v[0]] | onBoundary[v[1]] | onBoundary[v[2]];
  }
  std::vector<std::uint8_t> flip(static_cast<std::size_t>(n), 0);
  for (Index r = 0; r < n; ++r)
  {
    if (component[r] == r)
    {
      flip[r] = open[r] ? (agree[r] < 0.0) : (volume[r] < 0.0);
      *flipped += flip[r] && !mesh.TrianglesOf(r).empty() ? 1 : 0;
    }
  }
  for (std::int64_t t = 0; t < numTris; ++t)
  {
    if (flip[find(tris[3 * t])])
    {
      std::swap(tris[3 * t + 1], tris[3 * t + 2]);
    }
  }
  return tris;
}
} // namespace

//------------------------------------------------------------------------------
bool Remesher::Run(const double* points, const double* normals, Index n,
  const RemeshOptions& options, const Execution& ex, RemeshResult& result)
{
  result = RemeshResult();
  if (n < 3)
  {
    result.UnusedPoints = std::max<Index>(0, n);
    return true;
  }
  Stopwatch clock;
  PointGrid grid(points, n);
  OrientedMesh mesh(points, n, 2 * static_cast<std::int64_t>(n));
  {
    Candidates cand;
    if (!ComputeCandidates(points, normals, n, options, ex, grid, cand))
    {
      return false;
    }
    result.CandidateTriangles = static_cast<std::int64_t>(cand.Multiplicity.size());
    result.CandidateTime = clock.Seconds();
    clock.Restart();
    SelectTriangles(points, cand, options, ex, mesh, result);
    result.SelectionTime = clock.Seconds();
    clock.Restart();
  }
  ex.Report(0.65);
  result.NonManifoldVertexRepairs = mesh.RepairVertices();
  result.FragmentTriangles = RemoveFragments(mesh, 10);
  if (ex.Aborted())
  {
    return false;
  }
  ex.Report(0.75);
  if (options.MaximumHoleEdges >= 3)
  {
    const HoleFillingCounts holes = FillHoles(mesh, options.MaximumHoleEdges, grid, options.HoleEmptyRadius);
    result.HolesFilled = holes.Filled;
    result.HoleTriangles = holes.Triangles;
    result.HolesLeftOpen = holes.LeftOpen;
    result.BridgeTriangles = holes.BridgeTriangles;
  }
  if (ex.Aborted())
  {
    return false;
  }
  ex.Report(0.85);
  if (options.InsertUnusedPoints)
  {
    // Points whose neighbours were unused too may be reachable once those are in.
    for (int pass = 0; pass < 16; ++pass)
    {
      const std::int64_t inserted = InsertUnusedPoints(mesh, grid, 1e-6);
      result.InsertedPoints += inserted;
      if (inserted == 0)
      {
        break;
      }
    }
  }
  result.RepairTime = clock.Seconds();
  clock.Restart();
  // Final check: nothing above may leave a vertex with two fans; if it did, those
  // triangles go (counted, warned about by the caller).
  result.RepairDroppedTriangles = mesh.RepairVertices(true);
  result.NonManifoldVertexRepairs += result.RepairDroppedTriangles;
  ex.Report(0.9);
  // The counters from the umbrellas (the flips below change no count).
  std::vector<std::uint8_t> onBoundary;
  std::vector<Index> component;
  MeshTopology topo = mesh.Topology(&onBoundary, &component);
  if (topo.NonManifoldVertices > 0 || topo.NonManifoldEdges > 0)
  {
    // Not reachable by construction; should it happen, the full repair runs (the directed
    // edges are unique, so edges are manifold; vertices are after a full repair).
    const std::int64_t dropped = mesh.RepairVertices();
    result.RepairDroppedTriangles += dropped;
    result.NonManifoldVertexRepairs += dropped;
    topo = mesh.Topology(&onBoundary, &component);
  }
  result.Triangles = OrientComponents(
    mesh, points, normals, n, onBoundary, component, &result.FlippedComponents);
  result.NonManifoldEdges = topo.NonManifoldEdges;
  result.NonManifoldVertices = topo.NonManifoldVertices;
  result.BoundaryLoops = topo.BoundaryLoops;
  result.Components = topo.Components;
  result.Edges = topo.Edges;
  result.UsedPoints = topo.UsedPoints;
  result.UnusedPoints = n - topo.UsedPoints;
  result.Genus = topo.Genus;
  result.FinishTime = clock.Seconds();
  ex.Report(1.0);
  return true;
}
} // namespace solt
