// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTExecution.h
 * @brief (private) The core's Execution for a SOLT filter: vtkSMPTools::For as the
 * parallel loop, the filter's progress and abort flag, and its warning/error macros.
 */
#ifndef SOLTExecution_h
#define SOLTExecution_h

#include "Core/Execution.h"

#include "vtkAlgorithm.h"
#include "vtkSMPTools.h"

#include <algorithm>

/// warn / fail: how the filter reports a message (vtkWarningMacro / vtkErrorMacro bodies
/// cannot be written outside the class: the filter passes lambdas that call them).
template <typename Warn, typename Fail>
solt::Execution SOLTExecution(vtkAlgorithm* self, Warn warn, Fail fail)
{
  solt::Execution e;
  e.ParallelFor = [](std::int64_t b, std::int64_t en, std::int64_t grain,
                    const solt::Execution::Range& f) {
    if (grain > 0)
    {
      vtkSMPTools::For(static_cast<vtkIdType>(b), static_cast<vtkIdType>(en),
        static_cast<vtkIdType>(grain),
        [&f](vtkIdType bb, vtkIdType ee) { f(bb, ee); });
    }
    else
    {
      vtkSMPTools::For(static_cast<vtkIdType>(b), static_cast<vtkIdType>(en),
        [&f](vtkIdType bb, vtkIdType ee) { f(bb, ee); });
    }
  };
  e.Progress = [self](double p) { self->UpdateProgress(p); };
  e.AbortRequested = [self]() { return self->GetAbortExecute() != 0; };
  e.Warn = warn;
  e.Fail = fail;
  e.Threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  return e;
}

#endif
