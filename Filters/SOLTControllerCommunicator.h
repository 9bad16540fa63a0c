// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTControllerCommunicator.h
 * @brief (private) The core's Communicator (Core/Communicator.h) over a
 * vtkMultiProcessController: MPI ranks under pvbatch/ParaView's server, or one process
 * (vtkDummyController, or none: a single rank).
 *
 * Reductions and gathers map onto the controller's collectives. `Exchange` (every rank
 * to every rank) runs as rounds of a round-robin tournament: in each round the ranks form
 * disjoint pairs, and in a pair the lower rank sends first and receives second, the
 * higher rank the other way round, so blocking sends can never wait on each other in a
 * cycle. Each message goes as its length, then its bytes in chunks of at most 256 MiB
 * (MPI counts are ints).
 */
#ifndef SOLTControllerCommunicator_h
#define SOLTControllerCommunicator_h

#include "Core/Communicator.h"

class vtkMultiProcessController;
class vtkPoints;

class SOLTControllerCommunicator : public solt::Communicator
{
public:
  /// controller may be null: one rank.
  explicit SOLTControllerCommunicator(vtkMultiProcessController* controller);
  int GetSize() const override;
  int GetRank() const override;
  bool AllReduce(double* values, int count, solt::Reduction op) override;
  bool AllReduce(std::int64_t* values, int count, solt::Reduction op) override;
  bool AllGather(const solt::Bytes& mine, std::vector<solt::Bytes>& all) override;
  bool Exchange(const std::vector<solt::Bytes>& send, std::vector<solt::Bytes>& received) override;

  /// The partner of `rank` in round `round` (0 .. RoundsFor(size) - 1) of the
  /// tournament, or -1 when it sits the round out (odd sizes).
  static int Partner(int rank, int round, int size);
  static int RoundsFor(int size);

private:
  bool SendBytes(const solt::Bytes& bytes, int to);
  bool ReceiveBytes(solt::Bytes& bytes, int from);

  vtkMultiProcessController* Controller;
};

/// The centre of the box of every rank's finite points (NaN/Inf left out; `points` may be
/// null or empty), the frame the distributed filters share; (0, 0, 0) when no rank has a
/// finite point. Collective.
bool SOLTGlobalBoxCentre(solt::Communicator& comm, vtkPoints* points, double centre[3]);

#endif
