# The whole-process budget (bench/whole_process.py, docs/verification.md "Loading and the whole
# process") run once per variant as a test: every variant it cuts from
# scenarios/nominal_entry.lua must still run, write the files it should and not the ones whose
# part it cut, so the script keeps measuring what its table says when the scenario changes.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME bench_whole_process
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/whole_process.py
                   $<TARGET_FILE:arfds> ${CMAKE_CURRENT_SOURCE_DIR} --runs 1)
  set_tests_properties(bench_whole_process PROPERTIES LABELS bench TIMEOUT 300)
endif()
