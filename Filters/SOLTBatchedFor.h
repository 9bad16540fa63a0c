// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTBatchedFor.h
 * @brief (private) solt::Execution::BatchedFor for a filter: vtkSMPTools::For in a few
 * sequential batches, so a SOLT filter reports progress and honours an abort request
 * between batches. Batching does not change results: every SOLT stage writes per-item
 * slots.
 */
#ifndef SOLTBatchedFor_h
#define SOLTBatchedFor_h

#include "SOLTExecution.h"

#include <string>
#include <utility>

/// Runs f(begin, end) over [0, n) (threaded unless parallel is false), moving the
/// algorithm's progress from p0 to p1. Returns false when an abort was requested.
template <typename F>
bool SOLTBatchedFor(vtkAlgorithm* self, vtkIdType n, double p0, double p1, bool parallel, F&& f)
{
  auto silent = [](const std::string&) {};
  const solt::Execution execution = SOLTExecution(self, silent, silent);
  return execution.BatchedFor(n, p0, p1, parallel,
    [&f](std::int64_t b, std::int64_t e) { f(static_cast<vtkIdType>(b), static_cast<vtkIdType>(e)); });
}

/// The threaded form.
template <typename F>
bool SOLTBatchedFor(vtkAlgorithm* self, vtkIdType n, double p0, double p1, F&& f)
{
  return SOLTBatchedFor(self, n, p0, p1, true, std::forward<F>(f));
}

#endif
