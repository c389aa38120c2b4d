# The run report (docs/report.md): `arfds plot` and the report library in
# report/src/ (its page files in report/assets/). The charting library is Debian's libjs-dygraphs; its
# minified script and the page files in report/assets/ are built into arfds (so a
# report is one file that opens without a network). Images need gnuplot
# (gnuplot-nox) at run time; the browser test needs chromium.

find_file(ARFDS_DYGRAPH_JS dygraph.min.js PATHS /usr/share/javascript/dygraphs NO_DEFAULT_PATH)
find_file(ARFDS_DYGRAPH_CSS dygraph.css PATHS /usr/share/javascript/dygraphs NO_DEFAULT_PATH)
find_file(ARFDS_DYGRAPH_SYNC synchronizer.js PATHS /usr/share/javascript/dygraphs/extras NO_DEFAULT_PATH)
if(NOT ARFDS_DYGRAPH_JS OR NOT ARFDS_DYGRAPH_SYNC OR NOT ARFDS_DYGRAPH_CSS)
  message(WARNING "report: dygraphs not found in /usr/share/javascript/dygraphs "
                  "(apt-get install libjs-dygraphs): `arfds plot` will stop with an error "
                  "and the report tests will fail until it is installed and cmake re-run")
  set(ARFDS_DYGRAPH_JS "")
  set(ARFDS_DYGRAPH_CSS "")
  set(ARFDS_DYGRAPH_SYNC "")
endif()

set(_report_dir ${CMAKE_CURRENT_SOURCE_DIR}/report/assets)
set(_assets
    "dygraph.min.js=${ARFDS_DYGRAPH_JS}" "dygraph.css=${ARFDS_DYGRAPH_CSS}" "synchronizer.js=${ARFDS_DYGRAPH_SYNC}"
    "report.html=${_report_dir}/report.html" "report.js=${_report_dir}/report.js"
    "report.css=${_report_dir}/report.css"
    "study.html=${_report_dir}/study.html" "study.js=${_report_dir}/study.js" "study.css=${_report_dir}/study.css")
set(_deps ${_report_dir}/report.html ${_report_dir}/report.js ${_report_dir}/report.css
          ${_report_dir}/study.html ${_report_dir}/study.js ${_report_dir}/study.css
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/report_embed.cmake)
foreach(f ${ARFDS_DYGRAPH_JS} ${ARFDS_DYGRAPH_CSS} ${ARFDS_DYGRAPH_SYNC})
  list(APPEND _deps ${f})
endforeach()
set(_assets_cpp ${CMAKE_BINARY_DIR}/report/report_assets.cpp)
string(REPLACE ";" "|" _assets_arg "${_assets}")  # "|": a list would be split into arguments
add_custom_command(
  OUTPUT ${_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_assets_cpp} "-DASSETS=${_assets_arg}" -P
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/report_embed.cmake
  DEPENDS ${_deps}
  COMMENT "report: embedding dygraphs and report/ page files"
  VERBATIM)

file(GLOB _report_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/src/*.cpp)
add_library(arfds_report STATIC ${_report_srcs} ${_assets_cpp})
target_include_directories(arfds_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arfds_report PUBLIC arfds_kernel arfds_host)
target_link_libraries(arfds PRIVATE arfds_report)

# Tests (label "report"): the generator on synthetic run folders, and the page
# in headless chromium (skipped, visibly, when chromium is not installed).
file(GLOB _report_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/report/test_*.cpp)
if(_report_tests)
  add_executable(test_report ${_report_tests} $<TARGET_OBJECTS:arfds_test_main>)
  target_link_libraries(test_report PRIVATE arfds_report arfds_kernel arfds_host Catch2::Catch2)
  target_compile_definitions(test_report PRIVATE
    ARFDS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    ARFDS_BINARY="$<TARGET_FILE:arfds>")
  add_dependencies(test_report arfds)
  # The diagram SVG test reads the SVG back with pugixml (Debian libpugixml-dev).
  find_package(pugixml QUIET)
  if(pugixml_FOUND)
    target_link_libraries(test_report PRIVATE pugixml::pugixml)
  else()
    message(WARNING "report: pugixml not found (apt-get install libpugixml-dev): test_report will not build")
  endif()
  add_test(NAME report COMMAND test_report --order decl "~[doc_commands]")
  set_tests_properties(report PROPERTIES LABELS report TIMEOUT 600)
  # The docs' commands (tests/report/test_doc_commands.cpp) fly full entries and studies:
  # run in the optimised build only; under the sanitizers those code paths have their own
  # tests and the runs would take minutes.
  if(NOT ARFDS_SANITIZE)
    add_test(NAME doc_commands COMMAND test_report "[doc_commands]")
    set_tests_properties(doc_commands PROPERTIES LABELS report TIMEOUT 900)
  endif()
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/report/browser_check.cpp)
  add_executable(report_browser_check ${CMAKE_CURRENT_SOURCE_DIR}/tests/report/browser_check.cpp)
  target_compile_definitions(report_browser_check PRIVATE
    ARFDS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    ARFDS_BINARY="$<TARGET_FILE:arfds>")
  add_dependencies(report_browser_check arfds)
  add_test(NAME report_browser COMMAND report_browser_check ${CMAKE_BINARY_DIR}/report/browser)
  # 77: chromium is not installed; CTest prints the test as skipped.
  set_tests_properties(report_browser PROPERTIES LABELS report TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()
# The dispersion study's report page in chromium (docs/montecarlo.md).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/report/study_browser_check.cpp)
  add_executable(study_browser_check ${CMAKE_CURRENT_SOURCE_DIR}/tests/report/study_browser_check.cpp)
  target_compile_definitions(study_browser_check PRIVATE
    ARFDS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    ARFDS_BINARY="$<TARGET_FILE:arfds>")
  add_dependencies(study_browser_check arfds)
  add_test(NAME study_report_browser COMMAND study_browser_check ${CMAKE_BINARY_DIR}/report/study_browser)
  set_tests_properties(study_report_browser PROPERTIES LABELS "report;montecarlo" TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()
