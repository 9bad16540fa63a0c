# SOLT::Core: the algorithm core (C++17 and Eigen, no VTK include, no VTK link), a static
# library under the VTK module SOLT::Filters, which links it privately.
# Two roles:
#  - added by Filters/CMakeLists.txt (SOLT's own build, or the remote-module role);
#  - standalone, to build and test the core without VTK:
#      cmake -S Filters/Core -B build-core && cmake --build build-core && ctest --test-dir build-core
#    (Testing/Scripts/core-builds-without-vtk.sh runs that and checks the compile and link
#    lines name no VTK.)
cmake_minimum_required(VERSION 3.16...3.25)
if (CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  project(SOLTCore LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if (NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif ()
  set(_solt_core_standalone ON)
endif ()

if (NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif ()

add_library(SOLTCore STATIC
  AdaptiveElimination.cxx
  AttributePolicy.cxx
  ClosedVolume.cxx
  ClosePairReseat.cxx
  DelaunayFan.cxx
  DistributedMetrics.cxx
  DistributedPoints.cxx
  DistributedSampling.cxx
  DistributedTriangles.cxx
  DistributedFeatures.cxx
  DistributedFeatureSampler.cxx
  DistributedAdaptive.cxx
  Denoising.cxx
  DenoisingProjection.cxx
  EliminationSamplers.cxx
  FarthestPointSampler.cxx
  FeatureAwareSampler.cxx
  FeatureChaining.cxx
  FeatureScores.cxx
  FeatureDetection.cxx
  FeatureDistanceField.cxx
  LargeAllocator.cxx
  LASExtraBytes.cxx
  LASFormat.cxx
  LASWriter.cxx
  LocalTriangulation.cxx
  OrientedMesh.cxx
  OutlierDetection.cxx
  NeighborSelection.cxx
  Neighborhoods.cxx
  NormalOrientation.cxx
  PlanePairChaining.cxx
  PlanePairNeighbours.cxx
  PlanePairScores.cxx
  PointGrid.cxx
  PointKdTree.cxx
  Remesher.cxx
  RemeshSteps.cxx
  ResamplingMetrics.cxx
  Sampler.cxx
  SamplingPlan.cxx
  SmallPieces.cxx
  SampleElimination.cxx
  SpacingRefinement.cxx
  SurfaceRelaxation.cxx
  SpatialOrder.cxx
  SurfaceSampler.cxx
  TileHalo.cxx
  TilePlan.cxx
  TriangleGrid.cxx
  WindingNumberVolume.cxx)
add_library(SOLT::Core ALIAS SOLTCore)
target_include_directories(SOLTCore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_compile_features(SOLTCore PUBLIC cxx_std_17)
target_link_libraries(SOLTCore PRIVATE Eigen3::Eigen)
# Linked into a shared module: position-independent; its symbols stay inside the module
# (a program that uses the core links SOLT::Core itself).
set_target_properties(SOLTCore PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

if (_solt_core_standalone)
  include(CTest)
  if (BUILD_TESTING)
    add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../../Testing/Core" Testing)
  endif ()
endif ()

# In the fuzz build, comparison tracing on the LAS parser (off for the rest of the build)
# lets libFuzzer match its signature, versions, formats and counts.
if (SOLT_ENABLE_FUZZING)
  set_source_files_properties(LASFormat.cxx PROPERTIES COMPILE_OPTIONS "-fsanitize-coverage=trace-cmp")
endif ()
