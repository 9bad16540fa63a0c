// SPDX-License-Identifier: BSD-3-Clause
#include "LargeAllocator.h"

#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace solt
{
void* AllocateLarge(std::size_t bytes)
{
  void* p = nullptr;
#if defined(__linux__)
  constexpr std::size_t huge = std::size_t(2) << 20;
  if (bytes >= HugePageThreshold)
  {
    const std::size_t rounded = (bytes + huge - 1) / huge * huge;
    p = std::aligned_alloc(huge, rounded);
    if (p)
    {
      madvise(p, rounded, MADV_HUGEPAGE); // a hint: failure only costs speed
      return p;
    }
  }
#endif
  p = std::malloc(bytes > 0 ? bytes : 1);
  if (!p)
  {
    throw std::bad_alloc();
  }
  return p;
}
} // namespace solt
