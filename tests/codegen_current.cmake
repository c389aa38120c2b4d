# CTest `codegen_current`: models/orbiter/generated/orbiter_tapes.cpp is what `arfds codegen`
# writes for the orbiter today. If a diagram changed, regenerate it (docs/architecture.md):
#   ./build/arfds codegen models/orbiter/orbiter.yaml --out models/orbiter/generated/orbiter_tapes.cpp
# Run as: cmake -DARFDS=<arfds> -DSRC=<source dir> -DOUT=<scratch file> -P codegen_current.cmake
execute_process(COMMAND ${ARFDS} codegen models/orbiter/orbiter.yaml --out ${OUT}
                WORKING_DIRECTORY ${SRC} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "arfds codegen failed (exit ${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}
                ${SRC}/models/orbiter/generated/orbiter_tapes.cpp RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
  message(FATAL_ERROR "models/orbiter/generated/orbiter_tapes.cpp is stale: regenerate it with\n"
          "  ./build/arfds codegen models/orbiter/orbiter.yaml --out models/orbiter/generated/orbiter_tapes.cpp")
endif()
