# Editing diagrams and scenarios like code (issue 29): `arfds schema` and the shipped
# schemas/diagram.schema.json, the Lua API annotations scenarios/arfds.d.lua. Tests in
# tests/editing/ run the arfds binary and Debian's /usr/bin/python3 (python3-jsonschema).
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(arfds PRIVATE nlohmann_json::nlohmann_json)
file(GLOB editing_tsrcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/editing/*.cpp)
if(editing_tsrcs)
  add_executable(test_editing ${editing_tsrcs} $<TARGET_OBJECTS:arfds_test_main>)
  arfds_link_all(test_editing)  # the test main prints the build kind (engine/build_info)
  target_link_libraries(test_editing PRIVATE Catch2::Catch2)
  target_include_directories(test_editing PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_editing PRIVATE
    ARFDS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    ARFDS_BINARY="$<TARGET_FILE:arfds>")
  add_dependencies(test_editing arfds)
  add_test(NAME editing COMMAND test_editing --order decl)
  set_tests_properties(editing PROPERTIES LABELS editing TIMEOUT 600)
endif()
