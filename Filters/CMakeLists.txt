# The SOLT::Filters module: VTK pipeline classes (this folder) over a VTK-free
# algorithm core (Core/, plain C++17 + Eigen, no VTK header: a test enforces it).
set(classes
  vtkSOLTSurface)

set(core_sources
  Core/LargeAllocator.cxx
  Core/LocalTriangulation.cxx
  Core/PointGrid.cxx)
set(core_headers
  Core/LargeAllocator.h
  Core/LocalTriangulation.h
  Core/PointGrid.h
  Core/SOLTCoreExport.h)

vtk_module_add_module(SOLT::Filters
  CLASSES         ${classes}
  SOURCES         ${core_sources}
  PRIVATE_HEADERS ${core_headers})
vtk_module_link(SOLT::Filters PRIVATE Eigen3::Eigen)
