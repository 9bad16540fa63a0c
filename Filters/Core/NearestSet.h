// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NearestSet.h
 * @brief The k nearest found so far by (squared distance, id), kept sorted by insertion:
 * the exact k-nearest queries of PointGrid and PointKdTree share it (k <= 128). VTK-free.
 */
#ifndef solt_NearestSet_h
#define solt_NearestSet_h

#include <cstdint>

namespace solt
{
struct NearestSet
{
  static constexpr int MaxK = 128;
  int K = 0;
  int Count = 0;
  double D[MaxK];
  std::int32_t Id[MaxK];

  explicit NearestSet(int k)
    : K(k < 0 ? 0 : (k > MaxK ? MaxK : k))
  {
  }
  bool Full() const { return this->Count == this->K; }
  double Worst() const { return this->D[this->K - 1]; }
  std::int32_t WorstId() const { return this->Id[this->K - 1]; }
  void Offer(double d, std::int32_t id)
  {
    if (this->Full() && !(d < this->Worst() || (d == this->Worst() && id < this->WorstId())))
    {
      return;
    }
    int pos = this->Count < this->K ? this->Count++ : this->K - 1;
    while (pos > 0 && (d < this->D[pos - 1] || (d == this->D[pos - 1] && id < this->Id[pos - 1])))
    {
      this->D[pos] = this->D[pos - 1];
      this->Id[pos] = this->Id[pos - 1];
      --pos;
    }
    this->D[pos] = d;
    this->Id[pos] = id;
  }
  /// Copies the set out (ids, and squared distances when d2 is not null); returns Count.
  int Write(std::int32_t* ids, double* d2) const
  {
    for (int j = 0; j < this->Count; ++j)
    {
      ids[j] = this->Id[j];
      if (d2)
      {
        d2[j] = this->D[j];
      }
    }
    return this->Count;
  }
};
} // namespace solt

#endif
