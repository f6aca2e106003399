# Benchmarks of the flexible rig solver: each executable prints its figure and the ratio to its anchor.
add_executable(flex_bench rig_timing_bench.cc)
target_link_libraries(flex_bench PRIVATE fsdyn_flex)
