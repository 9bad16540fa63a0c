// SPDX-License-Identifier: BSD-3-Clause
// GlobalFeatures: the features of a surface split over the ranks, the same on every rank
// (DistributedFeatures.h).
#include "DistributedFeatures.h"

#include "DistributedPoints.h"
#include "DistributedTriangles.h"
#include "FeatureDistanceField.h"
#include "FeatureScores.h"
#include "SurfaceRelaxation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

namespace solt
{
namespace
{
using Index = FeatureDetection::Index;

// Points in cells of a given size: does a point lie within r (<= the size) of one?
class PointCells
{
public:
  PointCells(const std::vector<double>& xyz, double size)
    : XYZ(xyz)
    , Size(size > 0.0 ? size : 1.0)
  {
    for (std::size_t i = 0; i < xyz.size() / 3; ++i)
    {
      this->Cells[this->Key(&xyz[3 * i], 0, 0, 0)].push_back(i);
    }
  }
  bool Near(const double* x, double r) const
  {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
        {
          const auto at = this->Cells.find(this->Key(x, dx, dy, dz));
          for (std::size_t k = 0; at != this->Cells.end() && k < at->second.size(); ++k)
          {
            const double* y = &this->XYZ[3 * at->second[k]];
            const double d2 = (x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
              (x[2] - y[2]) * (x[2] - y[2]);
            if (d2 <= r * r)
            {
              return true;
            }
          }
        }
    return false;
  }

private:
  std::uint64_t Key(const double* x, int dx, int dy, int dz) const
  {
    auto c = [&](int a, int d) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(x[a] / this->Size)) + d) &
        0x1FFFFFu;
    };
    return c(0, dx) | (c(1, dy) << 21) | (c(2, dz) << 42);
  }
  const std::vector<double>& XYZ;
  double Size;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> Cells;
};

double Distance(const double* a, const double* b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// The flagged points of this rank's own triangles, scored with complete fans, and the
// longest edge of an own triangle at one of them.
bool FlaggedPoints(Communicator& comm, const TriangleSoup& soup, const FeatureOptions& options,
  double reach, const Execution& execution, std::vector<double>& flagged, double* longest,
  std::vector<float>& scores)
{
  BorderTriangles ring;
  const double band = (options.Method == 0 ? 0.05 : 16.0) * reach;
  if (!ring.Build(comm, soup, band, true))
  {
    return false;
  }
  const TriangleSoup& e = ring.GetSoup();
  const auto np = static_cast<Index>(e.GetNumberOfPoints());
  FeatureDetection detection(e.Points.data(), np, e.Triangles.data(), e.GetNumberOfTriangles(),
    e.HasMultiplicity ? e.Multiplicity.data() : nullptr, options.MinimumMultiplicity);
  if (e.GetNumberOfTriangles() > 0)
  {
    ComputeFeatureScores(detection, e.Points.data(), np, options.Method, execution, 0.0, 0.03);
  }
  if (!AgreeToGoOn(comm, execution))
  {
    return false; // aborted on some rank (the scores stop at an abort)
  }
  if (e.GetNumberOfTriangles() > 0)
  {
    detection.Classify(options.Angle);
    scores.assign(detection.GetScores().begin(),
      detection.GetScores().begin() + soup.GetNumberOfPoints());
  }
  scores.resize(static_cast<std::size_t>(soup.GetNumberOfPoints()), 0.0f);
  std::vector<std::uint8_t> taken(static_cast<std::size_t>(np), 0);
  *longest = 0.0;
  for (std::int64_t t = 0; t < soup.GetNumberOfTriangles(); ++t)
  {
    const auto* v = soup.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      if (!detection.GetIsFeature()[v[k]])
      {
        continue;
      }
      for (int j = 0; j < 3; ++j)
      {
        *longest = std::max(*longest, Distance(soup.Point(v[k]), soup.Point(v[j])));
      }
      if (!taken[v[k]])
      {
        taken[v[k]] = 1;
        flagged.insert(flagged.end(), soup.Point(v[k]), soup.Point(v[k]) + 3);
      }
    }
  }
  return comm.AllReduce(longest, 1, Reduction::Max);
}

// One gathered triangle: its vertices' keys and coordinates, attributes, order key, and
// its owner's id.
struct Record
{
  std::int64_t PointKey[3];
  double XYZ[9];
  double Weight;
  std::int64_t TriangleKey;
  std::int64_t Local;
  std::int32_t Owner;
  std::uint8_t Multiplicity;
};

// The triangles of all ranks with a vertex within `radius` of a flagged point, in rank
// order (each rank sends its own to every rank). Collective.
bool GatherNear(Communicator& comm, const TriangleSoup& soup, const std::int64_t* pointKeys,
  const std::int64_t* triangleKeys, const std::vector<double>& flagged, double radius,
  std::vector<Record>& tris)
{
  const PointCells cells(flagged, radius);
  Bytes records;
  for (std::int64_t t = 0; t < soup.GetNumberOfTriangles() && !flagged.empty(); ++t)
  {
    const auto* v = soup.Triangle(t);
    if (!cells.Near(soup.Point(v[0]), radius) && !cells.Near(soup.Point(v[1]), radius) &&
      !cells.Near(soup.Point(v[2]), radius))
    {
      continue;
    }
    Record r{};
    for (int k = 0; k < 3; ++k)
    {
      r.PointKey[k] = pointKeys[v[k]];
      std::copy_n(soup.Point(v[k]), 3, &r.XYZ[3 * k]);
    }
    r.Weight = soup.Weights[t];
    r.TriangleKey = triangleKeys[t];
    r.Local = t;
    r.Owner = comm.GetRank();
    r.Multiplicity = soup.Multiplicity[t];
    AppendBytes(records, r);
  }
  std::vector<Bytes> all;
  if (!comm.AllGather(records, all))
  {
    return false;
  }
  for (const Bytes& b : all)
  {
    ByteReader reader(b);
    for (std::size_t k = 0; k < b.size() / sizeof(Record); ++k)
    {
      tris.push_back(reader.Read<Record>());
    }
  }
  return true;
}
} // namespace

GlobalFeatures::GlobalFeatures() = default;
GlobalFeatures::~GlobalFeatures() = default;

//------------------------------------------------------------------------------
bool GlobalFeatures::Build(Communicator& comm, const TriangleSoup& soup,
  const std::int64_t* pointKeys, const std::int64_t* triangleKeys, const FeatureOptions& options,
  const Execution& execution)
{
  double reach = 0.0, longest = 0.0;
  std::vector<double> mine;
  if (!GlobalTriangleReach(comm, soup, &reach) ||
    !FlaggedPoints(comm, soup, options, reach, execution, mine, &longest, this->OwnScores))
  {
    return false;
  }
  Bytes packed;
  AppendBytes(packed, mine.data(), mine.size());
  std::vector<Bytes> all;
  if (!comm.AllGather(packed, all))
  {
    return false;
  }
  std::vector<double> flagged;
  for (const Bytes& b : all)
  {
    const std::size_t n = b.size() / sizeof(double);
    const std::size_t at = flagged.size();
    flagged.resize(at + n);
    ByteReader(b).Read(flagged.data() + at, n);
  }
  // This rank's triangles within R of a flagged point, to every rank.
  const double radius = 16.0 * longest + 4.0 * reach;
  std::vector<Record> tris;
  std::int64_t multiplicity = soup.HasMultiplicity ? 1 : 0;
  if (!GatherNear(comm, soup, pointKeys, triangleKeys, flagged, radius, tris) ||
    !comm.AllReduce(&multiplicity, 1, Reduction::Max))
  {
    return false;
  }
  std::stable_sort(tris.begin(), tris.end(),
    [](const Record& a, const Record& b) { return a.TriangleKey < b.TriangleKey; });
  // Points in the order of their keys (one process's order of its ids).
  std::map<std::int64_t, Index> id;
  for (const Record& r : tris)
  {
    for (int k = 0; k < 3; ++k)
    {
      id.emplace(r.PointKey[k], 0);
    }
  }
  this->Soup = TriangleSoup();
  std::copy_n(soup.Center, 3, this->Soup.Center);
  this->Soup.HasMultiplicity = multiplicity > 0;
  this->Soup.Points.resize(3 * id.size());
  this->Keys.clear();
  Index next = 0;
  for (auto& entry : id)
  {
    entry.second = next++;
    this->Keys.push_back(entry.first);
  }
  this->Owner.clear();
  this->Local.clear();
  for (const Record& r : tris)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Index p = id[r.PointKey[k]];
      std::copy_n(&r.XYZ[3 * k], 3, &this->Soup.Points[3 * static_cast<std::size_t>(p)]);
      this->Soup.Triangles.push_back(p);
    }
    this->Soup.Weights.push_back(r.Weight);
    this->Soup.Multiplicity.push_back(r.Multiplicity);
    this->Soup.SourceCell.push_back(r.TriangleKey);
    this->Owner.push_back(r.Owner);
    this->Local.push_back(r.Local);
  }
  // The one-process detection on it, the same on every rank.
  const TriangleSoup& s = this->Soup;
  const auto np = static_cast<Index>(s.GetNumberOfPoints());
  this->Detection.reset(new FeatureDetection(s.Points.data(), np, s.Triangles.data(),
    s.GetNumberOfTriangles(), s.HasMultiplicity ? s.Multiplicity.data() : nullptr,
    options.MinimumMultiplicity));
  if (!ComputeFeatureScores(*this->Detection, s.Points.data(), np, options.Method, Execution(),
        0.0, 0.0) ||
    !AgreeToGoOn(comm, execution))
  {
    return false;
  }
  if (np > 0 && this->Detection->Classify(options.Angle) > 0)
  {
    this->Detection->ChainPolylines(options.Angle, options.MinimumSize);
  }
  return true;
}

//------------------------------------------------------------------------------
std::vector<std::uint8_t> GlobalFeatures::FeatureFlagsOn(const TriangleSoup& soup) const
{
  std::set<std::array<double, 3>> features;
  for (Index p = 0; p < this->Soup.GetNumberOfPoints(); ++p)
  {
    if (this->Detection->GetIsFeature()[p])
    {
      const double* x = this->Soup.Point(p);
      features.insert({ x[0], x[1], x[2] });
    }
  }
  std::vector<std::uint8_t> flags(static_cast<std::size_t>(soup.GetNumberOfPoints()), 0);
  for (Index p = 0; p < soup.GetNumberOfPoints() && !features.empty(); ++p)
  {
    const double* x = soup.Point(p);
    flags[p] = features.count({ x[0], x[1], x[2] }) ? 1 : 0;
  }
  return flags;
}

//------------------------------------------------------------------------------
bool DistributedFeatureDistance(Communicator& comm, const TriangleSoup& soup,
  const GlobalFeatures& features, double cap, const Execution& execution,
  std::vector<double>& distance)
{
  BorderTriangles band;
  if (!band.Build(comm, soup, 1.5 * cap, true))
  {
    return false;
  }
  const TriangleSoup& e = band.GetSoup();
  const FeatureDistanceField field(e.Points.data(), e.GetNumberOfPoints(), e.Triangles.data(),
    e.GetNumberOfTriangles());
  distance = field.Compute(
    features.FeatureFlagsOn(e), [&execution](double) { return !execution.Aborted(); });
  distance.resize(static_cast<std::size_t>(soup.GetNumberOfPoints()));
  return AgreeToGoOn(comm, execution);
}
} // namespace solt
