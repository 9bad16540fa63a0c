// SPDX-License-Identifier: BSD-3-Clause
// solt-picture: the picture solt-resample --picture draws, of any cloud or mesh file
// (its points), for comparing a scan with its resampling.
//
//   solt-picture INPUT OUTPUT.png [--color-by NAME]
//
// INPUT: every format solt-resample reads. Needs an X display (xvfb-run -a). Exit 0 on
// success, 1 when the file cannot be read or the picture rendered, 2 on a usage error.
#include "CloudColoring.h"
#include "CloudPicture.h"
#include "PointCloudFiles.h"
#include "PointCloudTextReaders.h"
#include "VTKMessageCapture.h"

#include <fstream>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  const std::string usage = "usage: solt-picture INPUT OUTPUT.png [--color-by NAME]";
  const bool colored = argc == 5 && std::string(argv[3]) == "--color-by";
  if ((argc != 3 && !colored) || solt_cli::Extension(argv[2]) != "png" ||
    !solt_cli::IsInputFormat(solt_cli::Extension(argv[1])))
  {
    std::cerr << usage << "\n";
    return 2;
  }
  const std::string colorBy = colored ? argv[4] : "";
  VTKMessageCapture* capture = VTKMessageCapture::Install();
  solt_cli::PictureDisplay display;
  if (!display.GetProblem().empty())
  {
    std::cerr << "solt-picture: error: " << display.GetProblem() << "\n";
    return 1;
  }
  try
  {
    solt_cli::InputCloud input = solt_cli::ReadPointCloud(argv[1], capture);
    const std::string problem =
      colorBy.empty() ? std::string() : solt_cli::ColorByProblem(input.Cloud, colorBy);
    if (!problem.empty())
    {
      std::cerr << "solt-picture: error: " << problem << "\n";
      return 2;
    }
    const std::string png = solt_cli::RenderCloudPicture(input.Cloud, &display, colorBy);
    std::ofstream out(argv[2], std::ios::binary);
    out.write(png.data(), static_cast<std::streamsize>(png.size()));
    out.close();
    if (png.empty() || !out)
    {
      std::cerr << "solt-picture: error: " << argv[2] << ": cannot render or write the picture\n";
      return 1;
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "solt-picture: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
