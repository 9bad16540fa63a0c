// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IndexedHeap.h
 * @brief The max-heap of the weighted sample eliminations (SampleElimination,
 * AdaptiveElimination): items keyed by (count, weight), ties by the larger index, with
 * positions for in-place key decreases (a removal lowers its neighbours' weights), so
 * each item is in the heap once. The order is a strict total order on the keys, so the
 * sequence of tops does not depend on how the heap is laid out. Design notes:
 * docs/design/resampling.md.
 */
#ifndef solt_IndexedHeap_h
#define solt_IndexedHeap_h

#include <cstdint>
#include <utility>
#include <vector>

namespace solt
{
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
} // namespace solt

#endif
