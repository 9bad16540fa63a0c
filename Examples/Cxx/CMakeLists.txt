# Examples/Cxx: the command-line tools solt-resample and solt-picture and the example
# application solt-pipeline. Two ways to build it:
#  - from SOLT's own build (SOLT_BUILD_EXAMPLES, default ON): add_subdirectory'd by the
#    top-level CMakeLists.txt, linked against the SOLT::Filters target of that build,
#    installed into <prefix>/bin;
#  - standalone, as a downstream VTK application against an installed SOLT:
#      cmake -S Examples/Cxx -B build-example -DSOLT_DIR=<prefix>/lib/cmake/SOLT
cmake_minimum_required(VERSION 3.16...3.25)

set(_solt_example_components
  CommonCore CommonDataModel FiltersCore FiltersPoints IOPLY IOXML IOGeometry IOImage RenderingCore RenderingOpenGL2
  InteractionStyle)
if (CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  project(SOLTExamples LANGUAGES C CXX)
  include(GNUInstallDirs)
  find_package(SOLT REQUIRED)
  if (SOLT_MODE STREQUAL "VTK")
    find_package(VTK REQUIRED COMPONENTS ${_solt_example_components})
  endif () # in ParaView mode, find_package(SOLT) found ParaView and its VTK
  set(_solt_example_version "${SOLT_VERSION}")
else ()
  set(_solt_example_version "${PROJECT_VERSION}")
endif ()
list(TRANSFORM _solt_example_components PREPEND "VTK::" OUTPUT_VARIABLE _solt_example_targets)

# What the tools share (files, pictures, messages), compiled once.
add_library(solt_cli_support STATIC
  PointCloudFiles.cxx
  PointCloudTextReaders.cxx
  MeshFiles.cxx
  MeshTriangles.cxx
  VTKMessageCapture.cxx
  CloudPicture.cxx
  CloudColoring.cxx
  StagedOutputs.cxx)
target_include_directories(solt_cli_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(solt_cli_support PUBLIC SOLT::Filters ${_solt_example_targets})
target_compile_features(solt_cli_support PUBLIC cxx_std_17)

# solt-resample: read, SOLT, resample, metrics, write (README "Command-line tool").
add_executable(solt-resample SOLTResample.cxx ResampleOptions.cxx OutputPaths.cxx)
target_link_libraries(solt-resample PRIVATE solt_cli_support)
target_compile_definitions(solt-resample PRIVATE
  SOLT_RESAMPLE_VERSION="${_solt_example_version}")

# solt-pipeline: the smallest complete C++ pipeline (kept as the downstream example).
add_executable(solt-pipeline SOLTPipelineExample.cxx CloudPicture.cxx CloudColoring.cxx)
target_link_libraries(solt-pipeline PRIVATE SOLT::Filters ${_solt_example_targets})
target_compile_features(solt-pipeline PRIVATE cxx_std_17)

# solt-picture: the picture of --picture for any input file (a scan before resampling).
add_executable(solt-picture SOLTPicture.cxx)
target_link_libraries(solt-picture PRIVATE solt_cli_support)

vtk_module_autoinit(TARGETS solt_cli_support solt-resample solt-pipeline solt-picture
  MODULES SOLT::Filters VTK::RenderingOpenGL2 VTK::InteractionStyle)

# Installed next to lib/: find libSOLTFilters through $ORIGIN/../lib, and VTK/ParaView
# (outside the default linker path in ParaView mode) through the link directories.
set_target_properties(solt-resample solt-pipeline solt-picture PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}"
  INSTALL_RPATH_USE_LINK_PATH ON)
install(TARGETS solt-resample solt-pipeline solt-picture RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
