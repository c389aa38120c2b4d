cmake_minimum_required(VERSION 3.25)
project(arfds VERSION 0.1.0 LANGUAGES CXX)

# arfds: a re-creation of the Automatic Reentry Flight Dynamics Simulator (NASA TM X-3496).
# Layers, each a library: engine (knows nothing about shuttles) <- blocks (generic block
# library) <- models/physics (Earth, atmosphere, aero database, rigid body) <- models/orbiter.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(ARFDS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ARFDS_TSAN "Build with ThreadSanitizer (cmake/tsan.cmake: the threaded tests, test_tsan)" OFF)
option(ARFDS_BENCH "Build the Google Benchmark programs" ON)
option(ARFDS_FUZZ "Build the libFuzzer harnesses in fuzz/ (needs clang)" OFF)
option(ARFDS_LTO "Link-time optimisation of Release builds" ON)
# The per-pass path crosses files (a block's output() calls its model's function in another
# file: aero forces, kinematics, atmosphere); link-time inlining removes those calls. On the
# nominal entry it saves 8% of the instructions with the same results bit for bit (SSE2
# arithmetic either way: no FMA contraction is enabled).
if(ARFDS_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT ARFDS_SANITIZE AND NOT ARFDS_TSAN AND NOT ARFDS_FUZZ)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT arfds_ipo_ok OUTPUT arfds_ipo_msg LANGUAGES CXX)
  if(arfds_ipo_ok)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # GCC 12 false positive at link time inside std::string's char_traits copy.
      add_link_options(-Wno-stringop-overflow)
    endif()
  else()
    message(STATUS "arfds: no link-time optimisation (${arfds_ipo_msg})")
  endif()
endif()

# Profile-guided optimisation (run.sh builds Release this way; docs/architecture.md,
# "Profile-guided build"). ARFDS_PGO_GENERATE=DIR: an instrumented build whose programs write
# their branch and call counts to DIR when they exit. ARFDS_PGO_USE=DIR: a build optimised with
# the counts in DIR. Object files are named relative to each build directory
# (-fprofile-prefix-path), so the two builds can live in different directories. GCC keeps the
# IEEE semantics either way (no -ffast-math, no FMA on the default target): the same results
# bit for bit. Code the training run never reached (tests, benchmarks) is optimised as usual
# (-fprofile-partial-training), and a file edited since the training loses only its profile.
set(ARFDS_PGO_GENERATE "" CACHE PATH "Write a training profile to this directory (instrumented build)")
set(ARFDS_PGO_USE "" CACHE PATH "Optimise with the training profile in this directory")
if(ARFDS_PGO_GENERATE OR ARFDS_PGO_USE)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    message(FATAL_ERROR "arfds: ARFDS_PGO_GENERATE / ARFDS_PGO_USE need GCC, not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(ARFDS_PGO_GENERATE AND ARFDS_PGO_USE)
    message(FATAL_ERROR "arfds: set ARFDS_PGO_GENERATE or ARFDS_PGO_USE, not both")
  endif()
  if(ARFDS_SANITIZE OR ARFDS_FUZZ)
    message(FATAL_ERROR "arfds: profile-guided builds are Release builds, not sanitizer or fuzz builds")
  endif()
endif()
if(ARFDS_PGO_GENERATE)
  add_compile_options(-fprofile-generate=${ARFDS_PGO_GENERATE} -fprofile-prefix-path=${CMAKE_BINARY_DIR}
                      -fprofile-update=single)
  add_link_options(-fprofile-generate=${ARFDS_PGO_GENERATE})
elseif(ARFDS_PGO_USE)
  if(NOT IS_DIRECTORY "${ARFDS_PGO_USE}")
    message(FATAL_ERROR "arfds: ARFDS_PGO_USE=${ARFDS_PGO_USE} is not a directory (run the instrumented build first)")
  endif()
  add_compile_options(-fprofile-use=${ARFDS_PGO_USE} -fprofile-prefix-path=${CMAKE_BINARY_DIR}
                      -fprofile-partial-training -Wno-missing-profile -Wno-coverage-mismatch)
  add_link_options(-fprofile-use=${ARFDS_PGO_USE})
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)  # GCC 12 false positives inside std::string concatenation
endif()
if(ARFDS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # Block::work<T>() / object<T>() check the declared type, as in Debug builds (engine/kernel/block.hpp).
  add_compile_definitions(ARFDS_CHECKED_CASTS)
endif()

if(ARFDS_TSAN)
  add_compile_options(-fsanitize=thread)
  add_link_options(-fsanitize=thread)
endif()

if(ARFDS_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)  # a UBSan report ends the run: a finding
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)

# Each layer is an object library built from every .cpp in its folder. Block types register
# themselves from static initialisers, so programs link the layers' objects directly (an
# archive would drop the unreferenced registration objects).
function(arfds_library name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(${name} OBJECT ${srcs} ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

# engine/kernel: the loaded model and its runs; engine/host: scenario runs, recording, the Lua
# scenario host, Monte Carlo. No kernel file includes a host file (the `layering` test).
arfds_library(arfds_kernel engine/kernel)
target_link_libraries(arfds_kernel PUBLIC yaml-cpp Threads::Threads)
target_compile_definitions(arfds_kernel PUBLIC ARFDS_VERSION="${PROJECT_VERSION}")
arfds_library(arfds_host engine/host)
target_link_libraries(arfds_host PUBLIC arfds_kernel PkgConfig::LUA)
# glibc's vector math library (part of libc6 on x86-64) for engine/kernel/batch_math.cpp's
# four-lane atan2, sin and cos; without it each lane is a libm call.
find_library(ARFDS_LIBMVEC mvec)
if(ARFDS_LIBMVEC AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_link_libraries(arfds_kernel PUBLIC ${ARFDS_LIBMVEC})
  target_compile_definitions(arfds_kernel PUBLIC ARFDS_HAVE_LIBMVEC=1)
endif()
# The build kind `arfds --version` and the benchmarks report (engine/kernel/build_info.cpp only).
set(arfds_build_kind "${CMAKE_BUILD_TYPE}")
if(CMAKE_INTERPROCEDURAL_OPTIMIZATION)
  string(APPEND arfds_build_kind "+LTO")
endif()
if(ARFDS_PGO_GENERATE)
  string(APPEND arfds_build_kind "+PGO-instrumented")
elseif(ARFDS_PGO_USE)
  string(APPEND arfds_build_kind "+PGO")
endif()
if(ARFDS_SANITIZE)
  string(APPEND arfds_build_kind "+ASan+UBSan")
endif()
if(ARFDS_TSAN)
  string(APPEND arfds_build_kind "+TSan")
endif()
if(ARFDS_FUZZ)
  string(APPEND arfds_build_kind "+fuzz")
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/engine/kernel/build_info.cpp PROPERTIES
  COMPILE_DEFINITIONS "ARFDS_BUILD_KIND=\"${arfds_build_kind}\"")
message(STATUS "arfds: build kind ${arfds_build_kind}")
arfds_library(arfds_blocks blocks)
target_link_libraries(arfds_blocks PUBLIC arfds_kernel Eigen3::Eigen PkgConfig::MUPARSER)
arfds_library(arfds_physics models/physics)
target_link_libraries(arfds_physics PUBLIC arfds_blocks)
arfds_library(arfds_orbiter models/orbiter)
target_link_libraries(arfds_orbiter PUBLIC arfds_physics)

# Everything a program needs.
function(arfds_link_all target)
  # arfds_daveml: cmake/daveml.cmake (the `daveml` block type, on pugixml); arfds_orbiter_tapes:
  # cmake/codegen.cmake (the orbiter's compiled tapes, generated at build time).
  target_link_libraries(${target} PRIVATE arfds_kernel arfds_host arfds_blocks arfds_physics arfds_orbiter arfds_daveml
                        arfds_orbiter_tapes)
endfunction()

file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
add_executable(arfds ${app_srcs})
arfds_link_all(arfds)

# Tests: one Catch2 program per folder of tests/, registered with CTest under that label.
enable_testing()
add_library(arfds_test_main OBJECT tests/main.cpp)
target_link_libraries(arfds_test_main PUBLIC Catch2::Catch2)
target_include_directories(arfds_test_main PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(arfds_test_main PUBLIC
  ARFDS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  ARFDS_SHARED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared")
foreach(area engine blocks physics orbiter scenario)
  file(GLOB tsrcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${area}/*.cpp)
  if(tsrcs)
    add_executable(test_${area} ${tsrcs} $<TARGET_OBJECTS:arfds_test_main>)
    arfds_link_all(test_${area})
    target_link_libraries(test_${area} PRIVATE Catch2::Catch2)
    target_compile_definitions(test_${area} PRIVATE
      ARFDS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
      ARFDS_SHARED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared"
      ARFDS_BINARY="$<TARGET_FILE:arfds>")
    add_test(NAME ${area} COMMAND test_${area} --order decl)
    set_tests_properties(${area} PROPERTIES LABELS ${area} TIMEOUT 1200)
  endif()
endforeach()

if(ARFDS_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB bsrcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
    foreach(b ${bsrcs})
      get_filename_component(bn ${b} NAME_WE)
      add_executable(${bn} ${b})
      arfds_link_all(${bn})
      target_link_libraries(${bn} PRIVATE benchmark::benchmark)
      target_compile_definitions(${bn} PRIVATE ARFDS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    endforeach()
  endif()
endif()

if(ARFDS_FUZZ)
  file(GLOB fsrcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*.cpp)
  foreach(f ${fsrcs})
    get_filename_component(fn ${f} NAME_WE)
    add_executable(${fn} ${f})
    # The harnesses use the engine and the generic blocks only (no orbiter model).
    target_link_libraries(${fn} PRIVATE arfds_kernel arfds_host arfds_blocks)
    target_link_options(${fn} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# Feature areas keep their build rules in cmake/ (regression suite, run report, Monte Carlo,
# fuzzing); each file is optional so an area can be added without touching this one.
foreach(area codegen layering regression report montecarlo fuzz daveml linear console python editing tsan bench)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/${area}.cmake OPTIONAL)
endforeach()
