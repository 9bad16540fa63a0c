// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTBatchedFor.h
 * @brief (private) vtkSMPTools::For in a few sequential batches, so a SOLT filter reports
 * progress and honours an abort request between batches.
 *
 * Batching does not change results: every SOLT stage writes per-item slots.
 */
#ifndef SOLTBatchedFor_h
#define SOLTBatchedFor_h

#include "vtkAlgorithm.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <utility>

/// Runs f(begin, end) over [0, n) (threaded unless parallel is false), moving the
/// algorithm's progress from p0 to p1. Returns false when an abort was requested.
template <typename F>
bool SOLTBatchedFor(vtkAlgorithm* self, vtkIdType n, double p0, double p1, bool parallel, F&& f)
{
  const vtkIdType batches = std::max<vtkIdType>(1, std::min<vtkIdType>(10, n / 20000));
  for (vtkIdType b = 0; b < batches; ++b)
  {
    const vtkIdType begin = n * b / batches, end = n * (b + 1) / batches;
    if (parallel)
    {
      vtkSMPTools::For(begin, end, f);
    }
    else
    {
      f(begin, end);
    }
    self->UpdateProgress(p0 + (p1 - p0) * static_cast<double>(b + 1) / batches);
    if (self->GetAbortExecute())
    {
      return false;
    }
  }
  return true;
}

/// The threaded form.
template <typename F>
bool SOLTBatchedFor(vtkAlgorithm* self, vtkIdType n, double p0, double p1, F&& f)
{
  return SOLTBatchedFor(self, n, p0, p1, true, std::forward<F>(f));
}

#endif
