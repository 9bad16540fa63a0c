// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DisjointSets.h
 * @brief Union-find over [0, n) with path halving; a union makes the smaller root the
 * parent, so every set's root is its smallest member. VTK-free, header-only.
 */
#ifndef solt_DisjointSets_h
#define solt_DisjointSets_h

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace solt
{
/// Over indices of type I (a signed integer type wide enough for n).
template <typename I>
struct BasicDisjointSets
{
  std::vector<I> Parent;
  explicit BasicDisjointSets(I n = 0) { this->Reset(n); }
  /// n singletons.
  void Reset(I n)
  {
    this->Parent.resize(static_cast<std::size_t>(n));
    std::iota(this->Parent.begin(), this->Parent.end(), I(0));
  }
  I Find(I x)
  {
    while (this->Parent[x] != x)
    {
      this->Parent[x] = this->Parent[this->Parent[x]];
      x = this->Parent[x];
    }
    return x;
  }
  /// False when a and b were in one set already.
  bool Unite(I a, I b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a == b)
    {
      return false;
    }
    this->Parent[std::max(a, b)] = std::min(a, b);
    return true;
  }
};

using DisjointSets = BasicDisjointSets<std::int64_t>;
} // namespace solt

#endif
