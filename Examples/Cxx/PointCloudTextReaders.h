// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   PointCloudTextReaders.h
 * @brief  Parsers for the point cloud formats VTK has no reader for: XYZ, PTS and PCD.
 *
 * Each parser takes the whole file content (already read, so a file is opened once) and
 * returns a vtkPolyData with points only (double precision, no cells) and named point
 * arrays, or throws solt_cli::FileError with one line that names the file and, for
 * text, the line number.
 *
 *  - XYZ: ASCII rows of `x y z` or `x y z nx ny nz` (-> `Normals`); separators spaces,
 *    tabs, commas or semicolons; `#` starts a comment (whole line or end of line). Every
 *    data row must have the column count of the first one.
 *  - PTS (laser-scan exports): optional count lines (one integer: the number of rows that
 *    follow; several blocks, one per scan, are allowed), then `x y z`, `x y z i`,
 *    `x y z r g b` or `x y z i r g b` rows. Intensity -> `Intensity` (float), colour ->
 *    `Colors` (3 unsigned chars, values must be integers 0..255). A block with fewer or
 *    more rows than its count line declares is an error (truncated or corrupt file).
 *  - PCD (Point Cloud Library, versions 0.6/0.7): header VERSION FIELDS SIZE TYPE COUNT
 *    WIDTH HEIGHT VIEWPOINT POINTS DATA; DATA `ascii` or `binary` (little endian, the
 *    only byte order PCL writes); `binary_compressed` is refused with a clear message.
 *    Fields x y z are required (type F); normal_x/normal_y/normal_z -> `Normals`,
 *    intensity -> `Intensity`, rgb/rgba (packed 0x00RRGGBB, F or U) -> `Colors`, every
 *    other single-count field -> a float array of its name (`_` padding is skipped).
 *    Data shorter than POINTS declares is an error, as are header inconsistencies
 *    (list lengths, WIDTH x HEIGHT != POINTS, unknown TYPE/SIZE pairs).
 *
 * Rows whose x, y or z is NaN or Inf are dropped (organised PCD clouds mark missing
 * returns that way) and counted in `skippedNonFinite`; NaN/Inf normals become (0,0,0).
 * Non-numeric tokens, wrong column counts and empty files (or files with no data rows)
 * are errors, never silently skipped.
 */
#ifndef PointCloudTextReaders_h
#define PointCloudTextReaders_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <stdexcept>
#include <string>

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
  const std::string& name, const std::string& content, long long& skippedNonFinite);
vtkSmartPointer<vtkPolyData> ParsePTS(
  const std::string& name, const std::string& content, long long& skippedNonFinite);
vtkSmartPointer<vtkPolyData> ParsePCD(
  const std::string& name, const std::string& content, long long& skippedNonFinite);
}

#endif
