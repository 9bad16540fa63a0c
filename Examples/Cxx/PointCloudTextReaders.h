// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   PointCloudTextReaders.h
 * @brief  Parsers for the point cloud formats VTK has no reader for: XYZ, PTS and PCD.
 *
 * Each parser takes the whole file content (already read, so a file is opened once; a
 * leading UTF-8 byte-order mark is the caller's to strip) and returns a vtkPolyData with
 * named point arrays, or throws solt_cli::FileError with one line that names the file
 * and, for text, the line number. Nothing is trusted: every count is checked against the
 * bytes present (without overflow), every number token whole ("1e309" is out of range
 * for a double, "1,5" is a decimal comma).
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
 *    WIDTH HEIGHT VIEWPOINT POINTS DATA; DATA `ascii` or `binary` (little endian, the
 *    only byte order PCL writes); `binary_compressed` is refused with a clear message.
 *    Fields x y z are required; normal_x/normal_y/normal_z -> `Normals`,
 *    intensity -> `Intensity`, rgb/rgba (packed 0x00RRGGBB, F or U) -> `Colors`, every
 *    other single-count field -> a float array of its name (`_` padding is skipped).
 *    Data shorter than POINTS declares is an error, as are header inconsistencies
 *    (list lengths, WIDTH x HEIGHT != POINTS, unknown TYPE/SIZE pairs).
 *
 * Rows whose x, y or z is NaN or Inf are dropped from XYZ, PTS and PCD (organised PCD
 * clouds mark missing returns that way) and counted in `skippedNonFinite`; NaN/Inf
 * normals become (0,0,0). Non-numeric tokens, wrong column counts and empty files (or
 * files with no data rows) are errors, never silently skipped.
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
}

#endif
