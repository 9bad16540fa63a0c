// SPDX-License-Identifier: BSD-3-Clause
#include "SpacingRefinement.h"

#include "ClosePairReseat.h"
#include "PointGrid.h"
#include "SurfaceRelaxation.h"
#include "TriangleGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

namespace solt
{
//------------------------------------------------------------------------------
namespace
{
// The offsets (points + 1) and the incident triangles of every point, ascending, with no
// second offset array: the counts are summed in place into each point's range end, then
// a backward pass over the corners moves every end down to its range's start.
template <typename OffsetT, typename IdT>
void BuildIncidence(
  const TriangleSoup& soup, LargeVector<OffsetT>& start, LargeVector<IdT>& incident)
{
  const std::int64_t corners = 3 * soup.GetNumberOfTriangles();
  const auto n = static_cast<std::size_t>(soup.GetNumberOfPoints());
  start.assign(n + 1, 0);
  for (std::int64_t t = 0; t < corners; ++t)
  {
    ++start[static_cast<std::size_t>(soup.Triangles[t])];
  }
  for (std::size_t p = 1; p < n; ++p)
  {
    start[p] += start[p - 1];
  }
  start[n] = static_cast<OffsetT>(corners);
  incident.resize(static_cast<std::size_t>(corners));
  for (std::int64_t t = corners; t-- > 0;)
  {
    incident[--start[static_cast<std::size_t>(soup.Triangles[t])]] = static_cast<IdT>(t / 3);
  }
}
} // namespace

SurfaceWalk::SurfaceWalk(const TriangleSoup& soup)
  : Soup(soup)
{
  const std::int64_t nt = soup.GetNumberOfTriangles();
  const auto limit = static_cast<std::int64_t>(std::numeric_limits<std::uint32_t>::max());
  if (3 * nt <= limit)
  {
    BuildIncidence(soup, this->Start32, this->Incident32);
  }
  else if (nt <= limit)
  {
    BuildIncidence(soup, this->Start64, this->Incident32);
  }
  else
  {
    BuildIncidence(soup, this->Start64, this->Incident64);
  }
}

namespace
{
// Barycentric weights of x's projection on the plane of (a, b, c), unclamped; false for a
// degenerate triangle.
bool PlaneBarycentric(const double* x, const double* a, const double* b, const double* c, double* w)
{
  const double e0[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double e1[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double e2[3] = { x[0] - a[0], x[1] - a[1], x[2] - a[2] };
  auto dot = [](const double* u, const double* v) {
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  };
  const double d00 = dot(e0, e0), d01 = dot(e0, e1), d11 = dot(e1, e1);
  const double d20 = dot(e2, e0), d21 = dot(e2, e1);
  const double den = d00 * d11 - d01 * d01;
  if (!(den > 0.0))
  {
    return false;
  }
  w[1] = (d11 * d20 - d01 * d21) / den;
  w[2] = (d00 * d21 - d01 * d20) / den;
  w[0] = 1.0 - w[1] - w[2];
  return true;
}
} // namespace

double SurfaceWalk::Project(const double* x, std::int64_t* triangle, double* q, int maxSteps) const
{
  const TriangleSoup& soup = this->Soup;
  std::int64_t best = *triangle;
  double bestD = 0.0;
  for (int step = 0;; ++step)
  {
    const auto* v = soup.Triangle(best);
    const double *a = soup.Point(v[0]), *b = soup.Point(v[1]), *c = soup.Point(v[2]);
    double w[3];
    const bool flat = PlaneBarycentric(x, a, b, c, w);
    if (flat && w[0] >= 0.0 && w[1] >= 0.0 && w[2] >= 0.0)
    {
      // x projects inside the triangle: on a locally flat surface no triangle sharing a
      // vertex is closer; keep it (the cheap common case).
      bestD = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        q[k] = w[0] * a[k] + w[1] * b[k] + w[2] * c[k];
        bestD += (x[k] - q[k]) * (x[k] - q[k]);
      }
      break;
    }
    bestD = PointTriangleDistance2(x, a, b, c, q);
    if (step == maxSteps)
    {
      break;
    }
    // Beyond an edge (one negative weight) the closer triangles share one of its two
    // vertices; beyond a vertex (two negative), that vertex.
    const std::int64_t from = best;
    for (int k = 0; k < 3; ++k)
    {
      if (flat && w[k] < 0.0)
      {
        continue;
      }
      for (std::int64_t s = this->StartOf(v[k]); s < this->StartOf(v[k] + 1); ++s)
      {
        const std::int64_t t = this->IncidentTriangle(s);
        if (t == from)
        {
          continue;
        }
        const auto* u = soup.Triangle(t);
        const double d =
          PointTriangleDistance2(x, soup.Point(u[0]), soup.Point(u[1]), soup.Point(u[2]));
        if (d < bestD || (d == bestD && t < best))
        {
          bestD = d;
          best = t;
        }
      }
    }
    if (best == from)
    {
      break;
    }
  }
  *triangle = best;
  return bestD;
}

double SurfaceWalk::ProjectFrom(const double* x, const double* corners, std::int64_t* triangle,
  double* q, int maxSteps) const
{
  // Project's first step on the given copy of the triangle's vertices: when x projects
  // inside, the answer is Project's (the same arithmetic on the same values).
  double w[3];
  if (PlaneBarycentric(x, corners, corners + 3, corners + 6, w) && w[0] >= 0.0 && w[1] >= 0.0 &&
    w[2] >= 0.0)
  {
    double d = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      q[k] = w[0] * corners[k] + w[1] * corners[3 + k] + w[2] * corners[6 + k];
      d += (x[k] - q[k]) * (x[k] - q[k]);
    }
    return d;
  }
  return this->Project(x, triangle, q, maxSteps);
}

namespace
{
constexpr int ListCap = 24;
constexpr double ListRadius = 1.6; // x s: 1.35 lost pairs that came closer (bunny: 0.66)
constexpr double Contact = 0.92;   // x s, repulsion iterations
constexpr double RepairContact = 0.88;
constexpr double Step = 0.5;
constexpr double Momentum = 0.4;

void UnitNormal(const TriangleSoup& soup, std::int64_t t, float* n)
{
  const auto* v = soup.Triangle(t);
  const double *a = soup.Point(v[0]), *b = soup.Point(v[1]), *c = soup.Point(v[2]);
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double m[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
    u[0] * w[1] - u[1] * w[0] };
  const double l = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
  for (int k = 0; k < 3; ++k)
  {
    n[k] = l > 0.0 ? static_cast<float>(m[k] / l) : 0.0f;
  }
}

struct Refinement
{
  const TriangleSoup& Soup;
  SampleSet& Samples;
  std::int64_t N;
  std::int64_t Owned; // the samples that move: [0, Owned); the others are ghosts
  double Spacing;
  SurfaceWalk Walk;
  LargeVector<PointGrid::Index> Neighbors; // ListCap per sample
  std::vector<std::uint8_t> Count;
  std::vector<std::uint8_t> Truncated;
  std::vector<float> Normal;
  LargeVector<double> X, Previous, Next;
  LargeVector<double> Anchor; // the positions the neighbour lists were built on
  // The vertices of each owned sample's triangle (9 doubles): the walk's common case, a
  // sample that stays on its triangle, reads them in sample order instead of four random
  // reads of the soup (on a large SOLT in random point order, the refinement's cost).
  LargeVector<double> Corners;
  std::unique_ptr<PointGrid> AnchorGrid;
  std::vector<float> Moved; // CoverFarMoves' scratch: each sample's distance from its anchor

  // owned: the samples that move, the first of `samples` (the others are ghosts).
  Refinement(const TriangleSoup& soup, SampleSet& samples, std::int64_t owned, double spacing,
    const Execution& execution)
    : Soup(soup)
    , Samples(samples)
    , N(samples.GetNumberOfSamples())
    , Owned(owned)
    , Spacing(spacing)
    , Walk(soup)
    , Neighbors(static_cast<std::size_t>(N) * ListCap)
    , Count(static_cast<std::size_t>(N))
    , Truncated(static_cast<std::size_t>(N))
    , Normal(3 * static_cast<std::size_t>(N))
    , X(samples.Positions.begin(), samples.Positions.end())
    , Previous(X)
    , Next(X.size())
    , Anchor(X)
    , Corners(9 * static_cast<std::size_t>(Owned))
  {
    execution.For(0, this->Owned, [this](std::int64_t b, std::int64_t e) {
      for (std::int64_t i = b; i < e; ++i)
      {
        this->CopyCorners(i);
      }
    });
  }

  void CopyCorners(std::int64_t i)
  {
    const auto* v = this->Soup.Triangle(this->Samples.Triangle[i]);
    for (int k = 0; k < 3; ++k)
    {
      std::copy_n(this->Soup.Point(v[k]), 3, &this->Corners[9 * i + 3 * k]);
    }
  }

  // The neighbour lists of the owned samples, found among all N at their current
  // positions, which become the anchors (kept in a grid for CoverFarMoves).
  void BuildLists(const Execution& execution)
  {
    std::copy(this->X.begin(), this->X.end(), this->Anchor.begin());
    this->AnchorGrid.reset(new PointGrid(
      this->Anchor.data(), static_cast<PointGrid::Index>(this->N), ListRadius * this->Spacing));
    execution.For(0, this->Owned,
      [&](std::int64_t b, std::int64_t e) { this->CollectNeighbors(*this->AnchorGrid, b, e); });
  }

  // Keeps every pair in contact listed by both its samples (owned ones). A pair missing
  // from the lists was farther apart than the list radius L at the anchors, so it is
  // closer than the contact radius c now only if its samples moved by L - c together,
  // one of them by (L - c) / 2 at least. Those few (a handful of 200,000 on the dragon)
  // are searched in the anchors' grid; when one is in contact with a sample that the
  // lists of the pair lack, or they are many, the lists are rebuilt. Without it, samples
  // drifting over a long refinement met unlisted neighbours (the dragon at 219k points,
  // 48 iterations: a flat pair at 0.70 s).
  // Sequential: deterministic.
  void CoverFarMoves(const Execution& execution)
  {
    const double c = Contact * this->Spacing, margin = (ListRadius - Contact) * this->Spacing;
    if (this->N == 0)
    {
      return; // a rank without samples or ghosts
    }
    std::vector<float>& moved = this->Moved;
    moved.resize(static_cast<std::size_t>(this->N));
    execution.For(0, this->N, [this, &moved](std::int64_t b, std::int64_t e) {
      for (std::int64_t i = b; i < e; ++i)
      {
        const double* p = &this->X[3 * i];
        const double* a = &this->Anchor[3 * i];
        // Rounded up: the bounds below stay bounds.
        moved[i] = std::nextafter(static_cast<float>(std::sqrt((p[0] - a[0]) * (p[0] - a[0]) +
                                    (p[1] - a[1]) * (p[1] - a[1]) + (p[2] - a[2]) * (p[2] - a[2]))),
          HUGE_VALF);
      }
    });
    const double largest = *std::max_element(moved.begin(), moved.end());
    if (2.0 * largest < margin)
    {
      return;
    }
    std::vector<std::int64_t> far;
    for (std::int64_t i = 0; i < this->N && far.size() * 16 <= static_cast<std::size_t>(this->N); ++i)
    {
      if (2.0 * moved[i] >= margin)
      {
        far.push_back(i);
      }
    }
    if (far.size() * 16 > static_cast<std::size_t>(this->N))
    {
      this->BuildLists(execution);
      return;
    }
    std::vector<std::pair<double, PointGrid::Index>> near;
    for (const std::int64_t f : far)
    {
      // A sample now within c of f has its anchor within c + largest of f.
      near.clear();
      this->AnchorGrid->CollectWithinRadius(
        &this->X[3 * f], static_cast<PointGrid::Index>(f), c + largest, near);
      for (const auto& hit : near)
      {
        const std::int64_t j = hit.second;
        const double* p = &this->X[3 * f];
        const double* q = &this->X[3 * j];
        const double d2 =
          (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
        if (d2 < c * c && !(this->List(f, j) && this->List(j, f)))
        {
          this->BuildLists(execution);
          return;
        }
      }
    }
  }

  // Whether sample a's list holds b (always true for a ghost a: ghosts have no list).
  bool List(std::int64_t a, std::int64_t b) const
  {
    if (a >= this->Owned)
    {
      return true;
    }
    const PointGrid::Index* row = &this->Neighbors[a * ListCap];
    return std::find(row, row + this->Count[a], static_cast<PointGrid::Index>(b)) != row + this->Count[a];
  }

  void CollectNeighbors(const PointGrid& grid, std::int64_t begin, std::int64_t end)
  {
    std::vector<std::pair<double, PointGrid::Index>> scratch;
    for (std::int64_t i = begin; i < end; ++i)
    {
      bool truncated;
      const int count = grid.FindWithinRadius(static_cast<PointGrid::Index>(i),
        ListRadius * this->Spacing, ListCap, &this->Neighbors[i * ListCap], &truncated, scratch);
      this->Count[i] = static_cast<std::uint8_t>(count);
      this->Truncated[i] = truncated ? 1 : 0;
      UnitNormal(this->Soup, this->Samples.Triangle[i], &this->Normal[3 * i]);
    }
  }

  // One Jacobi step into Next (header, steps 2 and 3).
  void Move(double r, double maxMove, std::int64_t begin, std::int64_t end)
  {
    for (std::int64_t i = begin; i < end; ++i)
    {
      const double* p = &this->X[3 * i];
      const float* n = &this->Normal[3 * i];
      double m[3] = { 0.0, 0.0, 0.0 };
      int contacts = 0;
      for (int k = 0; k < this->Count[i]; ++k)
      {
        const double* o = &this->X[3 * static_cast<std::size_t>(this->Neighbors[i * ListCap + k])];
        const double u[3] = { p[0] - o[0], p[1] - o[1], p[2] - o[2] };
        const double d2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
        if (!(d2 > 0.0) || d2 >= r * r)
        {
          continue; // coincident samples: no direction; their other neighbours separate them
        }
        // The tangential move that brings the pair to distance r: u's normal part h
        // stays, its tangential part t grows to sqrt(r^2 - h^2) (r - d along u on a
        // flat surface; across a thin part, the sideways move that the distance needs).
        const double h = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
        const double ut[3] = { u[0] - h * n[0], u[1] - h * n[1], u[2] - h * n[2] };
        const double t = std::sqrt(ut[0] * ut[0] + ut[1] * ut[1] + ut[2] * ut[2]);
        if (!(t > 1e-9 * r))
        {
          continue; // straight across the surface: no sideways direction to choose
        }
        const double push = (std::sqrt(r * r - h * h) - t) / t;
        for (int c = 0; c < 3; ++c)
        {
          m[c] += push * ut[c];
        }
        ++contacts;
      }
      const double scale = Step * (contacts > 1 ? std::sqrt(2.0 / contacts) : 1.0);
      for (int c = 0; c < 3; ++c)
      {
        m[c] = scale * m[c] + Momentum * (p[c] - this->Previous[3 * i + c]);
      }
      const double dn = m[0] * n[0] + m[1] * n[1] + m[2] * n[2];
      for (int c = 0; c < 3; ++c)
      {
        m[c] -= dn * n[c];
      }
      const double length = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
      const double cap = length > maxMove ? maxMove / length : 1.0;
      for (int c = 0; c < 3; ++c)
      {
        this->Next[3 * i + c] = p[c] + cap * m[c];
      }
    }
  }

  // Next walked back onto the surface; X becomes Previous, Next the new X.
  void Project(std::int64_t begin, std::int64_t end)
  {
    for (std::int64_t i = begin; i < end; ++i)
    {
      std::int64_t t = this->Samples.Triangle[i];
      double q[3];
      this->Walk.ProjectFrom(&this->Next[3 * i], &this->Corners[9 * i], &t, q);
      if (t != this->Samples.Triangle[i])
      {
        this->Samples.Triangle[i] = t;
        UnitNormal(this->Soup, t, &this->Normal[3 * i]);
        this->CopyCorners(i);
      }
      for (int c = 0; c < 3; ++c)
      {
        this->Next[3 * i + c] = q[c];
      }
    }
  }

  // Iteration `it` of `iterations` into Next for the owned samples (the lists rebuilt
  // first when stale; the second half are repair iterations, header step 3).
  void Iterate(const Execution& execution, int it, int iterations)
  {
    if (it > 0)
    {
      this->CoverFarMoves(execution); // local: needs no other rank
    }
    const bool repair = it >= iterations - iterations / 2;
    const double r = (repair ? RepairContact : Contact) * this->Spacing;
    const double maxMove = (repair ? 0.1 : 0.25) * this->Spacing;
    execution.For(0, this->Owned, [&](std::int64_t b, std::int64_t e) {
      this->Move(r, maxMove, b, e);
      this->Project(b, e);
    });
  }

  // The exact smallest pair distance (before Finish). A pair in no list was farther than
  // the list radius L at the anchors (the positions the lists were built on), so it is
  // closer than the lists' smallest distance m now only if its two samples moved by more
  // than L - m together, one of them by more than (L - m) / 2: those samples, and those
  // whose list was truncated, are searched exactly.
  double SmallestDistance() const
  {
    auto distance2 = [](const double* a, const double* b) {
      return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
        (a[2] - b[2]) * (a[2] - b[2]);
    };
    double smallest2 = HUGE_VAL;
    std::vector<double> moved(static_cast<std::size_t>(this->N));
    for (std::int64_t i = 0; i < this->N; ++i)
    {
      const double* p = &this->X[3 * i];
      moved[i] = std::sqrt(distance2(p, &this->Anchor[3 * i]));
      for (int k = 0; k < this->Count[i]; ++k)
      {
        smallest2 = std::min(smallest2,
          distance2(p, &this->X[3 * static_cast<std::size_t>(this->Neighbors[i * ListCap + k])]));
      }
    }
    const double limit = 0.5 * (ListRadius * this->Spacing - std::sqrt(smallest2));
    std::unique_ptr<PointGrid> grid;
    for (std::int64_t i = 0; i < this->N; ++i)
    {
      if (moved[i] > limit || this->Truncated[i])
      {
        if (!grid)
        {
          grid.reset(new PointGrid(this->X.data(), static_cast<PointGrid::Index>(this->N)));
        }
        PointGrid::Index id;
        double d2 = 0.0;
        if (grid->FindKNearest(static_cast<PointGrid::Index>(i), 1, &id, &d2))
        {
          smallest2 = std::min(smallest2, d2);
        }
      }
    }
    return std::sqrt(smallest2);
  }

  void Finish(const Execution& execution)
  {
    execution.For(0, this->Owned, [this](std::int64_t b, std::int64_t e) {
      for (std::int64_t i = b; i < e; ++i)
      {
        const auto* v = this->Soup.Triangle(this->Samples.Triangle[i]);
        double* x = &this->Samples.Positions[3 * i];
        for (int c = 0; c < 3; ++c)
        {
          x[c] = this->X[3 * i + c];
        }
        ProjectedBarycentric(x, this->Soup.Point(v[0]), this->Soup.Point(v[1]),
          this->Soup.Point(v[2]), &this->Samples.Barycentric[3 * i]);
      }
    });
  }
};

// The close-pair repair that ends RefineSpacing (ClosePairReseat.h): rounds of moving one
// sample of each pair closer than ReseatBound s into a hole, each followed by
// ReseatIterations repair iterations of the samples within ReseatRegion s of a move
// (the others push but stay), until no pair is that close or after ReseatRounds rounds;
// the samples end as in the round with the largest smallest distance.
constexpr double ReseatBound = 0.80; // x s
constexpr int ReseatRounds = 8;
constexpr int ReseatIterations = 16;
constexpr double ReseatRegion = 4.0; // x s

// The samples that may have a neighbour closer than d: one listed that close, or moved
// too far from its anchor (or with a truncated list) for its list to tell (see
// SmallestDistance). Increasing ids.
std::vector<std::int64_t> ListedSuspects(const Refinement& r, double d, const Execution& execution)
{
  auto Distance2 = [](const double* a, const double* b) {
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
      (a[2] - b[2]) * (a[2] - b[2]);
  };
  std::vector<std::uint8_t> flag(static_cast<std::size_t>(r.N), 0);
  const double far = 0.5 * (ListRadius * r.Spacing - d);
  execution.For(0, r.N, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i)
    {
      const double* p = &r.X[3 * i];
      bool suspect = r.Truncated[i] || Distance2(p, &r.Anchor[3 * i]) > far * far;
      for (int k = 0; k < r.Count[i] && !suspect; ++k)
      {
        const auto j = static_cast<std::size_t>(r.Neighbors[i * ListCap + k]);
        suspect = Distance2(p, &r.X[3 * j]) < d * d;
      }
      flag[i] = suspect ? 1 : 0;
    }
  });
  std::vector<std::int64_t> suspects;
  for (std::int64_t i = 0; i < r.N; ++i)
  {
    if (flag[i])
    {
      suspects.push_back(i);
    }
  }
  return suspects;
}

// The samples within ReseatRegion s of the moved samples' old and new positions (grid:
// over the new ones), with lists built again where they are now (their new anchors).
std::vector<std::int64_t> RelaxedRegion(Refinement& r, const PointGrid& grid,
  const std::vector<double>& places)
{
  std::vector<std::uint8_t> in(static_cast<std::size_t>(r.N), 0);
  std::vector<std::pair<double, PointGrid::Index>> hits;
  for (std::size_t k = 0; k < places.size(); k += 3)
  {
    hits.clear();
    grid.CollectWithinRadius(&places[k], -1, ReseatRegion * r.Spacing, hits);
    for (const auto& h : hits)
    {
      in[h.second] = 1;
    }
  }
  std::vector<std::int64_t> region;
  for (std::int64_t i = 0; i < r.N; ++i)
  {
    if (in[i])
    {
      region.push_back(i);
      std::copy_n(&r.X[3 * i], 3, &r.Anchor[3 * i]);
      r.CollectNeighbors(grid, i, i + 1);
    }
  }
  return region;
}

bool ReseatClosePairs(Refinement& r, const Execution& execution, double* smallest)
{
  const double bound = ReseatBound;
  std::vector<std::int64_t> suspects = ListedSuspects(r, bound * r.Spacing, execution);
  double best = -1.0; // the best round's smallest distance, exact when below the bound
  LargeVector<double> bestX;
  std::vector<std::int64_t> bestTriangle;
  for (int round = 0; !suspects.empty(); ++round)
  {
    double now = HUGE_VAL;
    std::vector<std::int64_t> out;
    const PointGrid before(r.X.data(), static_cast<PointGrid::Index>(r.N));
    const std::vector<Reseat> moves = FindReseats(r.X.data(), r.Normal.data(),
      r.Samples.Triangle.data(), r.N, before, suspects, r.Walk, r.Spacing, bound, execution,
      &now, &out);
    if (now >= bound * r.Spacing)
    {
      break; // no pair that close: these samples (their lists prove their smallest distance)
    }
    if (now > best)
    {
      best = now;
      bestX.assign(r.X.begin(), r.X.end());
      bestTriangle = r.Samples.Triangle;
    }
    if (moves.empty() || round == ReseatRounds)
    {
      std::copy(bestX.begin(), bestX.end(), r.X.begin());
      r.Samples.Triangle = bestTriangle;
      *smallest = best;
      return true;
    }
    std::vector<double> places;
    for (const std::int64_t i : out)
    {
      places.insert(places.end(), &r.X[3 * i], &r.X[3 * i] + 3);
    }
    for (const Reseat& m : moves)
    {
      std::copy_n(m.Position, 3, &r.X[3 * m.Sample]);
      std::copy_n(m.Position, 3, &r.Previous[3 * m.Sample]); // no momentum
      places.insert(places.end(), m.Position, m.Position + 3);
      r.Samples.Triangle[m.Sample] = m.Triangle;
      r.CopyCorners(m.Sample);
    }
    const PointGrid after(r.X.data(), static_cast<PointGrid::Index>(r.N), ListRadius * r.Spacing);
    suspects = RelaxedRegion(r, after, places);
    const auto count = static_cast<std::int64_t>(suspects.size());
    for (int it = 0; it < ReseatIterations; ++it)
    {
      // Repair iterations of the region only (Jacobi: all moves first, then applied).
      execution.For(0, count, [&](std::int64_t b, std::int64_t e) {
        for (std::int64_t k = b; k < e; ++k)
        {
          r.Move(RepairContact * r.Spacing, 0.1 * r.Spacing, suspects[k], suspects[k] + 1);
          r.Project(suspects[k], suspects[k] + 1);
        }
      });
      for (const std::int64_t i : suspects)
      {
        for (int c = 0; c < 3; ++c)
        {
          r.Previous[3 * i + c] = r.X[3 * i + c];
          r.X[3 * i + c] = r.Next[3 * i + c];
        }
      }
      if (execution.Aborted())
      {
        return false;
      }
    }
  }
  *smallest = r.SmallestDistance();
  return true;
}
} // namespace

//------------------------------------------------------------------------------
bool RefineSpacing(const TriangleSoup& soup, double area, int iterations,
  const Execution& execution, SampleSet& samples, double p0, double p1, double* smallest,
  bool repairClosePairs)
{
  if (smallest)
  {
    *smallest = -1.0;
  }
  const std::int64_t n = samples.GetNumberOfSamples();
  if (iterations <= 0 || n < 2 || !(area > 0.0))
  {
    return true;
  }
  const double s = std::sqrt(2.0 * area / (std::sqrt(3.0) * n));
  Refinement refinement(soup, samples, n, s, execution);
  // The samples' positions and barycentric weights are read by nothing until Finish
  // writes them all again (the refinement moves its own copy, X): their pages go back to
  // the system meanwhile (48 bytes per sample off the refinement's peak).
  ReleasePages(samples.Positions.data(), samples.Positions.size() * sizeof(double));
  ReleasePages(samples.Barycentric.data(), samples.Barycentric.size() * sizeof(double));
  refinement.BuildLists(execution);
  for (int it = 0; it < iterations; ++it)
  {
    refinement.Iterate(execution, it, iterations);
    refinement.Previous.swap(refinement.X); // Previous: the positions this step read
    refinement.X.swap(refinement.Next);     // X: the new ones
    execution.Report(p0 + (p1 - p0) * (it + 1) / iterations);
    if (execution.Aborted())
    {
      refinement.Finish(execution); // the samples stay valid, as far as they moved
      return false;
    }
  }
  double least = -1.0;
  if (!repairClosePairs)
  {
    least = refinement.SmallestDistance();
  }
  else if (!ReseatClosePairs(refinement, execution, &least))
  {
    refinement.Finish(execution);
    return false;
  }
  if (smallest)
  {
    *smallest = least;
  }
  refinement.Finish(execution);
  return true;
}
} // namespace solt

namespace solt
{
//------------------------------------------------------------------------------
SampleSet AppendGhosts(const SampleSet& samples, const LargeVector<double>& ghosts)
{
  const std::size_t n = samples.Triangle.size() + ghosts.size() / 3;
  SampleSet all = samples;
  all.Positions.insert(all.Positions.end(), ghosts.begin(), ghosts.end());
  all.Triangle.resize(n, 0);
  all.Barycentric.resize(3 * n, 0.0);
  return all;
}

//------------------------------------------------------------------------------
bool RefineSpacingWithGhosts(const TriangleSoup& soup, double spacing, int iterations,
  const Execution& execution, SampleSet& samples, const LargeVector<double>& ghosts,
  const std::function<bool(double*)>& refresh, double p0, double p1)
{
  const std::int64_t owned = samples.GetNumberOfSamples();
  if (iterations <= 0 || !(spacing > 0.0))
  {
    return true;
  }
  SampleSet all = AppendGhosts(samples, ghosts);
  Refinement refinement(soup, all, owned, spacing, execution);
  refinement.BuildLists(execution);
  for (int it = 0; it < iterations; ++it)
  {
    refinement.Iterate(execution, it, iterations);
    std::copy(refinement.X.begin() + 3 * owned, refinement.X.end(), refinement.Next.begin() + 3 * owned);
    const bool ok = refresh(refinement.Next.data()); // collective: reached on every iteration
    refinement.Previous.swap(refinement.X);
    refinement.X.swap(refinement.Next);
    execution.Report(p0 + (p1 - p0) * (it + 1) / iterations);
    if (!ok)
    {
      return false;
    }
  }
  refinement.Finish(execution);
  for (std::int64_t i = 0; i < owned; ++i)
  {
    std::copy_n(&all.Positions[3 * i], 3, &samples.Positions[3 * i]);
    samples.Triangle[i] = all.Triangle[i];
    std::copy_n(&all.Barycentric[3 * i], 3, &samples.Barycentric[3 * i]);
  }
  return true;
}
} // namespace solt
