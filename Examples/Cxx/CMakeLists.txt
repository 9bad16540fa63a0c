# A downstream VTK application of SOLT: configure it against an installed SOLT with
#   cmake -S Examples/Cxx -B build-example -DSOLT_DIR=<prefix>/lib/cmake/SOLT
cmake_minimum_required(VERSION 3.16...3.25)
project(SOLTExamples LANGUAGES C CXX)

find_package(SOLT REQUIRED)
if (SOLT_MODE STREQUAL "VTK")
  find_package(VTK REQUIRED COMPONENTS
    IOPLY IOXML IOImage RenderingCore RenderingOpenGL2 InteractionStyle)
endif () # in ParaView mode, find_package(SOLT) found ParaView and its VTK

add_executable(solt-pipeline SOLTPipelineExample.cxx)
target_link_libraries(solt-pipeline PRIVATE
  SOLT::Filters VTK::CommonDataModel VTK::IOPLY VTK::IOXML VTK::IOImage VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::InteractionStyle)
target_compile_features(solt-pipeline PRIVATE cxx_std_17)
vtk_module_autoinit(TARGETS solt-pipeline
  MODULES SOLT::Filters VTK::RenderingOpenGL2 VTK::InteractionStyle)
install(TARGETS solt-pipeline)
