# Benchmarks of the sloshing solver (issue 5 "Speed"): executables printing their figures and the ratio to
# their anchor. Not part of `make test`.
add_executable(slosh_dam_break_bench dam_break_bench.cc)
target_link_libraries(slosh_dam_break_bench PRIVATE fsdyn_slosh)
target_include_directories(slosh_dam_break_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(slosh_dam_break_bench PRIVATE FSDYN_VALIDATION_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/validation/data"
  FSDYN_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# The tank part's I3 benchmark (issue 6).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tank/CMakeLists.txt)
  add_subdirectory(tank)
endif()
