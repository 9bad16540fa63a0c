// SPDX-License-Identifier: BSD-3-Clause
#include "DistributedPoints.h"

#include "PointGrid.h"
#include "SpatialOrder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <unordered_set>
#include <utility>

namespace solt
{
namespace
{
// Regular samples per rank for the range ends of the sample sort.
constexpr int SamplesPerRank = 32;

//------------------------------------------------------------------------------
// A point's place in the global spatial order (see the file comment of the header).
struct OrderKey
{
  std::uint64_t Code;
  double X[3];
  std::int32_t Rank;
  std::int64_t Index;
  std::int64_t Slot; // where its record lies among the received ones
};

bool Before(const OrderKey& a, const OrderKey& b)
{
  if (a.Code != b.Code)
  {
    return a.Code < b.Code;
  }
  for (int c = 0; c < 3; ++c)
  {
    if (a.X[c] != b.X[c]) // 0 and -0 are equal
    {
      return a.X[c] < b.X[c];
    }
  }
  return a.Rank != b.Rank ? a.Rank < b.Rank : a.Index < b.Index;
}

// The box of n points over all ranks.
bool GlobalBounds(Communicator& communicator, const double* xyz, std::int64_t n, double box[6])
{
  BoundsOf(xyz, n, box);
  return ReduceBounds(communicator, box);
}

//------------------------------------------------------------------------------
// The range ends: size - 1 keys from every rank's regular samples of its sorted keys.
bool RangeEnds(Communicator& communicator, const std::vector<OrderKey>& sorted,
  std::vector<OrderKey>& ends)
{
  const std::size_t n = sorted.size();
  const std::size_t count = std::min<std::size_t>(n, SamplesPerRank);
  Bytes mine;
  for (std::size_t s = 0; s < count; ++s)
  {
    AppendBytes(mine, sorted[(2 * s + 1) * n / (2 * count)]);
  }
  std::vector<Bytes> all;
  if (!communicator.AllGather(mine, all))
  {
    return false;
  }
  std::vector<OrderKey> samples;
  for (const Bytes& bytes : all)
  {
    ByteReader reader(bytes);
    while (!reader.AtEnd() && reader.Ok())
    {
      samples.push_back(reader.Read<OrderKey>());
    }
  }
  std::sort(samples.begin(), samples.end(), Before);
  ends.clear();
  const int size = communicator.GetSize();
  for (int r = 1; r < size && !samples.empty(); ++r)
  {
    ends.push_back(samples[static_cast<std::size_t>(r) * samples.size() / size]);
  }
  return true;
}

//------------------------------------------------------------------------------
// This rank's points as order keys, sorted, on the global box's grid.
std::vector<OrderKey> SortedKeys(const double* xyz, std::int64_t n, const double box[6], int rank,
  const Execution& execution)
{
  LargeVector<std::int64_t> order;
  SpatialOrder(xyz, n, order, execution, box);
  const SpatialGrid grid = SpatialGridOf(box);
  std::vector<OrderKey> keys(static_cast<std::size_t>(n));
  for (std::int64_t r = 0; r < n; ++r)
  {
    OrderKey& key = keys[r];
    const double* x = xyz + 3 * order[r];
    key.Code = SpatialCode(x, grid);
    std::copy_n(x, 3, key.X);
    key.Rank = rank;
    key.Index = order[r];
  }
  // SpatialOrder falls back to coordinates alone for tiny sets; the keys decide.
  if (!std::is_sorted(keys.begin(), keys.end(), Before))
  {
    std::sort(keys.begin(), keys.end(), Before);
  }
  return keys;
}

//------------------------------------------------------------------------------
// Moves every key (and its record) to the rank of its range; mine gets the received keys
// (codes unset), their records are appended to `records` in Slot order.
bool MoveToRanges(Communicator& communicator, const std::vector<OrderKey>& keys,
  const std::vector<OrderKey>& ends, const std::uint8_t* records, std::size_t recordSize,
  std::vector<OrderKey>& mine, std::vector<std::uint8_t>& received)
{
  const int size = communicator.GetSize();
  std::vector<Bytes> send(size), got;
  int to = 0;
  for (const OrderKey& key : keys)
  {
    while (to < static_cast<int>(ends.size()) && !Before(key, ends[to]))
    {
      ++to; // keys are sorted: the destination never decreases
    }
    AppendBytes(send[to], key.X, 3);
    AppendBytes(send[to], key.Index);
    AppendBytes(send[to], records + recordSize * static_cast<std::size_t>(key.Index), recordSize);
  }
  if (!communicator.Exchange(send, got))
  {
    return false;
  }
  mine.clear();
  received.clear();
  for (int r = 0; r < size; ++r)
  {
    ByteReader reader(got[r]);
    while (!reader.AtEnd() && reader.Ok())
    {
      OrderKey key;
      reader.Read(key.X, 3);
      key.Index = reader.Read<std::int64_t>();
      key.Rank = r;
      key.Code = 0;
      key.Slot = static_cast<std::int64_t>(mine.size());
      mine.push_back(key);
      const std::size_t at = received.size();
      received.resize(at + recordSize);
      reader.Read(received.data() + at, recordSize);
    }
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
bool PartitionInSpatialOrder(Communicator& communicator, const double* xyz, std::int64_t n,
  DistributedCloud& cloud, const Execution& execution, const std::uint8_t* records,
  std::size_t recordSize)
{
  cloud = DistributedCloud();
  double box[6];
  std::int64_t total = n;
  if (!GlobalBounds(communicator, xyz, n, box) ||
    !communicator.AllReduce(&total, 1, Reduction::Sum))
  {
    return false;
  }
  std::copy_n(box, 6, cloud.Box);
  cloud.GlobalCount = total;
  if (total == 0)
  {
    return true;
  }
  const std::vector<OrderKey> keys = SortedKeys(xyz, n, box, communicator.GetRank(), execution);
  std::vector<OrderKey> ends, mine;
  std::vector<std::uint8_t> received;
  if (!AgreeToGoOn(communicator, execution) || !RangeEnds(communicator, keys, ends) ||
    !MoveToRanges(communicator, keys, ends, records, recordSize,
      mine, received))
  {
    return false;
  }
  cloud.RecordSize = recordSize;
  const SpatialGrid grid = SpatialGridOf(box);
  for (OrderKey& key : mine)
  {
    key.Code = SpatialCode(key.X, grid);
  }
  std::sort(mine.begin(), mine.end(), Before);
  const std::size_t m = mine.size();
  cloud.XYZ.resize(3 * m);
  cloud.SourceRank.resize(m);
  cloud.SourceIndex.resize(m);
  cloud.Records.resize(m * cloud.RecordSize);
  for (std::size_t i = 0; i < m; ++i)
  {
    std::copy_n(mine[i].X, 3, cloud.XYZ.data() + 3 * i);
    cloud.SourceRank[i] = mine[i].Rank;
    cloud.SourceIndex[i] = mine[i].Index;
    std::copy_n(received.data() + cloud.RecordSize * static_cast<std::size_t>(mine[i].Slot),
      cloud.RecordSize, cloud.Records.data() + cloud.RecordSize * i);
  }
  // The first global rank: the points of the lower ranks.
  Bytes count;
  AppendBytes(count, static_cast<std::int64_t>(m));
  std::vector<Bytes> counts;
  if (!communicator.AllGather(count, counts))
  {
    return false;
  }
  for (int r = 0; r < communicator.GetRank(); ++r)
  {
    ByteReader reader(counts[r]);
    cloud.FirstRank += reader.Read<std::int64_t>();
  }
  return true;
}

namespace
{
//------------------------------------------------------------------------------
double BoxDistance(const double* x, const double* box)
{
  double d2 = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    const double d = std::max({ box[c] - x[c], 0.0, x[c] - box[3 + c] });
    d2 += d * d;
  }
  return std::sqrt(d2);
}

// The state of GatherHalo between rings.
struct HaloBuilder
{
  Communicator& Comm;
  const DistributedCloud& Cloud;
  const HaloOptions& Options;
  HaloCloud& Halo;
  std::vector<double> Boxes;              // 6 per rank: its owned points' bounds
  std::vector<std::vector<std::uint8_t>> Sent; // per asking rank: owned points sent
  double Slack = 0.0;                     // absolute inflation of the balls (rounding)
  std::unordered_set<std::int64_t> Known;  // the global ranks of the points here

  // The balls' radii of the points [begin, end): the distance to their k-th nearest
  // known point (or the fixed radius), inflated for the rounding of coordinates.
  std::vector<double> Radii(std::int64_t begin, std::int64_t end, const Execution& execution) const
  {
    const std::int64_t known = this->Halo.GetNumberOfPoints();
    const PointGrid grid(this->Halo.XYZ.data(), static_cast<PointGrid::Index>(known));
    const int k = std::max(1, this->Options.Neighbors);
    std::vector<double> radius(static_cast<std::size_t>(end - begin));
    execution.For(begin, end, [&](std::int64_t b, std::int64_t e) {
      std::vector<PointGrid::Index> ids(k);
      std::vector<double> d2(k);
      for (std::int64_t p = b; p < e; ++p)
      {
        const int found = grid.FindKNearest(static_cast<PointGrid::Index>(p), k, ids.data(), d2.data());
        const double reach = this->Options.Radius > 0.0 ? this->Options.Radius
          : found < k                                  ? HUGE_VAL
                                                       : std::sqrt(d2[k - 1]);
        radius[p - begin] = reach * (1.0 + 1e-9) + this->Slack;
      }
    });
    return radius;
  }

  // Balls (x, y, z, radius) of the frontier points [begin, end) for the other ranks.
  std::vector<Bytes> Requests(std::int64_t begin, std::int64_t end, const Execution& execution)
  {
    const int size = this->Comm.GetSize(), me = this->Comm.GetRank();
    const std::vector<double> radius = this->Radii(begin, end, execution);
    std::vector<Bytes> send(size);
    for (std::int64_t p = begin; p < end; ++p)
    {
      const double* x = this->Halo.XYZ.data() + 3 * p;
      for (int r = 0; r < size; ++r)
      {
        if (r != me && BoxDistance(x, &this->Boxes[6 * r]) <= radius[p - begin])
        {
          AppendBytes(send[r], x, 3);
          AppendBytes(send[r], radius[p - begin]);
        }
      }
    }
    return send;
  }

  // Owned point i (global rank, coordinates, record) for rank r, unless sent before.
  void Send(std::vector<Bytes>& to, int r, std::int64_t i)
  {
    if (this->Sent[r][i])
    {
      return;
    }
    this->Sent[r][i] = 1;
    this->Pack(to[r], i);
  }

  void Pack(Bytes& to, std::int64_t i) const
  {
    const std::size_t size = this->Cloud.RecordSize;
    AppendBytes(to, this->Cloud.FirstRank + i);
    AppendBytes(to, this->Cloud.XYZ.data() + 3 * static_cast<std::size_t>(i), 3);
    AppendBytes(to, this->Cloud.Records.data() + size * static_cast<std::size_t>(i), size);
  }

  // The reverse half of ring 1 (after it): the owned points whose k nearest, exact now,
  // reach into another rank's box go there, so that rank knows every point that has one
  // of its points among its k nearest.
  std::vector<Bytes> Pushes(const Execution& execution)
  {
    const int size = this->Comm.GetSize(), me = this->Comm.GetRank();
    const std::int64_t n = this->Cloud.GetNumberOfPoints(); // the halo's first n points
    const std::vector<double> radius = this->Radii(0, n, execution);
    std::vector<Bytes> push(size);
    for (std::int64_t p = 0; p < n; ++p)
    {
      for (int r = 0; r < size; ++r)
      {
        if (r != me && BoxDistance(this->Cloud.XYZ.data() + 3 * p, &this->Boxes[6 * r]) <= radius[p])
        {
          // Not marked as sent: the receiver keeps it only when it reaches its points.
          AppendBytes(push[r], radius[p]);
          this->Pack(push[r], p);
        }
      }
    }
    return push;
  }

  // This rank's owned points inside the balls each rank asked for, not sent before.
  std::vector<Bytes> Answers(const std::vector<Bytes>& balls, const PointGrid& owned)
  {
    const int size = this->Comm.GetSize();
    std::vector<Bytes> reply(size);
    std::vector<std::pair<double, PointGrid::Index>> inside;
    for (int r = 0; r < size; ++r)
    {
      ByteReader reader(balls[r]);
      while (r != this->Comm.GetRank() && !reader.AtEnd() && reader.Ok())
      {
        double ball[4];
        reader.Read(ball, 4);
        inside.clear();
        owned.CollectWithinRadius(ball, -1, ball[3], inside);
        std::sort(inside.begin(), inside.end(),
          [](const auto& a, const auto& b) { return a.second < b.second; });
        for (const auto& hit : inside)
        {
          this->Send(reply, r, hit.second);
        }
      }
    }
    return reply;
  }

  // Adds the points received (pushes: each with the radius of its k nearest first, kept
  // when that ball holds an owned point), each once.
  void Add(const std::vector<Bytes>& points, int ring, const PointGrid* pushedTo = nullptr)
  {
    std::vector<std::pair<double, PointGrid::Index>> inside;
    for (int r = 0; r < static_cast<int>(points.size()); ++r)
    {
      ByteReader reader(points[r]);
      while (!reader.AtEnd() && reader.Ok())
      {
        const double reach = pushedTo ? reader.Read<double>() : 0.0;
        const auto global = reader.Read<std::int64_t>();
        double x[3];
        reader.Read(x, 3);
        std::vector<std::uint8_t> record(this->Cloud.RecordSize);
        reader.Read(record.data(), record.size());
        if (pushedTo)
        {
          inside.clear();
          pushedTo->CollectWithinRadius(x, -1, reach, inside);
        }
        if ((pushedTo && inside.empty()) || !this->Known.insert(global).second)
        {
          continue;
        }
        this->Halo.GlobalRank.push_back(global);
        this->Halo.XYZ.insert(this->Halo.XYZ.end(), x, x + 3);
        this->Halo.Owner.push_back(r);
        this->Halo.Ring.push_back(static_cast<std::uint8_t>(std::min(ring, 255)));
        this->Halo.Records.insert(this->Halo.Records.end(), record.begin(), record.end());
      }
    }
  }

  // Owned and ghost points together in global rank order.
  void SortByGlobalRank()
  {
    HaloCloud& h = this->Halo;
    std::vector<std::int64_t> order(h.GlobalRank.size());
    std::iota(order.begin(), order.end(), std::int64_t(0));
    std::sort(order.begin(), order.end(),
      [&h](std::int64_t a, std::int64_t b) { return h.GlobalRank[a] < h.GlobalRank[b]; });
    HaloCloud sorted;
    sorted.NumberOfOwned = h.NumberOfOwned;
    sorted.XYZ.resize(h.XYZ.size());
    const std::size_t size = this->Cloud.RecordSize;
    sorted.Records.resize(h.Records.size());
    for (std::size_t i = 0; i < order.size(); ++i)
    {
      std::copy_n(h.XYZ.data() + 3 * order[i], 3, sorted.XYZ.data() + 3 * i);
      std::copy_n(h.Records.data() + size * order[i], size, sorted.Records.data() + size * i);
      sorted.GlobalRank.push_back(h.GlobalRank[order[i]]);
      sorted.Owner.push_back(h.Owner[order[i]]);
      sorted.Ring.push_back(h.Ring[order[i]]);
    }
    h = std::move(sorted);
  }
};
} // namespace

//------------------------------------------------------------------------------
bool GatherHalo(Communicator& communicator, const DistributedCloud& cloud,
  const HaloOptions& options, HaloCloud& halo, const Execution& execution)
{
  halo = HaloCloud();
  const int size = communicator.GetSize(), me = communicator.GetRank();
  const std::int64_t n = cloud.GetNumberOfPoints();
  halo.XYZ.assign(cloud.XYZ.begin(), cloud.XYZ.end());
  halo.NumberOfOwned = n;
  for (std::int64_t i = 0; i < n; ++i)
  {
    halo.GlobalRank.push_back(cloud.FirstRank + i);
  }
  halo.Owner.assign(static_cast<std::size_t>(n), me);
  halo.Ring.assign(static_cast<std::size_t>(n), 0);
  halo.Records = cloud.Records;

  HaloBuilder builder{ communicator, cloud, options, halo, {}, {}, 0.0, {} };
  double bounds[6];
  BoundsOf(cloud.XYZ.data(), n, bounds);
  Bytes box;
  AppendBytes(box, bounds, 6);
  std::vector<Bytes> boxes;
  if (!communicator.AllGather(box, boxes))
  {
    return false;
  }
  for (const Bytes& b : boxes)
  {
    ByteReader reader(b);
    double v[6];
    reader.Read(v, 6);
    builder.Boxes.insert(builder.Boxes.end(), v, v + 6);
  }
  double magnitude = 0.0;
  for (double v : cloud.Box)
  {
    magnitude = std::max(magnitude, std::fabs(v));
  }
  builder.Slack = std::isfinite(magnitude) ? 1e-13 * magnitude : 0.0;
  builder.Sent.assign(size, std::vector<std::uint8_t>(static_cast<std::size_t>(n), 0));
  for (std::int64_t i = 0; i < n; ++i)
  {
    builder.Known.insert(cloud.FirstRank + i);
  }
  const PointGrid owned(cloud.XYZ.data(), static_cast<PointGrid::Index>(n));

  std::int64_t begin = 0, end = n; // the frontier: the newest ring's points
  for (int ring = 1; ring <= options.Rings; ++ring)
  {
    std::vector<Bytes> balls, points;
    if (!AgreeToGoOn(communicator, execution) ||
      !communicator.Exchange(builder.Requests(begin, end, execution), balls) ||
      !communicator.Exchange(builder.Answers(balls, owned), points))
    {
      halo = HaloCloud();
      return false;
    }
    begin = halo.GetNumberOfPoints();
    builder.Add(points, ring);
    std::vector<Bytes> pushed;
    if (ring == 1 && options.ReverseNeighbors &&
      !communicator.Exchange(builder.Pushes(execution), pushed))
    {
      halo = HaloCloud();
      return false;
    }
    builder.Add(pushed, ring, &owned);
    end = halo.GetNumberOfPoints();
  }
  builder.SortByGlobalRank();
  return true;
}

namespace
{
// Doubles to unsigned keys in the same order (-0 before 0; no NaN).
std::uint64_t OrderKeyOf(double v)
{
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return (bits >> 63) ? ~bits : bits | (std::uint64_t(1) << 63);
}

double ValueOf(std::uint64_t key)
{
  const std::uint64_t bits = (key >> 63) ? key & ~(std::uint64_t(1) << 63) : ~key;
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}
} // namespace

//------------------------------------------------------------------------------
bool GlobalOrderStatistic(
  Communicator& communicator, const std::vector<double>& values, std::int64_t k, double* result)
{
  *result = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::uint64_t> keys(values.size());
  std::transform(values.begin(), values.end(), keys.begin(), OrderKeyOf);
  std::int64_t total = static_cast<std::int64_t>(keys.size());
  if (!communicator.AllReduce(&total, 1, Reduction::Sum))
  {
    return false;
  }
  if (k < 0 || k >= total)
  {
    return true;
  }
  std::uint64_t prefix = 0; // the key's bits fixed so far
  for (int shift = 56; shift >= 0; shift -= 8)
  {
    const std::uint64_t high = shift == 56 ? 0 : ~std::uint64_t(0) << (shift + 8);
    std::int64_t count[256] = {};
    for (std::uint64_t key : keys)
    {
      if ((key & high) == prefix)
      {
        ++count[(key >> shift) & 255];
      }
    }
    if (!communicator.AllReduce(count, 256, Reduction::Sum))
    {
      return false;
    }
    int digit = 0;
    while (k >= count[digit])
    {
      k -= count[digit++];
    }
    prefix |= static_cast<std::uint64_t>(digit) << shift;
  }
  *result = ValueOf(prefix);
  return true;
}

//------------------------------------------------------------------------------
bool GlobalMedian(Communicator& communicator, const std::vector<double>& values, double* result)
{
  std::int64_t total = static_cast<std::int64_t>(values.size());
  return communicator.AllReduce(&total, 1, Reduction::Sum) &&
    GlobalOrderStatistic(communicator, values, total / 2, result);
}
//------------------------------------------------------------------------------
bool AgreeToGoOn(Communicator& communicator, const Execution& execution)
{
  std::int64_t stop = execution.Aborted() ? 1 : 0;
  return communicator.AllReduce(&stop, 1, Reduction::Max) && stop == 0;
}

//------------------------------------------------------------------------------
void BoundsOf(const double* xyz, std::int64_t n, double box[6])
{
  for (int c = 0; c < 3; ++c)
  {
    box[c] = HUGE_VAL;
    box[3 + c] = -HUGE_VAL;
  }
  for (std::int64_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      box[c] = std::min(box[c], xyz[3 * i + c]);
      box[3 + c] = std::max(box[3 + c], xyz[3 * i + c]);
    }
  }
}

//------------------------------------------------------------------------------
bool ReduceBounds(Communicator& communicator, double box[6])
{
  for (int c = 3; c < 6; ++c)
  {
    box[c] = -box[c];
  }
  const bool ok = communicator.AllReduce(box, 6, Reduction::Min);
  for (int c = 3; c < 6; ++c)
  {
    box[c] = -box[c];
  }
  return ok;
}
} // namespace solt
