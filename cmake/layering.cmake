# The `layering` test: no arrow from a lower layer to a higher one. The engine's kernel
# (engine/kernel) includes nothing of its host (engine/host), and the block and model layers
# (blocks/, models/) include nothing of the host either. Run as a script (cmake -P, with
# -DSRC=<source dir>) it is the check; included from CMakeLists.txt it registers the test.
if(CMAKE_SCRIPT_MODE_FILE)
  set(bad "")
  foreach(layer engine/kernel blocks models)
    file(GLOB_RECURSE srcs ${SRC}/${layer}/*.cpp ${SRC}/${layer}/*.hpp ${SRC}/${layer}/*.h)
    foreach(f ${srcs})
      file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]engine/host/")
      foreach(l ${lines})
        file(RELATIVE_PATH rel ${SRC} ${f})
        string(APPEND bad "  ${rel}: ${l}\n")
      endforeach()
    endforeach()
  endforeach()
  if(bad)
    message(FATAL_ERROR "layering: a lower layer includes the engine's host (engine/host):\n${bad}")
  endif()
  message("layering: ok")
  return()
endif()
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_LIST_FILE})
set_tests_properties(layering PROPERTIES LABELS engine TIMEOUT 60)
# The check itself refuses a kernel header that includes the host (a fixture tree).
add_test(NAME layering_catches COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/tests/fixtures/layering
         -P ${CMAKE_CURRENT_LIST_FILE})
set_tests_properties(layering_catches PROPERTIES LABELS engine TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "engine/kernel/includes_host.hpp: #include \"engine/host/recorder.hpp\"")
