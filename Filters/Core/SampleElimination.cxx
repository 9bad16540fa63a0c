// SPDX-License-Identifier: BSD-3-Clause
#include "SampleElimination.h"

#include "Morton.h"

#include <algorithm>
#include <cmath>

namespace solt
{
namespace
{
// Max-heap of candidates keyed by (Count, Weight), ties by larger index, with positions
// for in-place key decreases.
class IndexedHeap
{
public:
  IndexedHeap(std::vector<double>& weight, std::vector<std::int32_t>& count)
    : W(weight)
    , C(count)
    , Pos(weight.size())
  {
    const std::int32_t n = static_cast<std::int32_t>(weight.size());
    this->H.resize(n);
    for (std::int32_t i = 0; i < n; ++i)
    {
      this->H[i] = i;
      this->Pos[i] = i;
    }
    for (std::int32_t i = n / 2 - 1; i >= 0; --i)
    {
      this->Down(i);
    }
  }
  bool Empty() const { return this->H.empty(); }
  std::int32_t Top() const { return this->H[0]; }
  void Pop()
  {
    const std::int32_t last = this->H.back();
    this->H.pop_back();
    if (!this->H.empty())
    {
      this->H[0] = last;
      this->Pos[last] = 0;
      this->Down(0);
    }
  }
  void Decreased(std::int32_t item) { this->Down(this->Pos[item]); }

private:
  bool Above(std::int32_t a, std::int32_t b) const
  {
    if (this->C[a] != this->C[b])
    {
      return this->C[a] > this->C[b];
    }
    if (this->W[a] != this->W[b])
    {
      return this->W[a] > this->W[b];
    }
    return a > b;
  }
  void Down(std::int32_t i)
  {
    const std::int32_t n = static_cast<std::int32_t>(this->H.size());
    for (;;)
    {
      std::int32_t best = i;
      const std::int32_t l = 2 * i + 1, r = 2 * i + 2;
      if (l < n && this->Above(this->H[l], this->H[best]))
      {
        best = l;
      }
      if (r < n && this->Above(this->H[r], this->H[best]))
      {
        best = r;
      }
      if (best == i)
      {
        return;
      }
      std::swap(this->H[i], this->H[best]);
      this->Pos[this->H[i]] = i;
      this->Pos[this->H[best]] = best;
      i = best;
    }
  }
  std::vector<double>& W;
  std::vector<std::int32_t>& C;
  std::vector<std::int32_t> H, Pos;
};

inline double Pow8(double x)
{
  const double x2 = x * x, x4 = x2 * x2;
  return x4 * x4;
}
} // namespace

//------------------------------------------------------------------------------
SampleElimination::SampleElimination(const double* candidates, Index m, double radius)
  : M(m)
  , Radius(radius)
  , Offsets(static_cast<std::size_t>(m) + 1, 0)
{
  // Renumber the candidates along a Morton (Z-order) curve of cells of the neighbour
  // radius: a candidate's neighbours then have nearby numbers in every direction (row-major
  // cell order puts the cells above and below a whole slice away), which keeps the
  // elimination passes' random accesses in cache.
  {
    double lo[3] = { 0.0, 0.0, 0.0 };
    for (int c = 0; c < 3 && m > 0; ++c)
    {
      lo[c] = candidates[c];
    }
    for (Index i = 1; i < m; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        lo[c] = std::min(lo[c], candidates[3 * static_cast<std::size_t>(i) + c]);
      }
    }
    const double inv = radius > 0.0 ? 1.0 / radius : 1.0;
    std::vector<std::pair<std::uint64_t, Index>> keys(static_cast<std::size_t>(m));
    for (Index i = 0; i < m; ++i)
    {
      keys[i] = { MortonCode(candidates + 3 * static_cast<std::size_t>(i), lo, inv), i };
    }
    std::sort(keys.begin(), keys.end());
    this->Local.resize(3 * static_cast<std::size_t>(m));
    this->Order.resize(static_cast<std::size_t>(m));
    for (Index i = 0; i < m; ++i)
    {
      this->Order[i] = keys[i].second;
      std::copy_n(candidates + 3 * static_cast<std::size_t>(keys[i].second), 3,
        this->Local.data() + 3 * static_cast<std::size_t>(i));
    }
  }
  this->Candidates = this->Local.data();
  this->Grid.reset(new PointGrid(this->Candidates, m, radius));
}

std::vector<SampleElimination::Index> SampleElimination::ToInput(std::vector<Index> local) const
{
  for (Index& i : local)
  {
    i = this->Order[i];
  }
  std::sort(local.begin(), local.end());
  return local;
}

std::vector<SampleElimination::Index> SampleElimination::EliminateToCount(
  Index target, double twoRMax, const std::vector<std::uint8_t>* active) const
{
  if (!active)
  {
    return this->ToInput(this->CountLocal(target, twoRMax, nullptr));
  }
  std::vector<std::uint8_t> local(this->M, 0);
  for (Index i = 0; i < this->M; ++i)
  {
    local[i] = (*active)[this->Order[i]];
  }
  return this->ToInput(this->CountLocal(target, twoRMax, &local));
}

std::vector<SampleElimination::Index> SampleElimination::EliminateToDistance(double d) const
{
  return this->ToInput(this->DistanceLocal(d));
}

SampleElimination::~SampleElimination() = default;

double SampleElimination::RadiusForCount(double area, std::int64_t n)
{
  return 2.0 * std::sqrt(area / (2.0 * std::sqrt(3.0) * static_cast<double>(std::max<std::int64_t>(n, 1))));
}

//------------------------------------------------------------------------------
void SampleElimination::CountNeighbors(Index begin, Index end)
{
  std::vector<std::pair<double, Index>> scratch;
  std::vector<Index> ids(1);
  for (Index i = begin; i < end; ++i)
  {
    bool truncated;
    // cap 0 keeps nothing but the scratch holds every hit: its size is the count.
    this->Grid->FindWithinRadius(i, this->Radius, 0, ids.data(), &truncated, scratch);
    this->Offsets[i + 1] = static_cast<std::int64_t>(scratch.size());
  }
}

void SampleElimination::PrepareNeighbors()
{
  for (Index i = 0; i < this->M; ++i)
  {
    this->Offsets[i + 1] += this->Offsets[i];
  }
  this->Neighbors.resize(static_cast<std::size_t>(this->Offsets[this->M]));
  this->Distances.resize(static_cast<std::size_t>(this->Offsets[this->M]));
}

void SampleElimination::FillNeighbors(Index begin, Index end)
{
  std::vector<std::pair<double, Index>> scratch;
  for (Index i = begin; i < end; ++i)
  {
    const std::int64_t o = this->Offsets[i];
    const int cap = static_cast<int>(this->Offsets[i + 1] - o);
    bool truncated;
    const int got = this->Grid->FindWithinRadius(
      i, this->Radius, cap, this->Neighbors.data() + o, &truncated, scratch);
    for (int j = 0; j < got; ++j)
    {
      this->Distances[o + j] = static_cast<float>(std::sqrt(scratch[j].first));
    }
  }
}

//------------------------------------------------------------------------------
std::vector<SampleElimination::Index> SampleElimination::CountLocal(
  Index target, double twoRMax, const std::vector<std::uint8_t>* active) const
{
  const Index m = this->M;
  Index available = m;
  if (active)
  {
    available = static_cast<Index>(std::count(active->begin(), active->end(), 1));
  }
  target = std::max<Index>(0, std::min(target, available));
  const double rMax = 0.5 * twoRMax;
  const double ratio = available > 0 ? static_cast<double>(target) / available : 1.0;
  const double rMin = rMax * (1.0 - std::pow(ratio, 1.5)) * 0.65;
  auto w = [twoRMax, rMin](double d) {
    const double dd = std::min(std::max(d, rMin), twoRMax);
    return Pow8(1.0 - dd / twoRMax);
  };
  std::vector<std::uint8_t> removed(m, 0);
  if (active)
  {
    for (Index i = 0; i < m; ++i)
    {
      removed[i] = !(*active)[i];
    }
  }
  std::vector<double> weight(m, 0.0);
  std::vector<std::int32_t> rank(m, 0); // inactive candidates sink below every active one
  for (Index i = 0; i < m; ++i)
  {
    if (removed[i])
    {
      rank[i] = -1;
      continue;
    }
    for (std::int64_t k = this->Offsets[i]; k < this->Offsets[i + 1]; ++k)
    {
      if (!removed[this->Neighbors[k]])
      {
        weight[i] += w(this->Distances[k]);
      }
    }
  }
  IndexedHeap heap(weight, rank);
  for (Index left = available; left > target; --left)
  {
    const Index i = heap.Top();
    heap.Pop();
    removed[i] = 1;
    for (std::int64_t k = this->Offsets[i]; k < this->Offsets[i + 1]; ++k)
    {
      const Index j = this->Neighbors[k];
      if (!removed[j])
      {
        weight[j] -= w(this->Distances[k]);
        heap.Decreased(j);
      }
    }
  }
  std::vector<Index> kept;
  kept.reserve(target);
  for (Index i = 0; i < m; ++i)
  {
    if (!removed[i])
    {
      kept.push_back(i);
    }
  }
  return kept;
}

//------------------------------------------------------------------------------
std::vector<SampleElimination::Index> SampleElimination::EliminateToCountMaxMin(
  Index target, double area, double* achieved) const
{
  const double hex = std::sqrt(2.0 * area / (std::sqrt(3.0) * std::max<Index>(target, 1)));
  // First guess from measurements of the greedy pass (sphere, torus, bunny, dragon): it
  // keeps the target at d = hex (0.761 - 0.32 / f), f = candidates per target point
  // (0.681 at f = 4, 0.729 at f = 10); aimed 0.7% low so the first pass usually keeps a
  // small surplus and is the only one.
  const double factor = static_cast<double>(this->M) / std::max<Index>(target, 1);
  double d = std::min(hex * std::max(0.3, 0.993 * (0.761 - 0.32 / std::max(1.0, factor))), this->Radius);
  double bestD = 0.0;
  std::vector<Index> best;
  double lastD = 0.0, lastCount = 0.0;
  for (int iteration = 0; iteration < 6; ++iteration)
  {
    std::vector<Index> kept = this->DistanceLocal(d);
    const double count = static_cast<double>(kept.size());
    if (kept.size() >= static_cast<std::size_t>(target) && d > bestD)
    {
      bestD = d;
      best.swap(kept);
      if (count <= 1.02 * target)
      {
        break; // close enough: the surplus is tiny
      }
    }
    if (count <= 0.0)
    {
      d *= 0.5;
      continue;
    }
    // count ~ d^slope: slope -2 at first, then the secant of the last two steps (log-log).
    double slope = -2.0;
    if (lastCount > 0.0 && lastD != d && lastCount != count)
    {
      slope = std::log(count / lastCount) / std::log(d / lastD);
      slope = std::min(-0.5, std::max(-8.0, slope));
    }
    lastD = d;
    lastCount = count;
    d = std::min(this->Radius, d * std::pow(1.002 * target / count, 1.0 / slope));
  }
  if (best.empty())
  {
    *achieved = 0.0;
    return this->ToInput(
      this->CountLocal(target, std::min(this->Radius, RadiusForCount(area, target)), nullptr));
  }
  *achieved = bestD;
  if (best.size() == static_cast<std::size_t>(target))
  {
    return this->ToInput(best);
  }
  std::vector<std::uint8_t> active(this->M, 0);
  for (Index i : best)
  {
    active[i] = 1;
  }
  return this->ToInput(
    this->CountLocal(target, std::min(this->Radius, RadiusForCount(area, target)), &active));
}

//------------------------------------------------------------------------------
std::vector<SampleElimination::Index> SampleElimination::DistanceLocal(double d) const
{
  // Greedy: repeatedly remove the candidate with the most neighbours closer than d. The
  // conflict counts are small integers, so a bucket queue (doubly linked lists per
  // count) makes every step O(1); inside a bucket the most recently updated candidate
  // goes first, and the initial order is by decreasing closeness weight, then index.
  const Index m = this->M;
  const double d2 = d * d;
  // Neighbour k of a: the stored float distance decides unless it is within 1e-5 of d,
  // where the exact double test does (so the minimum distance is never violated).
  const float below = static_cast<float>(d * (1.0 - 1e-5)), above = static_cast<float>(d * (1.0 + 1e-5));
  auto closer = [this, d2, below, above](Index a, std::int64_t k) {
    const float dk = this->Distances[k];
    if (dk < below || dk > above)
    {
      return dk < below;
    }
    const double* x = this->Candidates + 3 * static_cast<std::size_t>(a);
    const double* y = this->Candidates + 3 * static_cast<std::size_t>(this->Neighbors[k]);
    const double dx = x[0] - y[0], dy = x[1] - y[1], dz = x[2] - y[2];
    return dx * dx + dy * dy + dz * dz < d2;
  };
  std::vector<std::int32_t> conflicts(m, 0);
  std::vector<float> weight(m, 0.0f);
  std::int32_t maxConflicts = 0;
  for (Index i = 0; i < m; ++i)
  {
    for (std::int64_t k = this->Offsets[i]; k < this->Offsets[i + 1] && this->Distances[k] <= above; ++k)
    {
      if (closer(i, k))
      {
        ++conflicts[i];
        weight[i] += static_cast<float>(Pow8(1.0 - std::min(1.0, this->Distances[k] / d)));
      }
    }
    maxConflicts = std::max(maxConflicts, conflicts[i]);
  }
  std::vector<Index> head(static_cast<std::size_t>(maxConflicts) + 1, -1);
  std::vector<Index> next(m, -1), prev(m, -1);
  auto link = [&](Index i) {
    const std::int32_t c = conflicts[i];
    prev[i] = -1;
    next[i] = head[c];
    if (head[c] >= 0)
    {
      prev[head[c]] = i;
    }
    head[c] = i;
  };
  auto unlink = [&](Index i) {
    const std::int32_t c = conflicts[i];
    if (prev[i] >= 0)
    {
      next[prev[i]] = next[i];
    }
    else
    {
      head[c] = next[i];
    }
    if (next[i] >= 0)
    {
      prev[next[i]] = prev[i];
    }
  };
  {
    std::vector<Index> order;
    order.reserve(m);
    for (Index i = 0; i < m; ++i)
    {
      if (conflicts[i] > 0)
      {
        order.push_back(i);
      }
    }
    // Linked last = popped first: insert in increasing (weight, -index).
    std::sort(order.begin(), order.end(), [&weight](Index a, Index b) {
      return weight[a] < weight[b] || (weight[a] == weight[b] && a > b);
    });
    for (Index i : order)
    {
      link(i);
    }
  }
  std::vector<std::uint8_t> removed(m, 0);
  for (std::int32_t top = maxConflicts; top > 0;)
  {
    const Index i = head[top];
    if (i < 0)
    {
      --top;
      continue;
    }
    unlink(i);
    removed[i] = 1;
    for (std::int64_t k = this->Offsets[i]; k < this->Offsets[i + 1] && this->Distances[k] <= above; ++k)
    {
      const Index j = this->Neighbors[k];
      if (!removed[j] && closer(i, k))
      {
        unlink(j);
        --conflicts[j];
        if (conflicts[j] > 0)
        {
          link(j);
        }
      }
    }
  }
  std::vector<Index> kept;
  for (Index i = 0; i < m; ++i)
  {
    if (!removed[i])
    {
      kept.push_back(i);
    }
  }
  return kept;
}
} // namespace solt
