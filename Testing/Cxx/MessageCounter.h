// SPDX-License-Identifier: BSD-3-Clause
// Counts the warnings and errors a VTK object emits (and keeps them off the terminal),
// so bad-input tests can assert that a clear message was given.
#ifndef solt_MessageCounter_h
#define solt_MessageCounter_h

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObject.h"

#include <string>

namespace solt_test
{
struct MessageCounter
{
  int Warnings = 0;
  int Errors = 0;
  std::string LastWarning; ///< the text of the last warning

  vtkNew<vtkCallbackCommand> Command;
  explicit MessageCounter(vtkObject* obj)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long event, void* data, void* text) {
      auto self = static_cast<MessageCounter*>(data);
      (event == vtkCommand::WarningEvent ? self->Warnings : self->Errors)++;
      if (event == vtkCommand::WarningEvent && text)
      {
        self->LastWarning = static_cast<const char*>(text);
      }
    });
    obj->AddObserver(vtkCommand::WarningEvent, this->Command);
    obj->AddObserver(vtkCommand::ErrorEvent, this->Command);
  }
  MessageCounter(const MessageCounter&) = delete;
  MessageCounter& operator=(const MessageCounter&) = delete;
};
}

#endif
