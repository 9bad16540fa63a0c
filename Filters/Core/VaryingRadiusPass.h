// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file VaryingRadiusPass.h
 * @brief One distance pass with a spatially varying radius, for AdaptiveElimination's
 * distance passes (feature-aware blue noise), VTK-free, header-only.
 *
 * Input: AdaptiveElimination's lists, candidate c's Size[c] pairs (neighbour, d / sigma_ij)
 * by increasing neighbour, a neighbour below F being a fixed sample and F + l candidate l.
 * Run(alpha, in, kept) keeps a maximal independent set of the candidates flagged in `in`
 * for the conflict rule d_ij < alpha sigma_ij, the fixed samples kept from the start.
 * Threads: the rounds run through the ParallelFor; the set does not depend on it.
 */
#ifndef solt_VaryingRadiusPass_h
#define solt_VaryingRadiusPass_h

#include "LargeAllocator.h"
#include "SampleElimination.h"
#include "WeightedElimination.h"

#include <cstdint>
#include <utility>

namespace solt
{
//------------------------------------------------------------------------------
// One distance pass at relative distance alpha over the lists (neighbour, d / sigma_ij):
// SampleElimination's min-degree greedy in synchronous rounds for the conflict rule
// d_ij < alpha sigma_ij. In a round, every undecided candidate that goes before all its
// undecided conflicting neighbours in the order "fewer undecided conflicts, then smaller
// closeness weight sum (1 - q_ij / alpha)^8 (fixed at the start), then smaller index" is
// kept, its undecided conflicting neighbours are removed, and the others' conflict counts
// drop. Each step reads only what the previous one wrote: the same set on any threads.
struct VaryingRadiusPass
{
  using Index = std::int32_t;
  using Pair = std::pair<Index, float>;
  const Pair* const* List;
  const std::int32_t* Size;
  Index F, M;
  const SampleElimination::ParallelFor& For;
  float Alpha = 0.0f;
  LargeVector<std::int32_t> Degree, DecidedIn; // DecidedIn: round kept (< 0: removed in)
  LargeVector<float> Weight;
  LargeVector<std::uint8_t> State; // 0 undecided, 1 kept, 2 removed or not in the set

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

  // The undecided candidates: those flagged in `in` and not within alpha of a fixed sample
  // (the fixed samples come first in a list); their conflicts among themselves.
  LargeVector<Index> Start(const LargeVector<std::uint8_t>& in)
  {
    this->Degree.assign(this->M, 0);
    this->DecidedIn.assign(this->M, 0);
    this->Weight.assign(this->M, 0.0f);
    this->State.assign(this->M, 2);
    this->For(this->M, [&](Index b, Index e) {
      for (Index c = b; c < e; ++c)
      {
        bool free = in[c] != 0;
        for (std::int32_t q = 0; free && q < this->Size[c] && this->List[c][q].first < this->F; ++q)
        {
          free = !(this->List[c][q].second < this->Alpha);
        }
        this->State[c] = free ? 0 : 2;
      }
    });
    this->For(this->M, [&](Index b, Index e) {
      for (Index c = b; c < e; ++c)
      {
        if (this->State[c] != 0)
        {
          continue;
        }
        for (std::int32_t q = 0; q < this->Size[c]; ++q)
        {
          const Pair& nb = this->List[c][q];
          const bool conflict = nb.first >= this->F && nb.second < this->Alpha;
          if (conflict && this->State[nb.first - this->F] == 0)
          {
            ++this->Degree[c];
            const double w = WeightedElimination::Pow8(1.0 - nb.second / this->Alpha);
            this->Weight[c] += static_cast<float>(w);
          }
        }
      }
    });
    LargeVector<Index> undecided;
    for (Index c = 0; c < this->M; ++c)
    {
      if (this->State[c] == 0)
      {
        undecided.push_back(c);
      }
    }
    return undecided;
  }

  // Calls f(a, j) for a's conflicting candidate neighbours j (local ids) while it returns true.
  template <typename Visit>
  void Conflicts(Index a, const Visit& f) const
  {
    for (std::int32_t q = 0; q < this->Size[a]; ++q)
    {
      const Pair& nb = this->List[a][q];
      if (nb.first >= this->F && nb.second < this->Alpha && !f(nb.first - this->F))
      {
        return;
      }
    }
  }

  void Round(LargeVector<Index>& undecided, std::int32_t round)
  {
    const Index nu = static_cast<Index>(undecided.size());
    LargeVector<std::uint8_t> flag(nu, 0);
    // 1. Kept: the undecided that go before all their undecided conflicting neighbours.
    this->For(nu, [&](Index b, Index e) {
      for (Index t = b; t < e; ++t)
      {
        const Index a = undecided[t];
        bool first = true;
        this->Conflicts(a, [&](Index j) {
          first = this->State[j] != 0 || this->Before(a, j);
          return first;
        });
        flag[t] = first;
      }
    });
    this->For(nu, [&](Index b, Index e) {
      for (Index t = b; t < e; ++t)
      {
        if (flag[t])
        {
          this->State[undecided[t]] = 1;
          this->DecidedIn[undecided[t]] = round;
        }
      }
    });
    // 2. Their undecided conflicting neighbours are removed.
    this->For(nu, [&](Index b, Index e) {
      for (Index t = b; t < e; ++t)
      {
        const Index a = undecided[t];
        bool removed = false;
        if (this->State[a] == 0)
        {
          this->Conflicts(a, [&](Index j) {
            removed = this->State[j] == 1 && this->DecidedIn[j] == round;
            return !removed;
          });
        }
        flag[t] = removed;
      }
    });
    this->For(nu, [&](Index b, Index e) {
      for (Index t = b; t < e; ++t)
      {
        if (flag[t])
        {
          this->State[undecided[t]] = 2;
          this->DecidedIn[undecided[t]] = -round;
        }
      }
    });
    // 3. The rest lose their conflicts with the candidates removed in this round.
    this->For(nu, [&](Index b, Index e) {
      for (Index t = b; t < e; ++t)
      {
        const Index a = undecided[t];
        if (this->State[a] != 0)
        {
          continue;
        }
        std::int32_t lost = 0;
        this->Conflicts(a, [&](Index j) {
          lost += this->DecidedIn[j] == -round;
          return true;
        });
        this->Degree[a] -= lost;
      }
    });
    Index w = 0;
    for (Index t = 0; t < nu; ++t)
    {
      if (this->State[undecided[t]] == 0)
      {
        undecided[w++] = undecided[t];
      }
    }
    undecided.resize(w);
  }

  // The pass at alpha: kept[c] = 1 for the kept candidates; returns their number.
  Index Run(float alpha, const LargeVector<std::uint8_t>& in, LargeVector<std::uint8_t>& kept)
  {
    this->Alpha = alpha;
    LargeVector<Index> undecided = this->Start(in);
    for (std::int32_t round = 1; !undecided.empty(); ++round)
    {
      this->Round(undecided, round);
    }
    kept.assign(this->M, 0);
    Index count = 0;
    for (Index c = 0; c < this->M; ++c)
    {
      kept[c] = this->State[c] == 1;
      count += kept[c];
    }
    return count;
  }
};
} // namespace solt

#endif
