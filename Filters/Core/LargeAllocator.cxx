// SPDX-License-Identifier: BSD-3-Clause
#include "LargeAllocator.h"

#include <cstdint>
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

void ReleasePages(void* p, std::size_t bytes)
{
#if defined(__linux__)
  const std::size_t page = 4096; // a multiple of it is a multiple of any smaller page
  const auto begin = (reinterpret_cast<std::uintptr_t>(p) + page - 1) / page * page;
  const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) / page * page;
  if (p && end > begin)
  {
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_DONTNEED);
  }
#else
  (void)p;
  (void)bytes;
#endif
}
} // namespace solt
