# Compiled tapes generated at build time (docs/architecture.md, "Compiled pass plans").
# arfds_codegen (tools/codegen/) links the engine and the block layers but no generated
# file, so it builds whatever the opcodes or the diagrams have become. It writes the
# orbiter's tapes into the build tree; arfds_orbiter_tapes compiles them, and every program
# links it (arfds_link_all). The file is rewritten only when its text changes, so an edit
# that leaves the plan alone recompiles nothing.
add_executable(arfds_codegen ${CMAKE_CURRENT_SOURCE_DIR}/tools/codegen/arfds_codegen.cpp)
target_link_libraries(arfds_codegen PRIVATE arfds_kernel arfds_host arfds_blocks arfds_physics arfds_orbiter)

file(GLOB_RECURSE arfds_orbiter_model_files CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/models/orbiter/*.yaml ${CMAKE_CURRENT_SOURCE_DIR}/models/orbiter/*.csv)
set(ARFDS_ORBITER_TAPES_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/orbiter_tapes.cpp)
set(arfds_tapes_stamp ${CMAKE_CURRENT_BINARY_DIR}/generated/orbiter_tapes.stamp)
# Run from the source folder with a relative path: the file's text (and so the compiler
# cache's key) is the same in every checkout.
add_custom_command(
  OUTPUT ${arfds_tapes_stamp}
  BYPRODUCTS ${ARFDS_ORBITER_TAPES_CPP}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND arfds_codegen models/orbiter/orbiter.yaml --out ${ARFDS_ORBITER_TAPES_CPP}.new
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${ARFDS_ORBITER_TAPES_CPP}.new ${ARFDS_ORBITER_TAPES_CPP}
  COMMAND ${CMAKE_COMMAND} -E touch ${arfds_tapes_stamp}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  DEPENDS arfds_codegen ${arfds_orbiter_model_files}
  COMMENT "Generating the orbiter's compiled tapes (arfds_codegen)"
  VERBATIM)
add_custom_target(arfds_orbiter_tapes_gen DEPENDS ${arfds_tapes_stamp})
add_library(arfds_orbiter_tapes OBJECT ${ARFDS_ORBITER_TAPES_CPP})
target_include_directories(arfds_orbiter_tapes PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arfds_orbiter_tapes PUBLIC arfds_kernel arfds_host)
add_dependencies(arfds_orbiter_tapes arfds_orbiter_tapes_gen)

# tests/scenario/test_manifest_rerun.cpp reads the generated file's table of tapes.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/tests/scenario/test_manifest_rerun.cpp PROPERTIES
  COMPILE_DEFINITIONS "ARFDS_ORBITER_TAPES_CPP=\"${ARFDS_ORBITER_TAPES_CPP}\"")
