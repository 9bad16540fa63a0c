// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file WeightedElimination.h
 * @brief The one weighted sample elimination kernel (Yuksel 2015, "Sample Elimination for
 * Generating Poisson Disk Sample Sets"), for a uniform or a spatially varying pair radius
 * and fixed samples, VTK-free. SampleElimination (plain blue noise) and
 * AdaptiveElimination (feature-aware blue noise) build the neighbour lists and call it.
 *
 * Candidate c weighs sum_j w(d_cj) over its live neighbours j (live candidates and the
 * fixed samples), w(d) = (1 - max(d, r_min) / s)^8 for d < s and 0 beyond, where the
 * caller's `Scale(c, j)` gives the pair radius s (2 r_max; uniform, or min(sigma_c,
 * sigma_j)) and the clamp r_min (Yuksel's 0.65 r_max (1 - (N / M)^1.5) scaled alike).
 * Heavy candidates are removed and their neighbours lightened until `target` are left;
 * fixed samples weigh but are never removed.
 *
 * Removal order (`rounds`): off, one at a time, the heaviest first (an indexed heap; ties
 * to the larger index). On, the bulk goes in synchronous rounds first: every live
 * candidate heavier than all its live neighbours (a local maximum of (weight, index); two
 * neighbours cannot both be) is removed at once and the others lose those neighbours'
 * terms, each summed in its list's order; once a round's maxima reach a quarter of the
 * surplus left, the rest goes one at a time, heaviest first, on a heap whose keys may be
 * stale (a stale top is pushed back with its current key): the same order as the indexed
 * heap with fewer heap moves. Every step reads only what the previous one wrote: the
 * result depends on the inputs only, not on threads.
 *
 * Lists: `Size(c)`, `Id(c, k)` (a fixed sample < numFixed, else numFixed + candidate) and
 * `Distance(c, k)` (float) of candidate c's neighbours, symmetric (j in c's list iff c in
 * j's, same distance); with `rounds` on, also by increasing id (a round subtracts the
 * removed maxima's terms going through the maxima in increasing order, which is then
 * each list's order).
 */
#ifndef solt_WeightedElimination_h
#define solt_WeightedElimination_h

#include "IndexedHeap.h"
#include "LargeAllocator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

namespace solt
{
namespace WeightedElimination
{
using Index = std::int32_t;
/// ParallelFor(n, f): f(begin, end) over disjoint ranges covering [0, n), any threads.
using ParallelFor = std::function<void(Index, const std::function<void(Index, Index)>&)>;

/// The round phase ends when its maxima reach 1 / TailFactor of the surplus left.
constexpr int TailFactor = 4;

inline double Pow8(double x)
{
  const double x2 = x * x, x4 = x2 * x2;
  return x4 * x4;
}

/// Yuksel's pair weight at distance d, pair radius s, clamp rMin.
inline double PairWeight(double d, double s, double rMin)
{
  const double dh = std::max(d, rMin);
  return Pow8(std::max(0.0, 1.0 - dh / s));
}

/// Yuksel's clamp r_min as a fraction of the pair radius s = 2 r_max: 0.65 r_max (1 -
/// (target / candidates)^1.5) / s.
inline double ClampOfPairRadius(double ratio)
{
  return 0.5 * 0.65 * (1.0 - std::pow(std::min(1.0, ratio), 1.5));
}

/// The weights and the removal steps shared by the two orders. weightOf(c, j, d): the pair
/// weight of candidate c and neighbour j (fixed < F, else F + candidate) at distance d.
template <typename Lists, typename WeightOf, typename Flags>
struct Removal
{
  const Lists& L;
  const WeightOf& PairWeight;
  Index F;
  Flags& Alive;
  std::vector<double> Weight;
  LargeVector<Index> Dominator; // FindMaxima's: a live neighbour above, or -1

  void Initialize(const LargeVector<Index>& live, Index m, const ParallelFor& parallelFor)
  {
    this->Weight.assign(m, 0.0);
    parallelFor(static_cast<Index>(live.size()), [&](Index b, Index e) {
      for (Index k = b; k < e; ++k)
      {
        const Index c = live[k];
        for (std::int32_t q = 0; q < this->L.Size(c); ++q)
        {
          const Index j = this->L.Id(c, q);
          if (j < this->F || this->Alive[j - this->F])
          {
            this->Weight[c] += this->PairWeight(c, j, this->L.Distance(c, q));
          }
        }
      }
    });
  }

  bool Above(Index a, Index b) const
  {
    return this->Weight[a] != this->Weight[b] ? this->Weight[a] > this->Weight[b] : a > b;
  }

  // One at a time, the heaviest first (Yuksel's order), on an indexed heap.
  void ByHeap(const LargeVector<Index>& live, Index surplus)
  {
    std::vector<std::int32_t> rank(this->Weight.size(), -1); // not live: below every live one
    for (const Index c : live)
    {
      rank[c] = 0;
    }
    IndexedHeap heap(this->Weight, rank);
    for (Index left = surplus; left > 0; --left)
    {
      const Index c = heap.Top();
      heap.Pop();
      this->Alive[c] = 0;
      for (std::int32_t q = 0; q < this->L.Size(c); ++q)
      {
        const Index j = this->L.Id(c, q);
        if (j >= this->F && this->Alive[j - this->F])
        {
          this->Weight[j - this->F] -= this->PairWeight(j - this->F, this->F + c, this->L.Distance(c, q));
          heap.Decreased(j - this->F);
        }
      }
    }
  }

  // The same order on a heap of (weight, index) keys that may be stale: a removal only
  // lowers its neighbours' weights, so a key is never below its candidate's (weight,
  // index) and a top whose key is current is the heaviest; a stale top takes its current
  // key and sinks in place. Fewer heap moves than one sift per lowered neighbour; four
  // children per node (a cache line of keys) halve a binary heap's depth. The order of
  // (weight, index) is total, so the removals do not depend on the heap's layout.
  void ByLazyHeap(const LargeVector<Index>& live, Index surplus)
  {
    struct Key
    {
      double Weight;
      Index Id;
      bool operator<(const Key& o) const
      {
        return this->Weight != o.Weight ? this->Weight < o.Weight : this->Id < o.Id;
      }
    };
    LargeVector<Key> heap(live.size());
    for (std::size_t k = 0; k < live.size(); ++k)
    {
      heap[k] = { this->Weight[live[k]], live[k] };
    }
    const std::size_t n0 = heap.size();
    auto sink = [&heap](std::size_t at, const Key key) {
      const std::size_t n = heap.size();
      for (;;)
      {
        const std::size_t first = 4 * at + 1;
        if (first >= n)
        {
          break;
        }
        std::size_t child = first;
        const std::size_t last = std::min(first + 4, n);
        for (std::size_t c = first + 1; c < last; ++c)
        {
          if (heap[child] < heap[c])
          {
            child = c;
          }
        }
        if (!(key < heap[child]))
        {
          break;
        }
        heap[at] = heap[child];
        at = child;
      }
      heap[at] = key;
    };
    for (std::size_t at = n0 > 1 ? (n0 - 2) / 4 + 1 : 0; at-- > 0;)
    {
      sink(at, heap[at]);
    }
    for (Index left = surplus; left > 0 && !heap.empty();)
    {
      const Index c = heap[0].Id;
      if (heap[0].Weight != this->Weight[c])
      {
        sink(0, { this->Weight[c], c });
        continue;
      }
      const Key last = heap.back();
      heap.pop_back();
      if (!heap.empty())
      {
        sink(0, last);
      }
      --left;
      this->Alive[c] = 0;
      for (std::int32_t q = 0; q < this->L.Size(c); ++q)
      {
        const Index j = this->L.Id(c, q);
        if (j >= this->F && this->Alive[j - this->F])
        {
          this->Weight[j - this->F] -=
            this->PairWeight(j - this->F, this->F + c, this->L.Distance(c, q));
        }
      }
    }
  }

  // The live local maxima of (weight, index) into removing (1) and maxima. A candidate
  // that is not one remembers the live neighbour found above it (Dominator): while that
  // neighbour is alive and still above it, it is not one either, without its list.
  void FindMaxima(const LargeVector<Index>& live, const ParallelFor& parallelFor,
    LargeVector<std::uint8_t>& removing, LargeVector<Index>& maxima)
  {
    this->Dominator.resize(this->Alive.size(), -1);
    parallelFor(static_cast<Index>(live.size()), [&](Index b, Index e) {
      for (Index k = b; k < e; ++k)
      {
        const Index c = live[k];
        const Index d = this->Dominator[c];
        if (d >= 0 && this->Alive[d] && this->Above(d, c))
        {
          removing[c] = 0;
          continue;
        }
        bool top = true;
        for (std::int32_t q = 0; q < this->L.Size(c) && top; ++q)
        {
          const Index j = this->L.Id(c, q);
          top = !(j >= this->F && this->Alive[j - this->F] && !this->Above(c, j - this->F));
          if (!top)
          {
            this->Dominator[c] = j - this->F;
          }
        }
        removing[c] = top;
      }
    });
    maxima.clear();
    for (const Index c : live)
    {
      if (removing[c])
      {
        maxima.push_back(c);
      }
    }
  }

  // The widest id distance from a candidate to a candidate in its list.
  Index Window(Index m, const ParallelFor& parallelFor) const
  {
    LargeVector<Index> widest(static_cast<std::size_t>(m), 0);
    parallelFor(m, [&](Index b, Index e) {
      for (Index c = b; c < e; ++c)
      {
        for (std::int32_t q = 0; q < this->L.Size(c); ++q)
        {
          const Index j = this->L.Id(c, q) - this->F;
          widest[c] = std::max(widest[c], j >= 0 ? (j > c ? j - c : c - j) : 0);
        }
      }
    });
    return widest.empty() ? 0 : *std::max_element(widest.begin(), widest.end());
  }

  // The maxima go; their live neighbours lose their terms. The lists are symmetric (same
  // distance both ways) and ordered by neighbour, so going through the maxima in
  // increasing order subtracts each neighbour's terms in its own list's order: the sums
  // are those of a sweep of every live list, from the maxima's lists alone. In parallel
  // over ranges of the neighbours: a range [b, e) goes through the maxima within `window`
  // ids of it (the widest id distance in a list), in increasing order, and lowers only its
  // own candidates.
  void RemoveMaxima(LargeVector<Index>& live, LargeVector<std::uint8_t>& removing,
    const LargeVector<Index>& maxima, Index window, const ParallelFor& parallelFor)
  {
    for (const Index c : maxima)
    {
      this->Alive[c] = 0;
    }
    // Ranges of at least 4 windows, so that at most a third of the maxima read is read
    // twice.
    const std::int64_t m = static_cast<std::int64_t>(this->Alive.size());
    const std::int64_t size = std::max<std::int64_t>(65536, 4 * static_cast<std::int64_t>(window));
    const auto ranges = static_cast<Index>((m + size - 1) / size);
    parallelFor(ranges, [&](Index r0, Index r1) {
      for (Index r = r0; r < r1; ++r)
      {
        const std::int64_t b = r * size, e = std::min(m, b + size);
        auto k = std::lower_bound(maxima.begin(), maxima.end(), b - window);
        const auto k1 = std::upper_bound(k, maxima.end(), e - 1 + window);
        for (; k != k1; ++k)
        {
          const Index c = *k;
          for (std::int32_t q = 0; q < this->L.Size(c); ++q)
          {
            const Index j = this->L.Id(c, q) - this->F;
            if (j >= b && j < e && this->Alive[j])
            {
              this->Weight[j] -= this->PairWeight(j, this->F + c, this->L.Distance(c, q));
            }
          }
        }
      }
    });
    for (const Index c : maxima)
    {
      removing[c] = 0;
    }
    Flags& alive = this->Alive;
    live.erase(std::remove_if(live.begin(), live.end(), [&alive](Index c) { return !alive[c]; }),
      live.end());
  }
};

/// Removes candidates (alive[c] = 0) until `target` of the alive ones are left; alive is
/// a vector of m byte flags (std::vector or LargeVector).
/// Returns false when progress (called after every round with the share of the surplus
/// removed) returned false. scale(c, j) -> std::pair<double, double> (s, r_min).
template <typename Lists, typename Scale, typename Flags>
bool Eliminate(const Lists& lists, Index numFixed, Index m, Flags& alive,
  Index target, const Scale& scale, const ParallelFor& parallelFor, bool rounds,
  const std::function<bool(double)>& progress)
{
  auto weightOf = [&scale](Index c, Index j, float d) {
    const auto sr = scale(c, j);
    return PairWeight(static_cast<double>(d), sr.first, sr.second);
  };
  LargeVector<Index> live; // the alive candidates, increasing
  for (Index c = 0; c < m; ++c)
  {
    if (alive[c])
    {
      live.push_back(c);
    }
  }
  target = std::max<Index>(0, target);
  const Index start = static_cast<Index>(live.size());
  if (start <= target)
  {
    return true;
  }
  Removal<Lists, decltype(weightOf), Flags> removal{ lists, weightOf, numFixed, alive, {}, {} };
  removal.Initialize(live, m, parallelFor);
  LargeVector<std::uint8_t> removing(m, 0);
  LargeVector<Index> maxima;
  const Index window = rounds ? removal.Window(m, parallelFor) : 0;
  while (static_cast<Index>(live.size()) > target)
  {
    const Index surplus = static_cast<Index>(live.size()) - target;
    if (rounds)
    {
      removal.FindMaxima(live, parallelFor, removing, maxima);
    }
    if (!rounds || static_cast<Index>(maxima.size()) * TailFactor > surplus)
    {
      if (rounds)
      {
        removal.ByLazyHeap(live, surplus);
      }
      else
      {
        removal.ByHeap(live, surplus);
      }
      return true;
    }
    removal.RemoveMaxima(live, removing, maxima, window, parallelFor);
    if (progress &&
      !progress(static_cast<double>(start - static_cast<Index>(live.size())) / (start - target)))
    {
      return false;
    }
  }
  return true;
}
} // namespace WeightedElimination
} // namespace solt

#endif
