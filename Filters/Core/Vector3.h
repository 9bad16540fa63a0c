// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Vector3.h
 * @brief Arithmetic on 3-vectors stored as raw `double[3]` (point coordinates and normals
 * in the core's flat arrays), for the per-point loops of the SOLT core.
 *
 * Plain inline functions: no allocation, no aliasing rule beyond the obvious one (r must
 * not alias a or b in Cross).
 */
#ifndef solt_Vector3_h
#define solt_Vector3_h

namespace solt
{
namespace vector3
{
/// r = a - b.
inline void Sub(const double* a, const double* b, double* r)
{
  r[0] = a[0] - b[0];
  r[1] = a[1] - b[1];
  r[2] = a[2] - b[2];
}

/// a . b
inline double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// r = a x b (r distinct from a and b).
inline void Cross(const double* a, const double* b, double* r)
{
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}
} // namespace vector3
} // namespace solt

#endif
