// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSOLTLASWriter
 * @brief   Writes a vtkPointSet as an ASPRS LAS 1.4 file (point formats 0-10).
 *
 * The input's points plus field data `LASOrigin` (double x 3, when present: what
 * vtkSOLTLASReader outputs) are the absolute coordinates, rounded to 32-bit integers with
 * the scale and offset below. Known point arrays (the names vtkSOLTLASReader writes:
 * `Intensity`, `ReturnNumber`, `NumberOfReturns`, `Classification`, `ClassificationFlags`,
 * `ScanDirectionFlag`, `EdgeOfFlightLine`, `UserData`, `ScanAngle` in degrees,
 * `PointSourceId`, `ScannerChannel`, `GpsTime`, `Colors` (3 components, or 4: RGBA, the
 * first three are used; values are written as they are, 8-bit colours are not scaled), `NIR`,
 * `WavePacketIndex`, `WaveformOffset`, `WaveformPacketSize`, `WaveformLocation`,
 * `WaveformXYZ`) go into their fields (values converted, rounded and clamped to the
 * field's range); a field without its array is zero, and a known array with the wrong
 * number of components or tuples is left out with a warning. Every other numeric point array of
 * 1-3 components becomes an extra-bytes dimension of its own type, described in an Extra
 * Bytes VLR (names longer than 32 characters are truncated, with a warning).
 *
 * PointFormat (-1, the default, is automatic): the input's `LASPointFormat` field data
 * when it is 0-10, otherwise 8 with `Colors` and `NIR`, 7 with `Colors`, else 6.
 * Scale: the input's `LASScale` field data when valid, otherwise per axis the power of ten
 * no coarser than min(0.1 mm, 1e-7 x the extent) that fits int32 (docs/las.md). Offset:
 * the input's `LASOffset` when present, otherwise the rounded bounding-box centre.
 * `LASGlobalEncoding` (GPS time type), `LASFileSourceId` and `LASSystemIdentifier` are
 * carried over, and so is the coordinate system: every unsigned char field array
 * `LASProjection<record id>` (what the reader makes of "LASF_Projection" records) is
 * written as a VLR of that id (a WKT, 2112, sets the WKT bit of the global encoding; GeoTIFF
 * keys alone with point formats 6-10, which the specification forbids, are written with a
 * warning). The output is deterministic (no creation date is written).
 *
 * WriteToOutputString (off by default) keeps the bytes in memory (GetOutputString())
 * instead of writing FileName, like VTK's XML writers.
 *
 * Errors (one vtkErrorMacro each, nothing written): no input points, NaN/Inf coordinates
 * (with their count), coordinates that do not fit int32 with the scale, a point format
 * outside 0-10, a file that cannot be opened or written (a partial file is removed).
 * Reports progress after every block of about 4 MB of records and honours AbortExecute
 * there: an aborted write leaves no file (and an empty output string), without an error.
 *
 * @sa vtkSOLTLASReader
 */
#ifndef vtkSOLTLASWriter_h
#define vtkSOLTLASWriter_h

#include "SOLTFiltersModule.h" // For export macro
#include "vtkWriter.h"

#include <string> // For OutputString

class vtkPointSet;

class SOLTFILTERS_EXPORT vtkSOLTLASWriter : public vtkWriter
{
public:
  static vtkSOLTLASWriter* New();
  vtkTypeMacro(vtkSOLTLASWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The LAS file to write. Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// LAS point data record format, 0-10, or -1 for automatic (see above). Default -1.
  vtkSetClampMacro(PointFormat, int, -1, 10);
  vtkGetMacro(PointFormat, int);
  ///@}

  ///@{
  /// Write into memory (GetOutputString()) instead of FileName. Default off.
  vtkSetMacro(WriteToOutputString, bool);
  vtkGetMacro(WriteToOutputString, bool);
  vtkBooleanMacro(WriteToOutputString, bool);
  ///@}

  /// The bytes of the last write in WriteToOutputString mode (empty after an error).
  const std::string& GetOutputString() const { return this->OutputString; }
  /// The point format the last successful write used (-1 before one).
  vtkGetMacro(WrittenPointFormat, int);

  /// The input (a vtkPointSet).
  vtkPointSet* GetInput();

protected:
  vtkSOLTLASWriter();
  ~vtkSOLTLASWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  int PointFormat = -1;
  bool WriteToOutputString = false;
  int WrittenPointFormat = -1;
  std::string OutputString;

private:
  vtkSOLTLASWriter(const vtkSOLTLASWriter&) = delete;
  void operator=(const vtkSOLTLASWriter&) = delete;
};

#endif
