// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Execution.h
 * @brief How a core stage runs: the parallel loop, progress, abort and messages, given by
 * the caller (the filters pass vtkSMPTools::For, vtkAlgorithm::UpdateProgress,
 * GetAbortExecute and vtkWarningMacro/vtkErrorMacro; Filters/SOLTExecution.h). An empty
 * Execution runs sequentially and silently, never aborts. VTK-free.
 */
#ifndef solt_Execution_h
#define solt_Execution_h

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>

namespace solt
{
struct Execution
{
  using Range = std::function<void(std::int64_t, std::int64_t)>;
  /// For(begin, end, grain, f) calls f over disjoint ranges covering [begin, end), in any
  /// order and on any threads; grain 0 lets the backend choose. Empty: one call f(begin,
  /// end) on the calling thread. Results never depend on how the range is split.
  std::function<void(std::int64_t, std::int64_t, std::int64_t, const Range&)> ParallelFor;
  std::function<void(double)> Progress;       ///< progress in [0, 1] of the whole filter
  std::function<bool()> AbortRequested;        ///< true: stop as soon as possible
  std::function<void(const std::string&)> Warn; ///< a warning for the user
  std::function<void(const std::string&)> Fail; ///< an error for the user
  int Threads = 1; ///< threads ParallelFor uses (a hint for how to split work)

  void For(std::int64_t begin, std::int64_t end, const Range& f, std::int64_t grain = 0) const
  {
    if (end <= begin)
    {
      return;
    }
    if (this->ParallelFor)
    {
      this->ParallelFor(begin, end, grain, f);
    }
    else
    {
      f(begin, end);
    }
  }
  void Report(double progress) const
  {
    if (this->Progress)
    {
      this->Progress(progress);
    }
  }
  bool Aborted() const { return this->AbortRequested && this->AbortRequested(); }
  void Warning(const std::string& text) const
  {
    if (this->Warn)
    {
      this->Warn(text);
    }
  }
  void Error(const std::string& text) const
  {
    if (this->Fail)
    {
      this->Fail(text);
    }
  }

  /// f over [0, n) in sequential batches of at least itemsPerBatch items, at most
  /// maxBatches of them (threaded unless parallel is false), progress moving from p0 to p1
  /// after each batch. Returns false when an abort was requested (checked after every
  /// batch). Expensive items (the volume's grid cells) take small batches, so an abort is
  /// honoured within a fraction of a second.
  bool BatchedFor(std::int64_t n, double p0, double p1, bool parallel, const Range& f,
    std::int64_t itemsPerBatch = 20000, std::int64_t maxBatches = 10) const
  {
    const std::int64_t batches =
      std::max<std::int64_t>(1, std::min<std::int64_t>(maxBatches, n / std::max<std::int64_t>(1, itemsPerBatch)));
    for (std::int64_t b = 0; b < batches; ++b)
    {
      const std::int64_t begin = n * b / batches, end = n * (b + 1) / batches;
      if (parallel)
      {
        this->For(begin, end, f);
      }
      else
      {
        f(begin, end);
      }
      this->Report(p0 + (p1 - p0) * static_cast<double>(b + 1) / batches);
      if (this->Aborted())
      {
        return false;
      }
    }
    return true;
  }
  bool BatchedFor(std::int64_t n, double p0, double p1, const Range& f) const
  {
    return this->BatchedFor(n, p0, p1, true, f);
  }
};
} // namespace solt

#endif
