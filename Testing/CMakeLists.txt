# SOLT's test harness (see README "Tests"):
#  - GoogleTest suites run by ctest through gtest_discover_tests;
#  - image regression (vtkTesting) under xvfb-run, with baselines in Data/Baseline;
#  - metric regression against JSON baselines in Data/Baseline;
#  - pvpython tests of the plugin (ParaView mode) / python3 tests of `solt` (VTK mode);
#  - a downstream find_package(SOLT) build against an installed, relocated tree;
#  - layout checks: Filters/Core includes no VTK header, and it builds and passes its
#    tests standalone with no VTK on the compile or link line.
find_package(GTest REQUIRED)
include(GoogleTest)

set(SOLT_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder of the shared benchmark/test data (files that may not be committed)")
set(SOLT_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${SOLT_TEST_OUTPUT_DIR}")

find_program(XVFB_RUN xvfb-run REQUIRED)
set(SOLT_XVFB "${XVFB_RUN}" -a -s "-screen 0 1280x1024x24")

# Helpers shared by the C++ tests.
add_library(SOLTTestSupport STATIC
  Cxx/AnalyticShapes.cxx
  Cxx/ImageRegression.cxx
  Cxx/MetricBaseline.cxx
  Cxx/TestData.cxx)
target_include_directories(SOLTTestSupport PUBLIC Cxx)
target_compile_definitions(SOLTTestSupport PRIVATE
  SOLT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/Data"
  SOLT_SHARED_DATA_DIR="${SOLT_SHARED_DATA_DIR}"
  SOLT_TEST_OUTPUT_DIR="${SOLT_TEST_OUTPUT_DIR}")
target_link_libraries(SOLTTestSupport PUBLIC
  VTK::CommonCore VTK::CommonDataModel VTK::IOPLY VTK::IOImage VTK::RenderingCore
  VTK::TestingRendering VTK::jsoncpp)
set_target_properties(SOLTTestSupport PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The core's tests link SOLT::Core only (Testing/Core).
add_subdirectory(Core)

# Filter tests.
add_executable(SOLTFilterTests
  Cxx/TestSOLTSurface.cxx Cxx/TestSOLTSurfaceOutliers.cxx Cxx/TestSOLTSurfaceDenoise.cxx
  Cxx/TestSOLTSurfaceNeighborhoods.cxx Cxx/TestSOLTSurfaceOrder.cxx Cxx/TestResamplingMetrics.cxx
  Cxx/TestBlueNoiseResampler.cxx Cxx/TestBlueNoiseQuality.cxx Cxx/TestAttributeTransfer.cxx
  Cxx/TestLASReaderWriter.cxx)
target_link_libraries(SOLTFilterTests PRIVATE SOLT::Filters SOLT::Core SOLTTestSupport
  VTK::FiltersCore GTest::gtest_main)
gtest_discover_tests(SOLTFilterTests PROPERTIES LABELS "cxx;filters" DISCOVERY_TIMEOUT 60)

# The distributed stages over real MPI ranks (mpirun -np 1..4), where VTK has its MPI
# module; the same stages run on in-process ranks in the core's tests.
if (TARGET VTK::ParallelMPI)
  find_program(SOLT_MPIEXEC NAMES mpiexec mpirun)
endif ()
if (TARGET VTK::ParallelMPI AND SOLT_MPIEXEC)
  add_executable(SOLTDistributedMPITest Cxx/TestDistributedMPI.cxx)
  target_include_directories(SOLTDistributedMPITest PRIVATE Cxx)
  target_link_libraries(SOLTDistributedMPITest PRIVATE SOLT::Filters SOLT::Core
    VTK::ParallelCore VTK::ParallelMPI)
  add_executable(SOLTSurfaceMPITest Cxx/TestSOLTSurfaceMPI.cxx)
  target_link_libraries(SOLTSurfaceMPITest PRIVATE SOLT::Filters SOLT::Core SOLTTestSupport
    VTK::ParallelCore VTK::ParallelMPI)
  add_executable(SOLTBlueNoiseMPITest Cxx/TestBlueNoiseResamplerMPI.cxx)
  target_link_libraries(SOLTBlueNoiseMPITest PRIVATE SOLT::Filters SOLT::Core SOLTTestSupport
    VTK::ParallelCore VTK::ParallelMPI VTK::IOPLY)
  add_executable(SOLTFeatureAwareMPITest Cxx/TestFeatureAwareMPI.cxx)
  target_link_libraries(SOLTFeatureAwareMPITest PRIVATE SOLT::Filters SOLT::Core SOLTTestSupport
    VTK::ParallelCore VTK::ParallelMPI)
  add_executable(SOLTResamplingMetricsMPITest Cxx/TestResamplingMetricsMPI.cxx)
  target_link_libraries(SOLTResamplingMetricsMPITest PRIVATE SOLT::Filters SOLT::Core
    SOLTTestSupport VTK::ParallelCore VTK::ParallelMPI)
  # MPI.<name>.<ranks>: the test program under mpirun -np <ranks>.
  function (solt_add_mpi_tests name target)
    foreach (ranks IN LISTS ARGN)
      add_test(NAME "MPI.${name}.${ranks}"
        COMMAND "${SOLT_MPIEXEC}" --allow-run-as-root --oversubscribe -np ${ranks}
          $<TARGET_FILE:${target}>)
      set_tests_properties("MPI.${name}.${ranks}" PROPERTIES LABELS "cxx;mpi"
        PROCESSORS ${ranks} TIMEOUT 300)
      if (SOLT_ENABLE_SANITIZERS)
        # Open MPI's own allocations outlive MPI_Finalize: no leak report for them.
        set_tests_properties("MPI.${name}.${ranks}" PROPERTIES
          ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
      endif ()
    endforeach ()
  endfunction ()
  solt_add_mpi_tests(SOLTSurface SOLTSurfaceMPITest 2 3 4)
  solt_add_mpi_tests(Distributed SOLTDistributedMPITest 1 2 3 4)
  solt_add_mpi_tests(BlueNoiseResampler SOLTBlueNoiseMPITest 2 3 4)
  solt_add_mpi_tests(ResamplingMetrics SOLTResamplingMetricsMPITest 2 3)
  solt_add_mpi_tests(FeatureAware SOLTFeatureAwareMPITest 2 3)
  # The distributed benchmark (scripts/benchmark-distributed.sh) on the bundled kitten:
  # its table has the one-rank rows, identical to one process, and the two-rank row.
  if (NOT SOLT_ENABLE_SANITIZERS)
    add_test(NAME Benchmark.DistributedSmoke
      COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/benchmark-distributed.sh" --repeat 1
        --target 2000 --build "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/Data/kitten.ply")
    set_tests_properties(Benchmark.DistributedSmoke PROPERTIES LABELS "benchmark;mpi"
      PROCESSORS 2 TIMEOUT 300 PASS_REGULAR_EXPRESSION
      "\\| 1 x 1 \\|[^\n]*\\| 2000 of 2000 \\|[^\n]*\n\\| 2 x 1 \\| [0-9.]+ \\| [0-9.]+ \\|[^\n]* of 2000 \\|")
  endif ()
endif ()

# Feature detection, feature distance field, feature-aware resampling.
add_executable(SOLTFeatureTests
  Cxx/TestFeatureDetection.cxx Cxx/TestFeatureDistanceField.cxx Cxx/TestFeatureAwareResampling.cxx)
target_link_libraries(SOLTFeatureTests PRIVATE SOLT::Filters SOLT::Core SOLTTestSupport
  GTest::gtest_main)
gtest_discover_tests(SOLTFeatureTests PROPERTIES LABELS "cxx;filters" DISCOVERY_TIMEOUT 60)

# The remesher (sphere, torus, eight, blade, fertility, bad input, abort).
add_executable(SOLTRemeshTests Cxx/TestSOLTRemesher.cxx)
target_link_libraries(SOLTRemeshTests PRIVATE SOLT::Filters SOLTTestSupport GTest::gtest_main)
gtest_discover_tests(SOLTRemeshTests PROPERTIES LABELS "cxx;filters" DISCOVERY_TIMEOUT 60)

# Image regression tests: need an X server, so each runs under xvfb-run.
add_executable(SOLTImageTests Cxx/TestSOLTSurfaceImage.cxx Cxx/TestFeatureImage.cxx)
target_link_libraries(SOLTImageTests PRIVATE SOLT::Filters SOLTTestSupport
  VTK::RenderingOpenGL2 VTK::InteractionStyle GTest::gtest_main)
vtk_module_autoinit(TARGETS SOLTImageTests MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
foreach (image_test IN ITEMS SOLTSurfaceImage.Fandisk FeatureImage.FandiskPlain
    FeatureImage.FandiskFeatureAware)
  add_test(NAME "Image.${image_test}"
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/Scripts/xvfb_retry.sh" "${XVFB_RUN}" 99
      $<TARGET_FILE:SOLTImageTests> --gtest_filter=${image_test})
  # One X server at a time (xvfb-run -a picks a free display racily).
  set_tests_properties("Image.${image_test}" PROPERTIES LABELS "cxx;image" RESOURCE_LOCK xvfb)
  if (SOLT_ENABLE_SANITIZERS)
    # Mesa/llvmpipe allocations reach LeakSanitizer with 2-frame stacks (the fast
    # unwinder stops in the uninstrumented driver) that no suppression can match, and
    # the slow unwinder takes many minutes there. ASan and UBSan stay on; leaks of our
    # code are checked by every other C++ test.
    set_tests_properties("Image.${image_test}" PROPERTIES
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif ()
endforeach ()

# Python.
if (SOLT_MODE STREQUAL "ParaView")
  find_program(PVPYTHON pvpython REQUIRED)
  set(_solt_plugin "$<TARGET_FILE:SOLTPlugin>")
  foreach (py_test IN ITEMS TestPluginSOLTSurface TestPluginFeatures TestPluginRemesh)
    add_test(NAME "pvpython.${py_test}"
      COMMAND "${PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/${py_test}.py"
        "${_solt_plugin}" "${CMAKE_CURRENT_SOURCE_DIR}/Data")
    set_tests_properties("pvpython.${py_test}" PROPERTIES LABELS "python;paraview"
      ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread")
  endforeach ()
  # The plugin as a ParaView user meets it: menu, readers, every mode, multiblock, progress;
  # its LAS reader and writer (OpenDataFile, SaveData).
  foreach (py_test IN ITEMS TestPluginFilters TestPluginLAS)
    add_test(NAME "pvpython.${py_test}"
      COMMAND "${PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/${py_test}.py"
        "${_solt_plugin}" "${CMAKE_CURRENT_SOURCE_DIR}/Data" "${SOLT_TEST_OUTPUT_DIR}/${py_test}")
    set_tests_properties("pvpython.${py_test}" PROPERTIES LABELS "python;paraview"
      ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread")
  endforeach ()
  # Examples/Python/batch_resample.py: serially under pvpython, and on 2 MPI ranks.
  find_program(PVBATCH pvbatch REQUIRED)
  find_program(SOLT_MPIRUN mpirun REQUIRED)
  foreach (batch_mode IN ITEMS serial mpi)
    if (batch_mode STREQUAL "mpi")
      set(_solt_batch_program "${PVBATCH}")
    else ()
      set(_solt_batch_program "${PVPYTHON}")
    endif ()
    add_test(NAME "pvpython.BatchResample.${batch_mode}"
      COMMAND "${PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestBatchResample.py"
        ${batch_mode} "${_solt_batch_program}" "${_solt_plugin}" "${PROJECT_SOURCE_DIR}"
        "${SOLT_TEST_OUTPUT_DIR}/BatchResample-${batch_mode}")
    set_tests_properties("pvpython.BatchResample.${batch_mode}" PROPERTIES
      LABELS "python;paraview" TIMEOUT 300
      ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread;SOLT_MPIRUN=${SOLT_MPIRUN}")
  endforeach ()
  set_tests_properties("pvpython.BatchResample.mpi" PROPERTIES PROCESSORS 2)
  # The piece-aware filters under mpirun -np 1, 2, 3 pvbatch: the 2- and 3-rank results
  # against the 1-rank one (SOLT identity, the resampler's bounds, the metrics' values).
  add_test(NAME pvpython.DistributedPipeline
    COMMAND "${PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestDistributedPipeline.py"
      "${PVBATCH}" "${SOLT_MPIRUN}" "${_solt_plugin}" "${PROJECT_SOURCE_DIR}"
      "${SOLT_TEST_OUTPUT_DIR}/DistributedPipeline")
  set_tests_properties(pvpython.DistributedPipeline PROPERTIES LABELS "python;paraview;mpi"
    TIMEOUT 900 PROCESSORS 2 ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread")
  # GUI: the paraview application under Xvfb loads the plugin from PV_PLUGIN_PATH, builds
  # reader -> SOLT Surface -> Blue Noise Resampler, and its screenshot matches a baseline.
  find_program(PARAVIEW_GUI paraview REQUIRED)
  add_test(NAME pvpython.TestGUIPipeline
    COMMAND "${PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestGUIPipeline.py"
      "${PARAVIEW_GUI}" "${XVFB_RUN}" "$<TARGET_FILE_DIR:SOLTPlugin>"
      "${CMAKE_CURRENT_SOURCE_DIR}/Data" "${SOLT_TEST_OUTPUT_DIR}")
  set_tests_properties(pvpython.TestGUIPipeline PROPERTIES LABELS "python;paraview;image;gui"
    TIMEOUT 300 RESOURCE_LOCK xvfb)
  # Examples/ParaView/solt-kitten.pvsm loads (plugin first) and its pipeline updates, from
  # the repository root and relocated through LoadState's data_directory.
  set(_solt_xvfb_server 80)
  foreach (state_mode IN ITEMS root relocated)
    add_test(NAME "pvpython.StateFile.${state_mode}"
      COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/Scripts/xvfb_retry.sh" "${XVFB_RUN}" ${_solt_xvfb_server}
        "${PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestStateFile.py"
        "${_solt_plugin}" "${PROJECT_SOURCE_DIR}" ${state_mode})
    # xvfb-run -a races when two start at once: distinct first display numbers and a lock;
    # xvfb_retry.sh tries twice more when the X connection itself failed.
    set_tests_properties("pvpython.StateFile.${state_mode}" PROPERTIES LABELS "python;paraview"
      RESOURCE_LOCK xvfb)
    math(EXPR _solt_xvfb_server "${_solt_xvfb_server} + 10")
  endforeach ()
  # Examples/Python/numpy_resample.py through the plugin (its VTK-mode twin is below).
  add_test(NAME pvpython.NumpyResampleExample
    COMMAND "${PVPYTHON}" "${PROJECT_SOURCE_DIR}/Examples/Python/numpy_resample.py"
      --plugin "${_solt_plugin}")
  set_tests_properties(pvpython.NumpyResampleExample PROPERTIES LABELS "python;paraview"
    FAIL_REGULAR_EXPRESSION "ERR\\|;Traceback")
else ()
  set(SOLT_PYTHON "/usr/bin/python3" CACHE FILEPATH "The python3 of Debian's python3-vtk9")
  foreach (py_test IN ITEMS TestVTKPythonSOLTSurface TestVTKPythonRemesher)
    add_test(NAME "python.${py_test}"
      COMMAND "${SOLT_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/${py_test}.py"
        "${CMAKE_CURRENT_SOURCE_DIR}/Data")
    set_tests_properties("python.${py_test}" PROPERTIES LABELS "python;vtk"
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SOLT_PYTHON_DESTINATION}")
  endforeach ()
  # The LAS reader and writer from Python (bytes in memory, UTM coordinates).
  add_test(NAME python.TestVTKPythonLAS
    COMMAND "${SOLT_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestVTKPythonLAS.py"
      "${SOLT_TEST_OUTPUT_DIR}/python-las")
  set_tests_properties(python.TestVTKPythonLAS PROPERTIES LABELS "python;vtk"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SOLT_PYTHON_DESTINATION}")
  # NumPy in, NumPy out with `import solt` (Examples/Python/numpy_resample.py).
  add_test(NAME python.NumpyResampleExample
    COMMAND "${SOLT_PYTHON}" "${PROJECT_SOURCE_DIR}/Examples/Python/numpy_resample.py")
  set_tests_properties(python.NumpyResampleExample PROPERTIES LABELS "python;vtk"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SOLT_PYTHON_DESTINATION}"
    FAIL_REGULAR_EXPRESSION "ERROR:;Traceback")
endif ()

# CLI: solt-resample's readers, writers, options and error paths (Testing/Cli); scan-like
# stress clouds through it (Testing/Scans).
if (TARGET solt-resample)
  add_subdirectory(Cli)
  add_subdirectory(BadInput) # the bad-input catalogue (Testing/BadInput)
  add_subdirectory(Scans) # stress clouds and the CLI on them (Testing/Scans)
endif ()

# Downstream: install, relocate, find_package(SOLT), build and run Examples/Cxx.
if (NOT SOLT_ENABLE_SANITIZERS)
  add_test(NAME Downstream.FindPackageSOLT
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Scripts/downstream.sh"
      "${CMAKE_BINARY_DIR}" "${PROJECT_SOURCE_DIR}" "${SOLT_TEST_OUTPUT_DIR}/downstream")
  set_tests_properties(Downstream.FindPackageSOLT PROPERTIES LABELS "install" TIMEOUT 600)
endif ()

# The top-level vtk.module in its remote-module role (the repository as a module
# directory of another project's vtk_module_build, as in VTK's Remote/ tree).
if (NOT SOLT_ENABLE_SANITIZERS)
  add_test(NAME RemoteModule.BuildAsVTKModule
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Scripts/remote-module.sh"
      "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/RemoteModuleCheck" "${SOLT_MODE}")
  set_tests_properties(RemoteModule.BuildAsVTKModule PROPERTIES LABELS "install" TIMEOUT 600)
endif ()

# The peer benchmark suite's smoke run (scripts/benchmark-suite.sh --quick on the bundled
# kitten, ours and every peer at one ratio; checks report.json/.md and the plots), so the
# suite breaks here when the benchmark does. ParaView mode runs it with pvpython, VTK mode
# with /usr/bin/python3 (the script reads SOLT_MODE from this build's cache). Passive
# OpenMP waiting keeps Open3D from spinning on a loaded 2-core CI machine.
if (NOT SOLT_ENABLE_SANITIZERS)
  find_program(SOLT_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  add_test(NAME Benchmark.SuiteSmoke
    COMMAND "${SOLT_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/Benchmarks/Suite/smoke_test.py"
      "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}" "${SOLT_TEST_OUTPUT_DIR}/benchmark-smoke")
  set_tests_properties(Benchmark.SuiteSmoke PROPERTIES LABELS "benchmark" TIMEOUT 300
    ENVIRONMENT "OMP_WAIT_POLICY=passive")
  # The remesh benchmark (scripts/benchmark-remesh.sh) on the bundled eight.ply, 2,000
  # points: ours, Open3D ball pivoting and Poisson, the report and the generated docs.
  if (SOLT_BUILD_BENCHMARKS)
    add_test(NAME Benchmark.RemeshSmoke
      COMMAND "${SOLT_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/Benchmarks/Remesh/smoke_test.py"
        "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}" "${SOLT_TEST_OUTPUT_DIR}/remesh-smoke")
    set_tests_properties(Benchmark.RemeshSmoke PROPERTIES LABELS "benchmark" TIMEOUT 300
      ENVIRONMENT "OMP_WAIT_POLICY=passive")
  endif ()
endif ()

add_test(NAME Layout.CoreIsVTKFree
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Scripts/core-is-vtk-free.sh"
    "${PROJECT_SOURCE_DIR}/Filters/Core")
set_tests_properties(Layout.CoreIsVTKFree PROPERTIES LABELS "layout")
if (NOT SOLT_ENABLE_SANITIZERS)
  add_test(NAME Layout.CoreBuildsWithoutVTK
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Scripts/core-builds-without-vtk.sh"
      "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/CoreWithoutVTK")
  set_tests_properties(Layout.CoreBuildsWithoutVTK PROPERTIES LABELS "layout" TIMEOUT 900)
endif ()
