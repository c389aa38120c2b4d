# Scenario regression suite (docs/regression.md): one CTest test per case
# scenarios/regression/<case>.lua, label `regression`:  ctest -L regression
#
# This file has two roles. Included from CMakeLists.txt it registers the tests; run as a
# script (cmake -P, CMAKE_SCRIPT_MODE_FILE set) it is the driver of one case: a fresh output
# folder, `arfds run CASE.lua --out DIR`, then the case's results.json status decides.
if(CMAKE_SCRIPT_MODE_FILE)
  foreach(v ARFDS CASE_FILE OUT_DIR)
    if(NOT DEFINED ${v})
      message(FATAL_ERROR "regression driver: -D${v}=... is required")
    endif()
  endforeach()
  file(REMOVE_RECURSE "${OUT_DIR}")
  execute_process(COMMAND "${ARFDS}" run "${CASE_FILE}" --out "${OUT_DIR}" --no-plot
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "regression: arfds run ${CASE_FILE} exited ${rc}")
  endif()
  file(READ "${OUT_DIR}/results.json" json)
  string(JSON status ERROR_VARIABLE jerr GET "${json}" status)
  if(jerr)
    message(FATAL_ERROR "regression: ${OUT_DIR}/results.json has no status (${jerr})")
  endif()
  if(status STREQUAL "SKIP")
    message("REGRESSION SKIPPED (see the reason above)")
  elseif(NOT status STREQUAL "PASS")
    message(FATAL_ERROR "regression: ${CASE_FILE}: ${status} (failures above; "
                        "tools/rebaseline re-baselines after review)")
  endif()
  return()
endif()

file(GLOB _regression_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/regression/*.lua)
foreach(_case_file ${_regression_cases})
  get_filename_component(_case ${_case_file} NAME_WE)
  if(_case MATCHES "^_")   # scratch scripts are not cases
    continue()
  endif()
  add_test(NAME regression.${_case}
           COMMAND ${CMAKE_COMMAND} -DARFDS=$<TARGET_FILE:arfds> -DCASE_FILE=${_case_file}
                   -DOUT_DIR=${CMAKE_BINARY_DIR}/regression/${_case}
                   -P ${CMAKE_CURRENT_LIST_FILE})
  set_tests_properties(regression.${_case} PROPERTIES LABELS regression TIMEOUT 300
                       SKIP_REGULAR_EXPRESSION "REGRESSION SKIPPED")
endforeach()
