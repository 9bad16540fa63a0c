// SPDX-License-Identifier: BSD-3-Clause
#include "SampleElimination.h"

#include "CountRadiusSearch.h"
#include "WeightedElimination.h"
#include "Morton.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <mutex>
#include <utility>

namespace solt
{
namespace
{
// Sorts (code, id) pairs by code, ties by id (they arrive by increasing id): an LSD
// radix sort over the code's used bytes, stable, so the same order as std::sort on the
// pairs (4M candidates: 0.27 s -> ~0.1 s).
void RadixSortByCode(LargeVector<std::pair<std::uint64_t, std::int32_t>>& keys)
{
  std::uint64_t all = 0;
  for (const auto& k : keys)
  {
    all |= k.first;
  }
  LargeVector<std::pair<std::uint64_t, std::int32_t>> tmp(keys.size());
  for (int shift = 0; shift < 64 && (all >> shift) != 0; shift += 8)
  {
    std::size_t count[257] = {};
    for (const auto& k : keys)
    {
      ++count[((k.first >> shift) & 0xffu) + 1];
    }
    for (int v = 0; v < 256; ++v)
    {
      count[v + 1] += count[v];
    }
    for (const auto& k : keys)
    {
      tmp[count[(k.first >> shift) & 0xffu]++] = k;
    }
    keys.swap(tmp);
  }
}

using WeightedElimination::Pow8;
} // namespace

//------------------------------------------------------------------------------
SampleElimination::ParallelFor SampleElimination::OrSequential(ParallelFor parallelFor)
{
  if (parallelFor)
  {
    return parallelFor;
  }
  return [](Index n, const std::function<void(Index, Index)>& f) { f(0, n); };
}

//------------------------------------------------------------------------------
SampleElimination::SampleElimination(
  const double* candidates, Index m, double radius, ParallelFor parallelFor)
  : For(OrSequential(std::move(parallelFor)))
  , M(m)
  , Radius(radius)
  , ListIds(static_cast<std::size_t>(m), nullptr)
  , ListDistances(static_cast<std::size_t>(m), nullptr)
  , ListSize(static_cast<std::size_t>(m), 0)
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
    // Cells two list radii wide: a candidate's neighbours lie in the 2 x 2 x 2 cells on
    // its side of its own cell's centre.
    // (A hair wider than 2 radii, so rounding cannot hide a neighbour at the radius.)
    const double inv = radius > 0.0 ? 0.5 / (radius * (1.0 + 1e-9)) : 1.0;
    std::copy_n(lo, 3, this->Lo);
    this->Inv = inv;
    LargeVector<std::pair<std::uint64_t, Index>> keys(static_cast<std::size_t>(m));
    this->For(m, [&](Index b, Index e) {
      for (Index i = b; i < e; ++i)
      {
        keys[i] = { MortonCode(candidates + 3 * static_cast<std::size_t>(i), lo, inv), i };
      }
    });
    RadixSortByCode(keys);
    this->Local.resize(3 * static_cast<std::size_t>(m));
    this->Order.resize(static_cast<std::size_t>(m));
    this->CellOf.resize(static_cast<std::size_t>(m));
    for (Index i = 0; i < m; ++i)
    {
      this->Order[i] = keys[i].second;
      const double* x = candidates + 3 * static_cast<std::size_t>(keys[i].second);
      std::copy_n(x, 3, this->Local.data() + 3 * static_cast<std::size_t>(i));
      if (i == 0 || keys[i].first != keys[i - 1].first)
      {
        // A new cell: the candidates of a cell are contiguous in Morton order.
        this->CellStart.push_back(i);
        for (int c = 0; c < 3; ++c)
        {
          this->CellXYZ.push_back(static_cast<std::int32_t>(MortonCell(x[c], lo[c], inv)));
        }
      }
      this->CellOf[i] = static_cast<Index>(this->CellStart.size() - 1);
    }
    const std::size_t cells = this->CellStart.size();
    this->CellStart.push_back(m);
    // Occupied cells by Morton code: open addressing, at most half full.
    int bits = 4;
    while ((std::size_t(1) << bits) < 2 * cells + 16)
    {
      ++bits;
    }
    this->HashBits = bits;
    this->HashCode.assign(std::size_t(1) << bits, 0);
    this->HashCell.assign(std::size_t(1) << bits, -1);
    for (std::size_t c = 0; c < cells; ++c)
    {
      const std::uint64_t code = keys[this->CellStart[c]].first;
      std::size_t h = this->Hash(code);
      while (this->HashCell[h] >= 0)
      {
        h = (h + 1) & ((std::size_t(1) << bits) - 1);
      }
      this->HashCode[h] = code;
      this->HashCell[h] = static_cast<Index>(c);
    }
  }
  this->Candidates = this->Local.data();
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

double SampleElimination::MinimumDistance(const std::vector<Index>& kept) const
{
  LargeVector<Index> local(this->M, 0);
  this->For(this->M, [&](Index b, Index e) {
    for (Index k = b; k < e; ++k)
    {
      local[this->Order[k]] = k;
    }
  });
  LargeVector<std::uint8_t> isKept(this->M, 0);
  for (Index i : kept)
  {
    isKept[local[i]] = 1;
  }
  // Per range: the first kept neighbour of each kept candidate is its nearest within the
  // list radius (lists are sorted); the smallest exact distance over all of them.
  std::mutex lock;
  double best = HUGE_VAL;
  this->For(this->M, [&](Index b, Index e) {
    double mine = HUGE_VAL;
    for (Index a = b; a < e; ++a)
    {
      if (!isKept[a])
      {
        continue;
      }
      for (std::int32_t q = 0; q < this->ListSize[a]; ++q)
      {
        const Index j = this->ListIds[a][q];
        if (isKept[j])
        {
          const double* x = this->Candidates + 3 * static_cast<std::size_t>(a);
          const double* y = this->Candidates + 3 * static_cast<std::size_t>(j);
          const double dx = x[0] - y[0], dy = x[1] - y[1], dz = x[2] - y[2];
          mine = std::min(mine, std::sqrt(dx * dx + dy * dy + dz * dz));
          break;
        }
      }
    }
    std::lock_guard<std::mutex> guard(lock);
    best = std::min(best, mine);
  });
  return best < HUGE_VAL ? best : -1.0;
}

SampleElimination::SampleElimination(const SampleElimination& parent, const std::vector<Index>& subset)
  : For(parent.For)
  , Progress(parent.Progress)
  , M(static_cast<Index>(subset.size()))
  , Radius(parent.Radius)
  , ListIds(subset.size(), nullptr)
  , ListDistances(subset.size(), nullptr)
  , ListSize(subset.size(), 0)
{
  // subset is increasing, so its order is the parent's (Morton) order and the filtered
  // lists stay sorted by (distance, id).
  this->Local.resize(3 * subset.size());
  this->Order.resize(subset.size());
  LargeVector<Index> toSub(parent.M, -1);
  for (Index k = 0; k < this->M; ++k)
  {
    this->Order[k] = k;
    toSub[subset[k]] = k;
    std::copy_n(parent.Candidates + 3 * static_cast<std::size_t>(subset[k]), 3,
      this->Local.data() + 3 * static_cast<std::size_t>(k));
  }
  this->Candidates = this->Local.data();
  this->For(this->M, [&](Index begin, Index end) {
    Block block;
    for (Index k = begin; k < end; ++k)
    {
      const Index p = subset[k];
      for (std::int32_t q = 0; q < parent.ListSize[p]; ++q)
      {
        const Index j = toSub[parent.ListIds[p][q]];
        if (j >= 0)
        {
          block.Neighbors.push_back(j);
          block.Distances.push_back(parent.ListDistances[p][q]);
          ++this->ListSize[k];
        }
      }
    }
    this->AdoptBlock(begin, end, std::move(block));
  });
}

double SampleElimination::ExpectedRelativeDistance(double factor)
{
  return 0.800 - 0.348 / std::max(1.0, factor);
}

double SampleElimination::ListRadiusForCount(double area, std::int64_t n, double factor)
{
  return RadiusForCount(area, n) * std::min(1.0, 1.1 * ExpectedRelativeDistance(factor));
}

double SampleElimination::RadiusForCount(double area, std::int64_t n)
{
  return 2.0 * std::sqrt(area / (2.0 * std::sqrt(3.0) * static_cast<double>(std::max<std::int64_t>(n, 1))));
}

//------------------------------------------------------------------------------
void SampleElimination::CollectNeighbors(Index begin, Index end)
{
  // One pass: this range's lists go to a block of their own, where they stay.
  Block block;
  std::vector<std::pair<double, Index>> scratch;
  const double r2 = this->Radius * this->Radius;
  Index ranges[27][2];
  Index lastCell = -1;
  for (Index i = begin; i < end; ++i)
  {
    if (i == begin + 64 && end - begin > 256)
    {
      // Reserve from the first lists (no regrowth copies; 25% margin).
      const double perCandidate = static_cast<double>(block.Neighbors.size()) / 64.0;
      const auto expected = static_cast<std::size_t>(1.25 * perCandidate * (end - begin)) + 64;
      block.Neighbors.reserve(expected);
      block.Distances.reserve(expected);
    }
    const Index cell = this->CellOf[i];
    const std::int32_t* xyz = this->CellXYZ.data() + 3 * static_cast<std::size_t>(cell);
    if (cell != lastCell)
    {
      // The 27 cells around this one, by offset (empty ranges for unoccupied ones).
      lastCell = cell;
      int r = 0;
      for (int dz = -1; dz <= 1; ++dz)
      {
        for (int dy = -1; dy <= 1; ++dy)
        {
          for (int dx = -1; dx <= 1; ++dx, ++r)
          {
            ranges[r][0] = ranges[r][1] = 0;
            const std::int64_t q[3] = { xyz[0] + dx, xyz[1] + dy, xyz[2] + dz };
            if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] > MortonMaxCell || q[1] > MortonMaxCell ||
              q[2] > MortonMaxCell)
            {
              continue;
            }
            const Index other = this->FindCell(MortonCodeOfCell(q));
            if (other >= 0)
            {
              ranges[r][0] = this->CellStart[other];
              ranges[r][1] = this->CellStart[other + 1];
            }
          }
        }
      }
    }
    scratch.clear();
    const double* x = this->Candidates + 3 * static_cast<std::size_t>(i);
    // Per axis, the neighbour cell on this candidate's side (cells are 2 radii wide). A
    // candidate clamped into a boundary cell (beyond 2^21 cells) scans both sides.
    int side[3][2];
    for (int a = 0; a < 3; ++a)
    {
      const double u = (x[a] - this->Lo[a]) * this->Inv - xyz[a];
      side[a][0] = 0;
      side[a][1] = u < 0.5 ? -1 : 1;
      if (!(u >= 0.0 && u < 1.0))
      {
        side[a][0] = -1;
        side[a][1] = 1;
      }
    }
    const int both[3] = { side[0][0] == -1, side[1][0] == -1, side[2][0] == -1 };
    for (int cz = 0; cz < 2 + both[2]; ++cz)
    {
      const int oz = cz < 2 ? side[2][cz] : 0;
      for (int cy = 0; cy < 2 + both[1]; ++cy)
      {
        const int oy = cy < 2 ? side[1][cy] : 0;
        for (int cx = 0; cx < 2 + both[0]; ++cx)
        {
          const int ox = cx < 2 ? side[0][cx] : 0;
          const int rr = ((oz + 1) * 3 + (oy + 1)) * 3 + (ox + 1);
          for (Index j = ranges[rr][0]; j < ranges[rr][1]; ++j)
          {
            const double* y = this->Candidates + 3 * static_cast<std::size_t>(j);
            const double dx = y[0] - x[0], dy = y[1] - x[1], dz = y[2] - x[2];
            const double dd = dx * dx + dy * dy + dz * dz;
            if (dd <= r2 && j != i)
            {
              scratch.emplace_back(dd, j);
            }
          }
        }
      }
    }
    std::sort(scratch.begin(), scratch.end());
    this->ListSize[i] = static_cast<std::int32_t>(scratch.size());
    for (const auto& hit : scratch)
    {
      block.Neighbors.push_back(hit.second);
      block.Distances.push_back(static_cast<float>(std::sqrt(hit.first)));
    }
  }
  this->AdoptBlock(begin, end, std::move(block));
}

void SampleElimination::AdoptBlock(Index begin, Index end, Block&& block)
{
  // The block's buffers are final (moving the block keeps them): point the lists of
  // [begin, end) (ListSize set) into them, then keep the block.
  std::size_t o = 0;
  for (Index i = begin; i < end; ++i)
  {
    this->ListIds[i] = block.Neighbors.data() + o;
    this->ListDistances[i] = block.Distances.data() + o;
    o += static_cast<std::size_t>(this->ListSize[i]);
  }
  std::lock_guard<std::mutex> lock(this->BlocksMutex);
  this->Blocks.push_back(std::move(block));
}

void SampleElimination::BuildNeighbors()
{
  this->For(this->M, [this](Index b, Index e) { this->CollectNeighbors(b, e); });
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
  std::vector<std::uint8_t> alive(m, 1);
  if (active)
  {
    for (Index i = 0; i < m; ++i)
    {
      alive[i] = (*active)[i];
    }
  }
  // A uniform pair radius, no fixed samples, one at a time (the heap).
  struct Lists
  {
    const SampleElimination* E;
    std::int32_t Size(Index c) const { return this->E->ListSize[c]; }
    Index Id(Index c, std::int32_t k) const { return this->E->ListIds[c][k]; }
    float Distance(Index c, std::int32_t k) const { return this->E->ListDistances[c][k]; }
  };
  const auto scale = [twoRMax, rMin](Index, Index) { return std::make_pair(twoRMax, rMin); };
  WeightedElimination::Eliminate(Lists{ this }, 0, m, alive, target, scale, this->For, false, {});
  std::vector<Index> kept;
  kept.reserve(target);
  for (Index i = 0; i < m; ++i)
  {
    if (alive[i])
    {
      kept.push_back(i);
    }
  }
  return kept;
}

//------------------------------------------------------------------------------
std::vector<SampleElimination::Index> SampleElimination::SearchDistance(
  Index target, double d, double tolerance, int passes, double* found) const
{
  // The largest d tried whose greedy pass keeps at least target, stopping early once a
  // pass keeps at most tolerance x target; count ~ d^slope (slope -2 at first, then the
  // secant of the last two passes in log-log), d never beyond the list radius.
  d = std::min(d, this->Radius);
  double bestD = 0.0;
  std::vector<Index> best;
  CountRadiusSearch search{ this->Radius };
  for (int pass = 0; pass < passes; ++pass)
  {
    std::vector<Index> kept = this->DistanceLocal(d);
    if (!this->Continue(1.0))
    {
      *found = 0.0;
      return {};
    }
    const double count = static_cast<double>(kept.size());
    if (kept.size() >= static_cast<std::size_t>(target) && d > bestD)
    {
      bestD = d;
      best.swap(kept);
      if (count <= tolerance * target || d >= this->Radius)
      {
        break;
      }
    }
    if (count <= 0.0)
    {
      d *= 0.5;
      continue;
    }
    d = search.Next(d, count, static_cast<double>(target));
  }
  *found = bestD;
  return best;
}

//------------------------------------------------------------------------------
std::vector<SampleElimination::Index> SampleElimination::EliminateToCountMaxMin(
  Index target, double area, double* achieved) const
{
  const double hex = std::sqrt(2.0 * area / (std::sqrt(3.0) * std::max<Index>(target, 1)));
  // 1. One greedy pass over all candidates at a distance aimed a little low, so that it
  // keeps a small surplus: the distance that keeps the target measured
  // hex (0.752 - 0.207 / f) with stratified candidates, f = candidates per target point
  // (bunny SOLT 0.695 at f = 4, 0.731 at 10, 0.734 at 20; dragon 0.709 at 4), aimed 2.5%
  // low (a surplus of ~5-10%).
  const double factor = static_cast<double>(this->M) / std::max<Index>(target, 1);
  const double guess = hex * std::max(0.3, 0.99 * ExpectedRelativeDistance(factor));
  double d1 = 0.0;
  std::vector<Index> first = this->SearchDistance(target, guess, 1.07, 8, &d1);
  if (!this->Continue(1.0))
  {
    *achieved = 0.0;
    return {};
  }
  if (first.empty())
  {
    *achieved = 0.0;
    return this->ToInput(
      this->CountLocal(target, std::min(this->Radius, RadiusForCount(area, target)), nullptr));
  }
  if (first.size() == static_cast<std::size_t>(target))
  {
    *achieved = d1;
    return this->ToInput(std::move(first));
  }
  // 2. The kept candidates become a sub-problem, their lists this object's lists
  // restricted to them: there the distance search goes on (cheap passes: a few conflicts
  // each) to the largest distance that still keeps the target, then weighted elimination
  // removes the last surplus, at most 1%, with weights over the neighbours within the list
  // radius (~0.78-0.86 hex in the resampler; a neighbour beyond it weighs below
  // (1 - 0.78)^8 = 5e-6, against ~2e-5 for one at the ~0.72 hex the set then has). An
  // earlier version searched the kept candidates again for lists to the full 2 r_max:
  // 0.5 s more at 1M points, and the same figures on the bunny. When the search cannot get
  // within 2% (it stopped at the list radius), that search is done after all: weighted
  // elimination of a large surplus over truncated lists would see many zero weights and
  // remove by index order, i.e. cut holes.
  const double twoRMax = RadiusForCount(area, target);
  const SampleElimination sub(*this, first);
  double d2 = 0.0;
  const double start = d1 * std::sqrt(static_cast<double>(first.size()) / (1.005 * target));
  std::vector<Index> second = sub.SearchDistance(target, std::max(d1, start), 1.01, 8, &d2);
  if (!this->Continue(1.0))
  {
    *achieved = 0.0;
    return {};
  }
  if (second.empty() || d2 < d1)
  {
    second.clear();
    for (Index k = 0; k < sub.M; ++k)
    {
      second.push_back(k);
    }
    d2 = d1;
  }
  *achieved = d2;
  std::vector<std::uint8_t> active(sub.M, 0);
  for (Index k : second)
  {
    active[k] = 1;
  }
  std::vector<Index> kept;
  if (second.size() > static_cast<std::size_t>(1.02 * target))
  {
    std::vector<double> xyz(3 * second.size());
    for (std::size_t k = 0; k < second.size(); ++k)
    {
      std::copy_n(sub.Candidates + 3 * static_cast<std::size_t>(second[k]), 3, xyz.data() + 3 * k);
    }
    SampleElimination full(xyz.data(), static_cast<Index>(second.size()), twoRMax, this->For);
    full.SetProgress(this->Progress);
    full.BuildNeighbors();
    kept = full.EliminateToCount(target, twoRMax); // ids into second, increasing
    for (Index& i : kept)
    {
      i = second[i];
    }
  }
  else
  {
    kept = sub.ToInput(sub.CountLocal(target, twoRMax, &active));
  }
  // Sub-problem ids -> this object's local ids -> input ids.
  for (Index& i : kept)
  {
    i = first[i];
  }
  return this->ToInput(std::move(kept));
}

//------------------------------------------------------------------------------
namespace
{
// The distance elimination's state and steps (see the header): candidates' lists, each
// candidate's conflicts (list prefix closer than d), the round-synchronous greedy.
struct DistanceRounds
{
  using Index = SampleElimination::Index;
  const Index* const* Ids;
  const float* const* Distances;
  const std::int32_t* Sizes;
  const double* Candidates;
  Index M;
  const SampleElimination::ParallelFor& For;
  double D;
  double D2;
  float Below, Above; // the float distances decide outside [Below, Above]
  LargeVector<std::int32_t> End, Degree;
  LargeVector<float> Weight;
  LargeVector<std::uint8_t> State; // 0 undecided, 1 kept, 2 removed
  LargeVector<std::int32_t> DecidedIn; // round of the decision (< 0: removed in it)

  DistanceRounds(const Index* const* ids, const float* const* distances, const std::int32_t* sizes,
    const double* candidates, Index m, const SampleElimination::ParallelFor& parallelFor, double d)
    : Ids(ids), Distances(distances), Sizes(sizes), Candidates(candidates), M(m), For(parallelFor)
    , D(d), D2(d * d), Below(static_cast<float>(d * (1.0 - 1e-5)))
    , Above(static_cast<float>(d * (1.0 + 1e-5))), End(m), Degree(m, 0), Weight(m, 0.0f)
    , State(m, 0), DecidedIn(m, 0)
  {
  }

  // Is a's k-th neighbour closer than d (exact double test near d)?
  bool Closer(Index a, std::int32_t k) const
  {
    const float dk = this->Distances[a][k];
    if (dk < this->Below || dk > this->Above)
    {
      return dk < this->Below;
    }
    const double* x = this->Candidates + 3 * static_cast<std::size_t>(a);
    const double* y = this->Candidates + 3 * static_cast<std::size_t>(this->Ids[a][k]);
    const double dx = x[0] - y[0], dy = x[1] - y[1], dz = x[2] - y[2];
    return dx * dx + dy * dy + dz * dz < this->D2;
  }

  // a is kept before b: fewer undecided conflicts, then smaller weight, then smaller id.
  bool Before(Index a, Index b) const
  {
    if (this->Degree[a] != this->Degree[b])
    {
      return this->Degree[a] < this->Degree[b];
    }
    if (this->Weight[a] != this->Weight[b])
    {
      return this->Weight[a] < this->Weight[b];
    }
    return a < b;
  }

  void CountConflicts()
  {
    this->For(this->M, [&](Index b, Index e) {
      for (Index i = b; i < e; ++i)
      {
        const float* dist = this->Distances[i];
        std::int32_t k = 0;
        for (; k < this->Sizes[i] && dist[k] <= this->Above; ++k)
        {
          if (this->Closer(i, k))
          {
            ++this->Degree[i];
            this->Weight[i] += static_cast<float>(Pow8(1.0 - std::min(1.0, dist[k] / this->D)));
          }
        }
        this->End[i] = k;
      }
    });
  }

  // 1. Kept: the undecided that go before all their undecided conflicting neighbours.
  void Keep(const LargeVector<Index>& undecided, std::int32_t round)
  {
    const Index nu = static_cast<Index>(undecided.size());
    LargeVector<std::uint8_t> keep(nu, 0);
    this->For(nu, [&](Index b, Index e) {
      for (Index t = b; t < e; ++t)
      {
        const Index a = undecided[t];
        bool first = true;
        for (std::int32_t k = 0; k < this->End[a] && first; ++k)
        {
          const Index j = this->Ids[a][k];
          first = this->State[j] != 0 || !this->Closer(a, k) || this->Before(a, j);
        }
        keep[t] = first;
      }
    });
    this->For(nu, [&](Index b, Index e) {
      for (Index t = b; t < e; ++t)
      {
        if (keep[t])
        {
          this->State[undecided[t]] = 1;
          this->DecidedIn[undecided[t]] = round;
        }
      }
    });
  }

  // 2. Their undecided conflicting neighbours are removed.
  void Remove(const LargeVector<Index>& undecided, std::int32_t round)
  {
    const Index nu = static_cast<Index>(undecided.size());
    this->For(nu, [&](Index b, Index e) {
      for (Index t = b; t < e; ++t)
      {
        const Index a = undecided[t];
        if (this->State[a] != 0)
        {
          continue;
        }
        for (std::int32_t k = 0; k < this->End[a]; ++k)
        {
          const Index j = this->Ids[a][k];
          if (this->State[j] == 1 && this->DecidedIn[j] == round && this->Closer(a, k))
          {
            this->DecidedIn[a] = -round; // removed this round (state set below)
            break;
          }
        }
      }
    });
    this->For(nu, [&](Index b, Index e) {
      for (Index t = b; t < e; ++t)
      {
        if (this->DecidedIn[undecided[t]] == -round)
        {
          this->State[undecided[t]] = 2;
        }
      }
    });
  }

  // 3. The rest lose the conflicts with everything decided in this round.
  void Discount(const LargeVector<Index>& undecided, std::int32_t round)
  {
    const Index nu = static_cast<Index>(undecided.size());
    this->For(nu, [&](Index b, Index e) {
      for (Index t = b; t < e; ++t)
      {
        const Index a = undecided[t];
        if (this->State[a] != 0)
        {
          continue;
        }
        std::int32_t lost = 0;
        for (std::int32_t k = 0; k < this->End[a]; ++k)
        {
          const Index j = this->Ids[a][k];
          lost += (this->DecidedIn[j] == round || this->DecidedIn[j] == -round) && this->Closer(a, k);
        }
        this->Degree[a] -= lost;
      }
    });
  }
};
} // namespace

//------------------------------------------------------------------------------
std::vector<SampleElimination::Index> SampleElimination::DistanceLocal(double d) const
{
  const Index m = this->M;
  DistanceRounds rounds(this->ListIds.data(), this->ListDistances.data(), this->ListSize.data(),
    this->Candidates, m, this->For, d);
  rounds.CountConflicts();
  LargeVector<Index> undecided(m);
  for (Index i = 0; i < m; ++i)
  {
    undecided[i] = i;
  }
  for (std::int32_t round = 1; !undecided.empty(); ++round)
  {
    if (!this->Continue(1.0 - static_cast<double>(undecided.size()) / std::max<Index>(m, 1)))
    {
      return {};
    }
    rounds.Keep(undecided, round);
    rounds.Remove(undecided, round);
    rounds.Discount(undecided, round);
    Index w = 0;
    for (Index t = 0; t < static_cast<Index>(undecided.size()); ++t)
    {
      if (rounds.State[undecided[t]] == 0)
      {
        undecided[w++] = undecided[t];
      }
    }
    undecided.resize(w);
  }
  std::vector<Index> kept;
  for (Index i = 0; i < m; ++i)
  {
    if (rounds.State[i] == 1)
    {
      kept.push_back(i);
    }
  }
  return kept;
}

} // namespace solt
