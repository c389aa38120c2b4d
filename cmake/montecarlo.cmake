# Monte Carlo dispersion studies (docs/montecarlo.md). The engine part
# (engine/host/montecarlo/) and the command (apps/cmd_montecarlo.cpp) are globbed
# with their layers; this adds the optional MPI backend to the arfds program.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_sources(arfds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/apps/mpi/montecarlo_mpi.cpp)
  target_compile_definitions(arfds PRIVATE ARFDS_MC_MPI=1)
  target_link_libraries(arfds PRIVATE MPI::MPI_CXX)
  find_program(ARFDS_MPIEXEC NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})
  message(STATUS "arfds montecarlo: MPI backend on (${MPI_CXX_LIBRARIES})")
else()
  set(ARFDS_MPIEXEC "")
  message(STATUS "arfds montecarlo: MPI not found; `mpirun arfds montecarlo` will refuse to run")
endif()
# The scenario tests run `mpirun` when the backend is built and mpirun exists.
if(TARGET test_scenario)
  if(MPI_CXX_FOUND AND ARFDS_MPIEXEC)
    target_compile_definitions(test_scenario PRIVATE ARFDS_MPIEXEC="${ARFDS_MPIEXEC}")
  else()
    target_compile_definitions(test_scenario PRIVATE ARFDS_MPIEXEC="")
  endif()
endif()
