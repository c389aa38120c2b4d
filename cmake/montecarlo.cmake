# Monte Carlo dispersion studies (docs/montecarlo.md). The engine part
# (engine/host/montecarlo/) and the command (apps/cmd_montecarlo.cpp) are globbed
# with their layers; this adds the optional MPI backend.
#
# The backend is a module, arfds_mpi.so, beside the arfds program; arfds does not
# link MPI (Open MPI's libraries tripled the start-up of every arfds process) and
# loads the module only under an MPI launcher (apps/mpi/load_mpi_backend.cpp).
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_library(arfds_mpi MODULE ${CMAKE_CURRENT_SOURCE_DIR}/apps/mpi/montecarlo_mpi.cpp)
  # Only the header-only Distributed class of the engine: no engine objects.
  target_include_directories(arfds_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(arfds_mpi PRIVATE MPI::MPI_CXX)
  # Found from arfds's own folder (/proc/self/exe), so built there; hidden visibility:
  # it exports only its entry point.
  set_target_properties(arfds_mpi PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY $<TARGET_FILE_DIR:arfds>
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(NOT ARFDS_SANITIZE AND NOT ARFDS_TSAN AND NOT ARFDS_FUZZ)
    # Everything it uses is in MPI and the C++ runtime: the engine is not there to bind to.
    # (Sanitizer builds leave their runtime's symbols to the program, as clang's does.)
    target_link_options(arfds_mpi PRIVATE -Wl,--no-undefined)
  endif()
  target_sources(arfds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/apps/mpi/load_mpi_backend.cpp)
  target_compile_definitions(arfds PRIVATE ARFDS_MPI_MODULE="$<TARGET_FILE_NAME:arfds_mpi>")
  target_link_libraries(arfds PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(arfds arfds_mpi)  # `--target arfds` (run.sh nominal) builds the module too
  find_program(ARFDS_MPIEXEC NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})
  message(STATUS "arfds montecarlo: MPI backend on, as module arfds_mpi (${MPI_CXX_LIBRARIES})")
else()
  set(ARFDS_MPIEXEC "")
  message(STATUS "arfds montecarlo: MPI not found; `mpirun arfds montecarlo` will refuse to run")
endif()
# The scenario tests run `mpirun` when the backend is built and mpirun exists, and
# check that arfds refuses to run without its module.
if(TARGET test_scenario)
  if(MPI_CXX_FOUND AND ARFDS_MPIEXEC)
    target_compile_definitions(test_scenario PRIVATE ARFDS_MPIEXEC="${ARFDS_MPIEXEC}")
  else()
    target_compile_definitions(test_scenario PRIVATE ARFDS_MPIEXEC="")
  endif()
  if(MPI_CXX_FOUND)
    target_compile_definitions(test_scenario PRIVATE ARFDS_MPI_MODULE="$<TARGET_FILE_NAME:arfds_mpi>")
  endif()
endif()
