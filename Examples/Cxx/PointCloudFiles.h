// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   PointCloudFiles.h
 * @brief  Reading clouds and writing clouds/surfaces by file extension, for solt-resample.
 *
 * Reading (extension, case-insensitive): .ply, .obj, .xyz, .pts, .pcd by the parsers of
 * PointCloudTextReaders.h (a leading UTF-8 byte-order mark skipped, UTF-16 refused),
 * .vtp (vtkXMLPolyDataReader; every cell's ids then checked against the points), .stl
 * (vtkSTLReader, ASCII or binary; duplicate corners merged; its size checked first),
 * .las (vtkSOLTLASReader: double points relative to the `LASOrigin` field data, the LAS
 * arrays, LAS field data; its errors are one line; .laz is refused with the fix).
 * Mesh vertices become the cloud; the cells are kept in `Data` (a mesh's own triangles
 * are what solt-resample resamples by default, MeshTriangles.h, and the ground-truth
 * surface of the metrics). A cloud whose finite bounding box has a longest side above
 * 1e60 or below 1e-60 (but not 0) is refused: SOLT's squared areas leave the double
 * range there.
 * Writing: .ply (binary little endian; x y z double when the points are double, float
 * when they are float; with `Normals` and `Colors` when present: the arrays vtkPLYWriter
 * supports), .vtp (every array, compressed binary) and, for clouds, .xyz (`x y z nx ny
 * nz` per line, no header; `x y z` without normals; 17 significant digits for double
 * points, 9 for float ones), .las (vtkSOLTLASWriter: point format, scale and offset from
 * the input's LAS field data, or automatic; LASOrigin added back); .ply and .xyz, which
 * hold no field data, write point + `LASOrigin` (absolute, double) when the data has one,
 * .vtp keeps both as they are. All through StagedOutputs (temporary files committed
 * together, see StagedOutputs.h).
 *
 * Failures throw solt_cli::FileError with one line. VTK's own error messages are
 * collected by VTKMessageCapture and turned into such an exception.
 */
#ifndef PointCloudFiles_h
#define PointCloudFiles_h

#include "PointCloudTextReaders.h"
#include "StagedOutputs.h"

#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class VTKMessageCapture;

namespace solt_cli
{
/// The lower-case extension without the dot ("" when none).
std::string Extension(const std::string& path);

/// Why a known but unsupported extension is refused, with the fix ("laz": decompress it
/// to LAS), or "" for any other extension.
std::string FormatHint(const std::string& ext);

/// Extensions accepted for input, for output clouds and for output surfaces.
bool IsInputFormat(const std::string& ext);
bool IsCloudOutputFormat(const std::string& ext);
bool IsSurfaceOutputFormat(const std::string& ext);

struct InputCloud
{
  vtkSmartPointer<vtkPointSet> Data;  ///< as read, cells included
  vtkSmartPointer<vtkPolyData> Cloud; ///< its points, point arrays and field data only
  std::string Format;                 ///< lower-case extension
  long long SkippedNonFinite = 0;     ///< rows dropped by the text readers
};

/// Reads `path`; errors (missing, unreadable, empty, malformed, no points) throw FileError.
InputCloud ReadPointCloud(const std::string& path, VTKMessageCapture* capture);

/// Writes `data` as the staged output `target` in the format of `ext` (.ply, .vtp, .xyz
/// or .las): VTK's XML writer and the LAS writer write to memory, every byte reaches the file through
/// StagedFile's checked writes. Throws FileError naming `target`.
void WritePolyData(vtkPolyData* data, const std::string& target, const std::string& ext,
  StagedOutputs& staged, VTKMessageCapture* capture);
}

#endif
