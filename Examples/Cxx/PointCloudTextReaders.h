// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   PointCloudTextReaders.h
 * @brief  The parsers solt-resample reads point clouds and meshes with: XYZ, PTS, PCD, PLY
 *         and OBJ.
 *
 * Each parser takes the whole file content (already read, so a file is opened once; a
 * leading UTF-8 byte-order mark is the caller's to strip) and returns a vtkPolyData with
 * named point arrays, or throws solt_cli::FileError with one line that names the file
 * and, for text, the line number. Nothing is trusted: every count is checked against the
 * bytes present (without overflow), every cell index against the vertex count, every
 * number token whole ("1e309" is out of range for a double, "1,5" is a decimal comma).
 *
 *  - XYZ: ASCII rows of `x y z` or `x y z nx ny nz` (-> `Normals`); separators spaces,
 *    tabs, commas or semicolons; `#` starts a comment (whole line or end of line). Every
 *    data row must have the column count of the first one. Rows written with decimal
 *    commas (`1,5 2,25 3,0`) are refused, not split at the commas.
 *  - PTS (laser-scan exports): optional count lines (one integer: the number of rows that
 *    follow; several blocks, one per scan, are allowed), then `x y z`, `x y z i`,
 *    `x y z r g b` or `x y z i r g b` rows. Intensity -> `Intensity` (float), colour ->
 *    `Colors` (3 unsigned chars, values must be integers 0..255). A block with fewer or
 *    more rows than its count line declares is an error (truncated or corrupt file).
 *  - PCD (Point Cloud Library, versions 0.6/0.7): header VERSION FIELDS SIZE TYPE COUNT
 *    WIDTH HEIGHT VIEWPOINT POINTS DATA; DATA `ascii`, `binary` (little endian, the
 *    only byte order PCL writes) or `binary_compressed` (PCL's LZF stream of each
 *    non-padding field of every point in turn, checked to decode to exactly POINTS rows).
 *    Fields x y z are required; normal_x/normal_y/normal_z -> `Normals`,
 *    intensity -> `Intensity`, rgb/rgba (packed 0x00RRGGBB, F or U) -> `Colors`, every
 *    other single-count field -> a float array of its name (`_` padding is skipped).
 *    Data shorter than POINTS declares is an error, as are header inconsistencies
 *    (list lengths, WIDTH x HEIGHT != POINTS, unknown TYPE/SIZE pairs).
 *  - PLY (ascii, binary_little_endian, binary_big_endian; any element order): the
 *    `vertex` element's x y z (any PLY type) are the points: float32 points when the
 *    three are binary float or integers of at most 16 bits, double otherwise (double or
 *    32-bit integer properties, and ASCII files, whose text may hold more digits than
 *    the declared type). nx ny nz -> `Normals`; uchar red green blue [alpha] -> `Colors`;
 *    u v, s t or texture_u texture_v -> `TCoords`; every other scalar vertex property
 *    -> a float array of its name. The `face` element's `vertex_indices` (or
 *    `vertex_index`) lists -> polygons; every index must name an existing vertex.
 *    Headers up to 16 MiB; only the keywords of the format (ply, format, comment,
 *    obj_info, element, property, end_header); data after the declared elements is an
 *    error (the header's counts are wrong).
 *  - OBJ (Wavefront): `v x y z [w]` -> points (double), `f` -> polygons (the vertex part
 *    of `v`, `v/vt`, `v//vn`, `v/vt/vn`); negative indices count back from the last
 *    vertex defined so far (the format's relative references); index 0, an index beyond
 *    the vertices and a negative one reaching before the first vertex are errors. Other
 *    statements (vt, vn, g, o, s, usemtl, mtllib, l, p, ...) are ignored.
 *
 * Rows whose x, y or z is NaN or Inf are dropped from XYZ, PTS and PCD (organised PCD
 * clouds mark missing returns that way) and counted in `skippedNonFinite`; NaN/Inf
 * normals become (0,0,0). PLY and OBJ keep such vertices (their faces refer to them by
 * index); the filters skip them. Faces with fewer than 3 corners cover no area: they are
 * not kept, and counted in `skippedFaces`. Non-numeric tokens, wrong column counts and
 * empty files (or files with no data rows) are errors, never silently skipped.
 */
#ifndef PointCloudTextReaders_h
#define PointCloudTextReaders_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <stdexcept>
#include <string>
#include <string_view>

namespace solt_cli
{
/// A file that cannot be used: missing, unreadable, empty, malformed. what() is one line.
class FileError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// `name` is used in messages only; `content` is the whole file.
vtkSmartPointer<vtkPolyData> ParseXYZ(
  const std::string& name, std::string_view content, long long& skippedNonFinite);
vtkSmartPointer<vtkPolyData> ParsePTS(
  const std::string& name, std::string_view content, long long& skippedNonFinite);
vtkSmartPointer<vtkPolyData> ParsePCD(
  const std::string& name, std::string_view content, long long& skippedNonFinite);
vtkSmartPointer<vtkPolyData> ParsePLY(
  const std::string& name, std::string_view content, long long& skippedFaces);
vtkSmartPointer<vtkPolyData> ParseOBJ(
  const std::string& name, std::string_view content, long long& skippedFaces);
}

#endif
