// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   VTKMessageCapture
 * @brief   A vtkOutputWindow that records VTK's errors and warnings instead of printing them.
 *
 * solt-resample installs one with Install() before it creates any reader or filter.
 * Every vtkErrorMacro / vtkWarningMacro / vtkGenericWarningMacro of any VTK object then
 * lands here (readers, writers, SOLT's filters, even internal helpers that have no
 * observer), reformatted as one line `ClassName: message` (VTK's "ERROR: In file, line"
 * header and the object address are dropped). The tool checks HasErrors() after every
 * stage and fails with the first error; warnings are printed at the end of a successful
 * run (or folded into the error line of a failed one), so a failed run prints exactly
 * one line on stderr.
 */
#ifndef VTKMessageCapture_h
#define VTKMessageCapture_h

#include "vtkOutputWindow.h"

#include <string>
#include <vector>

class VTKMessageCapture : public vtkOutputWindow
{
public:
  static VTKMessageCapture* New();
  vtkTypeMacro(VTKMessageCapture, vtkOutputWindow);

  /// Makes a new capture the process-wide output window and returns it.
  static VTKMessageCapture* Install();

  void DisplayText(const char* text) override;
  void DisplayErrorText(const char* text) override;
  void DisplayWarningText(const char* text) override;
  void DisplayGenericWarningText(const char* text) override;
  void DisplayDebugText(const char*) override {}

  bool HasErrors() const { return !this->Errors.empty(); }
  const std::vector<std::string>& GetErrors() const { return this->Errors; }
  const std::vector<std::string>& GetWarnings() const { return this->Warnings; }
  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }

  /// VTK's multi-line message as one line: header dropped, address dropped, newlines -> "; ".
  static std::string OneLine(const char* text);

protected:
  VTKMessageCapture() = default;
  ~VTKMessageCapture() override = default;

private:
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

  VTKMessageCapture(const VTKMessageCapture&) = delete;
  void operator=(const VTKMessageCapture&) = delete;
};

#endif
