# DAVE-ML import (daveml/): a layer above blocks/ on Debian's pugixml (libpugixml-dev).
find_package(pugixml REQUIRED)
arfds_library(arfds_daveml daveml)
target_link_libraries(arfds_daveml PUBLIC arfds_blocks pugixml::pugixml)
# The `daveml` block type and `arfds import daveml` are part of the program.
# (arfds_link_all links it into every program.)

file(GLOB daveml_tsrcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/daveml/*.cpp)
add_executable(test_daveml ${daveml_tsrcs} $<TARGET_OBJECTS:arfds_test_main>)
arfds_link_all(test_daveml)
target_link_libraries(test_daveml PRIVATE Catch2::Catch2 arfds_daveml)
target_compile_definitions(test_daveml PRIVATE
  ARFDS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  ARFDS_SHARED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared"
  ARFDS_BINARY="$<TARGET_FILE:arfds>")
add_dependencies(test_daveml arfds)
add_test(NAME daveml COMMAND test_daveml --order decl)
set_tests_properties(daveml PROPERTIES LABELS daveml TIMEOUT 600)

if(TARGET bench_daveml)
  target_link_libraries(bench_daveml PRIVATE arfds_daveml)
endif()
