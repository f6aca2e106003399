# Benchmarks of the swim solver: time per step at the paper's default discretisation and full Table 1 runs.
add_executable(swim_bench swim_bench.cc)
target_link_libraries(swim_bench PRIVATE fsdyn_swim benchmark::benchmark)
add_executable(swim_case_timing swim_case_timing.cc)
target_link_libraries(swim_case_timing PRIVATE fsdyn_swim)
