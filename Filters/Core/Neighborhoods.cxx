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
void Neighborhoods::CompactRows(const std::uint8_t* sizes)
{
  if (this->Offsets.empty())
  {
    return;
  }
  const std::size_t n = this->Offsets.size() - 1;
  std::int64_t kept = 0;
  for (std::size_t p = 0; p < n; ++p)
  {
    // Row p starts at or after `kept`: moving down never overwrites a later row.
    const std::int64_t b = this->Offsets[p], e = this->Offsets[p + 1];
    const std::int64_t m = std::min<std::int64_t>(sizes[p], e - b);
    if (kept != b)
    {
      std::copy(this->Ids.begin() + b, this->Ids.begin() + b + m, this->Ids.begin() + kept);
    }
    this->Offsets[p] = kept;
    kept += m;
  }
  this->Offsets[n] = kept;
  // The tail's pages go back to the system in place: a copy to a buffer of the kept size
  // would hold the full rows and the kept ones at once (the merge's transient peak).
  const std::size_t full = this->Ids.size();
  this->Ids.resize(static_cast<std::size_t>(kept));
  ReleasePages(this->Ids.data() + kept, (full - static_cast<std::size_t>(kept)) * sizeof(Index));
}

//------------------------------------------------------------------------------
void Neighborhoods::Release()
{
  LargeVector<std::int64_t>().swap(this->Offsets);
  LargeVector<Index>().swap(this->Ids);
}
} // namespace solt
