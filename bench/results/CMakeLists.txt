# Results benchmarks (docs/results.md "Speed"): an executable printing each figure and its ratio to its anchor.
add_executable(fsdyn_results_bench results_bench.cc)
target_link_libraries(fsdyn_results_bench PRIVATE fsdyn_results)
