# ThreadSanitizer build of the threaded tests (`./run.sh sanitize` builds it in build-tsan):
# test_tsan = the engine's concurrency test (tests/engine/test_concurrency.cpp, with the test
# blocks it flies), tests/tsan/ (the orbiter flown by two threads from one loaded diagram, a
# Monte Carlo study on a pool of two threads) and
# tests/engine/test_loaded_models.cpp (four threads loading one model at once). Only this
# program is built there: the engine, blocks and the two model layers under
# -fsanitize=thread (ARFDS_TSAN, CMakeLists.txt).
if(NOT ARFDS_TSAN)
  return()
endif()
file(GLOB _tsan_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/tsan/*.cpp)
add_executable(test_tsan ${_tsan_tests} ${CMAKE_CURRENT_SOURCE_DIR}/tests/engine/test_concurrency.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/tests/engine/test_loaded_models.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/tests/engine/test_blocks_fixture.cpp $<TARGET_OBJECTS:arfds_test_main>)
target_link_libraries(test_tsan PRIVATE arfds_kernel arfds_host arfds_blocks arfds_physics arfds_orbiter Catch2::Catch2)
target_compile_definitions(test_tsan PRIVATE ARFDS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_test(NAME tsan COMMAND test_tsan --order decl)
set_tests_properties(tsan PROPERTIES LABELS tsan TIMEOUT 600
                     ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1")
