# Benchmarks of the rig solver (targets of issue 3 / spec 6.7); run build/<dir>/bench/rig/rig_bench.
add_executable(rig_bench rig_bench.cc)
target_link_libraries(rig_bench PRIVATE fsdyn_rig benchmark::benchmark)
