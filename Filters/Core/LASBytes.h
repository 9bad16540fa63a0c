// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LASBytes.h
 * @brief (private) Little-endian field access for LAS records: memcpy into a value (never
 * a cast of a packed struct), byte-swapped on a big-endian host. VTK-free.
 */
#ifndef solt_LASBytes_h
#define solt_LASBytes_h

#include "LASFormat.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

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

/// A fixed-size character field: up to the first NUL, trailing spaces removed.
inline std::string FixedString(const unsigned char* p, std::size_t n)
{
  std::size_t len = 0;
  while (len < n && p[len] != 0)
  {
    ++len;
  }
  while (len > 0 && p[len - 1] == ' ')
  {
    --len;
  }
  return std::string(reinterpret_cast<const char*>(p), len);
}

/// Stores s (truncated to n bytes) in a zero-filled fixed-size field.
inline void PutString(unsigned char* p, const std::string& s, std::size_t n)
{
  std::memcpy(p, s.data(), std::min(n, s.size()));
}

/// Stores v rounded and clamped to T's range (NaN/Inf as 0) for an integer T, cast for a
/// floating-point T.
template <typename T>
inline void PutRounded(unsigned char* p, double v)
{
  if (std::is_floating_point<T>::value)
  {
    const double big = static_cast<double>(std::numeric_limits<T>::max());
    Put<T>(p,
      std::isfinite(v) && std::abs(v) > big ? (v > 0 ? std::numeric_limits<T>::infinity()
                                                      : -std::numeric_limits<T>::infinity())
                                            : static_cast<T>(v));
    return;
  }
  const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  v = std::isfinite(v) ? std::round(v) : 0.0;
  Put<T>(p,
    v <= lo ? std::numeric_limits<T>::lowest()
            : (v >= hi ? std::numeric_limits<T>::max() : static_cast<T>(v)));
}

/// The value of a LAS data type (1-10) at p, as a double.
double ReadValue(LASValueType type, const unsigned char* p);
/// Stores v at p as a LAS data type (1-10), rounded and clamped for integers.
void WriteValue(LASValueType type, unsigned char* p, double v);
}
}

#endif
