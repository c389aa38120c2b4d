# The Python module `arfds` (python/, docs/python.md): pybind11 bindings (python/src) and a
# pure-Python package around them (python/arfds), laid out in ${CMAKE_BINARY_DIR}/python so
# that `PYTHONPATH=build/python /usr/bin/python3 -c "import arfds"` works. Built against
# Debian's Python 3.11 (/usr/bin/python3), whatever `python3` comes first on PATH.
option(ARFDS_PYTHON "Build the Python module (needs pybind11-dev, python3-dev, python3-numpy)" ON)
# A sanitizer build instruments the module but not Debian's python3: its tests run with the
# ASan and UBSan runtimes preloaded into the interpreter (python/run_tests.py --sanitize ON).
# ARFDS_PYTHON_SANITIZED=OFF leaves the module out of a sanitizer build instead; its `python`
# test then reports itself skipped, with the reason.
option(ARFDS_PYTHON_SANITIZED "In a sanitizer build, build the module too and run its tests with the runtimes preloaded" ON)
if(NOT ARFDS_PYTHON)
  return()
endif()
if(ARFDS_SANITIZE AND NOT ARFDS_PYTHON_SANITIZED)
  add_test(NAME python COMMAND sh -c "echo 'SKIP: the Python module is not built in sanitizer builds with -DARFDS_PYTHON_SANITIZED=OFF; its tests run in the Release build'; exit 77")
  set_tests_properties(python PROPERTIES LABELS python SKIP_RETURN_CODE 77)
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.11 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "arfds python: no Python 3 development files or pybind11; module not built")
  return()
endif()

# A shared object needs position-independent code: the layers' object libraries are compiled
# with -fPIC (their own objects, shared with the programs, which are position-independent
# executables anyway on Debian), hidden visibility, and calls that bind locally
# (-fno-semantic-interposition), so the module reuses them instead of compiling the layers a
# second time. bench_nominal's instruction count shows the programs' speed unchanged
# (docs/python.md).
# arfds_daveml: the `daveml` block type (cmake/daveml.cmake); arfds_orbiter_tapes: the orbiter's
# compiled tapes, generated at build time (cmake/codegen.cmake); as every program links them.
set(arfds_py_layers arfds_kernel arfds_host arfds_blocks arfds_physics arfds_orbiter arfds_daveml arfds_orbiter_tapes)
set_target_properties(${arfds_py_layers} PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
foreach(layer ${arfds_py_layers})
  target_compile_options(${layer} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
endforeach()

file(GLOB arfds_py_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/src/*.cpp)
pybind11_add_module(arfds_python MODULE ${arfds_py_srcs})
# Linked directly, an object library's objects are part of the module (the block types'
# registration objects included).
target_link_libraries(arfds_python PRIVATE ${arfds_py_layers})
target_include_directories(arfds_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(arfds_python PROPERTIES OUTPUT_NAME _arfds
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/arfds)

# The pure-Python package beside the extension (copied at build time, so edits show).
file(GLOB arfds_py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/arfds/*.py)
set(arfds_py_copied)
foreach(f ${arfds_py_files})
  get_filename_component(fn ${f} NAME)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/python/arfds/${fn}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${CMAKE_BINARY_DIR}/python/arfds/${fn}
                     DEPENDS ${f})
  list(APPEND arfds_py_copied ${CMAKE_BINARY_DIR}/python/arfds/${fn})
endforeach()
add_custom_target(arfds_python_package ALL DEPENDS ${arfds_py_copied})
add_dependencies(arfds_python arfds_python_package)

# pytest (python/tests) under ctest (python/run_tests.py says how a sanitizer build runs it).
add_test(NAME python COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/run_tests.py
         --pypath ${CMAKE_BINARY_DIR}/python --tests ${CMAKE_CURRENT_SOURCE_DIR}/python/tests
         --arfds $<TARGET_FILE:arfds> --src ${CMAKE_CURRENT_SOURCE_DIR}
         --work ${CMAKE_BINARY_DIR}/python-tests --sanitize ${ARFDS_SANITIZE} --cxx ${CMAKE_CXX_COMPILER})
set_tests_properties(python PROPERTIES LABELS python TIMEOUT 600 SKIP_RETURN_CODE 77)
