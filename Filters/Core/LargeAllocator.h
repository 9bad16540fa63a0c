// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LargeAllocator.h
 * @brief Allocation of large per-point buffers on transparent huge pages (Linux).
 *
 * SOLT's stages allocate tens to hundreds of MB of fresh per-point buffers (neighbour
 * lists, proposals, triangles); with 4 KiB pages the first touch of every page is a page
 * fault. Buffers of at least `HugePageThreshold` bytes (1 MiB) are therefore allocated
 * 2 MiB-aligned and marked `madvise(MADV_HUGEPAGE)`, which Debian's default THP mode
 * ("madvise") honours. The memory comes from std::aligned_alloc / std::malloc, so
 * `std::free` releases it (VTK's VTK_DATA_ARRAY_FREE can take ownership). Measured cost
 * of the page faults: docs/design/grids-and-memory.md.
 */
#ifndef solt_LargeAllocator_h
#define solt_LargeAllocator_h


#include <cstddef>
#include <vector>

namespace solt
{
constexpr std::size_t HugePageThreshold = std::size_t(1) << 20;

/// Allocates bytes (throws std::bad_alloc on failure); release with std::free.
void* AllocateLarge(std::size_t bytes);

/// Gives the whole pages inside [p, p + bytes) back to the system (Linux; elsewhere it
/// does nothing) while the allocation and its address stay: their contents are undefined
/// until the caller writes the whole range again (a page comes back zero-filled on its
/// first touch). For a buffer that others point to and that a stage does not read.
void ReleasePages(void* p, std::size_t bytes);

template <typename T>
struct LargeAllocator
{
  using value_type = T;
  LargeAllocator() = default;
  template <typename U>
  LargeAllocator(const LargeAllocator<U>&) noexcept
  {
  }
  T* allocate(std::size_t n) { return static_cast<T*>(AllocateLarge(n * sizeof(T))); }
  void deallocate(T* p, std::size_t) noexcept;
  template <typename U>
  bool operator==(const LargeAllocator<U>&) const noexcept
  {
    return true;
  }
  template <typename U>
  bool operator!=(const LargeAllocator<U>&) const noexcept
  {
    return false;
  }
};

/// A std::vector whose storage is a large allocation.
template <typename T>
using LargeVector = std::vector<T, LargeAllocator<T>>;
} // namespace solt

#include <cstdlib>
template <typename T>
void solt::LargeAllocator<T>::deallocate(T* p, std::size_t) noexcept
{
  std::free(p);
}

#endif
