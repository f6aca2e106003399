cmake_minimum_required(VERSION 3.25)
project(fsdyn VERSION 0.1.0 LANGUAGES CXX)

# fsdyn: simulation service for fluid-structure dynamics. Layout and dependency direction: docs/design.md.
#   solvers/*  numerical libraries (Eigen + std only)
#   jobs/      proto spec -> solver inputs, validation
#   storage/   SQLite store
#   server/    fsdynd (gRPC + HTTP/JSON)
#   client/    fsdyn CLI

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(FSDYN_ALL_SOLVERS rig flex slosh swim couple)  # couple: flex + slosh FSI, after both
set(FSDYN_SOLVERS "${FSDYN_ALL_SOLVERS}" CACHE STRING "Solver libraries to build (subset of ${FSDYN_ALL_SOLVERS})")
option(FSDYN_BUILD_JOBS "Build proto and jobs (the spec -> solver seam)" ON)
option(FSDYN_BUILD_SERVICE "Build storage, server and client (needs FSDYN_BUILD_JOBS)" ON)
option(FSDYN_BUILD_TESTS "Build tests" ON)
option(FSDYN_BUILD_BENCH "Build benchmarks" ON)
option(FSDYN_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(FSDYN_BUILD_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; make fuzz)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(FSDYN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FSDYN_BUILD_FUZZ)
  # Every library is instrumented for coverage and checked by ASan/UBSan; only fuzz/ links libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
if(FSDYN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()
if(FSDYN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Unity builds for the service, client and test targets: their files nearly all parse the same heavy headers
# (gRPC with the generated service header is about 6 s per file, GoogleTest 2.5 s), so compiling them four
# to a translation unit more than halves their compile time (fsdyn: 252 s -> 70 s of CPU). Precompiled headers
# were measured slower here: the gRPC PCH is 225 MB and loading it costs more than parsing. Not used for the
# solvers, whose time goes into optimising their own code. FSDYN_UNITY=OFF builds file by file.
option(FSDYN_UNITY "Compile the service, client and test targets as unity builds" ON)
function(fsdyn_unity_build)
  if(FSDYN_UNITY)
    set_target_properties(${ARGN} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
  endif()
endfunction()

# Benchmarks are not part of `all` (so `make test` does not compile them): `make bench` builds the target
# `benches`, which depends on every executable under bench/.
add_custom_target(benches)
function(fsdyn_add_bench_dir dir)
  add_subdirectory(${dir} EXCLUDE_FROM_ALL)
  set(pending ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
  while(pending)
    list(POP_FRONT pending d)
    get_property(targets DIRECTORY ${d} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t IN LISTS targets)
      get_target_property(type ${t} TYPE)
      if(type STREQUAL "EXECUTABLE")
        add_dependencies(benches ${t})
      endif()
    endforeach()
    get_property(subdirs DIRECTORY ${d} PROPERTY SUBDIRECTORIES)
    list(APPEND pending ${subdirs})
  endwhile()
endfunction()

# What every layer shares: Status, StatusOr, FieldViolation (standard library only).
add_subdirectory(base)
# Shared solver infrastructure: SolverContext, FieldViolations, rotations, ODE integrators.
add_subdirectory(solvers/common)
if(FSDYN_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/common/CMakeLists.txt)
  add_subdirectory(tests/common)
endif()

foreach(solver IN LISTS FSDYN_SOLVERS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/solvers/${solver}/CMakeLists.txt)
    add_subdirectory(solvers/${solver})
  endif()
endforeach()

if(FSDYN_BUILD_JOBS OR FSDYN_BUILD_SERVICE)
  add_subdirectory(proto)
  add_subdirectory(examples)
  add_subdirectory(jobs)
  if(FSDYN_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/jobs/CMakeLists.txt)
    add_subdirectory(tests/jobs)
  endif()
endif()
# Solver tests and benchmarks come after jobs/, so that they can use fsdyn_jobs (if(TARGET fsdyn_jobs)).
foreach(solver IN LISTS FSDYN_SOLVERS)
  if(FSDYN_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${solver}/CMakeLists.txt)
    add_subdirectory(tests/${solver})
  endif()
  if(FSDYN_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/${solver}/CMakeLists.txt)
    fsdyn_add_bench_dir(bench/${solver})
  endif()
endforeach()

if(FSDYN_BUILD_SERVICE)
  add_subdirectory(storage)
  # results/: plots, comparisons and exports (issue 9), used by the CLI and the HTTP gateway.
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/results/CMakeLists.txt)
    add_subdirectory(results)
  endif()
  add_subdirectory(server)
  add_subdirectory(client)
  add_subdirectory(deploy)  # make install / make package: unit, config, completions, Debian package
  foreach(area IN ITEMS storage server client integration results security cluster web python_client)
    if(FSDYN_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${area}/CMakeLists.txt)
      add_subdirectory(tests/${area})
    endif()
  endforeach()
  foreach(area IN ITEMS storage server results cluster web)
    if(FSDYN_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/${area}/CMakeLists.txt)
      fsdyn_add_bench_dir(bench/${area})
    endif()
  endforeach()
  if(FSDYN_BUILD_FUZZ)
    add_subdirectory(fuzz)
  endif()
endif()
# The validation tier (reference cases, tests/validation/) and the repository checks (tests/repository/):
# last, so that they can use every library above.
foreach(area IN ITEMS validation repository)
  if(FSDYN_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${area}/CMakeLists.txt)
    add_subdirectory(tests/${area})
  endif()
endforeach()
