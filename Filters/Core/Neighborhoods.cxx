// SPDX-License-Identifier: BSD-3-Clause
#include "Neighborhoods.h"

#include <algorithm>
#include <cstddef>

namespace solt
{
//------------------------------------------------------------------------------
void Neighborhoods::AllocateFixedRows(Index n, int k)
{
  this->Offsets.resize(static_cast<std::size_t>(n) + 1);
  this->Ids.resize(static_cast<std::size_t>(n) * k);
  for (Index i = 0; i <= n; ++i)
  {
    this->Offsets[i] = static_cast<std::int64_t>(i) * k;
  }
}

//------------------------------------------------------------------------------
void Neighborhoods::AssignFromSlots(
  Index n, int cap, const Index* slots, const std::uint8_t* counts)
{
  this->Offsets.resize(static_cast<std::size_t>(n) + 1);
  this->Offsets[0] = 0;
  for (Index i = 0; i < n; ++i)
  {
    this->Offsets[i + 1] = this->Offsets[i] + counts[i];
  }
  this->Ids.resize(static_cast<std::size_t>(this->Offsets[n]));
  for (Index i = 0; i < n; ++i)
  {
    const Index* row = slots + static_cast<std::size_t>(i) * cap;
    std::copy(row, row + counts[i], this->Ids.begin() + this->Offsets[i]);
  }
}
//------------------------------------------------------------------------------
void Neighborhoods::Release()
{
  LargeVector<std::int64_t>().swap(this->Offsets);
  LargeVector<Index>().swap(this->Ids);
}
} // namespace solt
