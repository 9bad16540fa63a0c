# The bad-input catalogue of solt-resample (label "badinput"): one ctest test per case of
# catalogue.py (cases in cases_*.py), which generates its inputs and checks the promise.
set(SOLT_CLI_PYTHON "/usr/bin/python3" CACHE FILEPATH "A python3 with numpy for the CLI tests")
execute_process(
  COMMAND "${SOLT_CLI_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/catalogue.py" --list
  OUTPUT_VARIABLE _solt_bad_cases
  RESULT_VARIABLE _solt_bad_result
  OUTPUT_STRIP_TRAILING_WHITESPACE)
if (NOT _solt_bad_result EQUAL 0 OR _solt_bad_cases STREQUAL "")
  message(FATAL_ERROR "Testing/BadInput/catalogue.py --list failed (needs ${SOLT_CLI_PYTHON} with numpy)")
endif ()
string(REPLACE "\n" ";" _solt_bad_cases "${_solt_bad_cases}")
file(GLOB _solt_bad_sources "${CMAKE_CURRENT_SOURCE_DIR}/*.py")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_solt_bad_sources})
# Sanitizer builds run the catalogue under ASan + UBSan too (label cxx, as the CLI cases).
set(_solt_bad_labels badinput)
if (SOLT_ENABLE_SANITIZERS)
  list(APPEND _solt_bad_labels cxx)
endif ()
foreach (bad_case IN LISTS _solt_bad_cases)
  add_test(NAME "BadInput.${bad_case}"
    COMMAND "${SOLT_CLI_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/catalogue.py"
      $<TARGET_FILE:solt-resample> "${SOLT_TEST_OUTPUT_DIR}/badinput" "${bad_case}")
  set_tests_properties("BadInput.${bad_case}" PROPERTIES LABELS "${_solt_bad_labels}" TIMEOUT 300)
endforeach ()
