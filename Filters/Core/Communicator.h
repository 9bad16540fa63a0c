// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Communicator.h
 * @brief The collective operations the distributed stages need, over any transport.
 * VTK-free.
 *
 * A Communicator connects the ranks 0..GetSize()-1 of one run (MPI processes under a
 * vtkMultiProcessController in the filters, threads in the tests). Every operation is
 * collective: all ranks call it, in the same sequence, with the same counts where a count
 * is an argument. An operation returns false when the transport failed; the caller then
 * gives up on the whole run (every rank sees the failure of a collective alike only if the
 * transport says so; the filters report it as an error).
 *
 * Bytes are exchanged as they are in memory: the ranks of one run share one machine
 * architecture (MPI's homogeneous case, the one ParaView supports).
 */
#ifndef solt_Communicator_h
#define solt_Communicator_h

#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

namespace solt
{
using Bytes = std::vector<std::uint8_t>;

enum class Reduction
{
  Min,
  Max,
  Sum
};

class Communicator
{
public:
  virtual ~Communicator() = default;
  virtual int GetSize() const = 0;
  virtual int GetRank() const = 0;
  ///@{
  /// values[0, count) reduced element-wise over the ranks, in place on every rank.
  /// Integer sums are exact, hence independent of the number of ranks; double sums are
  /// not (use them for figures, not for decisions).
  virtual bool AllReduce(double* values, int count, Reduction op) = 0;
  virtual bool AllReduce(std::int64_t* values, int count, Reduction op) = 0;
  ///@}
  /// all (resized to GetSize()) gets every rank's `mine`, all[r] from rank r.
  virtual bool AllGather(const Bytes& mine, std::vector<Bytes>& all) = 0;
  /// send[r] (send.size() == GetSize()) goes to rank r; received (resized to GetSize())
  /// gets received[r] from rank r (received[GetRank()] = send[GetRank()]).
  virtual bool Exchange(const std::vector<Bytes>& send, std::vector<Bytes>& received) = 0;
};

/// Appends n trivially copyable values to a byte buffer.
template <typename T>
void AppendBytes(Bytes& bytes, const T* values, std::size_t n)
{
  static_assert(std::is_trivially_copyable<T>::value, "plain values only");
  const std::size_t at = bytes.size();
  bytes.resize(at + n * sizeof(T));
  if (n > 0)
  {
    std::memcpy(bytes.data() + at, values, n * sizeof(T));
  }
}

template <typename T>
void AppendBytes(Bytes& bytes, const T& value)
{
  AppendBytes(bytes, &value, 1);
}

/// Reads values back in the order they were appended; Ok() turns false (and reads give
/// zeros) once a read runs past the end.
class ByteReader
{
public:
  explicit ByteReader(const Bytes& bytes)
    : Data(bytes.data())
    , Size(bytes.size())
  {
  }
  template <typename T>
  bool Read(T* values, std::size_t n)
  {
    static_assert(std::is_trivially_copyable<T>::value, "plain values only");
    if (!this->Good || n > (this->Size - this->At) / sizeof(T))
    {
      this->Good = false;
      if (n > 0)
      {
        std::memset(static_cast<void*>(values), 0, n * sizeof(T));
      }
      return false;
    }
    if (n > 0)
    {
      std::memcpy(static_cast<void*>(values), this->Data + this->At, n * sizeof(T));
    }
    this->At += n * sizeof(T);
    return true;
  }
  template <typename T>
  T Read()
  {
    T value;
    this->Read(&value, 1);
    return value;
  }
  bool Ok() const { return this->Good; }
  bool AtEnd() const { return this->At == this->Size; }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t At = 0;
  bool Good = true;
};
} // namespace solt

#endif
