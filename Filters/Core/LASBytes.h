// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LASBytes.h
 * @brief (private) Little-endian field access for LAS records: memcpy into a value (never
 * a cast of a packed struct), byte-swapped on a big-endian host. VTK-free.
 */
#ifndef solt_LASBytes_h
#define solt_LASBytes_h

#include <algorithm>
#include <cstddef>
#include <cstring>

namespace solt
{
namespace las_bytes
{
constexpr bool BigEndianHost =
#if defined(__BYTE_ORDER__) && defined(__ORDER_BIG_ENDIAN__)
  __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;
#else
  false;
#endif

/// The little-endian value of type T at p.
template <typename T>
inline T Get(const unsigned char* p)
{
  T v;
  if (BigEndianHost)
  {
    unsigned char b[sizeof(T)];
    std::reverse_copy(p, p + sizeof(T), b);
    std::memcpy(&v, b, sizeof(T));
  }
  else
  {
    std::memcpy(&v, p, sizeof(T));
  }
  return v;
}

/// Stores v at p, little-endian.
template <typename T>
inline void Put(unsigned char* p, T v)
{
  std::memcpy(p, &v, sizeof(T));
  if (BigEndianHost)
  {
    std::reverse(p, p + sizeof(T));
  }
}

/// Copies n little-endian elements of size bytes from src to native order at dst (either
/// direction: the swap is its own inverse).
inline void CopyLittleEndian(unsigned char* dst, const unsigned char* src, int size, int n)
{
  std::memcpy(dst, src, std::size_t(size) * n);
  if (BigEndianHost)
  {
    for (int k = 0; k < n; ++k)
    {
      std::reverse(dst + k * size, dst + (k + 1) * size);
    }
  }
}
}
}

#endif
