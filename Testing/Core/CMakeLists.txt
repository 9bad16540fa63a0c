# The core's unit tests: they link SOLT::Core and GoogleTest only (no VTK), in SOLT's
# build and in the core's standalone build (Filters/Core/CMakeLists.txt).
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
include(GoogleTest)
set(_solt_cxx "${CMAKE_CURRENT_SOURCE_DIR}/../Cxx")
add_executable(SOLTCoreTests
  ${_solt_cxx}/TestAdaptiveElimination.cxx
  ${_solt_cxx}/TestAttributePolicy.cxx
  ${_solt_cxx}/TestDenoising.cxx
  ${_solt_cxx}/TestDenoisingProjection.cxx
  ${_solt_cxx}/TestDistributedMetrics.cxx
  ${_solt_cxx}/TestDistributedPoints.cxx
  ${_solt_cxx}/TestDistributedSampling.cxx
  ${_solt_cxx}/TestLASFormat.cxx
  ${_solt_cxx}/TestLocalTriangulation.cxx
  ${_solt_cxx}/TestOutlierDetection.cxx
  ${_solt_cxx}/TestNeighborSelection.cxx
  ${_solt_cxx}/TestPointGrid.cxx
  ${_solt_cxx}/TestRemesher.cxx
  ${_solt_cxx}/TestSamplers.cxx
  ${_solt_cxx}/TestSpatialOrder.cxx
  ${_solt_cxx}/TestTileHalo.cxx
  ${_solt_cxx}/TestWindingNumberVolume.cxx
  ${_solt_cxx}/AnalyticShapes.cxx)
target_include_directories(SOLTCoreTests PRIVATE "${_solt_cxx}")
target_link_libraries(SOLTCoreTests PRIVATE SOLT::Core GTest::gtest_main Threads::Threads)
gtest_discover_tests(SOLTCoreTests PROPERTIES LABELS "cxx;core" DISCOVERY_TIMEOUT 60)
