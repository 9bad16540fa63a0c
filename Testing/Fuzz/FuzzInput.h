// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   FuzzInput.h
 * @brief  How the filter and core fuzz programs read their bytes: a small point cloud and
 * the parameters of every stage (SOLT surface, resampler, metrics, feature field). No VTK.
 *
 * The bytes are read front to back; past the end every value reads as 0, so any input is
 * valid and a short one means defaults. Layout (make_corpus.py writes seeds in it):
 *
 *  - header, 40 bytes: `Shape` (u8), point count (u16), noise (u8), shape seed (u32),
 *    offset code (u8), scale code (u8); SOLT: neighbourhood mode (u8), k (i8), radius
 *    code (u8), radius factor code (u8), tangent threshold (u8), degeneracy code (u8),
 *    minimum multiplicity (i8), orient (u8); resampler: mode (u8), target (u16),
 *    minimum-distance code (u8), relaxation (u8), seed (u32), candidate factor code (u8),
 *    flags (u8: multiplicity weights, feature aware, plane pairs), feature angle (u8),
 *    minimum feature size (u8), density factor code (u8), band width code (u8), feature
 *    minimum multiplicity (u8); metrics: coverage samples (u16), histogram bins (u8),
 *    volume resolution (u8), volume neighbours (u8), flags (u8: compute volume, compute
 *    distance of the feature field).
 *  - body: for the RAW shape, float32 x y z triples (NaN, Inf, huge values as they come);
 *    for a generated shape (plane, sphere, cube, two sheets, line, one point repeated),
 *    4-byte edits (u16 point, u8 kind, u8 value) that plant NaN, +-Inf, +-1e300, 1e7
 *    offsets, denormals, zeros and duplicates in it.
 *
 * Every count is capped (MaxPoints points, MaxTarget output points) so one run stays in
 * tens of milliseconds; out-of-range parameter values are kept on purpose (the filters
 * promise to clamp or refuse them).
 */
#ifndef FuzzInput_h
#define FuzzInput_h

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace solt_fuzz
{
constexpr int MaxPoints = 2000;
constexpr int MaxTarget = 2000;

/// Reads little-endian values front to back; 0 past the end.
class ByteReader
{
public:
  ByteReader(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  std::uint8_t U8() { return this->At < this->Size ? this->Data[this->At++] : (this->At++, 0); }
  std::int8_t I8() { return static_cast<std::int8_t>(this->U8()); }
  std::uint16_t U16()
  {
    const unsigned lo = this->U8();
    return static_cast<std::uint16_t>(lo | (unsigned(this->U8()) << 8));
  }
  std::uint32_t U32()
  {
    const std::uint32_t lo = this->U16();
    return lo | (std::uint32_t(this->U16()) << 16);
  }
  float F32()
  {
    const std::uint32_t bits = this->U32();
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
  }
  std::size_t Remaining() const { return this->At < this->Size ? this->Size - this->At : 0; }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t At = 0;
};

enum Shape : int
{
  RAW = 0,
  PLANE,
  SPHERE,
  CUBE,
  SHEETS,
  LINE,
  COINCIDENT,
  NUMBER_OF_SHAPES
};

struct SurfaceParameters
{
  int NeighborhoodMode = 0; // 0 k-nearest, 1 radius
  int NumberOfNeighbors = 16;
  double RadiusFraction = 0.0; // of the cloud extent; 0: automatic
  double RadiusFactor = 2.5;
  double TangentThreshold = 0.5;
  double DegeneracyTolerance = 1e-6;
  int MinimumMultiplicity = 1;
  bool OrientNormals = true;
};

struct ResamplerParameters
{
  int Mode = 1; // RANDOM, BLUE_NOISE_COUNT, BLUE_NOISE_DISTANCE, FARTHEST_POINT
  long long Target = 100;
  double DistanceExponent = 1.0; // MinimumDistance = extent * 10^-DistanceExponent
  int RelaxationIterations = 0;
  std::uint32_t Seed = 0;
  double CandidateFactor = 4.0;
  bool MultiplicityWeights = true;
  bool FeatureAware = false;
  bool PlanePairs = false;
  double FeatureAngle = 30.0;
  int MinimumFeatureSize = 10;
  double FeatureDensityFactor = 2.0;
  double FeatureBandWidth = 2.0;
  int FeatureMinimumMultiplicity = 2;
};

struct MetricsParameters
{
  int CoverageSamples = 1000;
  int HistogramBins = 50;
  int VolumeResolution = 8;
  int VolumeNeighbors = 16;
  bool ComputeVolume = true;
  bool ComputeFeatureDistance = true;
};

struct FuzzCase
{
  std::vector<double> Points; // 3 per point
  SurfaceParameters Surface;
  ResamplerParameters Resampler;
  MetricsParameters Metrics;
};

namespace detail
{
// splitmix64: the generated shapes depend on the shape seed only.
inline double Uniform(std::uint64_t& state)
{
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
}

inline void Generate(int shape, int n, double noise, std::uint64_t state, std::vector<double>& xyz)
{
  const double pi = 3.14159265358979323846;
  xyz.resize(3 * static_cast<std::size_t>(n));
  const int side = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(n))));
  for (int i = 0; i < n; ++i)
  {
    double* p = &xyz[3 * static_cast<std::size_t>(i)];
    const double u = Uniform(state), v = Uniform(state);
    switch (shape)
    {
      case PLANE: // a regular grid: co-circular quads everywhere
        p[0] = (i % side) / static_cast<double>(side);
        p[1] = (i / side) / static_cast<double>(side);
        p[2] = 0.0;
        break;
      case SPHERE:
      {
        const double z = 2.0 * u - 1.0, r = std::sqrt(std::max(0.0, 1.0 - z * z));
        p[0] = r * std::cos(2.0 * pi * v);
        p[1] = r * std::sin(2.0 * pi * v);
        p[2] = z;
        break;
      }
      case CUBE: // the surface of the unit cube: creases and corners
      {
        const int face = i % 6;
        const double c[3] = { u, v, (face & 1) ? 1.0 : 0.0 };
        p[face / 2] = c[2];
        p[(face / 2 + 1) % 3] = c[0];
        p[(face / 2 + 2) % 3] = c[1];
        break;
      }
      case SHEETS: // two parallel sheets closer than the spacing
        p[0] = u;
        p[1] = v;
        p[2] = (i & 1) ? 0.01 : 0.0;
        break;
      case LINE:
        p[0] = u;
        p[1] = 2.0 * u;
        p[2] = -u;
        break;
      default: // COINCIDENT
        p[0] = p[1] = p[2] = 0.5;
        break;
    }
    for (int c = 0; c < 3; ++c)
    {
      p[c] += noise * (Uniform(state) - 0.5);
    }
  }
}

inline void Edit(std::vector<double>& xyz, ByteReader& in)
{
  const std::size_t n = xyz.size() / 3;
  while (n > 0 && in.Remaining() >= 4)
  {
    const std::size_t i = in.U16() % n;
    const int kind = in.U8() % 8;
    const int value = in.U8();
    double* p = &xyz[3 * i];
    const int c = value % 3;
    switch (kind)
    {
      case 0:
        p[c] = std::numeric_limits<double>::quiet_NaN();
        break;
      case 1:
        p[c] = (value & 4) ? -std::numeric_limits<double>::infinity()
                           : std::numeric_limits<double>::infinity();
        break;
      case 2:
        p[c] = (value & 4) ? -1e300 : 1e300;
        break;
      case 3:
        p[c] += (value & 4) ? -1e7 : 1e7;
        break;
      case 4:
        p[c] = std::numeric_limits<double>::denorm_min();
        break;
      case 5:
        p[c] = 0.0;
        break;
      default: // a duplicate of another point
      {
        const double* q = &xyz[3 * ((i + 1 + value) % n)];
        p[0] = q[0];
        p[1] = q[1];
        p[2] = q[2];
        break;
      }
    }
  }
}
} // namespace detail

/// The whole case: header then body (see the file comment).
inline FuzzCase Decode(const std::uint8_t* data, std::size_t size)
{
  ByteReader in(data, size);
  FuzzCase f;
  const int shape = in.U8() % NUMBER_OF_SHAPES;
  const int count = 1 + in.U16() % MaxPoints;
  const double noise = std::pow(in.U8() / 255.0, 2.0) * 0.2;
  const std::uint32_t shapeSeed = in.U32();
  const int offsetCode = in.U8();
  const int scaleCode = in.U8();
  const double offset = (offsetCode & 0x80 ? -1.0 : 1.0) * std::pow(10.0, (offsetCode & 0x7f) % 10) *
    ((offsetCode & 0x7f) % 10 == 0 ? 0.0 : 1.0);
  const double scale = std::pow(10.0, (scaleCode % 25) - 12); // 1e-12 .. 1e12

  SurfaceParameters& s = f.Surface;
  s.NeighborhoodMode = in.U8() & 1;
  s.NumberOfNeighbors = in.I8();
  const int radiusCode = in.U8();
  s.RadiusFraction = radiusCode < 32 ? 0.0 : (radiusCode == 255 ? -1.0 : radiusCode / 1024.0);
  s.RadiusFactor = 0.05 + in.U8() / 2.0;
  s.TangentThreshold = in.U8() / 250.0 - 0.01;
  s.DegeneracyTolerance = std::pow(10.0, -in.U8() / 16.0);
  s.MinimumMultiplicity = in.I8() % 5;
  s.OrientNormals = (in.U8() & 1) == 0;

  ResamplerParameters& r = f.Resampler;
  r.Mode = in.U8() % 4;
  r.Target = static_cast<long long>(in.U16() % (MaxTarget + 3)) - 2; // -2 .. MaxTarget
  r.DistanceExponent = in.U8() / 80.0;                             // 0 .. ~3.2
  r.RelaxationIterations = in.U8() % 4;
  r.Seed = in.U32();
  r.CandidateFactor = 1.0 + in.U8() / 12.0; // 1 .. 22 (2 .. 20 valid)
  const int flags = in.U8();
  r.MultiplicityWeights = (flags & 1) == 0;
  r.FeatureAware = (flags & 2) != 0;
  r.PlanePairs = (flags & 4) != 0;
  r.FeatureAngle = in.U8() * 0.75;
  r.MinimumFeatureSize = in.U8() % 40;
  r.FeatureDensityFactor = in.U8() / 40.0;
  r.FeatureBandWidth = in.U8() / 4.0;
  r.FeatureMinimumMultiplicity = in.U8() % 5;

  MetricsParameters& m = f.Metrics;
  m.CoverageSamples = 1 + in.U16() % 2000;
  m.HistogramBins = 1 + in.U8();
  m.VolumeResolution = 8 + in.U8() % 9;
  m.VolumeNeighbors = 3 + in.U8() % 62;
  const int metricFlags = in.U8();
  m.ComputeVolume = (metricFlags & 1) != 0;
  m.ComputeFeatureDistance = (metricFlags & 2) == 0;

  if (shape == RAW)
  {
    while (in.Remaining() >= 12 && f.Points.size() < 3 * static_cast<std::size_t>(MaxPoints))
    {
      for (int c = 0; c < 3; ++c)
      {
        f.Points.push_back(static_cast<double>(in.F32()));
      }
    }
  }
  else
  {
    detail::Generate(shape, count, noise, shapeSeed, f.Points);
    for (double& x : f.Points)
    {
      x = x * scale + offset;
    }
    detail::Edit(f.Points, in);
  }
  return f;
}
} // namespace solt_fuzz

#endif
