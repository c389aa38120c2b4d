# Linear analysis (docs/linear.md): trim, linearisation, loop margins. The library is
# linear/ (on top of the engine); the commands `arfds linearize`, `arfds margins` and
# `arfds trim` are apps/cmd_linear.cpp; the tests tests/linear/, CTest label `linear`.
arfds_library(arfds_linear linear)
# The Lua bindings (linear/lua_linear.cpp: model:trim, model:linearize) use the host.
target_link_libraries(arfds_linear PUBLIC arfds_kernel arfds_host Eigen3::Eigen)
target_link_libraries(arfds PRIVATE arfds_linear)
file(GLOB _linear_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/linear/*.cpp)
if(_linear_tests)
  add_executable(test_linear ${_linear_tests} $<TARGET_OBJECTS:arfds_test_main>)
  arfds_link_all(test_linear)
  target_link_libraries(test_linear PRIVATE arfds_linear Catch2::Catch2)
  target_compile_definitions(test_linear PRIVATE
    ARFDS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    ARFDS_SHARED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared"
    ARFDS_BINARY="$<TARGET_FILE:arfds>")
  add_test(NAME linear COMMAND test_linear --order decl)
  set_tests_properties(linear PROPERTIES LABELS linear TIMEOUT 600)
endif()
# bench/bench_linear.cpp (built with ARFDS_BENCH) needs the library too.
if(TARGET bench_linear)
  target_link_libraries(bench_linear PRIVATE arfds_linear)
endif()
