// SPDX-License-Identifier: BSD-3-Clause
#include "ClosePairReseat.h"

#include "PointGrid.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace solt
{
namespace
{
constexpr double HoleNeighborRadius = 1.5; // x spacing: the neighbours a hole is built from
constexpr int HoleNeighborCap = 16;
constexpr std::size_t HolesPerMove = 64; // holes scored exactly per sample to move
constexpr std::size_t HolesScored = 2048; // and at least that many
constexpr std::int64_t Hosts = 8192;      // samples (spread: every k-th) holes are sought at

double Distance2(const double* a, const double* b)
{
  return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
    (a[2] - b[2]) * (a[2] - b[2]);
}

// Step 1: the samples to move, increasing ids, among the suspects and their nearest
// neighbours; *smallest: the suspects' smallest nearest-neighbour distance.
std::vector<std::int64_t> CrowdedSamples(const PointGrid& grid, std::int64_t n,
  const std::vector<std::int64_t>& suspects, double bound, const Execution& execution,
  double* smallest)
{
  struct Near
  {
    PointGrid::Index Nearest = -1;
    double First = HUGE_VAL, Second = HUGE_VAL;
  };
  auto query = [&grid](std::int64_t i) {
    Near q;
    PointGrid::Index ids[2];
    double d2[2];
    const int k = grid.FindKNearest(static_cast<PointGrid::Index>(i), 2, ids, d2);
    if (k > 0)
    {
      q.Nearest = ids[0];
      q.First = d2[0];
    }
    if (k > 1)
    {
      q.Second = d2[1];
    }
    return q;
  };
  std::vector<Near> near(suspects.size());
  execution.For(0, static_cast<std::int64_t>(suspects.size()), [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t k = b; k < e; ++k)
    {
      near[k] = query(suspects[k]);
    }
  });
  std::vector<std::size_t> close;
  double least = HUGE_VAL;
  for (std::size_t k = 0; k < suspects.size(); ++k)
  {
    least = std::min(least, near[k].First);
    if (near[k].First < bound * bound && near[k].Nearest >= 0)
    {
      close.push_back(k);
    }
  }
  *smallest = least < HUGE_VAL ? std::sqrt(least) : HUGE_VAL;
  std::sort(close.begin(), close.end(), [&](std::size_t a, std::size_t b) {
    return near[a].First != near[b].First ? near[a].First < near[b].First
                                          : suspects[a] < suspects[b];
  });
  std::vector<std::uint8_t> out(static_cast<std::size_t>(n), 0);
  std::vector<std::int64_t> moved;
  for (const std::size_t k : close)
  {
    const std::int64_t i = suspects[k], j = near[k].Nearest;
    if (out[i] || out[j])
    {
      continue;
    }
    const double secondJ = query(j).Second;
    const double secondI = near[k].Second;
    const std::int64_t victim = (secondI < secondJ || (secondI == secondJ && i < j)) ? i : j;
    out[victim] = 1;
    moved.push_back(victim);
  }
  std::sort(moved.begin(), moved.end());
  return moved;
}

struct Hole
{
  double Radius2 = -1.0; // in the host's tangent plane; < 0: none
  double Score2 = -1.0;  // exact squared distance to the nearest remaining sample
  std::int64_t Host = -1;
  std::int64_t Triangle = -1;
  double X[3] = { 0.0, 0.0, 0.0 };
};

// An orthonormal basis (u, v) of the plane of unit normal nf: u = nf x (the axis of nf's
// smallest component), normalised; v = nf x u. False when nf is zero or not finite.
bool TangentBasis(const float* nf, double u[3], double v[3])
{
  const double n[3] = { nf[0], nf[1], nf[2] };
  const int axis = std::fabs(n[0]) < std::fabs(n[1])
    ? (std::fabs(n[0]) < std::fabs(n[2]) ? 0 : 2)
    : (std::fabs(n[1]) < std::fabs(n[2]) ? 1 : 2);
  double e1[3] = { 0.0, 0.0, 0.0 };
  e1[axis] = 1.0;
  const double c0[3] = { n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2],
    n[0] * e1[1] - n[1] * e1[0] };
  const double l = std::sqrt(c0[0] * c0[0] + c0[1] * c0[1] + c0[2] * c0[2]);
  if (!(l > 0.0))
  {
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    u[c] = c0[c] / l;
  }
  v[0] = n[1] * u[2] - n[2] * u[1];
  v[1] = n[2] * u[0] - n[0] * u[2];
  v[2] = n[0] * u[1] - n[1] * u[0];
  return true;
}

// Step 2's tangent-plane hole of sample `host` at p (unit normal nf) among the 2D
// offsets of its neighbours.
Hole LargestEmptyCircle(std::int64_t host, const double* p, const float* nf,
  const std::vector<std::pair<double, double>>& q)
{
  Hole best;
  best.Host = host;
  std::vector<std::pair<double, std::size_t>> angle(q.size());
  for (std::size_t k = 0; k < q.size(); ++k)
  {
    angle[k] = { std::atan2(q[k].second, q[k].first), k };
  }
  std::sort(angle.begin(), angle.end());
  double u[3], v[3]; // the basis the offsets were taken in (TangentOffsets)
  if (!TangentBasis(nf, u, v) || q.size() < 2)
  {
    return best;
  }
  for (std::size_t k = 0; k < angle.size(); ++k)
  {
    const auto& a = q[angle[k].second];
    const auto& b = q[angle[(k + 1) % angle.size()].second];
    const double d = 2.0 * (a.first * b.second - a.second * b.first);
    if (!(d > 0.0))
    {
      continue; // a gap of half a turn or more: open side, no triangle
    }
    const double a2 = a.first * a.first + a.second * a.second;
    const double b2 = b.first * b.first + b.second * b.second;
    const double cx = (b.second * a2 - a.second * b2) / d;
    const double cy = (a.first * b2 - b.first * a2) / d;
    const double r2 = cx * cx + cy * cy;
    if (r2 <= best.Radius2)
    {
      continue;
    }
    bool empty = true;
    for (const auto& o : q)
    {
      const double dx = o.first - cx, dy = o.second - cy;
      if (dx * dx + dy * dy < r2 * (1.0 - 1e-9))
      {
        empty = false;
        break;
      }
    }
    if (empty)
    {
      best.Radius2 = r2;
      for (int c = 0; c < 3; ++c)
      {
        best.X[c] = p[c] + cx * u[c] + cy * v[c];
      }
    }
  }
  return best;
}

// Offsets of the neighbours of sample i in the basis LargestEmptyCircle uses.
void TangentOffsets(const double* p, const float* nf, const double* others,
  const PointGrid::Index* ids, int count, std::vector<std::pair<double, double>>& q)
{
  q.clear();
  double u[3], v[3];
  if (!TangentBasis(nf, u, v))
  {
    return;
  }
  for (int k = 0; k < count; ++k)
  {
    const double* o = others + 3 * static_cast<std::size_t>(ids[k]);
    const double w[3] = { o[0] - p[0], o[1] - p[1], o[2] - p[2] };
    q.emplace_back(
      w[0] * u[0] + w[1] * u[1] + w[2] * u[2], w[0] * v[0] + w[1] * v[1] + w[2] * v[2]);
  }
}
} // namespace

//------------------------------------------------------------------------------
std::vector<Reseat> FindReseats(const double* positions, const float* normals,
  const std::int64_t* triangles, std::int64_t n, const PointGrid& grid,
  const std::vector<std::int64_t>& suspects, const SurfaceWalk& walk, double spacing,
  double bound, const Execution& execution, double* smallest, std::vector<std::int64_t>* out)
{
  std::vector<Reseat> moves;
  *smallest = HUGE_VAL;
  out->clear();
  if (n < 3 || !(spacing > 0.0) || suspects.empty())
  {
    return moves;
  }
  *out = CrowdedSamples(grid, n, suspects, bound * spacing, execution, smallest);
  if (out->empty())
  {
    return moves;
  }
  std::vector<std::uint8_t> isOut(static_cast<std::size_t>(n), 0);
  for (const std::int64_t i : *out)
  {
    isOut[i] = 1;
  }
  // Hosts: every stride-th sample (the ids follow the elimination's cell order, so they
  // spread over the surface), those taken out left aside.
  const std::int64_t stride = std::max<std::int64_t>(1, n / Hosts);
  std::vector<std::int64_t> keep;
  for (std::int64_t i = 0; i < n; i += stride)
  {
    if (!isOut[i])
    {
      keep.push_back(i);
    }
  }
  const auto m = static_cast<std::int64_t>(keep.size());
  std::vector<Hole> holes(static_cast<std::size_t>(m));
  execution.For(0, m, [&](std::int64_t b, std::int64_t e) {
    std::vector<std::pair<double, PointGrid::Index>> scratch;
    std::vector<std::pair<double, double>> q;
    PointGrid::Index ids[HoleNeighborCap];
    for (std::int64_t k = b; k < e; ++k)
    {
      bool truncated = false;
      const int found = grid.FindWithinRadius(static_cast<PointGrid::Index>(keep[k]),
        HoleNeighborRadius * spacing, HoleNeighborCap, ids, &truncated, scratch);
      int count = 0;
      for (int f = 0; f < found; ++f)
      {
        if (!isOut[ids[f]])
        {
          ids[count++] = ids[f];
        }
      }
      const double* p = positions + 3 * keep[k];
      const float* nf = normals + 3 * keep[k];
      TangentOffsets(p, nf, positions, ids, count, q);
      holes[k] = LargestEmptyCircle(k, p, nf, q);
    }
  });
  // Step 2's exact scores for the largest holes.
  std::vector<std::int64_t> order(static_cast<std::size_t>(m));
  for (std::int64_t k = 0; k < m; ++k)
  {
    order[k] = k;
  }
  const std::size_t top =
    std::min(order.size(), std::max<std::size_t>(HolesScored, HolesPerMove * out->size()));
  std::partial_sort(order.begin(), order.begin() + top, order.end(),
    [&](std::int64_t a, std::int64_t b) {
      return holes[a].Radius2 != holes[b].Radius2 ? holes[a].Radius2 > holes[b].Radius2 : a < b;
    });
  order.resize(top);
  execution.For(0, static_cast<std::int64_t>(top), [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t o = b; o < e; ++o)
    {
      Hole& h = holes[order[o]];
      if (h.Radius2 < 0.0)
      {
        continue;
      }
      h.Triangle = triangles[keep[h.Host]];
      double x[3];
      walk.Project(h.X, &h.Triangle, x);
      std::copy_n(x, 3, h.X);
      // The nearest sample that stays (of the 4 nearest: those taken out are few).
      PointGrid::Index ids[4];
      double d2[4];
      const int found = grid.FindKNearest(h.X, -1, 4, ids, d2);
      for (int f = 0; f < found && h.Score2 < 0.0; ++f)
      {
        h.Score2 = (!isOut[ids[f]] || f == found - 1) ? d2[f] : -1.0;
      }
    }
  });
  std::sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) {
    return holes[a].Score2 != holes[b].Score2 ? holes[a].Score2 > holes[b].Score2 : a < b;
  });
  // Step 3.
  std::vector<const Hole*> accepted;
  for (const std::int64_t o : order)
  {
    const Hole& h = holes[o];
    if (accepted.size() == out->size() || !(h.Score2 > 0.0))
    {
      break;
    }
    bool free = true;
    for (const Hole* a : accepted)
    {
      free = free && Distance2(a->X, h.X) >= h.Score2;
    }
    if (free)
    {
      accepted.push_back(&h);
    }
  }
  for (std::size_t k = 0; k < accepted.size(); ++k)
  {
    Reseat r;
    r.Sample = (*out)[k];
    std::copy_n(accepted[k]->X, 3, r.Position);
    r.Triangle = accepted[k]->Triangle;
    moves.push_back(r);
  }
  return moves;
}
} // namespace solt
