// SPDX-License-Identifier: BSD-3-Clause
// Records the progress events of a VTK algorithm and, when armed, requests an abort at
// the first event inside a window, then counts the events that still follow: the
// progress-and-abort tests of every SOLT filter.
#ifndef solt_ProgressRecorder_h
#define solt_ProgressRecorder_h

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace solt_test
{
struct ProgressRecorder
{
  std::vector<double> Values;      // every event's progress, in order
  bool Abort = false;              // request an abort at the first value in (Above, Below)
  double Above = 0.0, Below = 2.0; // the window
  int EventsAfterAbort = -1;       // events after the one that requested it (-1: none did)
  vtkNew<vtkCallbackCommand> Command;

  explicit ProgressRecorder(vtkAlgorithm* algorithm)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject* caller, unsigned long, void* client, void* call) {
      auto self = static_cast<ProgressRecorder*>(client);
      const double p = *static_cast<double*>(call);
      self->Values.push_back(p);
      if (self->EventsAfterAbort >= 0)
      {
        self->EventsAfterAbort++;
      }
      else if (self->Abort && p > self->Above && p < self->Below)
      {
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
        self->EventsAfterAbort = 0;
      }
    });
    algorithm->AddObserver(vtkCommand::ProgressEvent, this->Command);
  }
  /// Forget the events; abort (or not) at the first one in (above, below) next time.
  void Arm(bool abort, double above = 0.0, double below = 2.0)
  {
    this->Values.clear();
    this->Abort = abort;
    this->Above = above;
    this->Below = below;
    this->EventsAfterAbort = -1;
  }
  int Events() const { return static_cast<int>(this->Values.size()); }
  /// After a run armed with (abort, Above, Below): progress never went backwards; with
  /// abort, at most the executive's own final event followed the one that requested it;
  /// without, more than two events fell inside the window (the stage reports progress).
  void ExpectWindowReportedOrStopped() const
  {
    EXPECT_TRUE(std::is_sorted(this->Values.begin(), this->Values.end())) << this->Abort;
    if (this->Abort)
    {
      EXPECT_GE(this->EventsAfterAbort, 0) << "an event inside the window requested the abort";
      EXPECT_LE(this->EventsAfterAbort, 1) << "stopped at the request";
    }
    else
    {
      const auto inside = std::count_if(this->Values.begin(), this->Values.end(),
        [this](double p) { return p > this->Above && p < this->Below; });
      EXPECT_GT(inside, 2) << "progress reported inside the window";
    }
  }
  double Last() const { return this->Values.empty() ? -1.0 : this->Values.back(); }
  ProgressRecorder(const ProgressRecorder&) = delete;
  ProgressRecorder& operator=(const ProgressRecorder&) = delete;
};
}

#endif
