# libFuzzer targets (SOLT_ENABLE_FUZZING, the `fuzz` preset; docs/testing.md "Fuzzing"):
#  - one per input format of solt-resample's reader front end (FuzzCloudFile.cxx);
#  - the filters: SOLT surface -> blue-noise resampler -> metrics and feature distance
#    field on a cloud and parameters decoded from the bytes (FuzzFilters.cxx);
#  - the core alone, no VTK (FuzzCore.cxx);
#  - the LAS reader, core and VTK class (FuzzLAS.cxx).
# Every SOLT source is built with ASan + UBSan + coverage (top-level CMakeLists.txt); VTK is
# the system's. Each target gets a short fixed-seed run as a ctest test (label `fuzz`) on
# a seed corpus that make_corpus.py writes into this build folder; scripts/fuzz.sh runs
# longer.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(SOLT_FUZZ_SECONDS 45 CACHE STRING "Seconds of each ctest fuzz run (label fuzz)")
set(SOLT_FUZZ_MAX_LEN 8192 CACHE STRING "Largest input (bytes) of the ctest fuzz runs")
set(_solt_fuzz_dir "${CMAKE_CURRENT_BINARY_DIR}")
set(_solt_examples "${PROJECT_SOURCE_DIR}/Examples/Cxx")

# solt-resample's readers, compiled here with the instrumentation (their sources stay in
# Examples/Cxx).
add_library(SOLTFuzzReaders STATIC
  "${_solt_examples}/PointCloudFiles.cxx"
  "${_solt_examples}/PointCloudTextReaders.cxx"
  "${_solt_examples}/StagedOutputs.cxx"
  "${_solt_examples}/VTKMessageCapture.cxx")
target_include_directories(SOLTFuzzReaders PUBLIC "${_solt_examples}")
# SOLT::Filters: PointCloudFiles reads and writes .las through vtkSOLTLASReader/Writer.
target_link_libraries(SOLTFuzzReaders PUBLIC
  SOLT::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOPLY VTK::IOXML VTK::IOGeometry)
target_compile_features(SOLTFuzzReaders PUBLIC cxx_std_17)
# Comparison tracing (off for the rest of the build): it lets libFuzzer match keywords and
# counts in the parsers.
target_compile_options(SOLTFuzzReaders PUBLIC -fsanitize-coverage=trace-cmp)

function (solt_add_fuzzer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "DICTIONARY" "SEED" "SOURCES;LIBRARIES;DEFINITIONS")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES})
  target_compile_definitions(${name} PRIVATE ${arg_DEFINITIONS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # The seed corpus is read from seeds/<name> (never written); what the run finds goes to
  # work/<name>, crashes, leaks and timeouts to findings/<name>-*.
  set(dictionary)
  if (arg_DICTIONARY)
    set(dictionary "-dict=${_solt_fuzz_dir}/seeds/${name}.dict")
  endif ()
  add_test(NAME "Fuzz.${name}"
    COMMAND $<TARGET_FILE:${name}> ${dictionary}
      -seed=${arg_SEED} -max_total_time=${SOLT_FUZZ_SECONDS} -max_len=${SOLT_FUZZ_MAX_LEN}
      -timeout=25 -rss_limit_mb=2560 -print_final_stats=1
      "-artifact_prefix=${_solt_fuzz_dir}/findings/${name}-"
      "${_solt_fuzz_dir}/work/${name}" "${_solt_fuzz_dir}/seeds/${name}")
  set_tests_properties("Fuzz.${name}" PROPERTIES LABELS "fuzz" FIXTURES_REQUIRED solt_fuzz_corpus
    TIMEOUT 300)
endfunction ()

set(_solt_fuzz_seed 1)
foreach (format IN ITEMS ply pcd xyz pts obj stl)
  solt_add_fuzzer(fuzz_read_${format}
    SOURCES FuzzCloudFile.cxx
    LIBRARIES SOLTFuzzReaders
    DEFINITIONS "SOLT_FUZZ_FORMAT=\"${format}\""
    DICTIONARY
    SEED ${_solt_fuzz_seed})
  math(EXPR _solt_fuzz_seed "${_solt_fuzz_seed} + 1")
endforeach ()

# The filters on decoded clouds and parameters, and the core alone (FuzzInput.h: the same
# bytes mean the same cloud and parameters to both).
solt_add_fuzzer(fuzz_filters
  SOURCES FuzzFilters.cxx
  LIBRARIES SOLT::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  SEED 7)
solt_add_fuzzer(fuzz_core
  SOURCES FuzzCore.cxx
  LIBRARIES SOLT::Core
  SEED 8)
# The LAS reader: the core on the bytes in memory, vtkSOLTLASReader on them as a file.
solt_add_fuzzer(fuzz_read_las
  SOURCES FuzzLAS.cxx
  LIBRARIES SOLT::Filters SOLT::Core VTK::CommonCore VTK::CommonDataModel
  DICTIONARY
  SEED 9)

# The seed corpus (make_corpus.py, fixed seeds) and empty work folders, before the runs.
add_test(NAME Fuzz.Corpus
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.py"
    --seeds "${_solt_fuzz_dir}/seeds" --work "${_solt_fuzz_dir}/work"
    --findings "${_solt_fuzz_dir}/findings")
set_tests_properties(Fuzz.Corpus PROPERTIES LABELS "fuzz" FIXTURES_SETUP solt_fuzz_corpus)
