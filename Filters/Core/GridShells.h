// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file GridShells.h
 * @brief Shell-by-shell traversal of a uniform grid around a query cell, shared by the
 * exact nearest-point (PointGrid) and nearest-triangle (TriangleGrid) searches.
 *
 * Shell r is the set of cells at Chebyshev distance r from the query cell c, clipped to
 * the grid. After shells 0..r, everything closer to x than `ShellBound` has been seen:
 * the distance from x to the faces of the visited block, ignoring faces on the grid
 * border (nothing lies beyond them).
 */
#ifndef solt_GridShells_h
#define solt_GridShells_h

#include <algorithm>
#include <cmath>
#include <limits>

namespace solt
{
/// The cell of a coordinate `u` given in cells from the grid origin, clamped to
/// [0, dims - 1] before the conversion to int: positions far outside the grid (or NaN,
/// which gives 0) are valid queries, and a double beyond the int range must not be
/// converted.
inline int ClampedCell(double u, int dims)
{
  return u >= 1.0 ? static_cast<int>(std::min(std::floor(u), static_cast<double>(dims - 1))) : 0;
}

/// Calls visit(cx, cy, cz) for every cell of shell r around c in a grid of dims cells.
template <typename Visit>
void ForEachShellCell(const int c[3], int r, const int dims[3], Visit&& visit)
{
  const int z0 = std::max(0, c[2] - r), z1 = std::min(dims[2] - 1, c[2] + r);
  const int y0 = std::max(0, c[1] - r), y1 = std::min(dims[1] - 1, c[1] + r);
  // Whether the shell's x ends (cx = c0 -+ r) and y rows (cy = c1 -+ r) lie in the grid.
  // Where they do not, the rows and slabs between the faces hold no shell cell and are
  // skipped: a grid one cell wide in x and y would otherwise take r steps per shell, r^2
  // to reach a neighbour r cells away (isolated points of a cloud with far outliers).
  const bool xEnds = c[0] - r >= 0 || c[0] + r < dims[0];
  const bool yRows = c[1] - r >= 0 || c[1] + r < dims[1];
  for (int cz = z0; cz <= z1; ++cz)
  {
    const bool zEdge = cz == c[2] - r || cz == c[2] + r;
    if (!zEdge && !xEnds && !yRows)
    {
      cz = std::max(cz, c[2] + r - 1); // on to the upper face
      continue;
    }
    for (int cy = y0; cy <= y1; ++cy)
    {
      const bool yEdge = cy == c[1] - r || cy == c[1] + r;
      if (zEdge || yEdge)
      {
        const int x0 = std::max(0, c[0] - r), x1 = std::min(dims[0] - 1, c[0] + r);
        for (int cx = x0; cx <= x1; ++cx)
        {
          visit(cx, cy, cz);
        }
      }
      else if (xEnds)
      {
        if (c[0] - r >= 0)
        {
          visit(c[0] - r, cy, cz);
        }
        if (r > 0 && c[0] + r < dims[0])
        {
          visit(c[0] + r, cy, cz);
        }
      }
      else
      {
        cy = std::max(cy, c[1] + r - 1); // on to the upper row
      }
    }
  }
}

/// Distance from x to the unvisited cells after shells 0..r; *covered when the visited
/// block is the whole grid (then the bound is infinite).
inline double ShellBound(const double* x, const int c[3], int r, const int dims[3],
  const double origin[3], double cellSize, bool* covered)
{
  double bound = std::numeric_limits<double>::infinity();
  *covered = true;
  for (int a = 0; a < 3; ++a)
  {
    if (c[a] - r > 0)
    {
      bound = std::min(bound, x[a] - (origin[a] + (c[a] - r) * cellSize));
      *covered = false;
    }
    if (c[a] + r < dims[a] - 1)
    {
      bound = std::min(bound, origin[a] + (c[a] + r + 1) * cellSize - x[a]);
      *covered = false;
    }
  }
  return std::max(0.0, bound);
}
} // namespace solt

#endif
