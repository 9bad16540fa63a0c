// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSOLTLASReader
 * @brief   Reads an ASPRS LAS 1.0-1.4 file (point formats 0-10) into a vtkPolyData.
 *
 * The output has one vertex cell per point, double-precision points relative to an origin
 * (OriginMode: the header's offset by default, or the centre of the header's bounds), so
 * UTM-sized coordinates lose nothing, and these point arrays:
 *  - `Intensity` (uint16), `ReturnNumber`, `NumberOfReturns` (uint8), `Classification`
 *    (uint8), `ClassificationFlags` (uint8: bit 0 synthetic, 1 keypoint, 2 withheld,
 *    3 overlap), `ScanDirectionFlag`, `EdgeOfFlightLine`, `UserData` (uint8), `ScanAngle`
 *    (float, degrees: the rank of formats 0-5 or 0.006 x the scaled angle of 6-10),
 *    `PointSourceId` (uint16);
 *  - `ScannerChannel` (uint8, formats 6-10), `GpsTime` (double, formats 1, 3-10),
 *    `Colors` (uint16 x 3, formats 2, 3, 5, 7, 8, 10), `NIR` (uint16, formats 8, 10);
 *  - wave packets (formats 4, 5, 9, 10): `WavePacketIndex` (uint8), `WaveformOffset`
 *    (uint64), `WaveformPacketSize` (uint32), `WaveformLocation` (float),
 *    `WaveformXYZ` (float x 3);
 *  - one array per extra-bytes dimension of the Extra Bytes VLR, named by its descriptor
 *    (prefixed `Extra` when the name is one of the above) with its own type and 1-3
 *    components, or double when the descriptor has a scale or offset (applied).
 * Field data: `LASOrigin`, `LASScale`, `LASOffset` (double x 3), `LASVersion` (int x 2:
 * major, minor), `LASPointFormat`, `LASGlobalEncoding`, `LASFileSourceId` (int), and the
 * strings `LASSystemIdentifier`, `LASGeneratingSoftware`; the coordinate system as read:
 * one unsigned char array `LASProjection<record id>` per "LASF_Projection" VLR or EVLR
 * (its raw payload: 2112 OGC WKT, 34735-34737 GeoTIFF keys; vtkSOLTLASWriter writes them
 * back) and the string `LASCoordinateSystemWKT` when there is a WKT. Absolute coordinates
 * are point + `LASOrigin`.
 *
 * Bad input (a truncated file, a count that disagrees with the file size, an unknown
 * version or point format, a short record length, a zero or NaN scale, NaN/Inf GPS
 * times, LAZ, absurd counts) is one vtkErrorMacro and an empty output. Skipped extra
 * bytes (undocumented or unknown data types) are one warning. Reports progress after
 * every block of about 4 MB and honours AbortExecute between blocks.
 *
 * Format details and the measured read speed: docs/las.md. Decoding: Filters/Core/LASFormat.h.
 *
 * @sa vtkSOLTLASWriter
 */
#ifndef vtkSOLTLASReader_h
#define vtkSOLTLASReader_h

#include "SOLTFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class SOLTFILTERS_EXPORT vtkSOLTLASReader : public vtkPolyDataAlgorithm
{
public:
  static vtkSOLTLASReader* New();
  vtkTypeMacro(vtkSOLTLASReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The LAS file to read. Default none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  enum OriginModes
  {
    HEADER_OFFSET = 0, ///< origin = the header's X/Y/Z offset
    BOUNDS_CENTER = 1  ///< origin = the centre of the header's bounding box
  };
  ///@{
  /// What the output points are relative to (field data `LASOrigin`). Default HEADER_OFFSET.
  vtkSetClampMacro(OriginMode, int, HEADER_OFFSET, BOUNDS_CENTER);
  vtkGetMacro(OriginMode, int);
  void SetOriginModeToHeaderOffset() { this->SetOriginMode(HEADER_OFFSET); }
  void SetOriginModeToBoundsCenter() { this->SetOriginMode(BOUNDS_CENTER); }
  ///@}

protected:
  vtkSOLTLASReader();
  ~vtkSOLTLASReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int OriginMode = HEADER_OFFSET;

private:
  vtkSOLTLASReader(const vtkSOLTLASReader&) = delete;
  void operator=(const vtkSOLTLASReader&) = delete;
};

#endif
