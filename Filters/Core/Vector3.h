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

#include <cmath>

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

/// Orthonormal tangent basis (u, v) of a unit normal n, (u, v, n) right-handed.
inline void TangentBasis(const double* n, double* u, double* v)
{
  const double ax = std::fabs(n[0]), ay = std::fabs(n[1]), az = std::fabs(n[2]);
  double e[3] = { 0.0, 0.0, 0.0 };
  if (ax <= ay && ax <= az)
  {
    e[0] = 1.0;
  }
  else if (ay <= az)
  {
    e[1] = 1.0;
  }
  else
  {
    e[2] = 1.0;
  }
  Cross(n, e, u);
  const double l = std::sqrt(Dot(u, u));
  u[0] /= l;
  u[1] /= l;
  u[2] /= l;
  Cross(n, u, v);
}
} // namespace vector3
} // namespace solt

#endif
