# Fuzzing (docs/hardening.md). CMakeLists.txt builds every fuzz/*.cpp as a
# libFuzzer program when ARFDS_FUZZ=ON (clang). Here: each harness replays its
# checked-in seed corpus as a CTest test (label "fuzz"), so a seed or a saved
# reproducer that crashes fails the build's tests; and `fuzz-<name>` targets run
# a harness for ARFDS_FUZZ_SECONDS on a scratch copy of its corpus.
if(NOT ARFDS_FUZZ)
  return()
endif()
set(ARFDS_FUZZ_SECONDS 600 CACHE STRING "Seconds per harness for the fuzz-<name> targets")
file(GLOB arfds_fuzz_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_*.cpp)
foreach(f ${arfds_fuzz_srcs})
  get_filename_component(fn ${f} NAME_WE)          # fuzz_diagram
  string(REPLACE "fuzz_" "" corpus ${fn})           # diagram
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${corpus})
  if(EXISTS ${seeds})
    add_test(NAME fuzz_${corpus}_seeds
             COMMAND ${fn} -runs=0 -timeout=10 -rss_limit_mb=2048 ${seeds})
    set_tests_properties(fuzz_${corpus}_seeds PROPERTIES LABELS fuzz TIMEOUT 300)
    add_custom_target(fuzz-${corpus}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/fuzz-work/${corpus}
      COMMAND ${CMAKE_COMMAND} -E copy_directory ${seeds} ${CMAKE_CURRENT_BINARY_DIR}/fuzz-work/${corpus}
      COMMAND $<TARGET_FILE:${fn}> -max_total_time=${ARFDS_FUZZ_SECONDS} -timeout=10
              -rss_limit_mb=2048 -print_final_stats=1
              -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/fuzz-work/${corpus}-
              ${CMAKE_CURRENT_BINARY_DIR}/fuzz-work/${corpus}
      DEPENDS ${fn} USES_TERMINAL)
  endif()
endforeach()
