// SPDX-License-Identifier: BSD-3-Clause
#include "SOLTControllerCommunicator.h"

#include "Core/DistributedPoints.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"
#include "vtkPoints.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace
{
constexpr int LengthTag = 747401;
constexpr int BytesTag = 747402;
constexpr vtkIdType Chunk = vtkIdType(1) << 28;

int OperationOf(solt::Reduction op)
{
  return op == solt::Reduction::Min ? vtkCommunicator::MIN_OP
    : op == solt::Reduction::Max    ? vtkCommunicator::MAX_OP
                                    : vtkCommunicator::SUM_OP;
}
}

//------------------------------------------------------------------------------
SOLTControllerCommunicator::SOLTControllerCommunicator(vtkMultiProcessController* controller)
  : Controller(controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr)
{
}

int SOLTControllerCommunicator::GetSize() const
{
  return this->Controller ? this->Controller->GetNumberOfProcesses() : 1;
}

int SOLTControllerCommunicator::GetRank() const
{
  return this->Controller ? this->Controller->GetLocalProcessId() : 0;
}

//------------------------------------------------------------------------------
bool SOLTControllerCommunicator::AllReduce(double* values, int count, solt::Reduction op)
{
  if (!this->Controller || count <= 0)
  {
    return true;
  }
  const std::vector<double> mine(values, values + count);
  return this->Controller->AllReduce(mine.data(), values, count, OperationOf(op)) != 0;
}

bool SOLTControllerCommunicator::AllReduce(std::int64_t* values, int count, solt::Reduction op)
{
  if (!this->Controller || count <= 0)
  {
    return true;
  }
  const std::vector<long long> mine(values, values + count);
  std::vector<long long> all(count);
  if (!this->Controller->AllReduce(mine.data(), all.data(), count, OperationOf(op)))
  {
    return false;
  }
  std::copy(all.begin(), all.end(), values);
  return true;
}

//------------------------------------------------------------------------------
bool SOLTControllerCommunicator::AllGather(const solt::Bytes& mine, std::vector<solt::Bytes>& all)
{
  const int size = this->GetSize();
  all.assign(size, solt::Bytes());
  if (!this->Controller)
  {
    all[0] = mine;
    return true;
  }
  const long long length = static_cast<long long>(mine.size());
  std::vector<long long> lengths(size);
  if (!this->Controller->AllGather(&length, lengths.data(), 1))
  {
    return false;
  }
  // One rank's bytes at a time from its owner (Broadcast): no total size limit.
  for (int r = 0; r < size; ++r)
  {
    all[r].resize(static_cast<std::size_t>(lengths[r]));
    if (r == this->GetRank())
    {
      all[r] = mine;
    }
    for (long long at = 0; at < lengths[r]; at += Chunk)
    {
      const vtkIdType n = static_cast<vtkIdType>(std::min<long long>(Chunk, lengths[r] - at));
      if (!this->Controller->Broadcast(all[r].data() + at, n, r))
      {
        return false;
      }
    }
  }
  return true;
}

//------------------------------------------------------------------------------
int SOLTControllerCommunicator::RoundsFor(int size)
{
  return size <= 1 ? 0 : (size % 2 == 0 ? size - 1 : size);
}

int SOLTControllerCommunicator::Partner(int rank, int round, int size)
{
  // Circle method on an even number of seats m (a dummy seat m - 1 for odd sizes): in
  // round r, seats i, j < m - 1 with i + j = r (mod m - 1) meet, and the seat i with
  // 2i = r (mod m - 1) meets seat m - 1.
  const int m = size % 2 == 0 ? size : size + 1;
  const int q = m - 1;
  int partner;
  if (rank == q)
  {
    partner = static_cast<int>((static_cast<long long>(round) * (m / 2)) % q); // 2^-1 = m/2
  }
  else
  {
    partner = ((round - rank) % q + q) % q;
    if (partner == rank)
    {
      partner = q;
    }
  }
  return partner < size ? partner : -1;
}

//------------------------------------------------------------------------------
bool SOLTControllerCommunicator::SendBytes(const solt::Bytes& bytes, int to)
{
  long long length = static_cast<long long>(bytes.size());
  if (!this->Controller->Send(&length, 1, to, LengthTag))
  {
    return false;
  }
  for (long long at = 0; at < length; at += Chunk)
  {
    const vtkIdType n = static_cast<vtkIdType>(std::min<long long>(Chunk, length - at));
    if (!this->Controller->Send(bytes.data() + at, n, to, BytesTag))
    {
      return false;
    }
  }
  return true;
}

bool SOLTControllerCommunicator::ReceiveBytes(solt::Bytes& bytes, int from)
{
  long long length = 0;
  if (!this->Controller->Receive(&length, 1, from, LengthTag) || length < 0)
  {
    return false;
  }
  bytes.resize(static_cast<std::size_t>(length));
  for (long long at = 0; at < length; at += Chunk)
  {
    const vtkIdType n = static_cast<vtkIdType>(std::min<long long>(Chunk, length - at));
    if (!this->Controller->Receive(bytes.data() + at, n, from, BytesTag))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool SOLTControllerCommunicator::Exchange(
  const std::vector<solt::Bytes>& send, std::vector<solt::Bytes>& received)
{
  const int size = this->GetSize(), me = this->GetRank();
  received.assign(size, solt::Bytes());
  if (static_cast<int>(send.size()) != size)
  {
    return false;
  }
  received[me] = send[me];
  for (int round = 0; round < RoundsFor(size); ++round)
  {
    const int partner = Partner(me, round, size);
    if (partner < 0)
    {
      continue;
    }
    const bool ok = me < partner
      ? this->SendBytes(send[partner], partner) && this->ReceiveBytes(received[partner], partner)
      : this->ReceiveBytes(received[partner], partner) && this->SendBytes(send[partner], partner);
    if (!ok)
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool SOLTGlobalBoxCentre(solt::Communicator& comm, vtkPoints* points, double centre[3])
{
  double box[6];
  solt::BoundsOf(nullptr, 0, box); // inverted: no point yet
  for (vtkIdType i = 0; points && i < points->GetNumberOfPoints(); ++i)
  {
    double x[3];
    points->GetPoint(i, x);
    if (std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]))
    {
      for (int c = 0; c < 3; ++c)
      {
        box[c] = std::min(box[c], x[c]);
        box[3 + c] = std::max(box[3 + c], x[c]);
      }
    }
  }
  if (!solt::ReduceBounds(comm, box))
  {
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    centre[c] = box[c] <= box[3 + c] ? 0.5 * (box[c] + box[3 + c]) : 0.0;
  }
  return true;
}
