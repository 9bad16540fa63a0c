// SPDX-License-Identifier: BSD-3-Clause
#include "VTKMessageCapture.h"

#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(VTKMessageCapture);

//------------------------------------------------------------------------------
VTKMessageCapture* VTKMessageCapture::Install()
{
  // VTK 9 also logs every error and warning to stderr through vtkLogger (loguru) before
  // handing it to the output window: silence that channel, the capture reports instead.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<VTKMessageCapture> capture;
  vtkOutputWindow::SetInstance(capture); // the output window keeps a reference
  return capture;
}

//------------------------------------------------------------------------------
std::string VTKMessageCapture::OneLine(const char* text)
{
  std::string s = text ? text : "";
  // VTK 9.1/9.2 prefix: "ERROR: In <file>, line <n>\n", "Warning: In ...",
  // "Generic Warning: In ...".
  for (const char* header : { "ERROR: In ", "Warning: In ", "Generic Warning: In " })
  {
    if (s.rfind(header, 0) == 0)
    {
      const size_t nl = s.find('\n');
      s = nl == std::string::npos ? std::string() : s.substr(nl + 1);
      break;
    }
  }
  // "vtkPLYReader (0x55d0c8): message" -> "vtkPLYReader: message"
  const size_t open = s.find(" (0x");
  const size_t close = s.find("): ");
  if (open != std::string::npos && close != std::string::npos && open < close &&
    s.find(' ') == open)
  {
    s = s.substr(0, open) + s.substr(close + 1);
  }
  std::string out;
  for (char c : s)
  {
    if (c == '\n' || c == '\r')
    {
      if (!out.empty() && out.back() != ' ')
      {
        out += "; ";
      }
    }
    else
    {
      out += c;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';'))
  {
    out.pop_back();
  }
  return out;
}

//------------------------------------------------------------------------------
void VTKMessageCapture::DisplayText(const char* text)
{
  // Plain text reaches here only from code that prints through the output window
  // without a level; keep it as a warning so it is not lost.
  this->Warnings.push_back(OneLine(text));
}

void VTKMessageCapture::DisplayErrorText(const char* text)
{
  this->Errors.push_back(OneLine(text));
}

void VTKMessageCapture::DisplayWarningText(const char* text)
{
  this->Warnings.push_back(OneLine(text));
}

void VTKMessageCapture::DisplayGenericWarningText(const char* text)
{
  this->Warnings.push_back(OneLine(text));
}
