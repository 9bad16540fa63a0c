# Scan tests (label "scans"): the stress-cloud generator and solt-resample on stress clouds
# of an analytic torus (Testing/Scans/scans_test.py; numpy only, so both modes run them).
# The CLI cases exit 77 (skipped) while the CLI has no outlier rejection (no --outliers).
execute_process(
  COMMAND "${SOLT_CLI_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/scans_test.py" --list
  OUTPUT_VARIABLE _solt_scan_cases
  RESULT_VARIABLE _solt_scan_result
  OUTPUT_STRIP_TRAILING_WHITESPACE)
if (NOT _solt_scan_result EQUAL 0 OR _solt_scan_cases STREQUAL "")
  message(FATAL_ERROR "Testing/Scans/scans_test.py --list failed (needs ${SOLT_CLI_PYTHON} with numpy)")
endif ()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/scans_test.py")
foreach (scan_case IN LISTS _solt_scan_cases)
  add_test(NAME "Scans.${scan_case}"
    COMMAND "${SOLT_CLI_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/scans_test.py"
      $<TARGET_FILE:solt-resample> "${SOLT_TEST_OUTPUT_DIR}/scans" "${scan_case}")
  set_tests_properties("Scans.${scan_case}" PROPERTIES LABELS "scans" TIMEOUT 120
    SKIP_RETURN_CODE 77)
endforeach ()
