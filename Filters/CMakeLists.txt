# The SOLT::Filters module: VTK pipeline classes (this folder) over the algorithm core
# SOLT::Core (Core/: C++17 and Eigen, no VTK; tests enforce it), linked privately.
add_subdirectory(Core)
set(classes
  vtkBlueNoiseResampler
  vtkFeatureDistanceField
  vtkResamplingMetrics
  vtkSOLTLASReader
  vtkSOLTLASWriter
  vtkSOLTRemesher
  vtkSOLTSurface)

vtk_module_add_module(SOLT::Filters
  CLASSES         ${classes}
  SOURCES         SOLTControllerCommunicator.cxx SOLTDistributedOrientation.cxx SOLTNeighborQuery.cxx vtkSOLTSurfaceDistributed.cxx vtkSOLTSurfaceTiled.cxx vtkBlueNoiseResamplerDistributed.cxx vtkResamplingMetricsDistributed.cxx vtkFeatureDistanceFieldDistributed.cxx
  PRIVATE_HEADERS SOLTAttributeTransfer.h SOLTBatchedFor.h SOLTControllerCommunicator.h SOLTDistributedOrientation.h SOLTExecution.h SOLTSurfaceParts.h SOLTFeatureScores.h SOLTGlobalKeys.h
    SOLTFinitePoints.h SOLTLargeArray.h SOLTLASArrays.h SOLTMergeStage.h SOLTNeighborQuery.h SOLTOutlierStage.h
    SOLTPolyDataSoup.h SOLTSmallPiecesSearch.h SOLTSurfaceContext.h SOLTSurfaceDenoising.h)
vtk_module_link(SOLT::Filters PRIVATE SOLT::Core)
