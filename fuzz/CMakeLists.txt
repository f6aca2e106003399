# libFuzzer targets (issue 8 "Tests: Fuzzing"; `make fuzz`, docs/operations.md "Fuzzing"). Built only with
# -DFSDYN_BUILD_FUZZ=ON and clang (Debian's clang + libclang-rt-dev: `make deps-fuzz`), in their own build
# directory, where every library is compiled with -fsanitize=fuzzer-no-link,address,undefined (top-level
# CMakeLists.txt). Each target is run for a bounded time by `make fuzz`; a crash it finds is saved under
# fuzz/regressions/<target>/ and replayed, with the seed corpus fuzz/corpus/<target>/, by
# tests/security/fuzz_regression_test.cc in the normal build (label unit).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/: libFuzzer needs clang (cmake -DCMAKE_CXX_COMPILER=clang++ -DFSDYN_BUILD_FUZZ=ON)")
endif()

add_library(fsdyn_fuzz_service STATIC fuzz_service.cc)
target_link_libraries(fsdyn_fuzz_service PUBLIC fsdyn_server_core fsdyn_client)
foreach(target IN ITEMS case_file spec_json http_request)
  add_executable(fuzz_${target} fuzz_${target}.cc)
  target_link_libraries(fuzz_${target} PRIVATE fsdyn_fuzz_service)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
