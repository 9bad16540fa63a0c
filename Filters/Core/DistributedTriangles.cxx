// SPDX-License-Identifier: BSD-3-Clause
#include "DistributedTriangles.h"

#include "DistributedSampling.h"
#include "SurfaceRelaxation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace solt
{
namespace
{
// Centroid of triangle t in the frame of all ranks, and its largest centroid-vertex
// distance.
double Centroid(const TriangleSoup& soup, std::int64_t t, double* c)
{
  const auto* v = soup.Triangle(t);
  for (int k = 0; k < 3; ++k)
  {
    c[k] = (soup.Point(v[0])[k] + soup.Point(v[1])[k] + soup.Point(v[2])[k]) / 3.0 + soup.Center[k];
  }
  double reach = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const double d = soup.Point(v[k])[a] + soup.Center[a] - c[a];
      d2 += d * d;
    }
    reach = std::max(reach, std::sqrt(d2));
  }
  return reach;
}
} // namespace

//------------------------------------------------------------------------------
bool GlobalTriangleReach(Communicator& comm, const TriangleSoup& soup, double* reach)
{
  *reach = 0.0;
  for (std::int64_t t = 0; t < soup.GetNumberOfTriangles(); ++t)
  {
    double c[3];
    *reach = std::max(*reach, Centroid(soup, t, c));
  }
  return comm.AllReduce(reach, 1, Reduction::Max);
}

//------------------------------------------------------------------------------
bool BorderTriangles::Build(Communicator& comm, const TriangleSoup& soup, double band, bool attributes)
{
  this->Soup = soup;
  this->Own = soup.GetNumberOfTriangles();
  this->GhostOwner.clear();
  this->GhostLocal.clear();
  std::vector<double> centroids(3 * static_cast<std::size_t>(this->Own));
  double reach = 0.0; // the largest centroid-vertex distance of all ranks' triangles
  for (std::int64_t t = 0; t < this->Own; ++t)
  {
    reach = std::max(reach, Centroid(soup, t, &centroids[3 * t]));
  }
  SampleHalo halo;
  if (!comm.AllReduce(&reach, 1, Reduction::Max) ||
    !BuildSampleHalo(comm, centroids.data(), this->Own, band + 2.0 * reach, false, halo))
  {
    return false;
  }
  // The owners' vertices, local triangle ids and (weight, multiplicity), copied to their
  // ghosts.
  const std::int64_t nh = halo.GetNumberOfPoints();
  std::vector<double> corners(9 * static_cast<std::size_t>(nh), 0.0);
  std::vector<double> values(2 * static_cast<std::size_t>(nh), 0.0);
  std::vector<std::int64_t> local(static_cast<std::size_t>(nh), -1);
  for (std::int64_t t = 0; t < this->Own; ++t)
  {
    const auto* v = soup.Triangle(t);
    const std::int64_t h = halo.OwnedIndex[t];
    for (int k = 0; k < 3; ++k)
    {
      std::copy_n(soup.Point(v[k]), 3, &corners[9 * h + 3 * k]);
    }
    local[h] = t;
    values[2 * h] = soup.Weights[t];
    values[2 * h + 1] = soup.Multiplicity[t];
  }
  if (!halo.Ghosts.Refresh(comm, corners.data(), 9) || !halo.Ghosts.Refresh(comm, local.data()) ||
    (attributes && !halo.Ghosts.Refresh(comm, values.data(), 2)))
  {
    return false;
  }
  if (!attributes)
  {
    for (std::int64_t h = 0; h < nh; ++h)
    {
      values[2 * h] = 0.0;
      values[2 * h + 1] = 255.0;
    }
  }
  this->Join(halo, corners, local, values);
  return true;
}

//------------------------------------------------------------------------------
bool BorderTriangles::HandOver(Communicator& comm, SampleSet& samples) const
{
  std::vector<Bytes> send(static_cast<std::size_t>(comm.GetSize())), received;
  SampleSet kept;
  for (std::int64_t i = 0; i < samples.GetNumberOfSamples(); ++i)
  {
    const std::int64_t t = samples.Triangle[i];
    if (t < this->Own)
    {
      kept.Append(&samples.Positions[3 * i], t, &samples.Barycentric[3 * i]);
      continue;
    }
    const std::size_t g = static_cast<std::size_t>(t - this->Own);
    AppendBytes(send[this->GhostOwner[g]], this->GhostLocal[g]);
    AppendBytes(send[this->GhostOwner[g]], &samples.Positions[3 * i], 3);
  }
  if (!comm.Exchange(send, received))
  {
    return false;
  }
  for (const Bytes& bytes : received)
  {
    ByteReader reader(bytes);
    for (std::size_t at = 0; at < bytes.size(); at += sizeof(std::int64_t) + 3 * sizeof(double))
    {
      const auto t = reader.Read<std::int64_t>();
      double x[3], w[3];
      for (double& c : x)
      {
        c = reader.Read<double>();
      }
      const auto* v = this->Soup.Triangle(t);
      ProjectedBarycentric(
        x, this->Soup.Point(v[0]), this->Soup.Point(v[1]), this->Soup.Point(v[2]), w);
      kept.Append(x, t, w);
    }
  }
  samples = std::move(kept);
  return true;
}

//------------------------------------------------------------------------------
// Appends the ghost triangles, joined to the own ones at bit-identical vertices (the
// first own point with those coordinates; a new point otherwise, once).
void BorderTriangles::Join(const SampleHalo& halo, const std::vector<double>& corners,
  const std::vector<std::int64_t>& local, const std::vector<double>& attributes)
{
  using Index = TriangleSoup::Index;
  std::map<std::array<double, 3>, Index> index; // the ghosts' corners only: few
  auto corner = [&](std::int64_t h, int k) {
    const double* x = &corners[9 * h + 3 * k];
    return std::array<double, 3>{ x[0], x[1], x[2] };
  };
  for (std::int64_t h = 0; h < halo.GetNumberOfPoints(); ++h)
  {
    for (int k = 0; k < 3 && !halo.IsOwned(h); ++k)
    {
      index.emplace(corner(h, k), -1);
    }
  }
  for (Index p = 0; p < this->Soup.GetNumberOfPoints() && !index.empty(); ++p)
  {
    const double* x = this->Soup.Point(p);
    const auto at = index.find(std::array<double, 3>{ x[0], x[1], x[2] });
    if (at != index.end() && at->second < 0)
    {
      at->second = p;
    }
  }
  for (std::int64_t h = 0; h < halo.GetNumberOfPoints(); ++h)
  {
    if (halo.IsOwned(h))
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      Index& id = index[corner(h, k)];
      if (id < 0)
      {
        id = this->Soup.GetNumberOfPoints();
        this->Soup.Points.insert(
          this->Soup.Points.end(), &corners[9 * h + 3 * k], &corners[9 * h + 3 * k] + 3);
      }
      this->Soup.Triangles.push_back(id);
    }
    this->Soup.Weights.push_back(attributes[2 * h]);
    this->Soup.Multiplicity.push_back(static_cast<std::uint8_t>(attributes[2 * h + 1]));
    this->Soup.SourceCell.push_back(-1);
    this->GhostOwner.push_back(halo.Halo.Owner[h]);
    this->GhostLocal.push_back(local[h]);
  }
}
} // namespace solt
