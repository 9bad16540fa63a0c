// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTLASArrays.h
 * @brief (private) What vtkSOLTLASReader and vtkSOLTLASWriter share: the standard LAS
 * point arrays (names, types, fields) and the VTK type of each LAS extra-bytes value type.
 */
#ifndef SOLTLASArrays_h
#define SOLTLASArrays_h

#include "Core/LASFormat.h"

#include "vtkType.h"

#include <cstdlib>
#include <cstring>
#include <set>
#include <string>

namespace solt_las
{
/// The field-data array holding the raw payload (unsigned char) of a coordinate-system
/// record (a VLR or EVLR with user id "LASF_Projection": 2112 OGC WKT, 34735-34737 GeoTIFF
/// keys, ...): "LASProjection" followed by its record id.
inline std::string ProjectionArrayName(int recordId)
{
  return "LASProjection" + std::to_string(recordId);
}

/// The record id in a name made by ProjectionArrayName, or -1 for any other name.
inline int ProjectionRecordId(const char* name)
{
  const char prefix[] = "LASProjection";
  const std::size_t n = sizeof(prefix) - 1;
  if (!name || std::strncmp(name, prefix, n) != 0 || name[n] < '0' || name[n] > '9')
  {
    return -1;
  }
  char* end = nullptr;
  const long id = std::strtol(name + n, &end, 10);
  return (*end == '\0' && id >= 0 && id <= 65535) ? static_cast<int>(id) : -1;
}

/// Calls f(name, vtkType, column, components) for every standard LAS field of p: the
/// point arrays the reader makes and the writer reads back, with their names and types.
template <typename Points, typename F>
void ForEachStandardColumn(Points& p, F&& f)
{
  f("Intensity", VTK_UNSIGNED_SHORT, p.Intensity, 1);
  f("ReturnNumber", VTK_UNSIGNED_CHAR, p.ReturnNumber, 1);
  f("NumberOfReturns", VTK_UNSIGNED_CHAR, p.NumberOfReturns, 1);
  f("Classification", VTK_UNSIGNED_CHAR, p.Classification, 1);
  f("ClassificationFlags", VTK_UNSIGNED_CHAR, p.ClassificationFlags, 1);
  f("ScanDirectionFlag", VTK_UNSIGNED_CHAR, p.ScanDirectionFlag, 1);
  f("EdgeOfFlightLine", VTK_UNSIGNED_CHAR, p.EdgeOfFlightLine, 1);
  f("UserData", VTK_UNSIGNED_CHAR, p.UserData, 1);
  f("ScanAngle", VTK_FLOAT, p.ScanAngle, 1);
  f("PointSourceId", VTK_UNSIGNED_SHORT, p.PointSourceId, 1);
  f("ScannerChannel", VTK_UNSIGNED_CHAR, p.ScannerChannel, 1);
  f("GpsTime", VTK_DOUBLE, p.GpsTime, 1);
  f("Colors", VTK_UNSIGNED_SHORT, p.Colors, 3);
  f("NIR", VTK_UNSIGNED_SHORT, p.NIR, 1);
  f("WavePacketIndex", VTK_UNSIGNED_CHAR, p.WavePacketIndex, 1);
  f("WaveformOffset", VTK_TYPE_UINT64, p.WaveformOffset, 1);
  f("WaveformPacketSize", VTK_UNSIGNED_INT, p.WaveformSize, 1);
  f("WaveformLocation", VTK_FLOAT, p.WaveformLocation, 1);
  f("WaveformXYZ", VTK_FLOAT, p.WaveformXYZ, 3);
}

/// Point arrays the reader makes from the standard fields (never extra-bytes names).
inline const std::set<std::string>& StandardNames()
{
  static const std::set<std::string> names = [] {
    std::set<std::string> all;
    solt::LASPoints none;
    ForEachStandardColumn(none, [&all](const char* name, int, const auto&, int) {
      all.insert(name);
    });
    return all;
  }();
  return names;
}

/// The VTK data type holding values of a LAS type.
inline int VTKType(solt::LASValueType t)
{
  switch (t)
  {
    case solt::LASValueType::UInt8:
      return VTK_UNSIGNED_CHAR;
    case solt::LASValueType::Int8:
      return VTK_SIGNED_CHAR;
    case solt::LASValueType::UInt16:
      return VTK_UNSIGNED_SHORT;
    case solt::LASValueType::Int16:
      return VTK_SHORT;
    case solt::LASValueType::UInt32:
      return VTK_UNSIGNED_INT;
    case solt::LASValueType::Int32:
      return VTK_INT;
    case solt::LASValueType::UInt64:
      return VTK_TYPE_UINT64;
    case solt::LASValueType::Int64:
      return VTK_TYPE_INT64;
    case solt::LASValueType::Float:
      return VTK_FLOAT;
    default:
      return VTK_DOUBLE;
  }
}

/// The LAS type of a VTK numeric type (false for strings, bits, ids of other sizes...).
inline bool LASType(int vtkType, int size, solt::LASValueType& t)
{
  const bool isSigned = !(vtkType == VTK_UNSIGNED_CHAR || vtkType == VTK_UNSIGNED_SHORT ||
    vtkType == VTK_UNSIGNED_INT || vtkType == VTK_UNSIGNED_LONG ||
    vtkType == VTK_UNSIGNED_LONG_LONG);
  if (vtkType == VTK_FLOAT || vtkType == VTK_DOUBLE)
  {
    t = vtkType == VTK_FLOAT ? solt::LASValueType::Float : solt::LASValueType::Double;
    return true;
  }
  if (vtkType == VTK_BIT || vtkType == VTK_STRING || vtkType == VTK_VARIANT || size < 1 ||
    size > 8 || (size & (size - 1)) != 0)
  {
    return false;
  }
  const int log2 = size == 1 ? 0 : (size == 2 ? 1 : (size == 4 ? 2 : 3));
  t = static_cast<solt::LASValueType>(1 + 2 * log2 + (isSigned ? 1 : 0));
  return true;
}
}

#endif
