# CLI tests of solt-resample (label "cli"): one ctest test per case of cli_test.py, which
# generates its input files (numpy only) and checks exit codes, stderr and the outputs.
set(SOLT_CLI_PYTHON "/usr/bin/python3" CACHE FILEPATH "A python3 with numpy for the CLI tests")
execute_process(
  COMMAND "${SOLT_CLI_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py" --list
  OUTPUT_VARIABLE _solt_cli_cases
  RESULT_VARIABLE _solt_cli_result
  OUTPUT_STRIP_TRAILING_WHITESPACE)
if (NOT _solt_cli_result EQUAL 0 OR _solt_cli_cases STREQUAL "")
  message(FATAL_ERROR "Testing/Cli/cli_test.py --list failed (needs ${SOLT_CLI_PYTHON} with numpy)")
endif ()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py")
# In sanitizer builds the cases also carry the `cxx` label, so the *-asan presets run the
# tool's parsers of untrusted files under ASan + UBSan (the driver passes the environment on).
set(_solt_cli_labels cli)
if (SOLT_ENABLE_SANITIZERS)
  list(APPEND _solt_cli_labels cxx)
endif ()
foreach (cli_case IN LISTS _solt_cli_cases)
  set(_solt_cli_launcher)
  if (cli_case MATCHES "^picture")
    set(_solt_cli_launcher ${SOLT_XVFB}) # rendering needs an X server (TOOLCHAIN.md)
  endif ()
  add_test(NAME "Cli.${cli_case}"
    COMMAND ${_solt_cli_launcher} "${SOLT_CLI_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py"
      $<TARGET_FILE:solt-resample> "${SOLT_TEST_OUTPUT_DIR}/cli" "${cli_case}")
  set_tests_properties("Cli.${cli_case}" PROPERTIES LABELS "${_solt_cli_labels}" TIMEOUT 120
    SKIP_RETURN_CODE 77)
  set_property(TEST "Cli.${cli_case}" APPEND PROPERTY
    ENVIRONMENT "SOLT_SHARED_DATA_DIR=${SOLT_SHARED_DATA_DIR}")
  if (cli_case MATCHES "^picture")
    # xvfb-run -a picks a free display racily: one X server at a time (Testing/CMakeLists.txt).
    set_tests_properties("Cli.${cli_case}" PROPERTIES RESOURCE_LOCK xvfb)
  endif ()
  if (SOLT_ENABLE_SANITIZERS AND cli_case MATCHES "^picture")
    # Mesa/llvmpipe leaks cannot be suppressed (see the image tests); ASan/UBSan stay on.
    set_tests_properties("Cli.${cli_case}" PROPERTIES
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif ()
endforeach ()
