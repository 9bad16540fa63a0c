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
 * surplus left, the rest goes one at a time on the heap. Every step reads only what the
 * previous one wrote: the result depends on the inputs only, not on threads.
 *
 * Lists: `Size(c)`, `Id(c, k)` (a fixed sample < numFixed, else numFixed + candidate) and
 * `Distance(c, k)` (float) of candidate c's neighbours, symmetric (j in c's list iff c in
 * j's, same distance).
 */
#ifndef solt_WeightedElimination_h
#define solt_WeightedElimination_h

#include "IndexedHeap.h"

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

/// Removes candidates (alive[c] = 0) until `target` of the alive ones are left.
/// Returns false when progress (called after every round with the share of the surplus
/// removed) returned false. scale(c, j) -> std::pair<double, double> (s, r_min).
template <typename Lists, typename Scale>
bool Eliminate(const Lists& lists, Index numFixed, Index m, std::vector<std::uint8_t>& alive,
  Index target, const Scale& scale, const ParallelFor& parallelFor, bool rounds,
  const std::function<bool(double)>& progress)
{
  const Index F = numFixed;
  auto weightOf = [&](Index c, Index j, float d) {
    const auto sr = scale(c, j);
    return PairWeight(static_cast<double>(d), sr.first, sr.second);
  };
  std::vector<Index> live; // the alive candidates, increasing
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
  std::vector<double> weight(m, 0.0);
  parallelFor(start, [&](Index b, Index e) {
    for (Index k = b; k < e; ++k)
    {
      const Index c = live[k];
      for (std::int32_t q = 0; q < lists.Size(c); ++q)
      {
        const Index j = lists.Id(c, q);
        if (j < F || alive[j - F])
        {
          weight[c] += weightOf(c, j, lists.Distance(c, q));
        }
      }
    }
  });
  auto above = [&weight](Index a, Index b) {
    return weight[a] != weight[b] ? weight[a] > weight[b] : a > b;
  };
  std::vector<std::uint8_t> removing(m, 0);
  std::vector<Index> maxima;
  while (static_cast<Index>(live.size()) > target)
  {
    const Index n = static_cast<Index>(live.size());
    maxima.clear();
    if (rounds)
    {
      parallelFor(n, [&](Index b, Index e) {
        for (Index k = b; k < e; ++k)
        {
          const Index c = live[k];
          bool top = true;
          for (std::int32_t q = 0; q < lists.Size(c) && top; ++q)
          {
            const Index j = lists.Id(c, q);
            top = !(j >= F && alive[j - F] && !above(c, j - F));
          }
          removing[c] = top;
        }
      });
      for (const Index c : live)
      {
        if (removing[c])
        {
          maxima.push_back(c);
        }
      }
    }
    const Index surplus = n - target;
    if (!rounds || static_cast<Index>(maxima.size()) * TailFactor > surplus)
    {
      // The tail: one at a time, the heaviest first (Yuksel's order), on an indexed heap.
      std::vector<std::int32_t> rank(m, -1); // not live: below every live one
      for (const Index c : live)
      {
        rank[c] = 0;
      }
      IndexedHeap heap(weight, rank);
      for (Index left = surplus; left > 0; --left)
      {
        const Index c = heap.Top();
        heap.Pop();
        alive[c] = 0;
        for (std::int32_t q = 0; q < lists.Size(c); ++q)
        {
          const Index j = lists.Id(c, q);
          if (j >= F && alive[j - F])
          {
            weight[j - F] -= weightOf(j - F, F + c, lists.Distance(c, q));
            heap.Decreased(j - F);
          }
        }
      }
      return true;
    }
    for (const Index c : maxima)
    {
      alive[c] = 0;
    }
    parallelFor(n, [&](Index b, Index e) {
      for (Index k = b; k < e; ++k)
      {
        const Index c = live[k];
        if (!alive[c])
        {
          continue;
        }
        for (std::int32_t q = 0; q < lists.Size(c); ++q)
        {
          const Index j = lists.Id(c, q);
          if (j >= F && removing[j - F])
          {
            weight[c] -= weightOf(c, j, lists.Distance(c, q));
          }
        }
      }
    });
    for (const Index c : maxima)
    {
      removing[c] = 0;
    }
    live.erase(std::remove_if(live.begin(), live.end(), [&alive](Index c) { return !alive[c]; }),
      live.end());
    if (progress && !progress(static_cast<double>(start - static_cast<Index>(live.size())) / (start - target)))
    {
      return false;
    }
  }
  return true;
}
} // namespace WeightedElimination
} // namespace solt

#endif
