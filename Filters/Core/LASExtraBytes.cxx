// SPDX-License-Identifier: BSD-3-Clause
// LAS extra bytes (ASPRS LAS 1.4 R15 section 2.5, table 24): the Extra Bytes VLR's
// 192-byte descriptors, and values of the data types 1-10.
#include "LASFormat.h"

#include "LASBytes.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

namespace solt
{
namespace las_bytes
{
namespace
{
template <typename T>
double ElementAt(const unsigned char* p)
{
  return static_cast<double>(Get<T>(p));
}
}

//------------------------------------------------------------------------------
double ReadValue(LASValueType type, const unsigned char* p)
{
  switch (type)
  {
    case LASValueType::UInt8:
      return ElementAt<std::uint8_t>(p);
    case LASValueType::Int8:
      return ElementAt<std::int8_t>(p);
    case LASValueType::UInt16:
      return ElementAt<std::uint16_t>(p);
    case LASValueType::Int16:
      return ElementAt<std::int16_t>(p);
    case LASValueType::UInt32:
      return ElementAt<std::uint32_t>(p);
    case LASValueType::Int32:
      return ElementAt<std::int32_t>(p);
    case LASValueType::UInt64:
      return ElementAt<std::uint64_t>(p);
    case LASValueType::Int64:
      return ElementAt<std::int64_t>(p);
    case LASValueType::Float:
      return ElementAt<float>(p);
    default:
      return ElementAt<double>(p);
  }
}

void WriteValue(LASValueType type, unsigned char* p, double v)
{
  switch (type)
  {
    case LASValueType::UInt8:
      PutRounded<std::uint8_t>(p, v);
      break;
    case LASValueType::Int8:
      PutRounded<std::int8_t>(p, v);
      break;
    case LASValueType::UInt16:
      PutRounded<std::uint16_t>(p, v);
      break;
    case LASValueType::Int16:
      PutRounded<std::int16_t>(p, v);
      break;
    case LASValueType::UInt32:
      PutRounded<std::uint32_t>(p, v);
      break;
    case LASValueType::Int32:
      PutRounded<std::int32_t>(p, v);
      break;
    case LASValueType::UInt64:
      PutRounded<std::uint64_t>(p, v);
      break;
    case LASValueType::Int64:
      PutRounded<std::int64_t>(p, v);
      break;
    case LASValueType::Float:
      PutRounded<float>(p, v);
      break;
    default:
      PutRounded<double>(p, v);
      break;
  }
}
}

//------------------------------------------------------------------------------
int LASValueSize(LASValueType type)
{
  static const int sizes[] = { 0, 1, 1, 2, 2, 4, 4, 8, 8, 4, 8 };
  const int t = static_cast<int>(type);
  return t >= 1 && t <= 10 ? sizes[t] : 0;
}

int LASExtraBytesDescriptor::Components() const
{
  return this->DataType == 0
    ? 0
    : (this->DataType <= 10 ? 1 : (this->DataType <= 20 ? 2 : (this->DataType <= 30 ? 3 : 0)));
}

LASValueType LASExtraBytesDescriptor::ElementType() const
{
  const int c = this->Components();
  return static_cast<LASValueType>(c == 0 ? 1 : this->DataType - 10 * (c - 1));
}

int LASExtraBytesDescriptor::Size() const
{
  if (this->DataType == 0)
  {
    return this->Options;
  }
  return this->Components() * LASValueSize(this->ElementType());
}

double LASExtraColumn::Get(std::size_t i) const
{
  return las_bytes::ReadValue(this->Type, this->Values.data() + i * LASValueSize(this->Type));
}

void LASExtraColumn::Set(std::size_t i, double v)
{
  las_bytes::WriteValue(this->Type, this->Values.data() + i * LASValueSize(this->Type), v);
}

//------------------------------------------------------------------------------
std::vector<LASExtraBytesDescriptor> ParseExtraBytes(const std::vector<unsigned char>& data)
{
  // LAS 1.4 R15 table 24: 192-byte descriptors.
  std::vector<LASExtraBytesDescriptor> out;
  for (std::size_t pos = 0; pos + 192 <= data.size(); pos += 192)
  {
    const unsigned char* d = data.data() + pos;
    LASExtraBytesDescriptor e;
    e.DataType = d[2];
    e.Options = d[3];
    e.Name = las_bytes::FixedString(d + 4, 32);
    std::memcpy(e.NoData, d + 40, 24);
    std::memcpy(e.MinValue, d + 64, 24);
    std::memcpy(e.MaxValue, d + 88, 24);
    for (int k = 0; k < 3; ++k)
    {
      e.Scale[k] = (e.Options & 0x08) ? las_bytes::Get<double>(d + 112 + 8 * k) : 1.0;
      e.Offset[k] = (e.Options & 0x10) ? las_bytes::Get<double>(d + 136 + 8 * k) : 0.0;
    }
    e.Description = las_bytes::FixedString(d + 160, 32);
    out.push_back(e);
  }
  return out;
}

//------------------------------------------------------------------------------
std::vector<unsigned char> EncodeExtraBytes(const std::vector<LASExtraBytesDescriptor>& ds)
{
  std::vector<unsigned char> out(192 * ds.size(), 0);
  for (std::size_t i = 0; i < ds.size(); ++i)
  {
    const LASExtraBytesDescriptor& e = ds[i];
    unsigned char* d = out.data() + 192 * i;
    d[2] = e.DataType;
    d[3] = e.Options;
    las_bytes::PutString(d + 4, e.Name, 32);
    std::memcpy(d + 40, e.NoData, 24);
    std::memcpy(d + 64, e.MinValue, 24);
    std::memcpy(d + 88, e.MaxValue, 24);
    for (int k = 0; k < 3; ++k)
    {
      las_bytes::Put<double>(d + 112 + 8 * k, (e.Options & 0x08) ? e.Scale[k] : 0.0);
      las_bytes::Put<double>(d + 136 + 8 * k, (e.Options & 0x10) ? e.Offset[k] : 0.0);
    }
    las_bytes::PutString(d + 160, e.Description, 32);
  }
  return out;
}
}
