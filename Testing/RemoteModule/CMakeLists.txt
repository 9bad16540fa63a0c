# Remote-module check: builds SOLT::Filters the way VTK's own build treats a module in
# its Remote/ tree. Testing/Scripts/remote-module.sh lays out a source tree like VTK's,
# this file at its root and Remote/SOLT -> the repository; vtk_module_scan reads the
# repository's top-level vtk.module and vtk_module_build add_subdirectory()s
# Remote/SOLT, i.e. the repository root, as the module's directory.
cmake_minimum_required(VERSION 3.16...3.25)
project(SOLTRemoteModuleCheck LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(BUILD_SHARED_LIBS ON)
include(GNUInstallDirs)
if (SOLT_MODE STREQUAL "ParaView")
  find_package(ParaView 5.11 REQUIRED)
else ()
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonMath IOCore ParallelCore)
endif ()
vtk_module_scan(
  MODULE_FILES     "${CMAKE_SOURCE_DIR}/Remote/SOLT/vtk.module"
  REQUEST_MODULES  SOLT::Filters
  PROVIDES_MODULES modules
  ENABLE_TESTS     OFF)
vtk_module_build(MODULES ${modules} INSTALL_HEADERS OFF ENABLE_WRAPPING OFF)

add_executable(remote-module-check RemoteModuleCheck.cxx)
target_link_libraries(remote-module-check PRIVATE SOLT::Filters)
