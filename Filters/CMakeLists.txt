# The SOLT::Filters module: VTK pipeline classes (this folder) over a VTK-free
# algorithm core (Core/, plain C++17 + Eigen, no VTK header: a test enforces it).
set(classes
  vtkBlueNoiseResampler
  vtkFeatureDistanceField
  vtkResamplingMetrics
  vtkSOLTSurface)

set(core_sources
  Core/AdaptiveElimination.cxx
  Core/DelaunayFan.cxx
  Core/FeatureDetection.cxx
  Core/FeatureDistanceField.cxx
  Core/LargeAllocator.cxx
  Core/LocalTriangulation.cxx
  Core/Neighborhoods.cxx
  Core/NormalOrientation.cxx
  Core/PlanePairScores.cxx
  Core/PointGrid.cxx
  Core/ResamplingMetrics.cxx
  Core/SampleElimination.cxx
  Core/SurfaceRelaxation.cxx
  Core/SurfaceSampler.cxx
  Core/TriangleGrid.cxx
  Core/WindingNumberVolume.cxx)
set(core_headers
  Core/AdaptiveElimination.h
  Core/DelaunayFan.h
  Core/FeatureDetection.h
  Core/FeatureDistanceField.h
  Core/LargeAllocator.h
  Core/LocalTriangulation.h
  Core/Neighborhoods.h
  Core/NormalOrientation.h
  Core/PlanePairScores.h
  Core/PointGrid.h
  Core/PointTriangles.h
  Core/CounterRandom.h
  Core/GridShells.h
  Core/IndexedHeap.h
  Core/Morton.h
  Core/ResamplingMetrics.h
  Core/SampleElimination.h
  Core/SurfaceRelaxation.h
  Core/SurfaceSampler.h
  Core/TriangleGrid.h
  Core/Vector3.h
  Core/WindingNumberVolume.h
  Core/SOLTCoreExport.h)

vtk_module_add_module(SOLT::Filters
  CLASSES         ${classes}
  SOURCES         ${core_sources}
  PRIVATE_HEADERS ${core_headers} SOLTBatchedFor.h SOLTFeatureScores.h SOLTFinitePoints.h)
# Eigen is header-only and private; found here too so the module also builds when this
# directory is reached from another project's vtk_module_build (remote-module role).
if (NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif ()
vtk_module_link(SOLT::Filters PRIVATE Eigen3::Eigen)
