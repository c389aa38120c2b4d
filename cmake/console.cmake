# The control station (docs/console.md): `arfds console`, a web page served by
# cpp-httplib (Debian's libcpp-httplib-dev) with JSON from nlohmann-json3-dev and
# dygraphs from libjs-dygraphs (served from /usr/share/javascript at run time).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json 3 REQUIRED)

set(_console_dir ${CMAKE_CURRENT_SOURCE_DIR}/console)
add_library(arfds_console STATIC ${_console_dir}/protocol.cpp ${_console_dir}/session.cpp
            ${_console_dir}/server.cpp)
target_include_directories(arfds_console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arfds_console PUBLIC arfds_kernel arfds_host arfds_report nlohmann_json::nlohmann_json
                      PkgConfig::HTTPLIB)
# The command is its own program, arfds-console, which `arfds console` execs
# (apps/cmd_console_exec.cpp): cpp-httplib and the OpenSSL it initialises at load cost
# every process about 8 ms of CPU, so only the console loads them.
add_executable(arfds-console ${_console_dir}/console_main.cpp ${_console_dir}/cmd_console.cpp)
arfds_link_all(arfds-console)
target_compile_definitions(arfds-console PRIVATE ARFDS_CONSOLE_WEB_DIR="${_console_dir}/web")
target_link_libraries(arfds-console PRIVATE arfds_console)
add_dependencies(arfds arfds-console)

# Tests (label "console"): the protocol and the session (Catch2), and the page in
# headless chromium driven through its DevTools protocol (skipped, visibly, without
# chromium or python3-websocket).
file(GLOB _console_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/console/test_*.cpp)
if(_console_tests)
  add_executable(test_console ${_console_tests} $<TARGET_OBJECTS:arfds_test_main>)
  arfds_link_all(test_console)
  target_link_libraries(test_console PRIVATE arfds_console Catch2::Catch2)
  target_compile_definitions(test_console PRIVATE
    ARFDS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    ARFDS_BINARY="$<TARGET_FILE:arfds>")
  add_dependencies(test_console arfds)
  add_test(NAME console COMMAND test_console --order decl)
  set_tests_properties(console PROPERTIES LABELS console TIMEOUT 600)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/console/browser_test.py)
  add_test(NAME console_browser
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/console/browser_test.py
                   $<TARGET_FILE:arfds> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/console/browser)
  set_tests_properties(console_browser PROPERTIES LABELS console TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
