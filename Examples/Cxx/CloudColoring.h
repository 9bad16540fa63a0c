// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   CloudColoring.h
 * @brief  The colours of a cloud's picture (`--color-by`): one RGB per point from a point
 *         array, the height, or none.
 *
 * Names (case-sensitive, as the arrays are named):
 * - `none`: one neutral clay colour; the shading alone shows the shape.
 * - `Elevation`: z when the picture's up is within 30 degrees of +z (a flat scene stored
 *   z up: terrain, LiDAR), else the height along the picture's up (+y for an object),
 *   through a viridis-like perceptual map over the 2nd-98th percentile range.
 * - `Colors`: the cloud's own RGB (the array `Colors`, else `RGB` as vtkPLYReader names
 *   it): unsigned char as is; other integer types as 16-bit when a value exceeds 255,
 *   else 8-bit; floating point in [0, 1] scaled to 255, else as the integer types.
 * - `Classification`: categorical, a fixed qualitative table of the ASPRS LAS classes
 *   (1 unclassified grey, 2 ground brown, 3/4/5 low/medium/high vegetation greens,
 *   6 building orange-red, 7 low noise magenta, 9 water blue, 10 rail purple, 11 road
 *   dark grey, 17 bridge deck yellow, 18 high noise pink, ...); any other value takes a
 *   colour of a 10-colour qualitative cycle by value.
 * - `Intensity`: a grey ramp over the 2nd-98th percentile range.
 * - `Normals`: |nx|, |ny|, |nz| as red, green, blue (independent of the orientation).
 * - any other point array: its values (the magnitude of a vector) through the perceptual
 *   map over the 2nd-98th percentile range.
 * Non-finite values take the lowest colour.
 */
#ifndef CloudColoring_h
#define CloudColoring_h

#include "vtkSmartPointer.h"

#include <string>

class vtkPolyData;
class vtkUnsignedCharArray;

namespace solt_cli
{
/// Why `name` cannot colour `cloud` (the one line names the point arrays it has), "" when
/// it can. `none` and `Elevation` always can.
std::string ColorByProblem(vtkPolyData* cloud, const std::string& name);

/// The colouring a picture of `cloud` uses when none is asked for: `Colors` when the cloud
/// has its own RGB, `Elevation` for a flat scene (terrain, airborne LiDAR: the height is
/// what its shading cannot show at an oblique view), `none` for an object.
std::string DefaultColorBy(vtkPolyData* cloud, bool flat);

/// One RGB per point of `cloud` for `name` (nullptr for `none` or a name that cannot
/// colour it); `up` is the direction of `Elevation` (unit).
vtkSmartPointer<vtkUnsignedCharArray> ComputeCloudColors(
  vtkPolyData* cloud, const std::string& name, const double up[3]);

/// The RGB (0..1) of `none`.
void NeutralColor(double rgb[3]);
}

#endif
