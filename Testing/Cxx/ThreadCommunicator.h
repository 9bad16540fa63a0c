// SPDX-License-Identifier: BSD-3-Clause
// An in-process solt::Communicator: the ranks are threads that meet at a barrier for
// every collective operation, so the distributed stages run and can be compared with
// the one-process result in a plain unit test (the MPI transport is tested separately).
#ifndef ThreadCommunicator_h
#define ThreadCommunicator_h

#include "Communicator.h"

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace solt_test
{
// The meeting place of `size` ranks: one slot per rank, a reusable barrier.
class ThreadHub
{
public:
  explicit ThreadHub(int size)
    : Size(size)
    , Slots(size)
  {
  }
  int Size;
  std::vector<std::vector<solt::Bytes>> Slots;
  int Operations = 0; // collective operations done (rank 0 counts)

  void Barrier()
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    const std::uint64_t generation = this->Generation;
    if (++this->Arrived == this->Size)
    {
      this->Arrived = 0;
      ++this->Generation;
      this->Wake.notify_all();
      return;
    }
    this->Wake.wait(lock, [&] { return this->Generation != generation; });
  }

private:
  std::mutex Mutex;
  std::condition_variable Wake;
  int Arrived = 0;
  std::uint64_t Generation = 0;
};

class ThreadCommunicator : public solt::Communicator
{
public:
  ThreadCommunicator(ThreadHub& hub, int rank)
    : Hub(hub)
    , Rank(rank)
  {
  }
  int GetSize() const override { return this->Hub.Size; }
  int GetRank() const override { return this->Rank; }
  bool AllReduce(double* values, int count, solt::Reduction op) override
  {
    return this->Reduce(values, count, op);
  }
  bool AllReduce(std::int64_t* values, int count, solt::Reduction op) override
  {
    return this->Reduce(values, count, op);
  }
  bool AllGather(const solt::Bytes& mine, std::vector<solt::Bytes>& all) override
  {
    this->Hub.Slots[this->Rank] = { mine };
    this->Hub.Barrier();
    all.clear();
    for (const auto& slot : this->Hub.Slots)
    {
      all.push_back(slot[0]);
    }
    this->Done();
    return true;
  }
  bool Exchange(const std::vector<solt::Bytes>& send, std::vector<solt::Bytes>& received) override
  {
    this->Hub.Slots[this->Rank] = send;
    this->Hub.Barrier();
    received.clear();
    for (const auto& slot : this->Hub.Slots)
    {
      received.push_back(slot[this->Rank]);
    }
    this->Done();
    return true;
  }

private:
  template <typename T>
  bool Reduce(T* values, int count, solt::Reduction op)
  {
    solt::Bytes mine;
    solt::AppendBytes(mine, values, static_cast<std::size_t>(count));
    std::vector<solt::Bytes> all;
    this->AllGather(mine, all);
    for (int r = 0; r < this->Hub.Size; ++r)
    {
      solt::ByteReader reader(all[r]);
      for (int i = 0; i < count; ++i)
      {
        const T v = reader.Read<T>();
        if (r == 0)
        {
          values[i] = v;
        }
        else if (op == solt::Reduction::Min)
        {
          values[i] = v < values[i] ? v : values[i];
        }
        else if (op == solt::Reduction::Max)
        {
          values[i] = v > values[i] ? v : values[i];
        }
        else
        {
          values[i] += v;
        }
      }
    }
    return true;
  }
  // Nobody writes a slot again before every rank has read them all.
  void Done()
  {
    this->Hub.Barrier();
    if (this->Rank == 0)
    {
      ++this->Hub.Operations;
    }
  }

  ThreadHub& Hub;
  int Rank;
};

// Runs rank(communicator) on `size` threads, one per rank, and waits for all.
inline void RunRanks(int size, const std::function<void(ThreadCommunicator&)>& rank)
{
  ThreadHub hub(size);
  std::vector<std::thread> threads;
  for (int r = 0; r < size; ++r)
  {
    threads.emplace_back([&hub, &rank, r] {
      ThreadCommunicator communicator(hub, r);
      rank(communicator);
    });
  }
  for (auto& t : threads)
  {
    t.join();
  }
}
} // namespace solt_test

#endif
