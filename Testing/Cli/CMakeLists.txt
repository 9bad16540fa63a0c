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
foreach (cli_case IN LISTS _solt_cli_cases)
  set(_solt_cli_launcher)
  if (cli_case MATCHES "^picture")
    set(_solt_cli_launcher ${SOLT_XVFB}) # rendering needs an X server (TOOLCHAIN.md)
  endif ()
  add_test(NAME "Cli.${cli_case}"
    COMMAND ${_solt_cli_launcher} "${SOLT_CLI_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py"
      $<TARGET_FILE:solt-resample> "${SOLT_TEST_OUTPUT_DIR}/cli" "${cli_case}")
  set_tests_properties("Cli.${cli_case}" PROPERTIES LABELS "cli" TIMEOUT 120)
endforeach ()
