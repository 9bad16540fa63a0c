// SPDX-License-Identifier: BSD-3-Clause
#include "SOLTDistributedOrientation.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <map>
#include <tuple>
#include <utility>

namespace
{
//------------------------------------------------------------------------------
// The state of SOLTOrientAcrossRanks (see the header).
struct CrossRankOrientation
{
  solt::Communicator& Comm;
  const solt::HaloCloud& Halo;
  const std::vector<std::int64_t>& Components;
  vtkDataArray* Normals;
  vtkDataArray* Lengths;
  std::map<std::int64_t, std::pair<std::int64_t, int>> Group; // node -> (root, parity)

  std::int64_t Node(std::int64_t seed) const
  {
    return (static_cast<std::int64_t>(this->Comm.GetRank()) << 40) | seed;
  }

  // Every rank's votes, (component here, component of the ghost's rank, sum of dots).
  bool GatherVotes(std::vector<std::tuple<std::int64_t, std::int64_t, double>>& votes)
  {
    const int size = this->Comm.GetSize();
    const vtkIdType n = this->Halo.GetNumberOfPoints();
    std::vector<solt::Bytes> send(size), got;
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (this->Halo.Ring[i] != 0 && this->Halo.Ring[i] <= 2 && this->Components[i] >= 0)
      {
        double v[3];
        this->Normals->GetTuple(i, v);
        solt::AppendBytes(send[this->Halo.Owner[i]], this->Halo.GlobalRank[i]);
        solt::AppendBytes(send[this->Halo.Owner[i]], this->Node(this->Components[i]));
        solt::AppendBytes(send[this->Halo.Owner[i]], v, 3);
      }
    }
    if (!this->Comm.Exchange(send, got))
    {
      return false;
    }
    std::map<std::pair<std::int64_t, std::int64_t>, double> sums;
    for (const solt::Bytes& bytes : got)
    {
      solt::ByteReader reader(bytes);
      while (!reader.AtEnd() && reader.Ok())
      {
        const auto global = reader.Read<std::int64_t>();
        const auto other = reader.Read<std::int64_t>();
        double v[3], w[3];
        reader.Read(v, 3);
        const auto it =
          std::lower_bound(this->Halo.GlobalRank.begin(), this->Halo.GlobalRank.end(), global);
        const auto i = static_cast<vtkIdType>(it - this->Halo.GlobalRank.begin());
        if (it == this->Halo.GlobalRank.end() || *it != global || this->Components[i] < 0)
        {
          continue;
        }
        this->Normals->GetTuple(i, w);
        sums[{ this->Node(this->Components[i]), other }] += v[0] * w[0] + v[1] * w[1] + v[2] * w[2];
      }
    }
    solt::Bytes mine;
    for (const auto& s : sums)
    {
      solt::AppendBytes(mine, s.first.first);
      solt::AppendBytes(mine, s.first.second);
      solt::AppendBytes(mine, s.second);
    }
    std::vector<solt::Bytes> all;
    if (!this->Comm.AllGather(mine, all))
    {
      return false;
    }
    for (const solt::Bytes& bytes : all)
    {
      solt::ByteReader reader(bytes);
      while (!reader.AtEnd() && reader.Ok())
      {
        const auto a = reader.Read<std::int64_t>();
        const auto b = reader.Read<std::int64_t>();
        votes.emplace_back(a, b, reader.Read<double>());
      }
    }
    return true;
  }

  void Join(const std::vector<std::tuple<std::int64_t, std::int64_t, double>>& votes)
  {
    SOLTJoinComponents(votes, this->Group);
  }

  // (root, parity) of a component here: alone when no vote joined it.
  std::pair<std::int64_t, int> Of(std::int64_t seed) const
  {
    const auto it = this->Group.find(this->Node(seed));
    return it == this->Group.end() ? std::make_pair(this->Node(seed), 0) : it->second;
  }

  bool Run(vtkPolyData* part, const double* center)
  {
    std::vector<std::tuple<std::int64_t, std::int64_t, double>> votes;
    if (!this->GatherVotes(votes))
    {
      return false;
    }
    this->Join(votes);
    // The joined components, indexed alike on every rank; a component alone is local.
    std::map<std::int64_t, std::size_t> index;
    for (const auto& g : this->Group)
    {
      index.emplace(g.second.first, index.size());
    }
    std::map<std::int64_t, std::array<double, 5>> local; // root -> x, y, z, count, flux
    std::vector<double> sums(4 * index.size(), 0.0), flux(index.size(), 0.0);
    const vtkIdType n = this->Halo.GetNumberOfPoints();
    auto slot = [&](vtkIdType i, int k) -> double& {
      const auto g = this->Of(this->Components[i]);
      const auto it = index.find(g.first);
      return it == index.end() ? local[g.first][k] : (k < 4 ? sums[4 * it->second + k] : flux[it->second]);
    };
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (this->Halo.Ring[i] == 0 && this->Components[i] >= 0)
      {
        for (int c = 0; c < 3; ++c)
        {
          slot(i, c) += part->GetPoint(i)[c] - center[c];
        }
        slot(i, 3) += 1.0;
      }
    }
    if (!this->Comm.AllReduce(sums.data(), static_cast<int>(sums.size()), solt::Reduction::Sum))
    {
      return false;
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (this->Halo.Ring[i] != 0 || this->Components[i] < 0)
      {
        continue;
      }
      double v[3], x[3];
      this->Normals->GetTuple(i, v);
      part->GetPoint(i, x);
      const double count = slot(i, 3), h = this->Lengths ? this->Lengths->GetTuple1(i) : 1.0;
      double d = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        d += v[c] * (x[c] - center[c] - slot(i, c) / count);
      }
      slot(i, 4) += (this->Of(this->Components[i]).second ? -d : d) * h * h;
    }
    if (!this->Comm.AllReduce(flux.data(), static_cast<int>(flux.size()), solt::Reduction::Sum))
    {
      return false;
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (this->Components[i] < 0)
      {
        continue;
      }
      const auto g = this->Of(this->Components[i]);
      const auto it = index.find(g.first);
      const double total = it == index.end() ? local[g.first][4] : flux[it->second];
      if ((g.second != 0) != (total < 0.0))
      {
        double v[3];
        this->Normals->GetTuple(i, v);
        for (double& c : v)
        {
          c = -c;
        }
        this->Normals->SetTuple(i, v);
      }
    }
    return true;
  }
};

} // namespace

//------------------------------------------------------------------------------
void SOLTJoinComponents(const std::vector<std::tuple<std::int64_t, std::int64_t, double>>& votes,
  std::map<std::int64_t, std::pair<std::int64_t, int>>& group)
{
  std::map<std::int64_t, std::vector<std::pair<std::int64_t, int>>> edges;
  for (const auto& v : votes)
  {
    const int parity = std::get<2>(v) < 0.0 ? 1 : 0;
    edges[std::get<0>(v)].emplace_back(std::get<1>(v), parity);
    edges[std::get<1>(v)].emplace_back(std::get<0>(v), parity);
  }
  for (auto& e : edges)
  {
    std::sort(e.second.begin(), e.second.end());
  }
  for (const auto& e : edges)
  {
    if (group.count(e.first))
    {
      continue;
    }
    std::vector<std::int64_t> queue{ e.first };
    group[e.first] = { e.first, 0 };
    for (std::size_t at = 0; at < queue.size(); ++at)
    {
      const int parity = group[queue[at]].second;
      for (const auto& next : edges[queue[at]])
      {
        if (group.emplace(next.first, std::make_pair(e.first, parity ^ next.second)).second)
        {
          queue.push_back(next.first);
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
bool SOLTOrientAcrossRanks(solt::Communicator& comm, const solt::HaloCloud& halo,
  const std::vector<std::int64_t>& components, vtkPolyData* part, const double* center)
{
  CrossRankOrientation orientation{ comm, halo, components, part->GetPointData()->GetNormals(),
    part->GetPointData()->GetArray("LocalLengthScale"), {} };
  return orientation.Run(part, center);
}

//------------------------------------------------------------------------------
void SOLTWindLikeNormals(vtkPolyData* part)
{
  vtkDataArray* normals = part->GetPointData()->GetNormals();
  vtkCellArray* polys = part->GetPolys();
  if (!normals || !polys)
  {
    return;
  }
  vtkNew<vtkCellArray> wound;
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType count;
    const vtkIdType* v;
    it->GetCurrentCell(count, v);
    vtkIdType tri[3] = { v[0], v[1], v[2] };
    double a[3], b[3], c[3], s[3] = { 0.0, 0.0, 0.0 };
    part->GetPoint(tri[0], a);
    part->GetPoint(tri[1], b);
    part->GetPoint(tri[2], c);
    for (vtkIdType k : tri)
    {
      double nk[3];
      normals->GetTuple(k, nk);
      s[0] += nk[0];
      s[1] += nk[1];
      s[2] += nk[2];
    }
    const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double ac[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double g[3] = { ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2],
      ab[0] * ac[1] - ab[1] * ac[0] };
    if (g[0] * s[0] + g[1] * s[1] + g[2] * s[2] < 0.0)
    {
      std::swap(tri[1], tri[2]);
    }
    wound->InsertNextCell(3, tri);
  }
  part->SetPolys(wound);
}
