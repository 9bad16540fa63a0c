# Benchmarks are programs that print figures (scripts/benchmark-solt.sh runs them with
# the peers); they are built with the project but never registered as tests.
add_executable(BenchmarkSOLTSurface BenchmarkSOLTSurface.cxx)
target_link_libraries(BenchmarkSOLTSurface PRIVATE SOLT::Filters VTK::IOPLY VTK::CommonCore)

add_executable(BenchmarkBlueNoise BenchmarkBlueNoise.cxx)
target_link_libraries(BenchmarkBlueNoise PRIVATE
  SOLT::Filters VTK::IOPLY VTK::IOXML VTK::CommonCore)

add_executable(BenchmarkFeatures BenchmarkFeatures.cxx)
target_link_libraries(BenchmarkFeatures PRIVATE SOLT::Filters VTK::IOPLY VTK::CommonCore)

add_executable(BenchmarkLAS BenchmarkLAS.cxx)
target_link_libraries(BenchmarkLAS PRIVATE SOLT::Filters SOLT::Core VTK::CommonCore)

add_executable(BenchmarkRemesh BenchmarkRemesh.cxx)
target_link_libraries(BenchmarkRemesh PRIVATE SOLT::Filters SOLT::Core VTK::IOPLY VTK::CommonCore)
