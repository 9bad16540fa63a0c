// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LASFormat.h
 * @brief Reading and writing ASPRS LAS 1.0-1.4 point clouds (point formats 0-10, extra
 * bytes), following the LAS 1.4 specification R15. VTK-free.
 *
 * Reading (ReadLAS from a memory buffer, ReadLASFile from a file read in blocks of about
 * 4 MB): the public header block, the VLRs and EVLRs (the Extra Bytes VLR, user id
 * "LASF_Spec", record id 4, is decoded; the others are kept as raw records), and every
 * point record decoded field by field (memcpy of little-endian values, no packed structs)
 * into one column per dimension (LASPoints). Coordinates come out as doubles relative to
 * an origin (LASReadOptions::Origin): X * scale + offset - origin.
 *
 * Extra bytes: each Extra Bytes descriptor of a scalar type 1-10 becomes one LASExtraColumn
 * of its own type; a descriptor with the scale or offset option bit becomes a column of
 * doubles with value * scale + offset. Undocumented extra bytes (data type 0), the
 * deprecated array types 11-30, and bytes no descriptor covers are skipped with one warning.
 *
 * Refused (one error, nothing decoded): a buffer shorter than the header, an unknown
 * version or point format, a header size too small for its version, a record length
 * shorter than the point format needs, points that do not fit the file (offset + count x
 * record length > file size), more than 2^31 points or more than memory allows, a zero,
 * NaN or Inf scale factor, NaN or Inf GPS times (the error counts them and names the
 * first), and LAZ (compressed) files.
 *
 * Writing (LASWriter): versions 1.2-1.4 with any point format the version allows (the
 * default is 1.4); the header (sizes 227/235/375, offset to point data, record
 * length, legacy and 64-bit counts as the specification requires, counts by return, the
 * bounds of the integer-rounded coordinates), then the Extra Bytes VLR when there are
 * extra columns, then the records. Prepare() validates and rounds everything first, so a
 * refused input writes nothing. Deterministic: the same input gives the same bytes.
 *
 * Design notes, array names and measured speed: docs/las.md.
 */
#ifndef solt_LASFormat_h
#define solt_LASFormat_h

#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace solt
{
/// The LAS public header block (all versions; fields a version lacks stay zero).
struct LASHeader
{
  std::uint16_t FileSourceId = 0;
  std::uint16_t GlobalEncoding = 0;
  unsigned char ProjectGuid[16] = {};
  std::uint8_t VersionMajor = 1;
  std::uint8_t VersionMinor = 4;
  std::string SystemIdentifier;   ///< up to 32 characters
  std::string GeneratingSoftware; ///< up to 32 characters
  std::uint16_t CreationDay = 0;
  std::uint16_t CreationYear = 0;
  std::uint16_t HeaderSize = 375;
  std::uint32_t OffsetToPointData = 375;
  std::uint32_t NumberOfVLRs = 0;
  std::uint8_t PointFormat = 6; ///< without the compression bits
  std::uint16_t RecordLength = 30;
  std::uint32_t LegacyPointCount = 0;
  std::uint32_t LegacyPointsByReturn[5] = {};
  double Scale[3] = { 0.001, 0.001, 0.001 };
  double Offset[3] = { 0, 0, 0 };
  double Max[3] = { 0, 0, 0 };
  double Min[3] = { 0, 0, 0 };
  std::uint64_t WaveformDataStart = 0; ///< 1.3+
  std::uint64_t FirstEVLR = 0;         ///< 1.4
  std::uint32_t NumberOfEVLRs = 0;     ///< 1.4
  std::uint64_t PointCount = 0;        ///< 1.4 field; for 1.0-1.3 the legacy count
  std::uint64_t PointsByReturn[15] = {};
};

/// A variable-length record (VLR or EVLR), its payload kept raw.
struct LASVariableRecord
{
  std::string UserId; ///< up to 16 characters
  std::uint16_t RecordId = 0;
  std::string Description; ///< up to 32 characters
  std::vector<unsigned char> Data;
  bool Extended = false; ///< an EVLR (after the point records)
};

/// The scalar value types of the Extra Bytes descriptor (LAS data types 1-10).
enum class LASValueType : std::uint8_t
{
  UInt8 = 1,
  Int8,
  UInt16,
  Int16,
  UInt32,
  Int32,
  UInt64,
  Int64,
  Float,
  Double
};
/// Bytes of one value of the type.
int LASValueSize(LASValueType type);

/// One Extra Bytes descriptor (192 bytes in the VLR).
struct LASExtraBytesDescriptor
{
  /// 0 undocumented (Options = its byte count), 1-10 scalars, 11-20 / 21-30 the
  /// (deprecated) 2- / 3-element arrays of types 1-10.
  std::uint8_t DataType = 0;
  std::uint8_t Options = 0; ///< bit 0 no_data, 1 min, 2 max, 3 scale, 4 offset
  std::string Name;         ///< up to 32 characters
  unsigned char NoData[24] = {}, MinValue[24] = {}, MaxValue[24] = {};
  double Scale[3] = { 1, 1, 1 };  ///< meaningful with option bit 3
  double Offset[3] = { 0, 0, 0 }; ///< meaningful with option bit 4
  std::string Description;        ///< up to 32 characters
  bool HasScaleOrOffset() const { return (this->Options & 0x18) != 0; }
  /// 1, 2 or 3 for types 1-30, 0 otherwise.
  int Components() const;
  /// The scalar type of an element (types 1-30).
  LASValueType ElementType() const;
  /// Bytes the dimension takes in a record (Options for type 0, 0 beyond 30).
  int Size() const;
};

/// The values of one extra-bytes dimension, one per point.
struct LASExtraColumn
{
  /// On reading: the file's descriptor. On writing: its DataType (1-30) and scale/offset
  /// options say how values are stored; DataType 0 means "the type of Values, unscaled".
  LASExtraBytesDescriptor Descriptor;
  /// Type of Values: the descriptor's element type, or Double when it has a scale or
  /// offset (then the values are raw x scale + offset).
  LASValueType Type = LASValueType::Double;
  int Components = 1;                ///< 1, 2 or 3 values per point
  std::vector<unsigned char> Values; ///< Count x Components x size of Type, native order
  const std::string& Name() const { return this->Descriptor.Name; }
  double Get(std::size_t i) const;   ///< value i (flat index) as a double
  void Set(std::size_t i, double v); ///< value i from a double (rounded for integers)
};

/// The point records as one column per dimension. Columns a point format lacks are
/// empty (the optional ones: GpsTime, Colors, NIR, the wave packet columns).
struct LASPoints
{
  std::size_t Count = 0;
  double Origin[3] = { 0, 0, 0 }; ///< XYZ is relative to it
  std::vector<double> XYZ;        ///< 3 per point
  std::vector<std::uint16_t> Intensity;
  std::vector<std::uint8_t> ReturnNumber, NumberOfReturns;
  std::vector<std::uint8_t> ScanDirectionFlag, EdgeOfFlightLine;
  std::vector<std::uint8_t> Classification; ///< formats 0-5: the low 5 bits
  /// bit 0 synthetic, 1 keypoint, 2 withheld, 3 overlap (formats 6-10; formats 0-5: bits
  /// 0-2 from the classification byte, and bit 3 for class 12 "overlap" is not inferred)
  std::vector<std::uint8_t> ClassificationFlags;
  std::vector<std::uint8_t> ScannerChannel; ///< formats 6-10 (zeros for 0-5)
  std::vector<float> ScanAngle;             ///< degrees (rank, or 0.006 x the int16)
  std::vector<std::uint8_t> UserData;
  std::vector<std::uint16_t> PointSourceId;
  std::vector<double> GpsTime;               ///< formats 1, 3-10
  std::vector<std::uint16_t> Colors;         ///< 3 per point, formats 2, 3, 5, 7, 8, 10
  std::vector<std::uint16_t> NIR;            ///< formats 8, 10
  std::vector<std::uint8_t> WavePacketIndex; ///< formats 4, 5, 9, 10
  std::vector<std::uint64_t> WaveformOffset; ///< byte offset to waveform data
  std::vector<std::uint32_t> WaveformSize;   ///< waveform packet size in bytes
  std::vector<float> WaveformLocation;       ///< return point waveform location
  std::vector<float> WaveformXYZ;            ///< 3 per point: X(t), Y(t), Z(t)
  std::vector<LASExtraColumn> Extra;

  /// Sizes every column a point format has (zeros), clears the others; Extra untouched.
  void Resize(std::size_t count, int pointFormat);
};

/// Fixed facts of a point format.
struct LASPointFormatInfo
{
  int Length = 0;     ///< standard record length in bytes
  int GpsOffset = -1; ///< byte offsets in the record, -1 when absent
  int RgbOffset = -1;
  int NirOffset = -1;
  int WaveOffset = -1;
  bool Extended = false; ///< formats 6-10
};
/// False for a format outside 0-10.
bool LASFormatInfo(int pointFormat, LASPointFormatInfo& info);
/// The smallest LAS 1.x minor version that defines the point format (0-5: 1.0/1.2/1.3,
/// 6-10: 1.4).
int LASMinimumMinorVersion(int pointFormat);

/// Everything read from a LAS file.
struct LASFile
{
  LASHeader Header;
  std::vector<LASVariableRecord> Records; ///< VLRs then EVLRs
  LASPoints Points;
};

/// Reading options, progress and abort.
struct LASReadOptions
{
  enum class OriginMode
  {
    HeaderOffset, ///< origin = the header's offset (the default)
    BoundsCenter, ///< origin = the centre of the header's bounds
    Custom        ///< origin = CustomOrigin
  };
  OriginMode Origin = OriginMode::HeaderOffset;
  double CustomOrigin[3] = { 0, 0, 0 };
  std::size_t MaxPoints = std::size_t(1) << 31; ///< more is refused
  std::function<void(double)> Progress;         ///< [0, 1], after every block
  std::function<bool()> AbortRequested;         ///< true: stop after the current block
  std::function<void(const std::string&)> Warn; ///< warnings (skipped VLR bytes)
};

/// Reads a LAS file held in memory. On failure returns false with one sentence in error;
/// file is then left empty. An abort returns false with error "aborted".
bool ReadLAS(const unsigned char* data,
  std::size_t size,
  const LASReadOptions& options,
  LASFile& file,
  std::string& error);
/// Reads a LAS file from disk (header and records, then the points in blocks of ~4 MB).
bool ReadLASFile(const std::string& path,
  const LASReadOptions& options,
  LASFile& file,
  std::string& error);
/// Only the header and the variable-length records (no points), for inspection.
bool ReadLASHeader(const unsigned char* data, std::size_t size, LASFile& file, std::string& error);

/// Extra Bytes descriptors of an Extra Bytes VLR payload (192 bytes each).
std::vector<LASExtraBytesDescriptor> ParseExtraBytes(const std::vector<unsigned char>& data);
/// The payload of an Extra Bytes VLR describing the descriptors.
std::vector<unsigned char> EncodeExtraBytes(const std::vector<LASExtraBytesDescriptor>& d);

/// What to write.
struct LASWriteOptions
{
  int VersionMinor = 4; ///< 2, 3 or 4
  int PointFormat = 6;  ///< 0-10, allowed by the version
  /// Scale; a component <= 0 is chosen from the extent (LASChooseScale).
  double Scale[3] = { 0, 0, 0 };
  /// Offset; used only when HasOffset, otherwise chosen (LASChooseOffset).
  double Offset[3] = { 0, 0, 0 };
  bool HasOffset = false;
  std::uint16_t FileSourceId = 0;
  std::uint16_t GlobalEncoding = 0; ///< bit 0 (GPS time type) is kept; the WKT bit (4) is
                                    ///< set for formats 6-10 as the specification requires
  std::string SystemIdentifier = "SOLT";
  std::string GeneratingSoftware = "SOLT LAS writer";
  std::uint16_t CreationDay = 0; ///< 0: not given (deterministic output)
  std::uint16_t CreationYear = 0;
  /// Further VLRs, written after the Extra Bytes VLR in this order (the coordinate system:
  /// user id "LASF_Projection"); Extended is ignored (all are VLRs). A payload of more than
  /// 65535 bytes is refused. An OGC WKT record (LASF_Projection 2112) sets the WKT bit.
  std::vector<LASVariableRecord> Records;
};

/// The scale for an axis of extent E: the power of
/// ten no coarser than min(0.1 mm, 1e-7 E), made coarser only when the coordinates would
/// not fit int32 around the offset (E / scale <= 2e9); never finer than 1e-9.
double LASChooseScale(double extent);
/// The offset for an axis: the centre of [min, max] rounded to a multiple of 1 (or of the
/// scale when it is coarser than 1).
double LASChooseOffset(double minimum, double maximum, double scale);

/// Writes LASPoints (absolute coordinates = XYZ + Origin) as a LAS file.
class LASWriter
{
public:
  /// Validates and rounds: no points, NaN/Inf coordinates (with their count), coordinates
  /// that do not fit int32 with the scale, an invalid version/format pair or scale, extra
  /// columns with empty or duplicate names all fail with one sentence in error.
  bool Prepare(const LASPoints& points, const LASWriteOptions& options, std::string& error);
  /// (The points are referenced, not copied: they must outlive Write().)
  /// The header Prepare() computed.
  const LASHeader& Header() const { return this->Head; }
  /// Writes the whole file; false when the stream failed or abortRequested returned true
  /// (asked after every block of about 4 MB; the caller removes the partial file). Needs
  /// a successful Prepare().
  bool Write(std::ostream& out, const std::function<void(double)>& progress = {},
    const std::function<bool()>& abortRequested = {}) const;

private:
  bool RoundCoordinates(const LASPoints& points, std::string& error);
  bool LayOut(const LASWriteOptions& options, std::string& error);
  void EncodeRecord(std::size_t i, unsigned char* record) const;
  const LASPoints* Points = nullptr;
  LASHeader Head;
  LASPointFormatInfo Info;
  std::vector<std::int32_t> Integer; ///< 3 per point
  std::vector<LASExtraBytesDescriptor> ExtraDescriptors;
  std::vector<int> ExtraOffsets;
  std::vector<LASVariableRecord> Records; ///< the options' further VLRs
};
}

#endif
