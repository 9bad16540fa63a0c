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
  double Last() const { return this->Values.empty() ? -1.0 : this->Values.back(); }
  ProgressRecorder(const ProgressRecorder&) = delete;
  ProgressRecorder& operator=(const ProgressRecorder&) = delete;
};
}

#endif
